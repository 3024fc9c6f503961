#pragma once
// From a plain Gmsh mesh to the kernel's registries: nodes split per triangle where crack
// elements are wanted (FDEM), shared elsewhere (plain FEM); 4-node crack elements on the edges
// between split triangles; boundary edges by group; arrays ordered along a space-filling
// curve, cut into tiles, and the tiles coloured so that no two tiles of a colour share a node.
#include <algorithm>
#include <vector>

#include "crackle/mesh_data.hpp"
#include "crackle/model.hpp"

namespace crackle {

// group_crack_law value for pre-existing fractures: crack elements with no law, broken from
// the start (contact and friction only).
inline constexpr Index kPreExistingLaw = -2;

// Triangles per tile: a 64th of the mesh, within [512, 16384]. A tile's nodes and elements
// stay in the core's caches while one thread runs it, its triangles then its crack elements.
// Small meshes get small tiles, so that each colour has tiles enough to share between threads;
// large ones large tiles, since each tile border costs shared nodes loaded once per colour
// pass. Measured on 1e6-triangle plates, one thread, against the bare loop: plain FEM 1.15
// times slower with 2048-triangle tiles, 1.08-1.12 with 8192, 1.05-1.07 with 16384.
inline constexpr Index kMinTileSize = 512, kMaxTileSize = 16384;
inline Index tileSize(Index triangles) { return std::clamp<Index>(triangles / 64, kMinTileSize, kMaxTileSize); }

struct DiscretiseOptions {
  std::vector<Index> region_material;  // per mesh region: material index (kNone: no triangles)
  std::vector<std::string> material_names;
  // Per mesh region: crack-law index for crack elements between its triangles, or kNone.
  std::vector<Index> region_crack_law;
  // Per mesh edge group: crack-law index for crack elements on its edges (bedding planes,
  // pre-existing fractures), or kNone; and the kind of interface it is.
  std::vector<Index> group_crack_law;
  std::vector<Interface> group_interface;
  std::vector<double> group_aperture;  // per mesh edge group: initial aperture (m); empty: none
  std::vector<std::string> crack_law_names;
};

void discretise(const MeshData& mesh, const DiscretiseOptions& options, Model& model);

}  // namespace crackle
