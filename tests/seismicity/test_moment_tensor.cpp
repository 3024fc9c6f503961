// Seismic sources: the moment tensor of a crack element's jump, its ISO/DC/CLVD parts, M0, Mw,
// and the crack_break detector's source columns on a hand-made model.
#include <doctest/doctest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "crackle/bulk_law.hpp"
#include "crackle/catalog.hpp"
#include "crackle/moment_tensor.hpp"
#include "crackle/post_processor.hpp"
#include "crackle/process.hpp"
#include "plugin_fixture.hpp"

using namespace crackle;
using namespace crackle::seismicity;

namespace {
constexpr double kLambda = 20e9, kMu = 12e9, kRho = 2500.0;  // nu = lambda / (2 (lambda + mu)) = 0.3125

// A linear-elastic stand-in with exact lambda and mu: the detector reads c_p, c_s and rho.
class ExactMaterial final : public BulkLaw {
 public:
  double density() const override { return kRho; }
  double youngsModulus() const override { return kMu * (3 * kLambda + 2 * kMu) / (kLambda + kMu); }
  double pWaveSpeed() const override { return std::sqrt((kLambda + 2 * kMu) / kRho); }
  double sWaveSpeed() const override { return std::sqrt(kMu / kRho); }
  double stableTimeStep(const Model&, Range, Index&) const override { return 1.0; }
  Index addForces(Model&, Range) const override { return 0; }
  double strainEnergy(const Model&, Range) const override { return 0.0; }
  void stress(const Model&, Range, double*) const override {}
};
}  // namespace

TEST_CASE("a pure opening jump gives the tensile tensor: lambda + 2 mu along n, lambda across it") {
  const double L = 0.2, u = 1e-4;
  const MomentTensor m = momentTensor(L, kLambda, kMu, 1.0, 0.0, u, 0.0);
  CHECK(m.xx == doctest::Approx(L * u * (kLambda + 2 * kMu)).epsilon(1e-14));
  CHECK(m.yy == doctest::Approx(L * u * kLambda).epsilon(1e-14));
  CHECK(m.zz == doctest::Approx(L * u * kLambda).epsilon(1e-14));
  CHECK(m.xy == 0.0);
  // Eigenvalues (l + 2m, l, l): ISO = (3 l + 2 m) / 3; deviatoric (4m/3, -2m/3, -2m/3), eps = 1/2,
  // so no double couple and CLVD = 4 m / 3: iso = (3 l + 2 m) / (3 l + 6 m), clvd = 4 m / (3 l + 6 m).
  const SourceParts s = decompose(m);
  CHECK(s.dc == doctest::Approx(0.0).epsilon(1e-12));
  CHECK(s.iso == doctest::Approx((3 * kLambda + 2 * kMu) / (3 * kLambda + 6 * kMu)).epsilon(1e-12));
  CHECK(s.clvd == doctest::Approx(4 * kMu / (3 * kLambda + 6 * kMu)).epsilon(1e-12));
  CHECK(std::string(modeName(sourceMode(s.dc))) == "I");
}

TEST_CASE("a pure slip jump gives a pure double couple with M0 = mu L W |[u]|") {
  const double L = 0.2, u = 3e-5, W = 0.5;
  const MomentTensor m = momentTensor(L, kLambda, kMu, 0.0, 1.0, u, 0.0);
  CHECK(m.xx == 0.0);
  CHECK(m.yy == 0.0);
  CHECK(m.zz == 0.0);
  CHECK(m.xy == doctest::Approx(kMu * L * u).epsilon(1e-14));
  const SourceParts s = decompose(m);
  CHECK(s.dc == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(std::abs(s.iso) < 1e-12);
  CHECK(std::abs(s.clvd) < 1e-12);
  CHECK(scalarMoment(m, W) == doctest::Approx(kMu * L * W * u).epsilon(1e-14));
  CHECK(std::string(modeName(sourceMode(s.dc))) == "II");
}

TEST_CASE("a rotated crack rotates the tensor, R M R^T, and keeps its decomposition") {
  const double L = 0.1, open = 2e-5, slip = 5e-5;
  const MomentTensor m0 = momentTensor(L, kLambda, kMu, 1.0, 0.0, open, slip);  // mixed, n = x
  const SourceParts s0 = decompose(m0);
  CHECK(s0.dc > 0.1);
  CHECK(s0.dc < 0.9);
  for (double theta : {0.3, 1.1, 2.5, -0.7}) {
    const double c = std::cos(theta), s = std::sin(theta);
    const MomentTensor m = momentTensor(L, kLambda, kMu, c, s, c * open - s * slip, s * open + c * slip);
    // R M0 R^T with R = [[c, -s], [s, c]].
    const double xx = c * c * m0.xx - 2 * c * s * m0.xy + s * s * m0.yy;
    const double yy = s * s * m0.xx + 2 * c * s * m0.xy + c * c * m0.yy;
    const double xy = c * s * (m0.xx - m0.yy) + (c * c - s * s) * m0.xy;
    const double scale = std::abs(m0.xx) + std::abs(m0.xy);
    CHECK(std::abs(m.xx - xx) < 1e-12 * scale);
    CHECK(std::abs(m.yy - yy) < 1e-12 * scale);
    CHECK(std::abs(m.xy - xy) < 1e-12 * scale);
    CHECK(m.zz == doctest::Approx(m0.zz).epsilon(1e-12));
    const SourceParts r = decompose(m);
    CHECK(r.iso == doctest::Approx(s0.iso).epsilon(1e-10));
    CHECK(r.dc == doctest::Approx(s0.dc).epsilon(1e-10));
    CHECK(r.clvd == doctest::Approx(s0.clvd).epsilon(1e-10));
    CHECK(scalarMoment(m, 1.0) == doctest::Approx(scalarMoment(m0, 1.0)).epsilon(1e-12));
  }
}

TEST_CASE("Mw = 2/3 log10 M0 - 6.07 and the circular source keeps the area of a disc of diameter L") {
  CHECK(momentMagnitude(1e9) == doctest::Approx(2.0 / 3.0 * 9 - 6.07).epsilon(1e-14));
  CHECK(momentMagnitude(std::pow(10.0, 1.5 * (-2.0 + 6.07))) == doctest::Approx(-2.0).epsilon(1e-12));
  const double L = 0.3;
  CHECK(circularSourceWidth(L) * L == doctest::Approx(std::numbers::pi * 0.25 * L * L).epsilon(1e-14));
  // Sneddon: a plane-strain crack of half-length a under a drop p opens by 2 (1 - nu) p a / mu
  // at its centre and pi (1 - nu) p a / (2 mu) on average; the stress drop from that mean returns p.
  const double nu = 0.25, p = 3e6, a = 0.5 * L;
  CHECK(stressDrop2D(std::numbers::pi * (1 - nu) * p * a / (2 * kMu), L, kMu, nu) == doctest::Approx(p).epsilon(1e-14));
}

// Two triangles sharing one crack element on x = 0 (n = +x), broken; B's nodes 3 and 4 carry the jump.
Model crackPair(double L, BulkLaw& rock) {
  Model m;
  m.nodes.resize(6);
  const double X[6] = {0, 0, -0.08, 0, 0, 0.08}, Y[6] = {0, L, 0.05, 0, L, 0.05};
  for (Index i = 0; i < 6; ++i) {
    m.nodes.X[i] = X[i];
    m.nodes.Y[i] = Y[i];
    m.nodes.mass[i] = 1.0;
    m.nodes.vx[i] = 0.1;  // kinetic energy: a magnitude
  }
  m.triangles.resize(2);
  m.triangles.nodes[0] = {0, 1, 2};
  m.triangles.nodes[1] = {3, 5, 4};
  m.triangles.material = {0, 0};
  m.materials.push_back({"rock", &rock, {}});
  m.cracks.resize(1);
  m.cracks.nodes[0] = {0, 1, 3, 4};
  m.cracks.tri_a = {0};
  m.cracks.tri_b = {1};
  m.cracks.vertex[0] = {0, 1};
  m.cracks.length0 = {L};
  m.cracks.mode = {FailureMode::ModeI};
  m.cracks.damage_I = {1.0};
  m.cracks.damage_II = {0.0};
  m.cracks.t_break = {kNaN};
  m.thickness = 1.0;

  return m;
}

TEST_CASE("crack_break writes the source of the jump gained over its window, after the window") {
  test::loadSeismicityPlugin();
  const double L = 0.1, open = 4e-5, slip = -1e-5;
  ExactMaterial rock;
  Model m = crackPair(L, rock);
  Diagnostics diags;
  const TypeEntry* entry = Registry::instance().find(EventDetector::kKind, "crack_break");
  REQUIRE(entry != nullptr);
  const Params p = validate(entry->params, YAML::Load("{source_window: 10 us}"), "scene.yaml", "events", diags);
  REQUIRE(diags.empty());
  auto detector = Registry::instance().create<EventDetector>("crack_break", p, "events");
  RunContext ctx;
  ctx.out_dir = (std::filesystem::path(CRACKLE_BINARY_DIR) / "tests" / "seismicity_tmp" / "source").string();
  std::filesystem::remove_all(ctx.out_dir);
  std::vector<Index> broke = {0};
  ctx.broke_this_step = &broke;
  REQUIRE(detector->setup(m, ctx));
  m.time = 1e-6;
  m.dt = 1e-6;
  detector->afterStep(m, ctx);  // the break: jump 0 so far
  broke.clear();
  CatalogReport rep;
  {
    std::ifstream in(ctx.out_dir + "/events.csv");
    std::string header, row;
    std::getline(in, header);
    CHECK_FALSE(std::getline(in, row));  // still inside its window
  }
  // The jump grows to (open, slip) by half the window and stays: the second half's mean is it.
  for (int step = 2; step <= 12; ++step) {
    m.time = step * 1e-6;
    const double f = std::min(1.0, (step - 1) / 5.0);
    for (Index i : {3, 4}) {
      m.nodes.ux[i] = f * open;
      m.nodes.uy[i] = f * slip;
    }
    detector->afterStep(m, ctx);
  }
  nlohmann::json summary;
  detector->finish(m, ctx, summary);
  const Catalog c = readEventsCsv(ctx.out_dir + "/events.csv", rep);
  REQUIRE(c.size() == 1);
  const MomentTensor expect = momentTensor(L, kLambda, kMu, 1.0, 0.0, open, slip);
  CHECK(c.m_xx[0] == doctest::Approx(expect.xx).epsilon(1e-12));
  CHECK(c.m_yy[0] == doctest::Approx(expect.yy).epsilon(1e-12));
  CHECK(c.m_xy[0] == doctest::Approx(expect.xy).epsilon(1e-12));
  CHECK(c.m_zz[0] == doctest::Approx(expect.zz).epsilon(1e-12));
  const double m0 = scalarMoment(expect, std::numbers::pi * L / 4);
  CHECK(c.m0[0] == doctest::Approx(m0).epsilon(1e-12));
  CHECK(c.mw[0] == doctest::Approx(2.0 / 3.0 * std::log10(m0) - 6.07).epsilon(1e-12));
  CHECK(std::abs(c.iso[0]) + std::abs(c.clvd[0]) + c.dc[0] == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(summary["event_detector"]["sources"]["events"] == 1);
  CHECK(summary["event_detector"]["sources"]["cut_short_by_the_end"] == 0);
}

TEST_CASE("an equivalent event's tensor is the sum of its elements', and 'magnitude: moment' reads Mw") {
  test::loadSeismicityPlugin();
  const auto dir = std::filesystem::path(CRACKLE_BINARY_DIR) / "tests" / "seismicity_tmp" / "moment_pipeline";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // Two elements of one fracture (they share vertex 2), one apart, and one event with no source.
  Catalog c;
  const double L = 0.05;
  const MomentTensor a = momentTensor(L, kLambda, kMu, 1, 0, 1e-5, 0), b = momentTensor(L, kLambda, kMu, 0, 1, 2e-5, 0);
  for (int i = 0; i < 4; ++i) {
    Event e;
    e.id = i + 1;
    e.time = 1e-6 * i;
    e.x = 0.1 * i;
    e.energy = 1e-6 * (i + 1);
    e.magnitude = magnitudeFromEnergy(e.energy);
    e.mode = FailureMode::ModeI;
    e.damage_I = 1;
    e.damage_II = 0;
    e.element = i;
    e.vertex_1 = i == 2 ? 10 : i + 1;
    e.vertex_2 = i == 2 ? 11 : i + 2;
    e.length = L;
    if (i < 3) {
      setSource(e, i == 1 ? b : a, circularSourceWidth(L));
      e.stress_drop = 1e6 * (i + 1);
    }
    c.push(e);
  }
  writeEventsCsv((dir / "events.csv").string(), c);
  const YAML::Node pipeline = YAML::Load(
      "- {name: fractures, type: spatial_clustering}\n"
      "- {name: clusters, type: equivalent_events}\n"
      "- {name: b_moment, type: b_value, events: raw, magnitude: moment, min_events: 2}\n");
  long clustered = -1;
  const nlohmann::json post = postProcessRun(dir.string(), pipeline, "test.yaml", dir.string(), clustered);
  CHECK(post["b_moment"]["population"]["events"] == 3);  // the event without a source is left out
  CHECK(post["b_moment"]["population"]["magnitude"] == "moment");
  CatalogReport rep;
  const Catalog back = readCatalogCsv((dir / "clustered_events.csv").string(), CatalogMapping{}, rep);
  REQUIRE(back.size() == 3);
  // Events 1 and 2 (ids 1, 2) are one fracture of length 2 L.
  CHECK(back.m_xx[0] == doctest::Approx(a.xx + b.xx).epsilon(1e-12));
  CHECK(back.m_xy[0] == doctest::Approx(a.xy + b.xy).epsilon(1e-12));
  CHECK(back.m_zz[0] == doctest::Approx(a.zz + b.zz).epsilon(1e-12));
  MomentTensor sum{a.xx + b.xx, a.yy + b.yy, a.xy + b.xy, a.zz + b.zz};
  CHECK(back.m0[0] == doctest::Approx(scalarMoment(sum, circularSourceWidth(2 * L))).epsilon(1e-12));
  CHECK(back.stress_drop[0] == doctest::Approx((1e6 + 2e6) * L * L / (4 * L * L)).epsilon(1e-12));
  CHECK(std::isnan(back.m0[2]));  // the event without a source: none for its cluster either
}

TEST_CASE("an event whose window the run's end cuts short gets the jump it has") {
  test::loadSeismicityPlugin();
  const double L = 0.1;
  ExactMaterial rock;
  Model m = crackPair(L, rock);
  Diagnostics diags;
  const TypeEntry* entry = Registry::instance().find(EventDetector::kKind, "crack_break");
  const Params p = validate(entry->params, YAML::Load("{}"), "scene.yaml", "events", diags);  // window 4 L / c_s
  auto detector = Registry::instance().create<EventDetector>("crack_break", p, "events");
  RunContext ctx;
  ctx.out_dir = (std::filesystem::path(CRACKLE_BINARY_DIR) / "tests" / "seismicity_tmp" / "cut_short").string();
  std::filesystem::remove_all(ctx.out_dir);
  std::vector<Index> broke = {0};
  ctx.broke_this_step = &broke;
  REQUIRE(detector->setup(m, ctx));
  m.time = m.dt = 1e-7;
  detector->afterStep(m, ctx);
  for (Index i : {3, 4}) m.nodes.ux[i] = 2e-5;  // opened by 20 um when the run ends, 0.1 us later
  nlohmann::json summary;
  detector->finish(m, ctx, summary);
  CatalogReport rep;
  const Catalog c = readEventsCsv(ctx.out_dir + "/events.csv", rep);
  REQUIRE(c.size() == 1);
  CHECK(c.m_xx[0] == doctest::Approx(L * 2e-5 * (kLambda + 2 * kMu)).epsilon(1e-12));
  CHECK(std::isfinite(c.mw[0]));
  CHECK(summary["event_detector"]["sources"]["cut_short_by_the_end"] == 1);
}
