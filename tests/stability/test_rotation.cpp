// A large rotation of an FDEM block (a crack element on every edge between its triangles, whose
// nodes are split): a quarter turn from an initial angular velocity.
// Objectivity: the rotation makes no strain beyond the centrifugal stretch (a formulation that
// is not objective strains by 1 - cos(theta), about 0.3 at 45 degrees); energy is conserved
// without damping; and the block ends turned by 90 degrees.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "crackle/structured_mesh.hpp"
#include "crackle_test.hpp"

using namespace crackle;

TEST_CASE(
    "stability: an FDEM block turned by 90 degrees stays unstrained, keeps its energy and ends a quarter turn on") {
  test::loadPlugins();
  const double L = 0.1, c = L / 2;
  auto sim = test::makeSimulation(structuredRectangle(6, 6, 0.0, 0.0, L, L), test::kRock, {}, 0.5, "mixed_mode",
                                  "{tensile_strength: 5 MPa, cohesion: 15 MPa, G_I: 20, G_II: 100}");
  Model& m = sim->model();
  // A quarter turn in 2 ms: omega = 785 rad/s, the centrifugal stress rho omega^2 c^2 = 4.2 MPa,
  // strain 1.4e-4.
  const double t_end = 2e-3, omega = 0.5 * std::numbers::pi / t_end;
  for (Index i = 0; i < m.nodes.size(); ++i) {
    m.nodes.vx[i] = -omega * (m.nodes.Y[i] - c);
    m.nodes.vy[i] = omega * (m.nodes.X[i] - c);
  }
  const double e0 = sim->kineticEnergy();
  const long steps = std::lround(t_end / m.dt);
  m.dt = t_end / static_cast<double>(steps);  // a little shorter, to end at t_end
  RunContext ctx;
  double worst_strain = 0.0, worst_drift = 0.0;
  for (long k = 0; k < steps; ++k) {
    sim->step(ctx);
    worst_strain = std::max(worst_strain, sim->strainEnergy() / e0);
    worst_drift = std::max(worst_drift, std::abs(sim->kineticEnergy() + sim->strainEnergy() - e0) / e0);
  }
  // The turn: each node's position relative to the centre against the reference one rotated
  // by 90 degrees (x, y) -> (-y, x), relative to the half width.
  double worst_place = 0.0;
  for (Index i = 0; i < m.nodes.size(); ++i) {
    const double rx = m.nodes.X[i] - c, ry = m.nodes.Y[i] - c;
    worst_place = std::max(worst_place, std::hypot(m.nodes.x(i) - c + ry, m.nodes.y(i) - c - rx) / c);
  }
  MESSAGE(steps, " steps: strain energy at most ", worst_strain, " of the kinetic, energy drift ", worst_drift,
          ", position off the quarter turn by ", worst_place, " of the half width; ", sim->brokenCount(),
          " crack elements broke");
  // Centrifugal stretch: strain energy ~ (rho omega^2 c^2)^2 / E per volume against
  // rho omega^2 c^2 / 3: a ratio of about 1e-4; the non-objective 1 - cos would give ~ 1.
  CHECK(worst_strain < 1e-3);
  // Undamped: the springs' energy (not in strainEnergy) is of the order of the bulk's.
  CHECK(worst_drift < 2e-3);
  // The centrifugal stretch moves nodes by about 1e-4 c; the step's phase error is O(dt^2).
  CHECK(worst_place < 1e-3);
  CHECK(sim->brokenCount() == 0);  // the springs see no spurious stretch
}
