// Pre-existing fractures as sets by orientation, spacing and length: conforming in the mesh,
// and crack elements broken from the start (contact and friction only).
#include <doctest/doctest.h>

#include <yaml-cpp/yaml.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>

#include "crackle/mesh_data.hpp"
#include "crackle/scene.hpp"
#include "crackle_test.hpp"

using namespace crackle;

TEST_CASE(
    "a fracture set is meshed conforming: every edge of its group runs at the set's angle, on traces one spacing "
    "apart") {
  const MeshData mesh = test::meshOf(R"({
      domain: {rectangle: {min: [0, 0], max: [1.0, 1.0]}},
      fracture_sets: [{name: joints, orientation: 30 deg, spacing: 0.2, length: 0.3, gap: 0.1, seed: 7}],
      mesh: {size: 0.05}})");
  Index group = kNone;
  for (size_t k = 0; k < mesh.edge_group_names.size(); ++k)
    if (mesh.edge_group_names[k] == "joints") group = static_cast<Index>(k);
  REQUIRE(group != kNone);
  const double th = std::numbers::pi / 6, dx = std::cos(th), dy = std::sin(th);
  std::vector<double> offsets;
  double total = 0;
  for (size_t e = 0; e < mesh.edges.size(); ++e) {
    if (mesh.edge_group[e] != group) continue;
    const auto [a, b] = mesh.edges[e];
    const double ex = mesh.x[b] - mesh.x[a], ey = mesh.y[b] - mesh.y[a], L = std::hypot(ex, ey);
    CHECK(std::abs(ex * dy - ey * dx) < 1e-9 * L);  // parallel to the set
    total += L;
    offsets.push_back(-dy * mesh.x[a] + dx * mesh.y[a]);  // distance along the set's normal
  }
  std::sort(offsets.begin(), offsets.end());
  std::vector<double> traces;
  for (double o : offsets)
    if (traces.empty() || o - traces.back() > 1e-9) traces.push_back(o);
  REQUIRE(traces.size() >= 3);
  for (size_t k = 1; k < traces.size(); ++k) CHECK(traces[k] - traces[k - 1] == doctest::Approx(0.2).epsilon(1e-9));
  // Persistence length / (length + gap) = 0.75 of the traces' length inside the square.
  MESSAGE("traces " << traces.size() << ", fracture length " << total << " m");
  CHECK(total > 0.5);
}

TEST_CASE("a scene's pre_existing fracture set becomes crack elements broken from the start") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "crackle_test_fracture_sets";
  fs::create_directories(dir);
  const fs::path scene = dir / "dfn.yaml";
  std::ofstream(scene) << R"(
geometry:
  domain: {rectangle: {min: [0, 0], max: [1 m, 1 m]}}
  fracture_sets: [{name: joints, orientation: 60 deg, spacing: 0.25 m, length: 0.4 m, seed: 3}]
  mesh: {size: 0.05 m}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3}
cracks:
  law: {type: mixed_mode, tensile_strength: 5 MPa, cohesion: 15 MPa, G_I: 10 J/m^2, G_II: 50 J/m^2}
  interfaces: [{group: joints, kind: pre_existing}]
time: {steps: 10}
output: {enabled: false}
)";
  test::loadPlugins();
  PluginLoader loader;
  auto s = loadScene(scene.string(), {}, (dir / "out").string(), loader);
  const Model& m = s->sim->model();
  Index pre = 0, rock = 0;
  for (Index c = 0; c < m.cracks.size(); ++c) {
    if (m.cracks.interface[c] == Interface::PreExisting) {
      ++pre;
      CHECK(m.cracks.broken[c] == 1);
    } else {
      ++rock;
      CHECK(m.cracks.broken[c] == 0);
    }
  }
  MESSAGE(pre << " pre-existing and " << rock << " intact crack elements");
  CHECK(pre > 10);
  CHECK(rock > 100);
  // The pre-existing ones are in no crack-law batch: no law runs them.
  Index batched = 0;
  for (const auto& g : m.crack_laws)
    for (const Range& r : g.batches) batched += r.size();
  CHECK(batched == rock);
  fs::remove_all(dir);
}
