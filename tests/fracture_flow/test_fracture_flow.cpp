// The fracture_flow driver through the kernel (tests/fracture_flow/scenes/open_fracture.yaml):
// the mass balance against the geometry with Carter leak-off, and the shut-in.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>

#include "crackle/crack_geometry.hpp"
#include "fluid_fixture.hpp"

using namespace crackle;

namespace {
constexpr double kK = 2.2e9, kLeak = 1e-4, kMinAperture = 1e-6;
const char* const kScene = "tests/fracture_flow/scenes/open_fracture.yaml";

Index group(const Model& m, const std::string& name) {
  for (std::size_t g = 0; g < m.interface_names.size(); ++g)
    if (m.interface_names[g] == name) return static_cast<Index>(g);
  FAIL("no interface " << name);
  return kNone;
}

// Fluid in the network, written out again from the geometry and the `fluid_pressure` field:
// each full wet element of the fracture (p > 0) holds V (1 + p / K_f), V = max(area between its
// faces + initial aperture x length, min_aperture x length); the notch (the well) its own volume
// at the well's pressure. An element at p = 0 holds less than V (it is filling, or the leak-off
// has drained it): its content is the driver's `fluid_stored`, checked to be at most V. Also the
// fracture's wet length and the share of the fluid measured from the geometry.
struct Content {
  double fluid = 0, wet_length = 0, from_geometry = 0;
  bool consistent = true;
};
Content content(const Model& m, Index notch) {
  const std::vector<double> wet = fluid_fixture::field(m, "wet"), p = fluid_fixture::field(m, "fluid_pressure");
  const std::vector<double> stored = fluid_fixture::field(m, "fluid_stored");
  Content out;
  for (Index c = 0; c < m.cracks.size(); ++c) {
    if (wet[static_cast<std::size_t>(c)] == 0.0) continue;
    const double L = m.cracks.length0[c];
    double v = crackArea(m, c) + m.cracks.aperture0[c] * L;
    if (m.cracks.group[c] != notch) {
      v = std::max(v, kMinAperture * L);
      out.wet_length += L;
    }
    const double pc = p[static_cast<std::size_t>(c)];
    if (pc > 0.0 || m.cracks.group[c] == notch) {
      out.fluid += v * (1 + pc / kK);
      out.from_geometry += v * (1 + pc / kK);
    } else {
      const double held = stored[static_cast<std::size_t>(c)];
      out.consistent = out.consistent && held <= v * (1 + 1e-12) && held >= 0.0;
      out.fluid += held;
    }
  }
  return out;
}

// The `fluid_pressure` of the fracture's element farthest from the well along x (the notch,
// the well itself, left out).
double farEndPressure(const Model& m, Index notch) {
  const std::vector<double> p = fluid_fixture::field(m, "fluid_pressure");
  double far = 0.0, far_x = 0.0;
  for (Index c = 0; c < m.cracks.size(); ++c) {
    const double x = std::abs(m.nodes.X[m.cracks.nodes[c][0]]);
    if (m.cracks.group[c] != notch && x > far_x) {
      far_x = x;
      far = p[static_cast<std::size_t>(c)];
    }
  }
  return far;
}
}  // namespace

TEST_CASE(
    "fracture_flow mass balance: injected = stored (from the geometry and the pressures) + leaked off "
    "(Carter's 4 C_L L sqrt(t)) within 0.1 % at every row while the pump runs, and the pressure drops along "
    "the fracture") {
  auto s = fluid_fixture::load(kScene, {"time.end=1 ms"});
  const Model& m = s->sim->model();
  const Index notch = group(m, "notch");
  const Content start = content(m, notch);
  REQUIRE(start.wet_length == doctest::Approx(0.2 - 0.008).epsilon(1e-6));  // the fracture is wet from t = 0
  double worst = 0.0, leaked_share = 0.0, worst_drop = 1.0, geometry_share = 1.0;
  long checks = 0;
  for (long k = 0; k < s->max_steps; ++k) {
    s->sim->step(s->ctx);
    const std::vector<double> row = fluid_fixture::lastFluidRow(m);
    if (row[0] != m.time || row[3] <= 0.0) continue;
    const Content now = content(m, notch);
    CHECK(now.consistent);
    geometry_share = now.from_geometry / now.fluid;  // at the last row
    const double leaked = 4 * kLeak * now.wet_length * std::sqrt(m.time);
    worst = std::max(worst, std::abs(row[3] - (now.fluid - start.fluid) - leaked) / row[3]);
    leaked_share = leaked / row[3];
    ++checks;
    // The far end of the fracture against the well, once the pump has run for 0.2 ms.
    if (m.time > 0.25e-3) {
      worst_drop = std::min(worst_drop, 1.0 - farEndPressure(m, notch) / row[1]);
    }
  }
  nlohmann::json summary;
  for (const auto& p : s->sim->processes()) p->finish(s->sim->model(), s->ctx, summary);
  MESSAGE("worst balance defect " << worst << " over " << checks << " rows; leaked share " << leaked_share
                                  << "; share of the fluid from the geometry at the end " << geometry_share
                                  << "; smallest relative drop from the well to the far end " << worst_drop
                                  << "; summary " << summary["fluid"].dump());
  CHECK(checks > 50);
  CHECK(worst < 1e-3);
  CHECK(leaked_share > 0.1);    // the leak-off is a sizeable part of the balance
  CHECK(geometry_share > 0.5);  // and by the end most of the fluid is measured from the geometry
  CHECK(summary["fluid"]["volume_balance_error"].get<double>() < 1e-9);
  CHECK(summary["fluid"]["flow_substeps_max_per_step"].get<long>() > 1);
  CHECK(worst_drop > 0.05);  // viscosity: the far end lags the well
  // The kernel clocks the flow apart from the driver's forces (stage fluid_flow), and lists it.
  const auto stages = s->sim->activeStages();
  CHECK(std::find(stages.begin(), stages.end(), "fluid_flow:fracture_flow") != stages.end());
  CHECK(s->sim->stageSeconds()[static_cast<size_t>(Stage::FluidFlow)] > 0.0);
  CHECK(s->sim->stageSeconds()[static_cast<size_t>(Stage::Fluid)] > 0.0);
}

TEST_CASE(
    "shut-in: after the pump stops the well pressure falls monotonically as the fluid spreads and leaks off, "
    "and the run stays bounded") {
  auto s = fluid_fixture::load(kScene);
  const Model& m = s->sim->model();
  // The well pressure at every fortieth of the shut-in (from 1.02 ms, the rate zero since 1.01 ms).
  std::vector<double> p;
  double p_shut = 0.0, next = 1.02e-3, kinetic_max = 0.0;
  for (long k = 0; k < s->max_steps; ++k) {
    s->sim->step(s->ctx);
    const std::vector<double> row = fluid_fixture::lastFluidRow(m);
    if (m.time <= 1.0e-3) p_shut = row[1];
    if (m.time < next) continue;
    REQUIRE(row[2] == 0.0);  // the pump is off
    p.push_back(row[1]);
    kinetic_max = std::max(kinetic_max, s->sim->kineticEnergy());
    next += 0.98e-3 / 40;
  }
  nlohmann::json summary;
  for (const auto& pr : s->sim->processes()) pr->finish(s->sim->model(), s->ctx, summary);
  std::string trace;
  for (double x : p) trace += std::to_string(x / 1e6) + " ";
  MESSAGE("pressure at shut-in " << p_shut / 1e6 << " MPa; after (MPa): " << trace << "; leaked "
                                 << summary["fluid"]["leaked_m2"] << " of " << summary["fluid"]["injected_m2"]
                                 << " m^2");
  REQUIRE(p.size() >= 35);
  CHECK(p.front() < p_shut);
  for (std::size_t i = 1; i < p.size(); ++i) CHECK(p[i] <= p[i - 1]);
  CHECK(std::isfinite(p.back()));
  // The fluid has spread: the far end of the fracture (at 0.22 of the well's pressure while the
  // pump ran) is within 10 % of the well at the end; spreading and leak-off took at least 40 %
  // off the well's pressure (46 % measured).
  const double far = farEndPressure(m, group(m, "notch"));
  MESSAGE("at the end: far end " << far / 1e6 << " MPa, well " << p.back() / 1e6 << " MPa; largest kinetic energy "
                                 << kinetic_max << " J/m against the final strain energy " << s->sim->strainEnergy());
  CHECK(far > 0.9 * p.back());
  CHECK(p.back() < 0.6 * p_shut);
  CHECK(kinetic_max < 0.01 * s->sim->strainEnergy());  // quasi-static throughout: nothing rings up
}
