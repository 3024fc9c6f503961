#pragma once
// Scenes of configs/ loaded through the kernel with the plugins of this build (no field output).
#include <array>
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

// Triangle t's centroid in the reference configuration (x, y).
inline std::array<double, 2> centroid(const crackle::Model& m, crackle::Index t) {
  double cx = 0, cy = 0;
  for (crackle::Index n : m.triangles.nodes[t]) {
    cx += m.nodes.X[n] / 3;
    cy += m.nodes.Y[n] / 3;
  }
  return {cx, cy};
}

}  // namespace hydrofrac
