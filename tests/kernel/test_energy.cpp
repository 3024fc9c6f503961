// Undamped free vibration conserves energy; the automatic step is stable.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "crackle/structured_mesh.hpp"
#include "crackle_test.hpp"

using namespace crackle;

namespace {

// Total energy at integer steps: the kinetic energy of central differences, (1/2) m
// v(n-1/2).v(n+1/2) (the quadratic form the scheme conserves exactly for a linear system), plus
// the strain energy at u(n), over `steps` steps. Returns the largest relative drift.
double energyDrift(Simulation& sim, long steps) {
  Model& m = sim.model();
  RunContext ctx;
  std::vector<double> vx_old, vy_old;
  double e0 = -1, worst = 0;
  for (long k = 0; k < steps; ++k) {
    vx_old = m.nodes.vx;
    vy_old = m.nodes.vy;
    const double strain = sim.strainEnergy();  // at u(n)
    sim.step(ctx);
    double kinetic = 0;
    for (Index i = 0; i < m.nodes.size(); ++i) {
      kinetic += 0.5 * m.nodes.mass[i] * (vx_old[i] * m.nodes.vx[i] + vy_old[i] * m.nodes.vy[i]);
    }
    const double e = kinetic + strain;
    if (k == 0) e0 = e;
    worst = std::max(worst, std::abs(e - e0) / e0);
  }
  return worst;
}

void bendingStart(Model& m) {
  // A smooth initial velocity: the plate's low modes, free boundaries.
  for (Index i = 0; i < m.nodes.size(); ++i) {
    m.nodes.vx[i] = 0.05 * std::sin(std::numbers::pi * m.nodes.Y[i]);
    m.nodes.vy[i] = 0.05 * std::cos(std::numbers::pi * m.nodes.X[i]);
  }
}

// Random velocities excite every mode, the highest included: the one an unstable step blows up.
void randomStart(Model& m) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (Index i = 0; i < m.nodes.size(); ++i) {
    m.nodes.vx[i] = u(rng);
    m.nodes.vy[i] = u(rng);
  }
}

}  // namespace

TEST_CASE("undamped free vibration keeps total energy within 0.5 % over 10^4 steps") {
  auto sim = test::makeSimulation(structuredRectangle(16, 16, 0, 0, 1, 1), test::kRock);
  bendingStart(sim->model());
  const double drift = energyDrift(*sim, 10000);
  MESSAGE("largest energy drift: " << drift);
  CHECK(drift < 0.005);
}

TEST_CASE("the automatic step runs 10^4 steps with bounded energy, also at safety 1 and on a graded mesh") {
  // Every mode excited; an unstable step would grow the energy exponentially. Bounded here
  // means within 1 % of the start over the whole run.
  for (double safety : {0.5, 0.9, 1.0}) {
    auto sim = test::makeSimulation(structuredRectangle(12, 12, 0, 0, 1, 1), test::kRock, {}, safety);
    randomStart(sim->model());
    const double drift = energyDrift(*sim, 10000);
    MESSAGE("safety " << safety << ": largest energy drift " << drift);
    CHECK(drift < 0.01);
  }
  // Graded: a structured mesh squeezed towards one side, element sizes from 1.25e-4 to 0.14.
  MeshData graded = structuredRectangle(20, 10, 0, 0, 1, 1);
  for (double& x : graded.x) x = x * x * x;
  auto sim = test::makeSimulation(graded, test::kRock, {}, 1.0);
  randomStart(sim->model());
  const double drift = energyDrift(*sim, 10000);
  MESSAGE("graded mesh, safety 1: largest energy drift " << drift);
  CHECK(drift < 0.01);
}
