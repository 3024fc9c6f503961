#pragma once
// Scenes of configs/ loaded through the kernel with the plugins of this build (no field output).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "crackle/scene.hpp"
#include "crackle_test.hpp"

namespace hydrofrac {

inline std::unique_ptr<crackle::Scene> load(const std::string& relative, const std::string& out_name,
                                            std::vector<std::string> overrides = {}) {
  return crackle::test::loadSourceScene(relative, std::move(overrides), out_name);
}

}  // namespace hydrofrac
