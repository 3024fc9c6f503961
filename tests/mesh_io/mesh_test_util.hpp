#pragma once
// Measures on a MeshData used by the mesh tests.
#include <map>
#include <string>
#include <utility>

#include "crackle/mesh_data.hpp"

namespace crackle::test {

// The geometry block's Params from YAML text, as a scene would hold them.
Params geometryParams(const std::string& yaml);

double triangleArea(const MeshData& m, std::size_t t);  // signed: > 0 counter-clockwise
double totalArea(const MeshData& m);
double regionArea(const MeshData& m, const std::string& region);
double edgeLength(const MeshData& m, const std::array<Index, 2>& e);
double groupLength(const MeshData& m, const std::string& group);
std::vector<std::array<Index, 2>> groupEdges(const MeshData& m, const std::string& group);
// Area enclosed by a group of edges forming closed loops (shoelace, unsigned).
double enclosedArea(const MeshData& m, const std::string& group);
// Each undirected triangle edge (low, high) and the triangles that share it.
std::map<std::pair<Index, Index>, std::vector<std::size_t>> edgeTriangles(const MeshData& m);
// Mean edge length of the triangles whose centroid satisfies `where`.
template <class Pred>
double meanEdgeLength(const MeshData& m, Pred where) {
  double sum = 0;
  long count = 0;
  for (const auto& t : m.triangles) {
    const double cx = (m.x[t[0]] + m.x[t[1]] + m.x[t[2]]) / 3, cy = (m.y[t[0]] + m.y[t[1]] + m.y[t[2]]) / 3;
    if (!where(cx, cy)) continue;
    for (int k = 0; k < 3; ++k) sum += edgeLength(m, {t[k], t[(k + 1) % 3]});
    count += 3;
  }
  return count ? sum / static_cast<double>(count) : 0.0;
}

}  // namespace crackle::test
