// in_situ_stress varying linearly (gradient_xx, gradient_yy, gradient_xy): its centroid stresses
// and consistent edge loads hold a plate in equilibrium, and the triangles carry the field.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "crackle/bulk_law.hpp"
#include "hydrofrac_fixture.hpp"

TEST_CASE("a linear in-situ stress without divergence holds a plate still, each triangle at its centroid's stress") {
  auto scene = hydrofrac::load("tests/hydrofrac/scenes/linear_stress_plate.yaml", "out_linear_stress");
  crackle::Simulation& sim = *scene->sim;
  const crackle::Model& m = sim.model();
  for (long k = 0; k < scene->max_steps; ++k) sim.step(scene->ctx);
  // sigma_0 = 20 MPa scale over a 2 m plate of E = 30 GPa: a strain of 1e-3, a millimetre; at
  // rest means displacements at rounding, below 1e-12 m.
  double umax = 0.0;
  for (crackle::Index n = 0; n < m.nodes.size(); ++n) umax = std::max(umax, std::hypot(m.nodes.ux[n], m.nodes.uy[n]));
  MESSAGE(m.step << " steps: largest displacement " << umax << " m");
  CHECK(umax < 1e-12);
  // Each triangle's stress is the field at its centroid: sxx = -20 MPa + 4 MPa/m (x - 0.5 m),
  // sxy = 1 MPa - 4 MPa/m y, syy = -25 MPa.
  std::vector<double> s;
  crackle::triangleStress(m, s);
  double worst = 0.0;
  for (crackle::Index t = 0; t < m.triangles.size(); ++t) {
    const auto [cx, cy] = hydrofrac::centroid(m, t);
    const double expect[3] = {-20e6 + 4e6 * (cx - 0.5), -25e6, 1e6 - 4e6 * cy};
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(s[4 * t + k] - expect[k]));
  }
  MESSAGE("largest stress error " << worst << " Pa");
  CHECK(worst < 1e-3);  // Pa: rounding on 20 MPa
}
