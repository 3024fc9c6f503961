// The `gravity` load: a block in free fall moves by g t^2 / 2, and the work the load reports is
// the kinetic energy it gave, to round-off (the energy balance's external work).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "crackle/structured_mesh.hpp"
#include "crackle_test.hpp"

using namespace crackle;

namespace {

double totalMass(const Model& m) {
  double s = 0.0;
  for (Index i = 0; i < m.nodes.size(); ++i) s += m.nodes.mass[i];
  return s;
}

}  // namespace

TEST_CASE("gravity: a free-falling block moves by g t^2/2 and its work equals its kinetic energy gain") {
  test::loadPlugins();
  const double gx = 3.0, gy = -9.81;
  auto gravity = test::make<Load>("gravity", "{g: [3, -9.81]}");
  // An FDEM block (crack elements between every pair of triangles): the split nodes fall
  // together, so the springs stay unloaded and the fall is exact.
  auto sim = test::makeSimulation(structuredRectangle(4, 3, 0.0, 0.0, 0.4, 0.3), test::kRock, {gravity}, 0.5,
                                  "mixed_mode", "{tensile_strength: 5 MPa, cohesion: 15 MPa, G_I: 20, G_II: 100}");
  Model& m = sim->model();
  const double dt = m.dt;
  // At rest at t = 0 on the staggered grid: v(-1/2) = -g dt/2, so that v(0) = 0.
  for (Index i = 0; i < m.nodes.size(); ++i) {
    m.nodes.vx[i] = -0.5 * gx * dt;
    m.nodes.vy[i] = -0.5 * gy * dt;
  }
  const double ke0 = sim->kineticEnergy();
  RunContext ctx;
  const long steps = 2000;
  for (long k = 0; k < steps; ++k) sim->step(ctx);
  const double t = m.time;
  double worst = 0.0;
  for (Index i = 0; i < m.nodes.size(); ++i) {
    worst = std::max(worst, std::abs(m.nodes.ux[i] - 0.5 * gx * t * t) / (0.5 * std::abs(gx) * t * t));
    worst = std::max(worst, std::abs(m.nodes.uy[i] - 0.5 * gy * t * t) / (0.5 * std::abs(gy) * t * t));
  }
  MESSAGE("free fall over ", steps, " steps (t = ", t, " s): largest relative displacement error ", worst);
  CHECK(worst < 1e-9);
  // Central differences integrate a constant force exactly: f . (u(n+1) - u(n-1)) / 2 summed
  // over the steps is the kinetic energy at the last half step less the first.
  const double gain = sim->kineticEnergy() - ke0;
  const double work = sim->processes().front()->externalWork();
  MESSAGE("work ", work, " J/m against kinetic energy gain ", gain, " J/m");
  CHECK(gain > 0.0);
  CHECK(std::abs(work - gain) <= 1e-9 * gain);
  // And it is the weight times the fall: M g . u, to the half step's offset (1 / steps).
  const double drop = totalMass(m) * (gx * gx + gy * gy) * t * t / 2.0;
  CHECK(std::abs(work - drop) <= 2.0 / steps * drop);
}

TEST_CASE("gravity: a block on a fixed base comes to rest with half the gravity work in its strain (Clapeyron)") {
  test::loadPlugins();
  // Plain FEM, heavily damped, fixed at the bottom: at rest, the kinetic energy is gone and the
  // weight is in the strain: the gravity work is twice the strain energy (Clapeyron: the load
  // is applied at once, half its work is damped out).
  auto gravity = test::make<Load>("gravity", "{g: [0, -1000]}");
  auto fixed = test::make<Load>("fixed", "{boundary: [bottom]}");
  auto sim = test::makeSimulation(structuredRectangle(4, 4, 0.0, 0.0, 0.1, 0.1),
                                  "{E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 1}", {gravity, fixed}, 0.5);
  RunContext ctx;
  for (long k = 0; k < 20000; ++k) sim->step(ctx);
  double work = 0.0;
  for (const auto& p : sim->processes())
    if (p->typeName() == "gravity") work = p->externalWork();
  const double strain = sim->strainEnergy();
  MESSAGE("at rest: gravity work ", work, " J/m, strain energy ", strain, " J/m, kinetic ", sim->kineticEnergy());
  CHECK(sim->kineticEnergy() < 1e-6 * strain);
  CHECK(work == doctest::Approx(2.0 * strain).epsilon(1e-3));
}

TEST_CASE("gravity: an unknown material is refused with a did-you-mean") {
  test::loadPlugins();
  auto gravity = test::make<Load>("gravity", "{g: [0, -9.81], materials: [rokc]}");
  CHECK_THROWS_WITH_AS(test::makeSimulation(structuredRectangle(2, 2, 0.0, 0.0, 0.1, 0.1), test::kRock, {gravity}),
                       doctest::Contains("did you mean 'rock'"), InputError);
}
