#pragma once
// A model split across ranks (docs/mpi.md): the triangles cut into contiguous runs along the
// space-filling curve, and one rank's part with its ghosts and halo (Model::partition).
#include <vector>

#include "crackle/model.hpp"

namespace crackle {

// The rank of each triangle: runs of triangles along the space-filling curve (the tiles in curve
// order, each tile's triangles in its order), each rank about the same work (a triangle and the
// crack elements of its tile, shared out over the tile's triangles).
std::vector<int> partitionAlongCurve(const Model& whole, int ranks);

// The rank that owns each node: the rank of the first triangle (in the model's order) that holds it.
std::vector<int> nodeOwners(const Model& whole, const std::vector<int>& triangle_rank);

// How a split cuts the model: what the halo carries and how even the work is.
struct PartitionStats {
  long ghost_nodes = 0;    // summed over ranks: nodes received each step
  long shared_cracks = 0;  // crack elements computed on two ranks
  double imbalance = 0.0;  // largest rank's work / the mean
};
PartitionStats partitionStats(const Model& whole, const std::vector<int>& triangle_rank, int ranks);

// Rank `rank`'s part of `whole` (split by `triangle_rank`) into `part`: its registries in the
// whole model's order, tiles and colours kept, batches per law, Model::partition filled. Made
// before any plugin's setup, which then sees only the part.
void extractPart(const Model& whole, const std::vector<int>& triangle_rank, int ranks, int rank, Model& part);

}  // namespace crackle
