// The in-situ initial state, with its matching boundary tractions, is in equilibrium.
#include <doctest/doctest.h>

#include <yaml-cpp/yaml.h>
#include <cmath>

#include "crackle/mesh_data.hpp"
#include "crackle/structured_mesh.hpp"
#include "crackle_test.hpp"

using namespace crackle;

namespace {

double peakVelocityAfter(const MeshData& mesh, long steps) {
  auto stress = test::make<Load>("in_situ_stress", "{xx: -25 MPa, yy: -12 MPa, xy: 4 MPa}");
  auto sim = test::makeSimulation(mesh, test::kRock, {stress});
  Model& m = sim->model();
  RunContext ctx;
  double peak = 0;
  for (long k = 0; k < steps; ++k) {
    sim->step(ctx);
    for (Index i = 0; i < m.nodes.size(); ++i) peak = std::max(peak, std::hypot(m.nodes.vx[i], m.nodes.vy[i]));
  }
  return peak;
}

}  // namespace

TEST_CASE("an in-situ stressed plate without holes stays at rest: peak velocity below 1e-9 m/s after 10^3 steps") {
  const double peak =
      peakVelocityAfter(test::meshOf("{domain: {rectangle: {min: [-1, -1], max: [1, 1]}}, mesh: {size: 0.1}}"), 1000);
  MESSAGE("peak velocity: " << peak << " m/s");
  CHECK(peak < 1e-9);
}

TEST_CASE("the in-situ state is also at rest with the hole's surface carrying its traction") {
  const double peak = peakVelocityAfter(
      test::meshOf("{domain: {rectangle: {min: [-1, -1], max: [1, 1]}}, holes: [{name: borehole, center: [0, 0], "
                   "radius: 0.1, size: 0.02}], mesh: {size: 0.15}}"),
      1000);
  MESSAGE("peak velocity: " << peak << " m/s");
  CHECK(peak < 1e-9);
}

TEST_CASE("a structured plate under in-situ stress stays at rest") {
  CHECK(peakVelocityAfter(structuredRectangle(20, 20, 0, 0, 2, 2), 1000) < 1e-9);
}
