// FDEM discretisation: node splitting, crack elements, colours that never share a node.
#include <doctest/doctest.h>

#include <map>
#include <set>

#include "crackle/discretise.hpp"
#include "crackle/structured_mesh.hpp"

using namespace crackle;

namespace {

DiscretiseOptions options(const MeshData& mesh, bool cracks) {
  DiscretiseOptions o;
  o.material_names = {"rock"};
  o.region_material.assign(mesh.region_names.size(), 0);
  if (cracks) {
    o.crack_law_names = {"rock"};
    o.region_crack_law.assign(mesh.region_names.size(), 0);
    o.group_crack_law.assign(mesh.edge_group_names.size(), kNone);
    o.group_interface.assign(mesh.edge_group_names.size(), Interface::IntactRock);
  }
  return o;
}

// Tiles cover each colour exactly, and no two tiles of a colour share a node (within a tile,
// one thread runs the elements in order, so they may).
template <size_t K>
void checkColours(const std::vector<Range>& colours, const std::vector<Range>& tiles,
                  const std::vector<std::array<Index, K>>& elems) {
  size_t t = 0;
  for (const Range& c : colours) {
    std::map<Index, size_t> tile_of_node;
    Index covered = c.begin;
    for (; t < tiles.size() && tiles[t].begin < c.end; ++t) {
      CHECK(tiles[t].begin == covered);
      CHECK(tiles[t].size() <= kTileSize);
      covered = tiles[t].end;
      for (Index e = tiles[t].begin; e < tiles[t].end; ++e)
        for (Index n : elems[e]) {
          auto [it, fresh] = tile_of_node.insert({n, t});
          CHECK((fresh || it->second == t));
        }
    }
    CHECK(covered == c.end);
  }
  CHECK(t == tiles.size());
}

}  // namespace

TEST_CASE("plain FEM: shared nodes, no crack elements, colours without shared nodes") {
  const Index nx = 7, ny = 5;
  MeshData mesh = structuredRectangle(nx, ny, 0, 0, 1, 1);
  Model m;
  discretise(mesh, options(mesh, false), m);
  CHECK(m.nodes.size() == (nx + 1) * (ny + 1));
  CHECK(m.triangles.size() == 2 * nx * ny);
  CHECK(m.cracks.size() == 0);
  checkColours(m.triangle_colours, m.triangle_tiles, m.triangles.nodes);
  double area = 0;
  for (double a : m.triangles.area0) area += a;
  CHECK(area == doctest::Approx(1.0).epsilon(1e-14));
  // The "boundary" group holds every free edge: 2 (nx + ny) of them.
  Index free = 0;
  for (Index e = 0; e < m.boundary.size(); ++e) free += m.boundary.group[e] == m.boundaryGroup("boundary");
  CHECK(free == 2 * (nx + ny));
}

TEST_CASE("a mesh of many tiles: tiles of one colour share no node, batches stay inside tiles") {
  for (bool cracks : {false, true}) {
    MeshData mesh = structuredRectangle(60, 45, 0, 0, 1.2, 0.9);  // 5400 triangles, 3 tiles or more
    Model m;
    discretise(mesh, options(mesh, cracks), m);
    CHECK(m.triangle_tiles.size() >= 3);
    checkColours(m.triangle_colours, m.triangle_tiles, m.triangles.nodes);
    checkColours(m.crack_colours, m.crack_tiles, m.cracks.nodes);
    if (!cracks) CHECK(m.triangle_colours.size() >= 2);  // neighbouring tiles share nodes
    if (cracks) {
      CHECK(m.triangle_colours.size() == 1);  // split nodes: triangles share none
      CHECK(m.crack_tiles.size() >= 3);
      for (const Range& b : m.crack_laws[0].batches) {
        bool inside = false;
        for (const Range& t : m.crack_tiles) inside |= b.begin >= t.begin && b.end <= t.end;
        CHECK(inside);
      }
    }
  }
}

TEST_CASE("FDEM: three nodes per triangle, one crack element per interior edge, b1 on a1") {
  const Index nx = 6, ny = 4;
  MeshData mesh = structuredRectangle(nx, ny, 0, 0, 1.2, 0.8);
  Model m;
  discretise(mesh, options(mesh, true), m);
  const Index nt = 2 * nx * ny;
  CHECK(m.nodes.size() == 3 * nt);
  const Index interior_edges = (3 * nt - 2 * (nx + ny)) / 2;
  CHECK(m.cracks.size() == interior_edges);
  checkColours(m.crack_colours, m.crack_tiles, m.cracks.nodes);
  checkColours(m.triangle_colours, m.triangle_tiles, m.triangles.nodes);
  for (Index c = 0; c < m.cracks.size(); ++c) {
    const auto& n = m.cracks.nodes[c];
    CHECK(m.nodes.X[n[0]] == m.nodes.X[n[2]]);
    CHECK(m.nodes.Y[n[0]] == m.nodes.Y[n[2]]);
    CHECK(m.nodes.X[n[1]] == m.nodes.X[n[3]]);
    CHECK(m.nodes.Y[n[1]] == m.nodes.Y[n[3]]);
    CHECK(m.nodes.vertex[n[0]] == m.cracks.vertex[c][0]);
    // The normal out of A, (dy, -dx) of a1 -> a2, points away from A's centroid.
    const auto& ta = m.triangles.nodes[m.cracks.tri_a[c]];
    const double cx = (m.nodes.X[ta[0]] + m.nodes.X[ta[1]] + m.nodes.X[ta[2]]) / 3;
    const double cy = (m.nodes.Y[ta[0]] + m.nodes.Y[ta[1]] + m.nodes.Y[ta[2]]) / 3;
    const double dx = m.nodes.X[n[1]] - m.nodes.X[n[0]], dy = m.nodes.Y[n[1]] - m.nodes.Y[n[0]];
    CHECK(dy * (m.nodes.X[n[0]] - cx) - dx * (m.nodes.Y[n[0]] - cy) > 0);
  }
  // Every crack element is in exactly one batch of its law.
  Index in_batches = 0;
  for (const Range& r : m.crack_laws[0].batches) in_batches += r.size();
  CHECK(in_batches == m.cracks.size());
}

TEST_CASE("cracks in one region only: the other region keeps shared nodes") {
  MeshData mesh = structuredRectangle(4, 2, 0, 0, 2, 1);
  mesh.region_names = {"left", "right"};
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& v = mesh.triangles[t];
    mesh.triangle_region[t] = (mesh.x[v[0]] + mesh.x[v[1]] + mesh.x[v[2]]) / 3 < 1 ? 0 : 1;
  }
  DiscretiseOptions o;
  o.material_names = {"rock"};
  o.region_material = {0, 0};
  o.crack_law_names = {"rock"};
  o.region_crack_law = {0, kNone};
  o.group_crack_law.assign(mesh.edge_group_names.size(), kNone);
  o.group_interface.assign(mesh.edge_group_names.size(), Interface::IntactRock);
  Model m;
  discretise(mesh, o, m);
  // Left: 8 triangles with own nodes (24); right: 3 x 3 shared vertices, of which the 3 on
  // x = 1 are shared with nobody on the left (the left ones are split).
  CHECK(m.nodes.size() == 24 + 9);
  // Crack edges: interior edges touching the left region: 8 inside its 2 x 2 cells
  // (4 diagonals, 2 vertical, 2 horizontal) + 2 on x = 1.
  CHECK(m.cracks.size() == 10);
}
