#include "crackle/structured_mesh.hpp"

namespace crackle {

MeshData structuredRectangle(Index nx, Index ny, double x0, double y0, double x1, double y1,
                             const std::string& region) {
  MeshData m;
  m.region_names = {region};
  m.edge_group_names = {"outer", "left", "right", "bottom", "top"};
  auto id = [&](Index i, Index j) { return j * (nx + 1) + i; };
  for (Index j = 0; j <= ny; ++j)
    for (Index i = 0; i <= nx; ++i) {
      m.x.push_back(x0 + (x1 - x0) * i / nx);
      m.y.push_back(y0 + (y1 - y0) * j / ny);
    }
  for (Index j = 0; j < ny; ++j)
    for (Index i = 0; i < nx; ++i) {
      const Index a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2 == 0) {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      } else {
        m.triangles.push_back({a, b, d});
        m.triangles.push_back({b, c, d});
      }
      m.triangle_region.push_back(0);
      m.triangle_region.push_back(0);
    }
  auto edge = [&](Index a, Index b, Index side) {
    m.edges.push_back({a, b});
    m.edge_group.push_back(0);
    m.edges.push_back({a, b});
    m.edge_group.push_back(side);
  };
  for (Index i = 0; i < nx; ++i) {
    edge(id(i, 0), id(i + 1, 0), 3);
    edge(id(i + 1, ny), id(i, ny), 4);
  }
  for (Index j = 0; j < ny; ++j) {
    edge(id(0, j + 1), id(0, j), 1);
    edge(id(nx, j), id(nx, j + 1), 2);
  }
  return m;
}

}  // namespace crackle
