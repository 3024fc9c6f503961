// The triangle-count bound applies to every local size (holes, perforations, polylines,
// fracture sets), not only mesh.size, and the estimate it uses follows Gmsh's count.
#include <doctest/doctest.h>

#include <chrono>
#include <numeric>

#include "mesh_geometry.hpp"
#include "mesh_test_util.hpp"

using namespace crackle;
using namespace crackle::test;

namespace {
// The message of the InputError that buildMesh throws for `yaml`, and how long it took.
std::string refusal(const std::string& yaml, double& seconds) {
  const auto start = std::chrono::steady_clock::now();
  try {
    buildMesh(geometryParams(yaml), "");
  } catch (const InputError& e) {
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return e.what();
  }
  FAIL("no error for " << yaml);
  return {};
}

double estimate(const std::string& yaml) {
  const auto parts = mesh_detail::triangleEstimates(mesh_detail::readGeometry(geometryParams(yaml)));
  return std::accumulate(parts.begin(), parts.end(), 0.0);
}

const std::string kPlate = "{domain: {rectangle: {min: [-1, -1], max: [1, 1]}}, ";
}  // namespace

TEST_CASE("a local size of 1 nm is refused before meshing, naming its key, place, estimate and limit") {
  struct Case {
    std::string yaml, key, value;  // value: the size as written, where the error is placed
  };
  const Case cases[] = {
      {kPlate + "holes: [{name: bh, center: [0, 0], radius: 0.1, size: 1 nm}], mesh: {size: 0.1}}",
       "geometry.holes[0].size (hole 'bh'): 1e-09 m would make about", "1 nm"},
      {kPlate + "polylines: [{name: f, points: [-0.5, 0, 0.5, 0], size: 1 nm}], mesh: {size: 0.1}}",
       "geometry.polylines[0].size (polyline 'f'): 1e-09 m would make about", "1 nm"},
      {kPlate + "fracture_sets: [{name: dfn, orientation: 30 deg, spacing: 0.5, length: 0.2, size: 1 nm}], "
                "mesh: {size: 0.1}}",
       "geometry.fracture_sets[0].size (fracture set 'dfn'): 1e-09 m would make about", "1 nm"},
      // A hole of the default size whose perforations are long: the hole's size refines them too,
      // so a fine hole size is refused even where the wall alone would pass.
      {kPlate + "holes: [{name: bh, center: [0, 0], radius: 0.1, size: 200 nm, perforations: [{length: 0.8, "
                "width: 1 cm}, {direction: 180 deg, length: 0.8, width: 1 cm}]}], mesh: {size: 0.1}}",
       "geometry.holes[0].size (hole 'bh'): 2e-07 m would make about", "200 nm"},
  };
  for (const Case& c : cases) {
    double seconds = 0;
    const std::string what = refusal(c.yaml, seconds);
    INFO(what);
    const std::string place = "test.yaml:1:" + std::to_string(c.yaml.find(c.value) + 1);
    CHECK(what.find(place + ": error: " + c.key) != std::string::npos);
    CHECK(what.find("triangles (at most 50000000) with mesh.size 0.1 m") != std::string::npos);
    CHECK(seconds < 1.0);  // refused from the estimate, not after Gmsh has run out of memory
  }
  // mesh.size itself is still bounded, and named when it is what adds the most.
  double seconds = 0;
  CHECK(refusal(kPlate + "mesh: {size: 10 um}}", seconds).find("geometry.mesh.size: 1e-05 m would make about") !=
        std::string::npos);
}

TEST_CASE("a hole's perforations count in its estimate: the refused 200 nm hole passes without them") {
  // The wall alone: 2 pi 0.1 m * 0.5 m / (0.433 * 2e-7 m * 0.1 m) = 3.6e7 triangles, under the
  // limit; the two 0.8 m slots of the refused case add 3.2 m of faces, 1.9e8 triangles.
  const double wall = estimate(kPlate + "holes: [{center: [0, 0], radius: 0.1, size: 200 nm}], mesh: {size: 0.1}}");
  CHECK(wall == doctest::Approx(3.63e7).epsilon(0.01));
}

TEST_CASE("the triangle estimate of graded holes, perforations and polylines is within 15 percent of Gmsh's count") {
  const std::string scenes[] = {
      kPlate + "holes: [{center: [0, 0], radius: 0.1, size: 2 mm}], mesh: {size: 0.1}}",
      kPlate +
          "holes: [{center: [0, 0], radius: 0.1, size: 5 mm, perforations: [{length: 0.5, width: 2 cm}]}], "
          "mesh: {size: 0.08, near_distance: 0.3}}",
      kPlate + "polylines: [{name: f, points: [-0.8, -0.3, 0.8, 0.3], size: 4 mm}], mesh: {size: 0.1}}",
      kPlate + "mesh: {size: 0.02}}",
  };
  for (const std::string& yaml : scenes) {
    const double predicted = estimate(yaml);
    const double meshed = static_cast<double>(buildMesh(geometryParams(yaml), "").triangles.size());
    INFO(yaml << ": estimate " << predicted << ", Gmsh " << meshed);
    CHECK(predicted == doctest::Approx(meshed).epsilon(0.15));  // measured 0.89 to 0.99
  }
}
