// A model split across ranks (crackle/partition.hpp): what each part holds, who counts what,
// and a halo whose lists pair up; checked without MPI, on every rank's part in turn.
#include <doctest/doctest.h>

#include <algorithm>
#include <set>

#include "crackle/discretise.hpp"
#include "crackle/partition.hpp"
#include "crackle/structured_mesh.hpp"
#include "crackle_test.hpp"

using namespace crackle;

namespace {

Model discretised(bool cracks) {
  // 40 x 30 cells: 2400 triangles, several tiles, so that a split cuts through tiles too.
  const MeshData mesh = structuredRectangle(40, 30, 0.0, 0.0, 4.0, 3.0);
  Model m;
  discretise(mesh, test::oneMaterialOptions(mesh, cracks), m);
  return m;
}

void checkSplit(const Model& whole, int ranks) {
  const std::vector<int> triangle_rank = partitionAlongCurve(whole, ranks);
  std::vector<int> owners_of_node(static_cast<size_t>(whole.nodes.size()), 0);
  std::vector<int> counted_triangle(static_cast<size_t>(whole.triangles.size()), 0);
  std::vector<int> counted_crack(static_cast<size_t>(whole.cracks.size()), 0);
  std::vector<Model> parts(static_cast<size_t>(ranks));
  for (int r = 0; r < ranks; ++r) extractPart(whole, triangle_rank, ranks, r, parts[static_cast<size_t>(r)]);
  for (int r = 0; r < ranks; ++r) {
    const Model& p = parts[static_cast<size_t>(r)];
    const Partition& q = p.partition;
    CHECK(q.split());
    CHECK(q.global_nodes == whole.nodes.size());
    for (Index i = 0; i < q.owned_nodes; ++i) ++owners_of_node[q.node_global[i]];
    for (Index t = 0; t < p.triangles.size(); ++t) {
      counted_triangle[q.triangle_global[t]] += q.triangle_owned[t];
      // The same triangle, its nodes renumbered.
      for (int k = 0; k < 3; ++k)
        CHECK(q.node_global[p.triangles.nodes[t][k]] == whole.triangles.nodes[q.triangle_global[t]][k]);
    }
    for (Index c = 0; c < p.cracks.size(); ++c) {
      counted_crack[q.crack_global[c]] += q.crack_owned[c];
      CHECK(q.triangle_global[p.cracks.tri_a[c]] == whole.cracks.tri_a[q.crack_global[c]]);
    }
    // Every element touching an owned node is held: its forces are all computed here.
    std::set<Index> held_triangles(q.triangle_global.begin(), q.triangle_global.end());
    std::set<Index> held_cracks(q.crack_global.begin(), q.crack_global.end());
    std::set<Index> owned(q.node_global.begin(), q.node_global.begin() + q.owned_nodes);
    for (Index t = 0; t < whole.triangles.size(); ++t)
      for (Index n : whole.triangles.nodes[t])
        if (owned.count(n)) CHECK(held_triangles.count(t) == 1);
    for (Index c = 0; c < whole.cracks.size(); ++c)
      for (Index n : whole.cracks.nodes[c])
        if (owned.count(n)) CHECK(held_cracks.count(c) == 1);
    // The tiles keep the whole model's colours; their ranges cover the part's computing elements.
    CHECK(p.tiles.size() == whole.tiles.size());
    CHECK(p.tile_colours.size() == whole.tile_colours.size());
    // Halo: what r receives from q is what q sends to r, node for node in the whole model's order.
    for (size_t k = 0; k < q.peers.size(); ++k) {
      const Partition& other = parts[static_cast<size_t>(q.peers[k])].partition;
      const auto back = std::find(other.peers.begin(), other.peers.end(), r);
      REQUIRE(back != other.peers.end());
      const auto& sent = other.send[static_cast<size_t>(back - other.peers.begin())];
      REQUIRE(sent.size() == q.receive[k].size());
      for (size_t i = 0; i < sent.size(); ++i) {
        CHECK(other.node_global[sent[i]] == q.node_global[q.receive[k][i]]);
        CHECK(q.receive[k][i] >= q.owned_nodes);  // into a ghost
        CHECK(sent[i] < other.owned_nodes);       // from its owner
      }
    }
    // Every ghost is received from its owner.
    Index received = 0;
    for (const auto& list : q.receive) received += static_cast<Index>(list.size());
    CHECK(received == p.nodes.size() - q.owned_nodes);
  }
  for (int k : owners_of_node) CHECK(k == 1);
  for (int k : counted_triangle) CHECK(k == 1);
  for (int k : counted_crack) CHECK(k == 1);
  // The work is shared evenly: within a tile's worth of the mean.
  const PartitionStats stats = partitionStats(whole, triangle_rank, ranks);
  CHECK(stats.imbalance < 1.1);
  CHECK(stats.ghost_nodes > 0);
}

}  // namespace

TEST_CASE("a split along the curve holds every element touching a rank's nodes, counts each once, and pairs its halo") {
  for (bool cracks : {true, false}) {  // FDEM (a node per triangle corner), plain FEM (shared nodes)
    const Model whole = discretised(cracks);
    REQUIRE(whole.tiles.size() > 1);
    for (int ranks : {2, 3, 5}) {
      CAPTURE(cracks);
      CAPTURE(ranks);
      checkSplit(whole, ranks);
    }
  }
}
