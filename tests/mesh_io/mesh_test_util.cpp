#include "mesh_test_util.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

namespace crackle::test {

Params geometryParams(const std::string& yaml) {
  Diagnostics diags;
  Params p = validate(geometrySpec(), YAML::Load(yaml), "test.yaml", "geometry", diags);
  diags.throwIfAny();
  return p;
}

double triangleArea(const MeshData& m, std::size_t t) {
  const auto& v = m.triangles[t];
  return 0.5 * ((m.x[v[1]] - m.x[v[0]]) * (m.y[v[2]] - m.y[v[0]]) - (m.x[v[2]] - m.x[v[0]]) * (m.y[v[1]] - m.y[v[0]]));
}

double totalArea(const MeshData& m) {
  double a = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) a += triangleArea(m, t);
  return a;
}

double regionArea(const MeshData& m, const std::string& region) {
  const auto it = std::find(m.region_names.begin(), m.region_names.end(), region);
  if (it == m.region_names.end()) return 0.0;
  const auto r = static_cast<Index>(it - m.region_names.begin());
  double a = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    if (m.triangle_region[t] == r) a += triangleArea(m, t);
  return a;
}

double edgeLength(const MeshData& m, const std::array<Index, 2>& e) {
  return std::hypot(m.x[e[1]] - m.x[e[0]], m.y[e[1]] - m.y[e[0]]);
}

std::vector<std::array<Index, 2>> groupEdges(const MeshData& m, const std::string& group) {
  std::vector<std::array<Index, 2>> out;
  const auto it = std::find(m.edge_group_names.begin(), m.edge_group_names.end(), group);
  if (it == m.edge_group_names.end()) return out;
  const auto g = static_cast<Index>(it - m.edge_group_names.begin());
  for (std::size_t e = 0; e < m.edges.size(); ++e)
    if (m.edge_group[e] == g) out.push_back(m.edges[e]);
  return out;
}

double groupLength(const MeshData& m, const std::string& group) {
  double length = 0;
  for (const auto& e : groupEdges(m, group)) length += edgeLength(m, e);
  return length;
}

double enclosedArea(const MeshData& m, const std::string& group) {
  // Gmsh orients the line elements of a curve along it, so the loops are consistently
  // oriented and the shoelace sum is their signed area.
  double twice = 0;
  for (const auto& e : groupEdges(m, group)) twice += m.x[e[0]] * m.y[e[1]] - m.x[e[1]] * m.y[e[0]];
  return 0.5 * std::abs(twice);
}

std::map<std::pair<Index, Index>, std::vector<std::size_t>> edgeTriangles(const MeshData& m) {
  std::map<std::pair<Index, Index>, std::vector<std::size_t>> out;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& v = m.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const Index a = v[k], b = v[(k + 1) % 3];
      out[{std::min(a, b), std::max(a, b)}].push_back(t);
    }
  }
  return out;
}

}  // namespace crackle::test
