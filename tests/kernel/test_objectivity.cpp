// Rigid motions give no stress: the neo-Hookean triangle is objective and exact under translation.
#include <doctest/doctest.h>

#include <cmath>

#include "crackle/bulk_law.hpp"
#include "crackle/structured_mesh.hpp"
#include "crackle_test.hpp"

using namespace crackle;

namespace {

double maxStressAfter(double angle, double tx, double ty) {
  auto sim = test::makeSimulation(structuredRectangle(8, 6, -0.3, -0.2, 0.5, 0.4), test::kRock);
  Model& m = sim->model();
  const double c = std::cos(angle), s = std::sin(angle);
  for (Index i = 0; i < m.nodes.size(); ++i) {
    const double X = m.nodes.X[i], Y = m.nodes.Y[i];
    m.nodes.ux[i] = c * X - s * Y + tx - X;
    m.nodes.uy[i] = s * X + c * Y + ty - Y;
  }
  for (const auto& g : m.materials)
    for (const Range& r : g.batches) CHECK(g.law->addForces(m, r) == 0);
  std::vector<double> stress;
  triangleStress(m, stress);
  double worst = 0;
  for (double v : stress) worst = std::max(worst, std::abs(v));
  return worst;
}

}  // namespace

TEST_CASE("a 90-degree rigid rotation gives stress below 1e-9 E") {
  CHECK(maxStressAfter(std::acos(0.0), 0, 0) < 1e-9 * 30e9);
}

TEST_CASE("a large rigid translation gives stress below 1e-9 E") {
  CHECK(maxStressAfter(0, 1.0e4, -3.0e4) < 1e-9 * 30e9);
  CHECK(maxStressAfter(0.7, 250.0, 125.0) < 1e-9 * 30e9);
}
