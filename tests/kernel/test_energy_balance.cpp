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

// The unit square of n x n cells of `rock`, set vibrating in its low bending modes, under `loads`.
std::unique_ptr<Simulation> vibratingSquare(int n, const std::string& rock = test::kRock,
                                            const std::vector<std::shared_ptr<Process>>& loads = {}) {
  auto sim = test::makeSimulation(structuredRectangle(n, n, 0, 0, 1, 1), rock, loads);
  Model& m = sim->model();
  for (Index i = 0; i < m.nodes.size(); ++i) {
    m.nodes.vx[i] = 0.05 * std::sin(std::numbers::pi * m.nodes.Y[i]);
    m.nodes.vy[i] = 0.05 * std::cos(std::numbers::pi * m.nodes.X[i]);
  }
  return sim;
}

// A bar of nx x ny cells, `length` x `height`, of the test rock under `loads`, run `steps` steps
// under the balance: its summary, which closes to `tolerance` of the energy.
nlohmann::json loadedBar(int nx, int ny, double length, double height,
                         const std::vector<std::shared_ptr<Process>>& loads, long steps, double tolerance) {
  auto sim = test::makeSimulation(structuredRectangle(nx, ny, 0, 0, length, height), test::kRock, loads);
  const auto s = balanced(*sim, steps);
  MESSAGE(s.dump());
  CHECK(s["max_relative_residual"].get<double>() < tolerance);
  return s;
}

// The balance's InstabilityError on a run of `steps` steps checked every `every`: its message
// (a run that ends without one fails the test).
std::string stopped(Simulation& sim, long steps, long every) {
  try {
    balanced(sim, steps, {0.05, every});
  } catch (const InstabilityError& e) {
    MESSAGE(e.what());
    return e.what();
  }
  FAIL("the balance did not stop the run");
  return {};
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
  auto sim = vibratingSquare(12);
  const auto s = balanced(*sim, 3000);
  MESSAGE(s.dump());
  CHECK(s["checks"].get<long>() == 31);
  CHECK(s["max_relative_residual"].get<double>() < 2e-3);
  CHECK(s["kinetic"].get<double>() > 0.0);
  CHECK(s["complete"].get<bool>());
}

TEST_CASE("energy balance: damping's dissipation is measured, over the damping range, at the automatic step") {
  for (double xi : {0.1, 1.0, 10.0, 100.0}) {
    auto sim = vibratingSquare(8, "{E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: " + std::to_string(xi) + "}");
    const double e0 = sim->kineticEnergy();
    const auto s = balanced(*sim, 2000);
    MESSAGE("damping " << xi << ": " << s.dump());
    // Most of the start's energy is dissipated, and the balance still closes.
    CHECK(s["damping"].get<double>() > 0.3 * e0);
    CHECK(s["max_relative_residual"].get<double>() < 0.01);
  }
}

TEST_CASE("energy balance: work of a pulled bar's constraints and tractions against its energy") {
  const auto s = loadedBar(16, 4, 1, 0.25,
                           {test::make<Load>("fixed", "{boundary: [left]}"),
                            test::make<Load>("prescribed_velocity", "{boundary: [right], vx: 0.5 m/s}"),
                            test::make<Load>("boundary_traction", "{boundary: [top], pressure: 2 MPa}")},
                           4000, 1e-3);
  const double pulled = s["external_work"]["prescribed_velocity"].get<double>();
  const double pressed = s["external_work"]["boundary_traction"].get<double>();
  CHECK(pulled > 0.0);
  CHECK(pressed > 0.0);
  CHECK(s["strain"].get<double>() > 0.3 * (pulled + pressed));
}

TEST_CASE("energy balance: in-situ stress held by its tractions stores what they do") {
  loadedBar(12, 6, 1, 0.5,
            {test::make<Load>("in_situ_stress", "{xx: -20 MPa, yy: -10 MPa, xy: 3 MPa}"),
             test::make<Load>("prescribed_velocity", "{boundary: [right], vx: -0.5 m/s}"),
             test::make<Load>("fixed", "{boundary: [left]}")},
            3000, 2e-3);
}

TEST_CASE("energy balance: a force that does unreported work stops the run, naming step and place") {
  auto sim = vibratingSquare(6, test::kRock, {std::make_shared<HiddenPush>()});
  const std::string what = stopped(*sim, 2000, 10);
  CHECK(what.find("energy balance: energy created at step") != std::string::npos);
  CHECK(what.find("largest kinetic energy at node") != std::string::npos);
}

TEST_CASE("energy balance: a step 1.15 times the estimated stable limit is stopped before it inverts a triangle") {
  // Every mode excited, the step 1.15 h / c_p (1.1 runs stable on this mesh): the unstable
  // modes grow by a factor each step, checked every third step here.
  auto sim = vibratingSquare(8);
  sim->model().dt *= 1.15 / 0.5;  // past the limit, around setTimeStep's refusal
  // An unstable mode is caught by its stiffness against the step: E(n) is what the scheme
  // conserves for a linear system, unstable or not, so it is not the energy that tells.
  CHECK(stopped(*sim, 20000, 1).find("energy balance: the velocity field oscillates faster than the step can follow") !=
        std::string::npos);
}
