// The lumped injection driver against closed forms and invariants (physics.md sections 10, 16).
#include <doctest/doctest.h>

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "fluid_fixture.hpp"

using namespace crackle;
using fluid_fixture::load;

namespace {

constexpr double kE = 30e9, kNu = 0.25;

// Runs the scene to its end; `each(step)` after every step.
template <class Each>
void run(Scene& s, Each each) {
  for (long k = 0; k < s.max_steps; ++k) {
    s.sim->step(s.ctx);
    each(k);
  }
}

// Opening at the crack's centre vertex (the crack runs along y = 0 from -a to a).
double centreOpening(const Model& m) {
  double best = 1e300, opening = 0.0;
  for (Index c = 0; c < m.cracks.size(); ++c)
    for (int end = 0; end < 2; ++end) {
      const Index a = m.cracks.nodes[c][end], b = m.cracks.nodes[c][2 + end];
      if (std::abs(m.nodes.X[a]) < best) {
        best = std::abs(m.nodes.X[a]);
        opening = std::abs(m.nodes.uy[b] - m.nodes.uy[a]);
      }
    }
  REQUIRE(best < 1e-9);  // a mesh vertex sits at the centre
  return opening;
}

}  // namespace

// Skipped under ASan (three meshes, the finest 1.25 mm): gold_sneddon runs the scene sanitized.
TEST_CASE(
    "Sneddon: a pressurised crack's centre opening and volume are within 3 % of the closed form, the error "
    "falling with the element size" *
    doctest::skip(crackle::test::kSanitized)) {
  // w(0) = 4 (1 - nu^2) p a / E, V = 2 pi (1 - nu^2) p a^2 / E; a = 0.1 m, p = 10 MPa.
  const double a = 0.1, p = 10e6;
  const double w0 = 4 * (1 - kNu * kNu) * p * a / kE, v0 = 2 * std::numbers::pi * (1 - kNu * kNu) * p * a * a / kE;
  double last_w = 1.0, last_v = 1.0;
  for (const char* size : {"5 mm", "2.5 mm", "1.25 mm"}) {
    auto s = load("configs/verification/sneddon.yaml", {std::string("geometry.polylines.0.size=") + size});
    // Static: averaged over the last 0.5 ms, after the 1 ms ramp has settled.
    double w = 0.0, v = 0.0;
    long n = 0;
    const Model& m = s->sim->model();
    run(*s, [&](long) {
      if (m.time < s->end_time - 0.5e-3) return;
      w += centreOpening(m);
      v += fluid_fixture::cavityVolume(m, "crack");
      ++n;
    });
    w /= static_cast<double>(n);
    v /= static_cast<double>(n);
    const double ew = std::abs(w / w0 - 1), ev = std::abs(v / v0 - 1);
    MESSAGE("crack elements " << std::string(size) << ": centre opening " << w << " m (" << 100 * (w / w0 - 1)
                              << " %), volume " << v << " m^2 (" << 100 * (v / v0 - 1) << " %)");
    CHECK(ew < last_w);
    CHECK(ev < last_v);
    last_w = ew;
    last_v = ev;
    // The driver's own volume is the same measure.
    CHECK(fluid_fixture::lastFluidRow(m)[4] == doctest::Approx(fluid_fixture::cavityVolume(m, "crack")).epsilon(1e-9));
  }
  CHECK(last_w < 0.03);
  CHECK(last_v < 0.03);
}

// Largest relative error of the pumped hole's pressure against its quasi-static value
// p = Q t / (pi R^2 (2 (1 + nu) / E + 1 / K_f)) after 0.1 ms (the hole's wall moves out by
// p R (1 + nu) / E), and the largest kinetic energy over the work 1/2 p dV at the end.
std::pair<double, double> pumpedHoleErrors(Scene& s, double K) {
  const Model& m = s.sim->model();
  const double R = 5e-3, Q = 2e-5;
  double worst = 0.0, kinetic_max = 0.0;
  run(s, [&](long) {
    kinetic_max = std::max(kinetic_max, s.sim->kineticEnergy());
    if (m.time < 0.1e-3) return;
    const double closed = Q * m.time / (std::numbers::pi * R * R * (2 * (1 + kNu) / kE + 1 / K));
    worst = std::max(worst, std::abs(fluid_fixture::lastFluidRow(m)[1] / closed - 1));
  });
  const double p_end = fluid_fixture::lastFluidRow(m)[1];
  const double work = 0.5 * p_end * 2 * std::numbers::pi * R * R * p_end * (1 + kNu) / kE;
  return {worst, kinetic_max / work};
}

TEST_CASE(
    "a stiff fluid (50 GPa) pumped into a small hole runs at the automatic step and its pressure follows the "
    "quasi-static compliance of hole and fluid") {
  auto s = load("tests/fluid/scenes/stiff_fluid.yaml");
  const Model& m = s->sim->model();
  // The fluid's limit is part of the step: without it the step would be longer.
  std::string who;
  double fluid_dt = 0.0;
  for (const auto& p : s->sim->processes())
    if (p->stage() == Stage::Fluid) fluid_dt = p->stableTimeStep(m, who);
  REQUIRE(std::isfinite(fluid_dt));
  CHECK(s->stable_dt < fluid_dt);
  const auto [pressure_error, kinetic_share] = pumpedHoleErrors(*s, 50e9);
  MESSAGE("largest pressure error after 0.1 ms: " << 100 * pressure_error << " %, step " << m.dt << " s (fluid alone "
                                                  << fluid_dt << " s), largest kinetic energy / work "
                                                  << kinetic_share);
  CHECK(pressure_error < 0.02);
  CHECK(kinetic_share < 0.05);  // quasi-static
}

TEST_CASE(
    "a step above the fluid's stable limit is refused, naming the fluid; at 0.98 of it the run is stable and "
    "agrees with a step half as long") {
  // K_f = 5e4 GPa in the small hole: the fluid sets the step.
  const std::string stiff = "fluid.fluid_bulk_modulus=5e13 Pa";
  auto probe = load("tests/fluid/scenes/stiff_fluid.yaml", {stiff});
  CHECK(probe->stable_who.find("fluid") != std::string::npos);
  try {
    // Written in full: std::to_string's six decimals would make 1.3e-8 s a step of 0.
    std::ostringstream dt;
    dt << std::setprecision(17) << 1.2 * probe->stable_dt;
    load("tests/fluid/scenes/stiff_fluid.yaml", {stiff, "time.dt=" + dt.str()});
    FAIL("a step above the limit was accepted");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("exceeds the stable limit") != std::string::npos);
    CHECK(std::string(e.what()).find("set by injection: fluid") != std::string::npos);
  }
  // The rank-one estimate of the fluid's frequency holds: at 0.98 of the limit the energy stays
  // bounded, and the pressure (which rings about its mean: a nanometre of the wall is 1e5 Pa here)
  // has the mean over the last quarter that a step half as long gives. (It was 15 % low when
  // the step's inflow entered the pressure of its start: a lag of K_f Q dt / V.)
  double mean[2] = {0.0, 0.0};
  int k = 0;
  for (const char* safety : {"0.98", "0.49"}) {
    auto s =
        load("tests/fluid/scenes/stiff_fluid.yaml", {stiff, "time.end=0.2 ms", std::string("time.safety=") + safety});
    const Model& m = s->sim->model();
    double sum = 0.0, kinetic_max = 0.0;
    long n = 0;
    run(*s, [&](long) {
      kinetic_max = std::max(kinetic_max, s->sim->kineticEnergy());
      if (m.time < 0.15e-3) return;
      sum += fluid_fixture::lastFluidRow(m)[1];
      ++n;
    });
    mean[k++] = sum / static_cast<double>(n);
    const double p_end = fluid_fixture::lastFluidRow(m)[1];
    const double work = 0.5 * p_end * 2 * std::numbers::pi * 25e-6 * p_end * (1 + kNu) / kE;
    MESSAGE("safety " << std::string(safety) << ", " << s->max_steps << " steps of " << m.dt << " s: mean pressure "
                      << mean[k - 1] << " Pa, kinetic energy / work " << kinetic_max / work);
    // Bounded at the limit (the fluid's mode rings undamped there: its share of the work
    // depends on how the step falls against the mode, 0.9 to 18 % seen), small at half of it.
    CHECK(kinetic_max < (k == 1 ? 0.5 : 0.05) * work);
  }
  CHECK(mean[0] == doctest::Approx(mean[1]).epsilon(1e-3));
}

TEST_CASE(
    "volume balance: injected volume = cavity change + fluid compression within 0.1 % at every check, while "
    "the cavity grows into the breaking fractures") {
  auto s = load("tests/fluid/scenes/hole_breakdown.yaml");
  const Model& m = s->sim->model();
  const double K = 2.2e9, v0 = fluid_fixture::cavityVolume(m, "well");
  double worst = 0.0;
  long checks = 0;
  run(*s, [&](long) {
    // Each row the driver writes, against the geometry it was written from.
    const std::vector<double> row = fluid_fixture::lastFluidRow(m);
    const double injected = row[3];
    if (row[0] != m.time || injected <= 0.0) return;
    const double v = fluid_fixture::cavityVolume(m, "well");
    worst = std::max(worst, std::abs(injected - (v * (1 + row[1] / K) - v0)) / injected);
    ++checks;
  });
  const std::vector<double> row = fluid_fixture::lastFluidRow(m);
  MESSAGE("worst balance defect " << worst << " over " << checks << " checks; wet elements " << row[5]
                                  << ", final pressure " << row[1] << " Pa");
  CHECK(checks > 20);
  CHECK(worst < 1e-3);
  CHECK(row[5] > 5);  // the cavity did grow into the fractures
  CHECK(s->sim->brokenCount() > 5);

  // Breakdown (wet: broken): the peak pressure before the wet set first grows, from the rows.
  nlohmann::json summary;
  for (const auto& p : s->sim->processes()) p->finish(s->sim->model(), s->ctx, summary);
  const auto& rows = fluid_fixture::fluidSeries(m).rows;
  double peak = 0.0;
  for (std::size_t r = 0; r < rows.size() && rows[r + 5] == rows[5]; r += 6) peak = std::max(peak, rows[r + 1]);
  MESSAGE("breakdown " << summary["fluid"]["breakdown_pressure_Pa"] << " Pa at " << summary["fluid"]["breakdown_time_s"]
                       << " s; peak of the rows before the wet set grew " << peak << " Pa");
  CHECK(summary["fluid"]["breakdown_pressure_Pa"].get<double>() >= peak);
  CHECK(summary["fluid"]["breakdown_pressure_Pa"].get<double>() == doctest::Approx(peak).epsilon(0.01));
}

TEST_CASE("a scene without fluid runs no fluid stage and spends nothing on it") {
  auto s = load("configs/default.yaml", {"time.steps=20"});
  for (const auto& stage : s->sim->activeStages()) CHECK(stage.rfind("fluid", 0) == std::string::npos);
  run(*s, [](long) {});
  CHECK(s->sim->stageSeconds()[static_cast<size_t>(Stage::Fluid)] == 0.0);
  CHECK(s->sim->stageSeconds()[static_cast<size_t>(Stage::FluidFlow)] == 0.0);
  CHECK(s->sim->model().series.empty());
}

TEST_CASE(
    "fill: at_pumping keeps a well that is being excavated open at zero pressure until the pump starts; "
    "at_start holds its fluid from t = 0, so the well's convergence raises the pressure") {
  const std::vector<std::string> excavated = {
      "loads=[{type: in_situ_stress, xx: -20 MPa, yy: -20 MPa, boundary: [outer], excavated: [well], excavation_time: "
      "0.05 ms}, {type: absorbing_boundary, boundary: [outer]}]",
      "fluid.history={shape: table, times: [0, 0.1 ms, 0.101 ms], values: [0, 0, 1]}", "time.end=0.2 ms"};
  for (const char* fill : {"at_start", "at_pumping"}) {
    std::vector<std::string> overrides = excavated;
    overrides.push_back(std::string("fluid.fill=") + fill);
    auto s = load("tests/fluid/scenes/stiff_fluid.yaml", overrides);
    const Model& m = s->sim->model();
    double before = 0.0, after = 0.0;
    run(*s, [&](long) {
      (m.time < 0.1e-3 ? before : after) =
          std::max(m.time < 0.1e-3 ? before : after, fluid_fixture::lastFluidRow(m)[1]);
    });
    MESSAGE(std::string(fill) << ": largest pressure before the pump " << before << " Pa, after " << after << " Pa");
    if (std::string(fill) == "at_pumping") {
      CHECK(before == 0.0);
      // From then on the pumped volume alone: Q (t - 0.1 ms) over the hole's and fluid's compliance.
      const double closed = 2e-5 * 0.1e-3 / (std::numbers::pi * 25e-6 * (2 * (1 + kNu) / kE + 1 / 50e9));
      CHECK(after == doctest::Approx(closed).epsilon(0.1));
    } else {
      // The closed well converges under 20 MPa against its fluid: its area shrinks by
      // 2 (1 + nu) (sigma - p) / E and the fluid answers p = K_f dV / V, so p = sigma a / (1 + a)
      // with a = 2 K_f (1 + nu) / E.
      const double a = 2 * 50e9 * (1 + kNu) / kE;
      CHECK(before == doctest::Approx(20e6 * a / (1 + a)).epsilon(0.05));
    }
  }
}
