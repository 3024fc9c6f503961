// FDEM discretisation: node splitting, crack elements, colours that never share a node.
#include <doctest/doctest.h>

#include <map>
#include <set>

#include "crackle/discretise.hpp"
#include "crackle/structured_mesh.hpp"
#include "crackle_test.hpp"

using namespace crackle;

namespace {

// Tiles cover the triangles and the crack elements that have a law in order, the colours cover
// the tiles in order, no two tiles of a colour share a node (within a tile, one thread runs the
// elements in order, so they may), and every law's batch lies inside one tile.
void checkTiles(const Model& m) {
  Index next_triangle = 0, next_crack = 0;
  for (const Model::Tile& t : m.tiles) {
    CHECK(t.triangles.begin == next_triangle);
    CHECK(t.cracks.begin == next_crack);
    CHECK(t.triangles.size() <= tileSize(m.triangles.size()));
    CHECK(!t.triangles.empty());
    next_triangle = t.triangles.end;
    next_crack = t.cracks.end;
  }
  CHECK(next_triangle == m.triangles.size());
  Index with_law = 0;
  while (with_law < m.cracks.size() && m.cracks.law[with_law] != kPreExistingLaw) ++with_law;
  CHECK(next_crack == with_law);
  Index covered = 0;
  for (const Range& c : m.tile_colours) {
    CHECK(c.begin == covered);
    covered = c.end;
    std::map<Index, Index> tile_of_node;
    for (Index k = c.begin; k < c.end; ++k) {
      auto claim = [&](Index n) {
        auto [it, fresh] = tile_of_node.insert({n, k});
        CHECK((fresh || it->second == k));
      };
      for (Index e = m.tiles[k].triangles.begin; e < m.tiles[k].triangles.end; ++e)
        for (Index n : m.triangles.nodes[e]) claim(n);
      for (Index e = m.tiles[k].cracks.begin; e < m.tiles[k].cracks.end; ++e)
        for (Index n : m.cracks.nodes[e]) claim(n);
    }
  }
  CHECK(covered == static_cast<Index>(m.tiles.size()));
  auto inside = [&](const Range& b, Range Model::Tile::*part) {
    for (const Model::Tile& t : m.tiles)
      if (b.begin >= (t.*part).begin && b.end <= (t.*part).end) return true;
    return false;
  };
  for (const auto& g : m.materials)
    for (const Range& b : g.batches) CHECK(inside(b, &Model::Tile::triangles));
  for (const auto& g : m.crack_laws)
    for (const Range& b : g.batches) CHECK(inside(b, &Model::Tile::cracks));
}

}  // namespace

TEST_CASE("plain FEM: shared nodes, no crack elements, colours without shared nodes") {
  const Index nx = 7, ny = 5;
  MeshData mesh = structuredRectangle(nx, ny, 0, 0, 1, 1);
  Model m;
  discretise(mesh, test::oneMaterialOptions(mesh, false), m);
  CHECK(m.nodes.size() == (nx + 1) * (ny + 1));
  CHECK(m.triangles.size() == 2 * nx * ny);
  CHECK(m.cracks.size() == 0);
  checkTiles(m);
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
    discretise(mesh, test::oneMaterialOptions(mesh, cracks), m);
    CHECK(m.tiles.size() >= 3);
    checkTiles(m);
    CHECK(m.tile_colours.size() >= 2);  // neighbouring tiles share nodes (FEM) or crack elements' nodes
    if (cracks) {
      // Each tile holds the crack elements that start on its triangles: about 1.5 per triangle.
      for (const Model::Tile& t : m.tiles) CHECK(t.cracks.size() > t.triangles.size());
    }
  }
}

TEST_CASE("FDEM: three nodes per triangle, one crack element per interior edge, b1 on a1") {
  const Index nx = 6, ny = 4;
  MeshData mesh = structuredRectangle(nx, ny, 0, 0, 1.2, 0.8);
  Model m;
  discretise(mesh, test::oneMaterialOptions(mesh, true), m);
  const Index nt = 2 * nx * ny;
  CHECK(m.nodes.size() == 3 * nt);
  const Index interior_edges = (3 * nt - 2 * (nx + ny)) / 2;
  CHECK(m.cracks.size() == interior_edges);
  checkTiles(m);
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
