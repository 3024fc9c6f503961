#include "crackle/whole_replica.hpp"

#include <algorithm>
#include <numeric>

namespace crackle {

WholeReplica::WholeReplica(Model& whole, Model& part, const Communicator& comm, std::vector<int> node_rank)
    : whole_(whole), part_(part), comm_(comm), node_rank_(std::move(node_rank)) {
  local_of_.assign(static_cast<std::size_t>(whole.nodes.size()), kNone);
  const std::vector<Index>& global = part.partition.node_global;
  for (std::size_t l = 0; l < global.size(); ++l)
    local_of_[static_cast<std::size_t>(global[l])] = static_cast<Index>(l);
  crack_local_.assign(static_cast<std::size_t>(whole.cracks.size()), kNone);
  const std::vector<Index>& cracks = part.partition.crack_global;
  for (std::size_t l = 0; l < cracks.size(); ++l)
    crack_local_[static_cast<std::size_t>(cracks[l])] = static_cast<Index>(l);
  counts_.reserve(static_cast<std::size_t>(comm.size()));
  cursor_.reserve(static_cast<std::size_t>(comm.size()));
  broken_.reserve(static_cast<std::size_t>(whole.cracks.size()));
}

Model& WholeReplica::prepare() {
  if (!masses_) {
    std::vector<Index> every(static_cast<std::size_t>(whole_.nodes.size()));
    std::iota(every.begin(), every.end(), Index{0});
    pull(every, {{&part_.nodes.mass, &whole_.nodes.mass}});
    masses_ = true;
  }
  return model();
}

Model& WholeReplica::model() {
  whole_.time = part_.time;
  whole_.step = part_.step;
  whole_.dt = part_.dt;
  return whole_;
}

void WholeReplica::pull(const std::vector<Index>& nodes, std::initializer_list<FromTo> arrays) {
  mine_.clear();
  for (Index n : nodes)
    if (owns(n))
      for (const FromTo& a : arrays) mine_.push_back((*a.first)[static_cast<std::size_t>(localOf(n))]);
  comm_.allGather(mine_, all_, counts_);
  // Rank r's values are its owned nodes' in the list's order, from its block's start on.
  cursor_.assign(counts_.size(), 0);
  for (std::size_t r = 1; r < counts_.size(); ++r) cursor_[r] = cursor_[r - 1] + counts_[r - 1];
  for (Index n : nodes) {
    int& at = cursor_[static_cast<std::size_t>(node_rank_[static_cast<std::size_t>(n)])];
    for (const FromTo& a : arrays) (*a.second)[static_cast<std::size_t>(n)] = all_[static_cast<std::size_t>(at++)];
  }
}

void WholeReplica::pullDisplacements(const std::vector<Index>& nodes) {
  pull(nodes, {{&part_.nodes.ux, &whole_.nodes.ux}, {&part_.nodes.uy, &whole_.nodes.uy}});
}

void WholeReplica::lendForces(const std::vector<Index>& nodes) {
  for (Index n : nodes) {
    const Index l = localOf(n);
    const auto g = static_cast<std::size_t>(n);
    whole_.nodes.fx[g] = l != kNone ? part_.nodes.fx[static_cast<std::size_t>(l)] : 0.0;
    whole_.nodes.fy[g] = l != kNone ? part_.nodes.fy[static_cast<std::size_t>(l)] : 0.0;
  }
}

void WholeReplica::returnForces(const std::vector<Index>& nodes) {
  for (Index n : nodes)
    if (const Index l = localOf(n); l != kNone) {
      part_.nodes.fx[static_cast<std::size_t>(l)] = whole_.nodes.fx[static_cast<std::size_t>(n)];
      part_.nodes.fy[static_cast<std::size_t>(l)] = whole_.nodes.fy[static_cast<std::size_t>(n)];
    }
}

const std::vector<Index>& WholeReplica::brokenThisStep(const std::vector<Index>* broke) {
  if (broken_step_ == part_.step) return broken_;  // every rank asks as often: the same answer
  broken_step_ = part_.step;
  broken_.clear();
  mine_.clear();
  const Partition& p = part_.partition;
  if (broke)
    for (Index c : *broke)
      if (p.crack_owned[static_cast<std::size_t>(c)])
        mine_.push_back(static_cast<double>(p.crack_global[static_cast<std::size_t>(c)]));
  if (!comm_.any(!mine_.empty())) return broken_;  // the usual step: one small reduction
  comm_.allGather(mine_, all_, counts_);
  for (double c : all_) broken_.push_back(static_cast<Index>(c));
  std::sort(broken_.begin(), broken_.end());
  for (Index c : broken_) whole_.cracks.broken[static_cast<std::size_t>(c)] = 1;
  return broken_;
}

void WholeReplica::pullBroken() {
  // A crack element counts on its owner (Partition::crack_owned), the rank of its first node.
  mine_.clear();
  const Partition& p = part_.partition;
  for (std::size_t l = 0; l < p.crack_global.size(); ++l)
    if (p.crack_owned[l] && part_.cracks.broken[l]) mine_.push_back(static_cast<double>(p.crack_global[l]));
  comm_.allGather(mine_, all_, counts_);
  std::fill(whole_.cracks.broken.begin(), whole_.cracks.broken.end(), std::uint8_t{0});
  for (double c : all_) whole_.cracks.broken[static_cast<std::size_t>(c)] = 1;
}

}  // namespace crackle
