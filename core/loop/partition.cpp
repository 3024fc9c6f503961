#include "crackle/partition.hpp"

#include "crackle/communicator.hpp"

#include <algorithm>
#include <array>
#include <numeric>
#include <stdexcept>

namespace crackle {

Communicator::~Communicator() = default;

std::vector<int> nodeOwners(const Model& w, const std::vector<int>& triangle_rank) {
  std::vector<int> node(static_cast<size_t>(w.nodes.size()), -1);
  for (Index t = 0; t < w.triangles.size(); ++t)
    for (Index n : w.triangles.nodes[t])
      if (node[n] < 0) node[n] = triangle_rank[t];
  return node;
}

namespace {

// Who owns what: a node is the rank of the first triangle (in the model's order) that holds it;
// a triangle and a crack element count on the rank of their first node.
struct Owners {
  std::vector<int> node;
  Owners(const Model& w, const std::vector<int>& triangle_rank) : node(nodeOwners(w, triangle_rank)) {}
};

// What rank r holds: the triangles and crack elements touching a node it owns, and the triangles
// of those crack elements (for their nodes' positions).
struct Held {
  std::vector<std::uint8_t> computing, triangle, crack, node;
  Held(const Model& w, const Owners& own, int r) {
    const Triangles& T = w.triangles;
    const CrackElements& C = w.cracks;
    computing.assign(static_cast<size_t>(T.size()), 0);
    triangle.assign(static_cast<size_t>(T.size()), 0);
    crack.assign(static_cast<size_t>(C.size()), 0);
    node.assign(static_cast<size_t>(w.nodes.size()), 0);
    for (Index t = 0; t < T.size(); ++t)
      for (Index n : T.nodes[t])
        if (own.node[n] == r) computing[t] = triangle[t] = 1;
    for (Index c = 0; c < C.size(); ++c) {
      for (Index n : C.nodes[c])
        if (own.node[n] == r) crack[c] = 1;
      if (crack[c]) triangle[C.tri_a[c]] = triangle[C.tri_b[c]] = 1;
    }
    for (Index t = 0; t < T.size(); ++t)
      if (triangle[t])
        for (Index n : T.nodes[t]) node[n] = 1;
  }
};

// count[i] = how many of the first i entries are set: an ordered subset's new index of entry i.
std::vector<Index> prefixCount(const std::vector<std::uint8_t>& set) {
  std::vector<Index> count(set.size() + 1, 0);
  for (size_t i = 0; i < set.size(); ++i) count[i + 1] = count[i] + (set[i] ? 1 : 0);
  return count;
}

// A range of the whole model in the part's numbering (the subset keeps the order).
Range mapped(const std::vector<Index>& count, Range r) { return {count[r.begin], count[r.end]}; }

// from[list[0]], from[list[1]], ...
template <class T>
std::vector<T> picked(const std::vector<T>& from, const std::vector<Index>& list) {
  std::vector<T> out;
  out.reserve(list.size());
  for (Index i : list) out.push_back(from[static_cast<size_t>(i)]);
  return out;
}

// Indices of the whole model (or arrays of them) in the part's numbering.
inline Index renumberedOne(Index i, const std::vector<Index>& local) { return local[static_cast<size_t>(i)]; }
template <size_t K>
std::array<Index, K> renumberedOne(std::array<Index, K> v, const std::vector<Index>& local) {
  for (Index& i : v) i = local[static_cast<size_t>(i)];
  return v;
}
template <class T>
std::vector<T> renumbered(std::vector<T> v, const std::vector<Index>& local) {
  for (T& x : v) x = renumberedOne(x, local);
  return v;
}

std::vector<Range> mappedBatches(const std::vector<Index>& count, const std::vector<Range>& batches) {
  std::vector<Range> out;
  for (const Range& b : batches)
    if (const Range m = mapped(count, b); !m.empty()) out.push_back(m);
  return out;
}

}  // namespace

std::vector<int> partitionAlongCurve(const Model& w, int ranks) {
  if (w.tiles.empty() || w.tile_curve.size() != w.tiles.size())
    throw std::logic_error("a model is split along its tiles: this one has none");
  const size_t nt = w.tiles.size();
  std::vector<size_t> along(nt);  // tiles in curve order
  for (size_t k = 0; k < nt; ++k) along[static_cast<size_t>(w.tile_curve[k])] = k;
  double total = 0.0;
  for (const Model::Tile& tile : w.tiles) total += static_cast<double>(tile.triangles.size() + tile.cracks.size());
  std::vector<int> rank(static_cast<size_t>(w.triangles.size()), 0);
  double before = 0.0;
  for (size_t p = 0; p < nt; ++p) {
    const Model::Tile& tile = w.tiles[along[p]];
    const double each = 1.0 + static_cast<double>(tile.cracks.size()) / std::max<Index>(1, tile.triangles.size());
    for (Index t = tile.triangles.begin; t < tile.triangles.end; ++t) {
      // The rank whose share of the work the triangle's middle falls in.
      rank[t] = std::min(ranks - 1, static_cast<int>((before + 0.5 * each) / total * ranks));
      before += each;
    }
  }
  return rank;
}

PartitionStats partitionStats(const Model& w, const std::vector<int>& triangle_rank, int ranks) {
  const Owners own(w, triangle_rank);
  PartitionStats s;
  std::vector<double> work(static_cast<size_t>(ranks), 0.0);
  for (int r = 0; r < ranks; ++r) {
    const Held held(w, own, r);
    for (Index n = 0; n < w.nodes.size(); ++n) s.ghost_nodes += held.node[n] && own.node[n] != r;
    for (Index t = 0; t < w.triangles.size(); ++t) work[r] += held.computing[t];
    for (Index c = 0; c < w.cracks.size(); ++c) {
      work[r] += held.crack[c];
      s.shared_cracks += held.crack[c] && own.node[w.cracks.nodes[c][0]] != r;
    }
  }
  const double mean = std::accumulate(work.begin(), work.end(), 0.0) / ranks;
  s.imbalance = mean > 0 ? *std::max_element(work.begin(), work.end()) / mean : 1.0;
  return s;
}

void extractPart(const Model& w, const std::vector<int>& triangle_rank, int ranks, int rank, Model& p) {
  const Owners own(w, triangle_rank);
  const Held held(w, own, rank);
  const Triangles& T = w.triangles;
  const CrackElements& C = w.cracks;
  const Nodes& N = w.nodes;

  // Triangles: the computing ones (in the tiles, the whole model's order), then the others held.
  std::vector<Index> tris, node_list;
  for (Index t = 0; t < T.size(); ++t)
    if (held.computing[t]) tris.push_back(t);
  const std::vector<Index> tri_count = prefixCount(held.computing);
  for (Index t = 0; t < T.size(); ++t)
    if (held.triangle[t] && !held.computing[t]) tris.push_back(t);
  // Nodes: owned, then ghosts, each in the whole model's order.
  for (Index n = 0; n < N.size(); ++n)
    if (own.node[n] == rank) node_list.push_back(n);
  const Index owned = static_cast<Index>(node_list.size());
  for (Index n = 0; n < N.size(); ++n)
    if (held.node[n] && own.node[n] != rank) node_list.push_back(n);
  std::vector<Index> node_local(static_cast<size_t>(N.size()), kNone), tri_local(static_cast<size_t>(T.size()), kNone);
  for (size_t i = 0; i < node_list.size(); ++i) node_local[node_list[i]] = static_cast<Index>(i);
  for (size_t i = 0; i < tris.size(); ++i) tri_local[tris[i]] = static_cast<Index>(i);
  const std::vector<Index> crack_count = prefixCount(held.crack);
  // Every array in the part's order; the index arrays renumbered.
  std::vector<Index> crack_list;
  for (Index g = 0; g < C.size(); ++g)
    if (held.crack[g]) crack_list.push_back(g);
  Nodes& n = p.nodes;
  n.resize(static_cast<Index>(node_list.size()));
  for (auto a : {&Nodes::X, &Nodes::Y, &Nodes::ux, &Nodes::uy, &Nodes::vx, &Nodes::vy}) n.*a = picked(N.*a, node_list);
  n.vertex = picked(N.vertex, node_list);
  Triangles& pt = p.triangles;
  pt.resize(static_cast<Index>(tris.size()));
  pt.nodes = renumbered(picked(T.nodes, tris), node_local);
  pt.inv_ref = picked(T.inv_ref, tris);
  for (auto a : {&Triangles::area0, &Triangles::h, &Triangles::s0xx, &Triangles::s0yy, &Triangles::s0xy})
    pt.*a = picked(T.*a, tris);
  pt.material = picked(T.material, tris);
  pt.region = picked(T.region, tris);
  CrackElements& pc = p.cracks;
  pc.resize(static_cast<Index>(crack_list.size()));
  pc.nodes = renumbered(picked(C.nodes, crack_list), node_local);
  pc.tri_a = renumbered(picked(C.tri_a, crack_list), tri_local);
  pc.tri_b = renumbered(picked(C.tri_b, crack_list), tri_local);
  pc.vertex = picked(C.vertex, crack_list);
  for (auto a : {&CrackElements::length0, &CrackElements::h, &CrackElements::aperture0, &CrackElements::damage_I,
                 &CrackElements::damage_II, &CrackElements::damage, &CrackElements::t_break})
    pc.*a = picked(C.*a, crack_list);
  pc.law = picked(C.law, crack_list);
  pc.interface = picked(C.interface, crack_list);
  pc.group = picked(C.group, crack_list);
  pc.broken = picked(C.broken, crack_list);
  pc.mode = picked(C.mode, crack_list);
  BoundaryEdges& pb = p.boundary;
  pb = {};
  for (Index e = 0; e < w.boundary.size(); ++e) {
    const Index t = tri_local[w.boundary.tri[e]];
    if (t == kNone) continue;
    pb.nodes.push_back({node_local[w.boundary.nodes[e][0]], node_local[w.boundary.nodes[e][1]]});
    pb.tri.push_back(t);
    pb.group.push_back(w.boundary.group[e]);
  }

  p.region_names = w.region_names;
  p.boundary_names = w.boundary_names;
  p.interface_names = w.interface_names;
  p.materials = w.materials;
  for (auto& m : p.materials) m.batches = mappedBatches(tri_count, m.batches);
  p.crack_laws = w.crack_laws;
  for (auto& l : p.crack_laws) l.batches = mappedBatches(crack_count, l.batches);
  p.tiles = w.tiles;
  for (auto& t : p.tiles) t = {mapped(tri_count, t.triangles), mapped(crack_count, t.cracks)};
  p.tile_colours = w.tile_colours;
  p.tile_curve = w.tile_curve;
  p.thickness = w.thickness;
  p.time = w.time;
  p.dt = w.dt;
  p.step = w.step;
  p.clusters = w.clusters;

  Partition& part = p.partition;
  part = {};
  part.rank = rank;
  part.ranks = ranks;
  part.owned_nodes = owned;
  part.global_nodes = N.size();
  part.global_triangles = T.size();
  part.global_cracks = C.size();
  part.node_global = node_list;
  part.triangle_global = tris;
  part.crack_global = crack_list;
  part.triangle_owned.resize(tris.size());
  for (size_t i = 0; i < tris.size(); ++i) part.triangle_owned[i] = own.node[T.nodes[tris[i]][0]] == rank;
  part.crack_owned.resize(crack_list.size());
  for (size_t i = 0; i < crack_list.size(); ++i) part.crack_owned[i] = own.node[C.nodes[crack_list[i]][0]] == rank;

  // The halo: from each owner its nodes this rank holds as ghosts; to each other rank the owned
  // nodes it holds. Both lists in the whole model's node order, so that they pair up.
  for (int q = 0; q < ranks; ++q) {
    if (q == rank) continue;
    std::vector<Index> send, receive;
    for (Index i = owned; i < static_cast<Index>(node_list.size()); ++i)
      if (own.node[node_list[i]] == q) receive.push_back(i);
    const Held other(w, own, q);
    for (Index i = 0; i < owned; ++i)
      if (other.node[node_list[i]]) send.push_back(i);
    if (send.empty() && receive.empty()) continue;
    part.peers.push_back(q);
    part.send.push_back(std::move(send));
    part.receive.push_back(std::move(receive));
  }
}

}  // namespace crackle
