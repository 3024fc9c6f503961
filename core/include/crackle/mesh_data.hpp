#pragma once
// A plain (shared-vertex) triangle mesh as Gmsh gives it, before the kernel splits nodes for
// crack elements. Made from the scene's geometry block or read from a .msh file.
#include <array>
#include <string>
#include <vector>

#include "crackle/error.hpp"
#include "crackle/model.hpp"
#include "crackle/params.hpp"

namespace crackle {

struct MeshData {
  std::vector<double> x, y;                     // vertices
  std::vector<std::array<Index, 3>> triangles;  // counter-clockwise
  std::vector<Index> triangle_region;           // index into region_names
  std::vector<std::string> region_names;        // physical surfaces ("rock", "steel", ...)
  // Edges on named curves: the outer boundary ("outer", and "left"/"right"/"bottom"/"top" for a
  // rectangle), holes ("hole" and the hole's own name), interfaces (polylines, by name).
  std::vector<std::array<Index, 2>> edges;
  std::vector<Index> edge_group;  // index into edge_group_names
  std::vector<std::string> edge_group_names;
  // The wells' perforation clusters (geometry.wells), each notch an edge group of its name.
  std::vector<PerforationCluster> clusters;
};

// The `geometry:` block's declaration (rectangle domain, circular holes with optional rings,
// polylines, target sizes and refinement near features, or a .msh file).
ParamSpec geometrySpec();

// Meshes the geometry with the Gmsh API, or reads the .msh (4.1) it names (relative to the
// scene's folder). Throws InputError naming the file for a missing or corrupt mesh.
MeshData buildMesh(const Params& geometry, const std::string& scene_dir);
// The same, and writes the mesh with its physical groups to `save_msh` (Gmsh .msh 4.1), e.g.
// to look at it in Gmsh or to reuse it as `geometry.file`.
MeshData buildMesh(const Params& geometry, const std::string& scene_dir, const std::string& save_msh);

// Reads a Gmsh .msh file: 2-D triangles with physical surfaces as regions, physical curves
// as edge groups.
MeshData readMsh(const std::string& file);

}  // namespace crackle
