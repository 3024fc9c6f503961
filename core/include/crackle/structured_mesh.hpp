#pragma once
// A structured triangle mesh of a rectangle, without Gmsh: for the benchmark (exact, repeatable
// sizes) and for tests that want a regular grid.
#include "crackle/mesh_data.hpp"

namespace crackle {

// nx * ny cells, each split into two triangles along alternating diagonals (no preferred
// direction). Region "rock"; edge groups "outer", "left", "right", "bottom", "top".
MeshData structuredRectangle(Index nx, Index ny, double x0, double y0, double x1, double y1,
                             const std::string& region = "rock");

}  // namespace crackle
