#pragma once
// Scenes of configs/ loaded through the kernel with the plugins of this build, and the nodes of
// a boundary group (for reaction forces).
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "crackle/scene.hpp"

namespace scene_fixture {

// Loads `relative` (from the source tree) without field output; plugins are loaded once per
// process into the global registry.
inline std::unique_ptr<crackle::Scene> load(const std::string& relative, const std::string& out_name) {
  static crackle::PluginLoader loader = [] {
    crackle::PluginLoader l;
    l.loadDirectory(std::string(CRACKLE_BINARY_DIR) + "/lib/crackle");
    return l;
  }();
  const auto out = std::filesystem::path(CRACKLE_BINARY_DIR) / "tests" / out_name;
  std::filesystem::create_directories(out);
  return crackle::loadScene(std::string(CRACKLE_SOURCE_DIR) + "/" + relative, {"output.enabled=false"},
                            out.string(), loader);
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

}  // namespace scene_fixture
