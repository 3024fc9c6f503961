// The penalty-spring stable step: the formula, and central differences on the spring itself
// stay bounded just below it and blow up just above it.
#include <doctest/doctest.h>

#include <cmath>

#include "crackle/crack_geometry.hpp"
#include "laws.hpp"

using namespace laws;

TEST_CASE("stable step is sqrt(2 m/k), k = max(p_n, p_t) L / h, on the smallest mass") {
  auto law = makeLaw<MixedMode>("normal_penalty: 100 GPa, shear_penalty: 400 GPa");
  auto pair = fixture::makePair(0.03, 0.01);
  const double masses[6] = {5.0, 4.0, 0.1, 3.0, 2.5, 0.05};  // apexes are not on the element
  for (int i = 0; i < 6; ++i) pair.m.nodes.mass[i] = masses[i];
  law.setup(pair.m, {0, 1});
  crackle::Index critical = crackle::kNone;
  const double dt = law.stableTimeStep(pair.m, {0, 1}, critical);
  CHECK(critical == 0);
  CHECK(dt == doctest::Approx(std::sqrt(2.0 * 2.5 / (4e11 * 0.03 / 0.01))).epsilon(1e-14));
}

namespace {
// Free vibration of B's face against A's (equal masses, both free) in the linear normal
// penalty of mode_II_slip_weakening; returns the largest opening over `steps` steps.
double vibrate(double dt_factor, int steps) {
  auto law = makeLaw<ModeIISlipWeakening>("normal_penalty: 300 GPa, shear_penalty: 100 GPa");
  auto pair = fixture::makePair(0.03, 0.01, 0.5, false, 2.0);
  law.setup(pair.m, {0, 1});
  crackle::Index critical = crackle::kNone;
  const double dt = dt_factor * law.stableTimeStep(pair.m, {0, 1}, critical);
  crackle::Nodes& n = pair.m.nodes;
  const double o0 = 1e-7;
  for (auto b : {fixture::kB1, fixture::kB2}) {
    n.ux[b] = o0 * pair.nx();
    n.uy[b] = o0 * pair.ny();
  }
  std::vector<crackle::Index> broke;
  double largest = 0.0;
  for (int k = 0; k < steps; ++k) {
    std::fill(n.fx.begin(), n.fx.end(), 0.0);
    std::fill(n.fy.begin(), n.fy.end(), 0.0);
    law.addForces(pair.m, {0, 1}, broke);
    for (crackle::Index i = 0; i < n.size(); ++i) {
      n.vx[i] += dt * n.fx[i] / n.mass[i];
      n.vy[i] += dt * n.fy[i] / n.mass[i];
      n.ux[i] += dt * n.vx[i];
      n.uy[i] += dt * n.vy[i];
    }
    largest = std::max(largest, std::abs(crackle::measureCrack(pair.m, 0).opening));
  }
  return largest / o0;
}
}  // namespace

TEST_CASE("central differences on a lone crack spring: stable below sqrt(2) times the limit, not above") {
  // Each node of a lone element is on one spring; the limit allows for two (a mesh vertex).
  CHECK(vibrate(0.98 * std::sqrt(2.0), 5000) < 10.0);
  CHECK(vibrate(1.02 * std::sqrt(2.0), 400) > 1e6);
}
