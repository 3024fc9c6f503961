#pragma once
// Scenes of configs/ loaded through the kernel with the plugins of this build, and the nodes of
// a boundary group and the internal force on them (for reaction forces).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "crackle/bulk_law.hpp"
#include "crackle/crack_law.hpp"
#include "crackle/scene.hpp"
#include "crackle_test.hpp"

namespace scene_fixture {

// Loads `relative` (from the source tree) without field output; plugins are loaded once per
// process into the global registry.
inline std::unique_ptr<crackle::Scene> load(const std::string& relative, const std::string& out_name) {
  return crackle::test::loadSourceScene(relative, {}, out_name);
}

inline std::vector<crackle::Index> groupNodes(const crackle::Model& m, const std::string& name) {
  const crackle::Index g = m.boundaryGroup(name);
  REQUIRE(g != crackle::kNone);
  std::vector<crackle::Index> nodes;
  for (crackle::Index e = 0; e < m.boundary.size(); ++e)
    if (m.boundary.group[e] == g)
      for (crackle::Index n : m.boundary.nodes[e]) nodes.push_back(n);
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

// Internal force (x, y) on `nodes` in the current state: the scene's own bulk and crack laws
// evaluated on a copy of the model (the kernel clears its force arrays within the step). The
// crack laws' damage history only takes the same maximum again when the kernel evaluates this
// state in the next step, so the run itself is unaffected. `copy` is scratch, kept between calls
// so that its arrays are reused.
inline std::array<double, 2> internalForce(const crackle::Model& m, const std::vector<crackle::Index>& nodes,
                                           crackle::Model& copy) {
  copy = m;
  std::fill(copy.nodes.fx.begin(), copy.nodes.fx.end(), 0.0);
  std::fill(copy.nodes.fy.begin(), copy.nodes.fy.end(), 0.0);
  for (const auto& material : copy.materials)
    for (const crackle::Range& r : material.batches) material.law->addForces(copy, r);
  std::vector<crackle::Index> broke;
  for (const auto& group : copy.crack_laws)
    for (const crackle::Range& r : group.batches) group.law->addForces(copy, r, broke);
  std::array<double, 2> f{0.0, 0.0};
  for (crackle::Index n : nodes) {
    f[0] += copy.nodes.fx[n];
    f[1] += copy.nodes.fy[n];
  }
  return f;
}

}  // namespace scene_fixture
