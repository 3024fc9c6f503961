// The energy balance closes on runs that are right, and stops (exit 3) runs that make energy.
#include <doctest/doctest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "crackle/energy_balance.hpp"
#include "crackle/error.hpp"
#include "crackle/structured_mesh.hpp"
#include "crackle_test.hpp"

using namespace crackle;

namespace {

// Runs `steps` steps under the balance; returns its summary block.
nlohmann::json balanced(Simulation& sim, long steps, EnergyGuardSettings settings = {}) {
  EnergyBalance energy(sim, settings);
  RunContext ctx;
  for (long k = 0; k < steps; ++k) {
    sim.step(ctx);
    energy.afterStep(steps - k - 1);
  }
  return energy.summary();
}

void bendingStart(Model& m) {
  for (Index i = 0; i < m.nodes.size(); ++i) {
    m.nodes.vx[i] = 0.05 * std::sin(std::numbers::pi * m.nodes.Y[i]);
    m.nodes.vy[i] = 0.05 * std::cos(std::numbers::pi * m.nodes.X[i]);
  }
}

// A load that pushes every node and does not say so: energy from nowhere, as far as the
// balance can tell, the signature of a scheme gone wrong.
class HiddenPush final : public Load {
 public:
  void addForces(Model& m) override {
    for (Index i = 0; i < m.nodes.size(); ++i) m.nodes.fx[i] += 1e3 * m.nodes.mass[i];
  }
};

}  // namespace

TEST_CASE("energy balance: undamped free vibration closes to 2e-3 of the energy") {
  // The balance's measure exceeds what central differences conserve by at most (omega dt)^2 / 2
  // of each mode's kinetic energy (energy_balance.cpp), an oscillation, not a drift: 5.2e-4
  // measured at safety 0.5 on these low modes.
  auto sim = test::makeSimulation(structuredRectangle(12, 12, 0, 0, 1, 1), test::kRock);
  bendingStart(sim->model());
  const auto s = balanced(*sim, 3000);
  MESSAGE(s.dump());
  CHECK(s["checks"].get<long>() == 31);
  CHECK(s["max_relative_residual"].get<double>() < 2e-3);
  CHECK(s["kinetic"].get<double>() > 0.0);
  CHECK(s["complete"].get<bool>());
}

TEST_CASE("energy balance: damping's dissipation is measured, over the damping range, at the automatic step") {
  for (double xi : {0.1, 1.0, 10.0, 100.0}) {
    const std::string rock = "{E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: " + std::to_string(xi) + "}";
    auto sim = test::makeSimulation(structuredRectangle(8, 8, 0, 0, 1, 1), rock);
    bendingStart(sim->model());
    const double e0 = sim->kineticEnergy();
    const auto s = balanced(*sim, 2000);
    MESSAGE("damping " << xi << ": " << s.dump());
    // Most of the start's energy is dissipated, and the balance still closes.
    CHECK(s["damping"].get<double>() > 0.3 * e0);
    CHECK(s["max_relative_residual"].get<double>() < 0.01);
  }
}

TEST_CASE("energy balance: work of a pulled bar's constraints and tractions against its energy") {
  auto left = test::make<Load>("fixed", "{boundary: [left]}");
  auto right = test::make<Load>("prescribed_velocity", "{boundary: [right], vx: 0.5 m/s}");
  auto top = test::make<Load>("boundary_traction", "{boundary: [top], pressure: 2 MPa}");
  auto sim = test::makeSimulation(structuredRectangle(16, 4, 0, 0, 1, 0.25), test::kRock, {left, right, top});
  const auto s = balanced(*sim, 4000);
  MESSAGE(s.dump());
  const double pulled = s["external_work"]["prescribed_velocity"].get<double>();
  const double pressed = s["external_work"]["boundary_traction"].get<double>();
  CHECK(pulled > 0.0);
  CHECK(pressed > 0.0);
  CHECK(s["strain"].get<double>() > 0.3 * (pulled + pressed));
  CHECK(s["max_relative_residual"].get<double>() < 1e-3);
}

TEST_CASE("energy balance: in-situ stress held by its tractions stores what they do") {
  auto stress = test::make<Load>("in_situ_stress", "{xx: -20 MPa, yy: -10 MPa, xy: 3 MPa}");
  auto push = test::make<Load>("prescribed_velocity", "{boundary: [right], vx: -0.5 m/s}");
  auto hold = test::make<Load>("fixed", "{boundary: [left]}");
  auto sim = test::makeSimulation(structuredRectangle(12, 6, 0, 0, 1, 0.5), test::kRock, {stress, push, hold});
  const auto s = balanced(*sim, 3000);
  MESSAGE(s.dump());
  CHECK(s["max_relative_residual"].get<double>() < 2e-3);
}

TEST_CASE("energy balance: a force that does unreported work stops the run, naming step and place") {
  auto sim = test::makeSimulation(structuredRectangle(6, 6, 0, 0, 1, 1), test::kRock, {std::make_shared<HiddenPush>()});
  bendingStart(sim->model());
  try {
    balanced(*sim, 2000, {0.05, 10});
    FAIL("the balance did not stop the run");
  } catch (const InstabilityError& e) {
    const std::string what = e.what();
    MESSAGE(what);
    CHECK(what.find("energy balance: energy created at step") != std::string::npos);
    CHECK(what.find("largest kinetic energy at node") != std::string::npos);
  }
}

TEST_CASE("energy balance: a step 1.15 times the estimated stable limit is stopped before it inverts a triangle") {
  // Every mode excited, the step 1.15 h / c_p (1.1 runs stable on this mesh): the unstable
  // modes grow by a factor each step, checked every third step here.
  auto sim = test::makeSimulation(structuredRectangle(8, 8, 0, 0, 1, 1), test::kRock);
  Model& m = sim->model();
  bendingStart(m);
  m.dt *= 1.15 / 0.5;  // past the limit, around setTimeStep's refusal
  try {
    balanced(*sim, 20000, {0.05, 1});
    FAIL("an unstable step ran to its end");
  } catch (const InstabilityError& e) {
    const std::string what = e.what();
    MESSAGE(what);
    // An unstable mode is caught by its stiffness against the step: E(n) is what the scheme
    // conserves for a linear system, unstable or not, so it is not the energy that tells.
    CHECK(what.find("energy balance: the velocity field oscillates faster than the step can follow") !=
          std::string::npos);
  }
}
