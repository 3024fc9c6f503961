#pragma once
// From a plain Gmsh mesh to the kernel's registries: nodes split per triangle where crack
// elements are wanted (FDEM), shared elsewhere (plain FEM); 4-node crack elements on the edges
// between split triangles; boundary edges by group; arrays ordered along a space-filling
// curve, cut into tiles, and the tiles coloured so that no two tiles of a colour share a node.
#include <vector>

#include "crackle/mesh_data.hpp"
#include "crackle/model.hpp"

namespace crackle {

// group_crack_law value for pre-existing fractures: crack elements with no law, broken from
// the start (contact and friction only).
inline constexpr Index kPreExistingLaw = -2;

// Elements per tile: a tile's elements and nodes (about 200 kB) stay in the core's cache while
// one thread runs it. Measured on a 1e6-triangle FDEM plate, one thread, in one process:
// tiles of 2048 run the crack stage 10-20 % faster than colouring single elements.
inline constexpr Index kTileSize = 2048;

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
