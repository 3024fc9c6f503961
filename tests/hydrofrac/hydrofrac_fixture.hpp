#pragma once
// Scenes of configs/ loaded through the kernel with the plugins of this build (no field output).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "crackle/scene.hpp"

namespace hydrofrac {

inline std::unique_ptr<crackle::Scene> load(const std::string& relative, const std::string& out_name,
                                            std::vector<std::string> overrides = {}) {
  static crackle::PluginLoader loader = [] {
    crackle::PluginLoader l;
    l.loadDirectory(std::string(CRACKLE_BINARY_DIR) + "/lib/crackle");
    return l;
  }();
  const auto out = std::filesystem::path(CRACKLE_BINARY_DIR) / "tests" / out_name;
  std::filesystem::create_directories(out);
  overrides.push_back("output.enabled=false");
  return crackle::loadScene(std::string(CRACKLE_SOURCE_DIR) + "/" + relative, overrides, out.string(), loader);
}

}  // namespace hydrofrac
