// The lumped injection driver against closed forms and invariants (physics.md sections 10, 16).
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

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

TEST_CASE("Sneddon: a pressurised crack's centre opening and volume are within 3 % of the closed form, the error "
          "falling with the element size") {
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
    MESSAGE("crack elements " << std::string(size) << ": centre opening " << w << " m (" << 100 * (w / w0 - 1) << " %), volume " << v
                              << " m^2 (" << 100 * (v / v0 - 1) << " %)");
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

TEST_CASE("a stiff fluid (50 GPa) pumped into a small hole runs at the automatic step and its pressure follows the "
          "quasi-static compliance of hole and fluid") {
  // p = Q t / (pi R^2 (2 (1 + nu) / E + 1 / K_f)): the hole's wall moves out by p R (1 + nu) / E.
  auto s = load("tests/fluid/scenes/stiff_fluid.yaml");
  const Model& m = s->sim->model();
  // The fluid's limit is part of the step: without it the step would be longer.
  std::string who;
  double fluid_dt = 0.0;
  for (const auto& p : s->sim->processes())
    if (p->stage() == Stage::Fluid) fluid_dt = p->stableTimeStep(m, who);
  REQUIRE(std::isfinite(fluid_dt));
  CHECK(s->stable_dt < fluid_dt);
  CHECK(s->stable_dt > 0.0);
  const double R = 5e-3, Q = 2e-5, K = 50e9;
  double worst = 0.0, kinetic_max = 0.0;
  run(*s, [&](long) {
    kinetic_max = std::max(kinetic_max, s->sim->kineticEnergy());
    if (m.time < 0.1e-3) return;
    const double closed = Q * m.time / (std::numbers::pi * R * R * (2 * (1 + kNu) / kE + 1 / K));
    worst = std::max(worst, std::abs(fluid_fixture::lastFluidRow(m)[1] / closed - 1));
  });
  MESSAGE("largest pressure error after 0.1 ms: " << 100 * worst << " %, step " << m.dt << " s (fluid alone "
                                                   << fluid_dt << " s), largest kinetic energy " << kinetic_max);
  CHECK(worst < 0.02);
  // Quasi-static: kinetic energy stays far below the work done, 1/2 p dV.
  const double p_end = fluid_fixture::lastFluidRow(m)[1];
  const double work = 0.5 * p_end * 2 * std::numbers::pi * R * R * p_end * (1 + kNu) / kE;
  CHECK(kinetic_max < 0.05 * work);
}

TEST_CASE("a step above the fluid's stable limit is refused, naming the fluid") {
  // K_f = 5e4 GPa in the small hole: the fluid sets the step.
  auto probe = load("tests/fluid/scenes/stiff_fluid.yaml", {"fluid.fluid_bulk_modulus=5e13 Pa"});
  CHECK(probe->stable_who.find("fluid") != std::string::npos);
  const std::string dt = std::to_string(1.2 * probe->stable_dt);
  try {
    load("tests/fluid/scenes/stiff_fluid.yaml", {"fluid.fluid_bulk_modulus=5e13 Pa", "time.dt=" + dt});
    FAIL("a step above the limit was accepted");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("fluid") != std::string::npos);
  }
  // At the limit itself the rank-one estimate holds: 20 000 steps at 0.98 of it stay bounded.
  auto s = load("tests/fluid/scenes/stiff_fluid.yaml", {"fluid.fluid_bulk_modulus=5e13 Pa", "time.safety=0.98"});
  CHECK_NOTHROW(run(*s, [](long) {}));
}

TEST_CASE("volume balance: injected volume = cavity change + fluid compression within 0.1 % at every check, while "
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
}

TEST_CASE("a scene without fluid runs no fluid stage and spends nothing on it") {
  auto s = load("configs/default.yaml", {"time.steps=20"});
  for (const auto& stage : s->sim->activeStages()) CHECK(stage.rfind("fluid", 0) == std::string::npos);
  run(*s, [](long) {});
  CHECK(s->sim->stageSeconds()[static_cast<size_t>(Stage::Fluid)] == 0.0);
  CHECK(s->sim->model().series.empty());
}
