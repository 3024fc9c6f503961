#include "crackle/discretise.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace crackle {
namespace {

std::uint64_t spreadBits(std::uint32_t v) {
  std::uint64_t x = v;
  x = (x | (x << 16)) & 0x0000FFFF0000FFFFull;
  x = (x | (x << 8)) & 0x00FF00FF00FF00FFull;
  x = (x | (x << 4)) & 0x0F0F0F0F0F0F0F0Full;
  x = (x | (x << 2)) & 0x3333333333333333ull;
  x = (x | (x << 1)) & 0x5555555555555555ull;
  return x;
}

// Morton order of triangle centroids: neighbours in space are neighbours in memory.
std::vector<Index> spatialOrder(const MeshData& mesh) {
  const Index nt = static_cast<Index>(mesh.triangles.size());
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (size_t i = 0; i < mesh.x.size(); ++i) {
    xmin = std::min(xmin, mesh.x[i]);
    xmax = std::max(xmax, mesh.x[i]);
    ymin = std::min(ymin, mesh.y[i]);
    ymax = std::max(ymax, mesh.y[i]);
  }
  const double sx = 65535.0 / std::max(xmax - xmin, 1e-300), sy = 65535.0 / std::max(ymax - ymin, 1e-300);
  std::vector<std::uint64_t> key(nt);
  for (Index t = 0; t < nt; ++t) {
    const auto& v = mesh.triangles[t];
    const double cx = (mesh.x[v[0]] + mesh.x[v[1]] + mesh.x[v[2]]) / 3.0;
    const double cy = (mesh.y[v[0]] + mesh.y[v[1]] + mesh.y[v[2]]) / 3.0;
    key[t] = spreadBits(static_cast<std::uint32_t>((cx - xmin) * sx)) |
             (spreadBits(static_cast<std::uint32_t>((cy - ymin) * sy)) << 1);
  }
  std::vector<Index> order(nt);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) { return key[a] < key[b]; });
  return order;
}

struct UnionFind {
  std::vector<Index> parent;
  explicit UnionFind(Index n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  Index find(Index a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(Index a, Index b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// Greedy colouring of tiles: no two tiles of a colour share a node. `nodesOf(k, visit)` calls
// visit(n) for each node of tile k.
template <class NodesOf>
std::vector<int> colourTiles(Index ntiles, Index num_nodes, NodesOf nodesOf) {
  std::vector<std::uint64_t> used(num_nodes, 0);
  std::vector<int> colour(ntiles, 0);
  for (Index k = 0; k < ntiles; ++k) {
    std::uint64_t mask = 0;
    nodesOf(k, [&](Index n) { mask |= used[n]; });
    if (~mask == 0) throw std::runtime_error("tile colouring needs more than 64 colours");
    int c = 0;
    while (mask & (std::uint64_t{1} << c)) ++c;
    colour[k] = c;
    nodesOf(k, [&](Index n) { used[n] |= std::uint64_t{1} << c; });
  }
  return colour;
}

// Batches: runs of equal (tile, group) in arrays sorted by tile then group.
void batches(const std::vector<Index>& tile, const std::vector<Index>& group, std::vector<std::vector<Range>>& out) {
  const Index n = static_cast<Index>(tile.size());
  for (Index i = 0; i < n;) {
    Index j = i;
    while (j < n && tile[j] == tile[i] && group[j] == group[i]) ++j;
    out[group[i]].push_back({i, j});
    i = j;
  }
}

// Ranges of equal value in a sorted array of `count` values, one per value 0..count-1.
std::vector<Range> rangesOf(const std::vector<Index>& sorted, Index count) {
  std::vector<Range> r(count, Range{});
  const Index n = static_cast<Index>(sorted.size());
  for (Index i = 0; i < n;) {
    Index j = i;
    while (j < n && sorted[j] == sorted[i]) ++j;
    r[sorted[i]] = {i, j};
    i = j;
  }
  // Empty ranges sit where their neighbours end, so that ranges stay ordered.
  for (Index k = 0; k < count; ++k)
    if (r[k].empty()) r[k].begin = r[k].end = k > 0 ? r[k - 1].end : 0;
  return r;
}

struct EdgeSlot {
  Index v0, v1, tri, local;
};
struct GroupEdge {
  Index v0, v1, group;
};
bool groupLess(const GroupEdge& a, const GroupEdge& b) {
  return a.v0 != b.v0 ? a.v0 < b.v0 : a.v1 != b.v1 ? a.v1 < b.v1 : a.group < b.group;
}
struct CrackEdge {
  Index ta, ka, tb;
  Index law;
  Interface iface;
  Index group;
};

// The mesh into FDEM arrays, phase by phase; each phase's results are members the later read.
class Discretiser {
 public:
  Discretiser(const MeshData& m, const DiscretiseOptions& o, Model& out) : mesh(m), opt(o), model(out) {}
  void run() {
    keepTriangles();
    collectEdges();
    chooseCrackEdges();
    numberNodes();
    makeTiles();
    orderTriangles();
    orderCrackElements();
    boundaryEdges();
  }

 private:
  void keepTriangles() {
    // Triangles kept (regions with a material), in space-filling-curve order.
    for (Index t : spatialOrder(mesh))
      if (opt.region_material.at(mesh.triangle_region[t]) != kNone) order.push_back(t);
    nt = static_cast<Index>(order.size());
    if (nt == 0) throw std::runtime_error("the mesh has no triangle with a material");
  }

  void collectEdges() {
    // Edges: each (sorted vertex pair) with the triangles on it.
    slots.reserve(3 * nt);
    for (Index t = 0; t < nt; ++t) {
      const auto& v = mesh.triangles[order[t]];
      for (Index k = 0; k < 3; ++k) {
        Index a = v[k], b = v[(k + 1) % 3];
        slots.push_back({std::min(a, b), std::max(a, b), t, k});
      }
    }
    std::sort(slots.begin(), slots.end(), [](const EdgeSlot& a, const EdgeSlot& b) {
      return a.v0 != b.v0 ? a.v0 < b.v0 : a.v1 != b.v1 ? a.v1 < b.v1 : a.tri < b.tri;
    });
    // Edge groups of the mesh, by sorted vertex pair.
    for (size_t e = 0; e < mesh.edges.size(); ++e) {
      Index a = mesh.edges[e][0], b = mesh.edges[e][1];
      groups.push_back({std::min(a, b), std::max(a, b), mesh.edge_group[e]});
    }
    std::sort(groups.begin(), groups.end(), groupLess);
  }

  void chooseCrackEdges() {
    // Which interior edges carry a crack element, and with which law and interface.
    uf = UnionFind(3 * nt);
    for (size_t i = 0; i < slots.size();) {
      size_t j = i;
      while (j < slots.size() && slots[j].v0 == slots[i].v0 && slots[j].v1 == slots[i].v1) ++j;
      if (j - i > 2) throw std::runtime_error("non-manifold mesh: an edge is shared by more than two triangles");
      if (j - i == 2) {
        const EdgeSlot& a = slots[i];
        const EdgeSlot& b = slots[i + 1];
        Index law = kNone, group = kNone;
        Interface iface = Interface::IntactRock;
        auto [lo, hi] = groupsOf(a.v0, a.v1);
        for (auto g = lo; g != hi; ++g)
          if (opt.group_crack_law.size() > static_cast<size_t>(g->group) && opt.group_crack_law[g->group] != kNone) {
            law = opt.group_crack_law[g->group];
            iface = opt.group_interface[g->group];
            group = g->group;
          }
        if (law == kNone) {
          const Index ra = mesh.triangle_region[order[a.tri]], rb = mesh.triangle_region[order[b.tri]];
          const Index la = opt.region_crack_law.empty() ? kNone : opt.region_crack_law[ra];
          const Index lb = opt.region_crack_law.empty() ? kNone : opt.region_crack_law[rb];
          law = la != kNone ? la : lb;
        }
        if (law != kNone) {
          crack_edges.push_back({a.tri, a.local, b.tri, law, iface, group});
        } else {
          for (Index vtx : {a.v0, a.v1}) uf.unite(3 * a.tri + localOf(a.tri, vtx), 3 * b.tri + localOf(b.tri, vtx));
        }
      }
      i = j;
    }

    // Crack elements in the triangles' (space-filling-curve) order, not the vertex numbering's,
    // so that a tile of them is a compact patch; pre-existing fractures (no law runs them) last.
    std::stable_sort(crack_edges.begin(), crack_edges.end(), [](const CrackEdge& a, const CrackEdge& b) {
      const bool pa = a.law == kPreExistingLaw, pb = b.law == kPreExistingLaw;
      return pa != pb ? pb : std::min(a.ta, a.tb) < std::min(b.ta, b.tb);
    });
  }

  void numberNodes() {
    // Nodes: one per union-find class, numbered in triangle order.
    std::vector<Index> node_of_class(3 * nt, kNone);
    nn = 0;
    slot_node.assign(3 * nt, 0);
    for (Index s = 0; s < 3 * nt; ++s) {
      Index r = uf.find(s);
      if (node_of_class[r] == kNone) node_of_class[r] = nn++;
      slot_node[s] = node_of_class[r];
    }
    Nodes& nodes = model.nodes;
    nodes.resize(nn);
    for (Index t = 0; t < nt; ++t)
      for (Index k = 0; k < 3; ++k) {
        const Index v = mesh.triangles[order[t]][k], n = slot_node[3 * t + k];
        nodes.X[n] = mesh.x[v];
        nodes.Y[n] = mesh.y[v];
        nodes.vertex[n] = v;
      }
  }

  void makeTiles() {
    // Tiles: `tile` consecutive triangles along the curve, with the crack elements (those
    // with a law) that start on them. Crack edges are sorted by their first triangle (above), so
    // each tile's crack elements are a contiguous run of them.
    tnodes.assign(nt, {});
    tmat.assign(nt, 0);
    for (Index t = 0; t < nt; ++t) {
      tnodes[t] = {slot_node[3 * t], slot_node[3 * t + 1], slot_node[3 * t + 2]};
      tmat[t] = opt.region_material[mesh.triangle_region[order[t]]];
    }
    const Index nc = static_cast<Index>(crack_edges.size());
    cn.assign(nc, {});
    for (Index c = 0; c < nc; ++c) {
      const CrackEdge& e = crack_edges[c];
      const Index v1 = mesh.triangles[order[e.ta]][e.ka], v2 = mesh.triangles[order[e.ta]][(e.ka + 1) % 3];
      cn[c] = {slot_node[3 * e.ta + e.ka], slot_node[3 * e.ta + (e.ka + 1) % 3],
               slot_node[3 * e.tb + localOf(e.tb, v1)], slot_node[3 * e.tb + localOf(e.tb, v2)]};
    }
    n_with_law = 0;
    while (n_with_law < nc && crack_edges[n_with_law].law != kPreExistingLaw) ++n_with_law;
    tile = tileSize(nt);
    ntiles = (nt + tile - 1) / tile;
    crack_start.assign(ntiles + 1, n_with_law);  // first crack edge of each tile
    for (Index c = n_with_law - 1; c >= 0; --c) crack_start[std::min(crack_edges[c].ta, crack_edges[c].tb) / tile] = c;
    for (Index k = ntiles - 1; k >= 0; --k) crack_start[k] = std::min(crack_start[k], crack_start[k + 1]);
    tile_colour = colourTiles(ntiles, nn, [&](Index k, auto visit) {
      for (Index t = k * tile; t < std::min(nt, (k + 1) * tile); ++t)
        for (Index n : tnodes[t]) visit(n);
      for (Index c = crack_start[k]; c < crack_start[k + 1]; ++c)
        for (Index n : cn[c]) visit(n);
    });
    // Tiles by (colour, position along the curve): their new numbering.
    tile_order.assign(ntiles, 0);
    std::iota(tile_order.begin(), tile_order.end(), 0);
    std::stable_sort(tile_order.begin(), tile_order.end(),
                     [&](Index a, Index b) { return tile_colour[a] < tile_colour[b]; });
    new_tile.assign(ntiles, 0);
    for (Index k = 0; k < ntiles; ++k) new_tile[tile_order[k]] = k;
  }

  void orderTriangles() {
    // Triangles ordered by (tile, material), the curve's order within.
    std::vector<Index> perm(nt);  // new position -> old (in `order` numbering)
    std::iota(perm.begin(), perm.end(), 0);
    auto tileOf = [&](Index t) { return new_tile[t / tile]; };
    std::stable_sort(perm.begin(), perm.end(), [&](Index a, Index b) {
      return tileOf(a) != tileOf(b) ? tileOf(a) < tileOf(b) : tmat[a] < tmat[b];
    });
    new_of_old.assign(nt, 0);
    for (Index i = 0; i < nt; ++i) new_of_old[perm[i]] = i;

    Triangles& T = model.triangles;
    const Nodes& nodes = model.nodes;
    T.resize(nt);
    sorted_tile.assign(nt, 0);
    for (Index i = 0; i < nt; ++i) {
      const Index o = perm[i];
      T.nodes[i] = tnodes[o];
      T.material[i] = tmat[o];
      T.region[i] = mesh.triangle_region[order[o]];
      sorted_tile[i] = tileOf(o);
      const auto& n = T.nodes[i];
      const double a = nodes.X[n[1]] - nodes.X[n[0]], b = nodes.X[n[2]] - nodes.X[n[0]];
      const double c = nodes.Y[n[1]] - nodes.Y[n[0]], d = nodes.Y[n[2]] - nodes.Y[n[0]];
      const double det = a * d - b * c;
      if (!(det > 0))
        throw std::runtime_error("mesh triangle " + std::to_string(order[o]) +
                                 " is not counter-clockwise or is degenerate");
      T.inv_ref[i] = {d / det, -c / det, -b / det, a / det};
      T.area0[i] = 0.5 * det;
      double lmax = 0;
      for (int k = 0; k < 3; ++k) {
        const Index p = n[k], q = n[(k + 1) % 3];
        lmax = std::max(lmax, std::hypot(nodes.X[q] - nodes.X[p], nodes.Y[q] - nodes.Y[p]));
      }
      T.h[i] = det / lmax;  // smallest altitude
    }
    model.region_names = mesh.region_names;
    model.materials.assign(opt.material_names.size(), {});
    for (size_t m = 0; m < opt.material_names.size(); ++m) model.materials[m].name = opt.material_names[m];
    std::vector<std::vector<Range>> tb(opt.material_names.size());
    batches(sorted_tile, T.material, tb);
    for (size_t m = 0; m < tb.size(); ++m) model.materials[m].batches = tb[m];
  }

  void orderCrackElements() {
    // Crack elements with a law ordered by (tile, law), the curve's order within; then the
    // pre-existing fractures, which no law runs.
    const Index nc = static_cast<Index>(crack_edges.size());
    const Nodes& nodes = model.nodes;
    const Triangles& T = model.triangles;
    std::vector<Index> ctile(n_with_law);
    for (Index k = 0; k < ntiles; ++k)
      for (Index c = crack_start[k]; c < crack_start[k + 1]; ++c) ctile[c] = new_tile[k];
    std::vector<Index> cperm(nc);
    std::iota(cperm.begin(), cperm.end(), 0);
    std::stable_sort(cperm.begin(), cperm.begin() + n_with_law, [&](Index a, Index b) {
      return ctile[a] != ctile[b] ? ctile[a] < ctile[b] : crack_edges[a].law < crack_edges[b].law;
    });
    CrackElements& C = model.cracks;
    C.resize(nc);
    std::vector<Index> ctile_sorted(n_with_law);
    for (Index i = 0; i < nc; ++i) {
      const Index o = cperm[i];
      const CrackEdge& e = crack_edges[o];
      C.nodes[i] = cn[o];
      C.tri_a[i] = new_of_old[e.ta];
      C.tri_b[i] = new_of_old[e.tb];
      C.vertex[i] = {nodes.vertex[cn[o][0]], nodes.vertex[cn[o][1]]};
      C.length0[i] = std::hypot(nodes.X[cn[o][1]] - nodes.X[cn[o][0]], nodes.Y[cn[o][1]] - nodes.Y[cn[o][0]]);
      C.h[i] = 0.5 * (T.h[C.tri_a[i]] + T.h[C.tri_b[i]]);
      C.law[i] = e.law;
      C.interface[i] = e.iface;
      if (e.law == kPreExistingLaw) {
        C.broken[i] = 1;
        C.damage[i] = 1.0;
        C.t_break[i] = 0.0;
      }
      C.group[i] = e.group;
      if (e.group != kNone && static_cast<size_t>(e.group) < opt.group_aperture.size())
        C.aperture0[i] = opt.group_aperture[e.group];
      if (i < n_with_law) ctile_sorted[i] = ctile[o];
    }
    model.interface_names = mesh.edge_group_names;
    model.crack_laws.assign(opt.crack_law_names.size(), {});
    for (size_t l = 0; l < opt.crack_law_names.size(); ++l) model.crack_laws[l].name = opt.crack_law_names[l];
    std::vector<std::vector<Range>> cb(opt.crack_law_names.size());
    const std::vector<Index> laws(C.law.begin(), C.law.begin() + n_with_law);
    batches(ctile_sorted, laws, cb);
    for (size_t l = 0; l < cb.size(); ++l) model.crack_laws[l].batches = cb[l];

    // The tiles in their new order, and the colours as runs of them.
    const std::vector<Range> tri_ranges = rangesOf(sorted_tile, ntiles), crack_ranges = rangesOf(ctile_sorted, ntiles);
    model.tiles.resize(ntiles);
    for (Index k = 0; k < ntiles; ++k) model.tiles[k] = {tri_ranges[k], crack_ranges[k]};
    model.tile_curve.resize(ntiles);
    for (Index k = 0; k < ntiles; ++k) model.tile_curve[new_tile[k]] = k;
    model.tile_colours.clear();
    for (Index k = 0; k < ntiles;) {
      Index j = k;
      while (j < ntiles && tile_colour[tile_order[j]] == tile_colour[tile_order[k]]) ++j;
      model.tile_colours.push_back({k, j});
      k = j;
    }
  }

  void boundaryEdges() {
    // Boundary edges: edges with one triangle, in every group they belong to, plus "boundary".
    model.boundary_names = mesh.edge_group_names;
    Index all_group = static_cast<Index>(model.boundary_names.size());
    model.boundary_names.push_back("boundary");
    BoundaryEdges& B = model.boundary;
    B = {};
    for (size_t i = 0; i < slots.size();) {
      size_t j = i;
      while (j < slots.size() && slots[j].v0 == slots[i].v0 && slots[j].v1 == slots[i].v1) ++j;
      if (j - i == 1) {
        const EdgeSlot& s = slots[i];
        const Index t = new_of_old[s.tri];
        const std::array<Index, 2> en = {slot_node[3 * s.tri + s.local], slot_node[3 * s.tri + (s.local + 1) % 3]};
        auto [lo, hi] = groupsOf(s.v0, s.v1);
        for (auto g = lo; g != hi; ++g) {
          B.nodes.push_back(en);
          B.tri.push_back(t);
          B.group.push_back(g->group);
        }
        B.nodes.push_back(en);
        B.tri.push_back(t);
        B.group.push_back(all_group);
      }
      i = j;
    }
  }

  // The mesh's edge groups on the edge (v0, v1), v0 < v1.
  std::pair<std::vector<GroupEdge>::const_iterator, std::vector<GroupEdge>::const_iterator> groupsOf(Index v0,
                                                                                                     Index v1) const {
    auto lo = std::lower_bound(groups.begin(), groups.end(), GroupEdge{v0, v1, -1}, groupLess);
    auto hi = lo;
    while (hi != groups.end() && hi->v0 == v0 && hi->v1 == v1) ++hi;
    return {lo, hi};
  }
  // The local index (0, 1, 2) of `vertex` in kept triangle t.
  Index localOf(Index t, Index vertex) const {
    const auto& v = mesh.triangles[order[t]];
    return v[0] == vertex ? 0 : v[1] == vertex ? 1 : 2;
  }

  const MeshData& mesh;
  const DiscretiseOptions& opt;
  Model& model;
  std::vector<Index> order;  // kept triangles, curve order
  Index nt = 0;
  std::vector<EdgeSlot> slots;
  std::vector<GroupEdge> groups;
  std::vector<CrackEdge> crack_edges;
  UnionFind uf{0};
  Index nn = 0;
  std::vector<Index> slot_node;  // node of each triangle corner (3 t + k)
  std::vector<std::array<Index, 3>> tnodes;
  std::vector<Index> tmat;
  std::vector<std::array<Index, 4>> cn;
  Index n_with_law = 0, tile = 0, ntiles = 0;
  std::vector<Index> crack_start, tile_order, new_tile, new_of_old, sorted_tile;
  std::vector<int> tile_colour;
};

}  // namespace

void discretise(const MeshData& mesh, const DiscretiseOptions& opt, Model& model) {
  Discretiser(mesh, opt, model).run();
}

}  // namespace crackle
