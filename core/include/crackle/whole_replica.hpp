#pragma once
// The whole model on every rank of a split run, for a process whose state spans it (contact's
// surface: two fragments that touch may lie on any two ranks). Such a process runs the whole
// model's computation on every rank alike, replicated: each step it pulls the displacements of
// the nodes it reads from their owners, and its forces go to the part's nodes in the order the
// serial run adds them (lendForces, returnForces), so that the split run stays bit for bit.
// What it costs: the whole mesh's arrays on every rank, and each step one all-gather of the
// nodes it reads (docs/mpi.md, "Contact and the fluid across ranks").
#include <initializer_list>
#include <utility>
#include <vector>

#include "crackle/communicator.hpp"
#include "crackle/model.hpp"

namespace crackle {

class WholeReplica {
 public:
  // `node_rank`: the owner of each of the whole model's nodes.
  WholeReplica(Model& whole, Model& part, const Communicator& comm, std::vector<int> node_rank);

  // Collective, in a process's setup (after the kernel's, which lumps the part's masses): the
  // whole model's masses from the nodes' owners, once. Returns model().
  Model& prepare();
  // The whole model, its clock (time, step, dt) the part's.
  Model& model();
  const Model& part() const { return part_; }
  const Communicator& comm() const { return comm_; }
  // The part's index of a whole-model node, kNone where the part does not hold it.
  Index localOf(Index node) const { return local_of_[static_cast<std::size_t>(node)]; }
  // Whether this rank owns that node (counts its energies, writes it).
  bool owns(Index node) const { return node_rank_[static_cast<std::size_t>(node)] == comm_.rank(); }
  const std::vector<int>& nodeRanks() const { return node_rank_; }  // each node's owner
  // The part's index of a whole-model crack element (kNone where it does not hold it), and the
  // rank that owns it (its first node's).
  Index localCrackOf(Index c) const { return crack_local_[static_cast<std::size_t>(c)]; }
  int crackRank(Index c) const { return node_rank_[static_cast<std::size_t>(whole_.cracks.nodes[c][0])]; }

  // Collective: the owners' displacements (ux, uy) of `nodes` (whole-model indices, the same
  // list on every rank) into model().
  void pullDisplacements(const std::vector<Index>& nodes);
  // The part's forces at `nodes` into model() (zero where the part does not hold one), and back
  // after the process added its own: its forces add to the bulk's and cracks' as in the serial
  // run.
  void lendForces(const std::vector<Index>& nodes);
  void returnForces(const std::vector<Index>& nodes);
  // Collective: the crack elements (whole-model indices, ascending) that broke on any rank in
  // this step, from each rank's `broke` (RunContext::broke_this_step: its part's indices, null as
  // none), each counted by its owner; marked broken in model(). Asked again in the same step (a
  // second process), the same list.
  const std::vector<Index>& brokenThisStep(const std::vector<Index>* broke);
  // Collective: every crack element's broken flag from its owner into model() (after a restart,
  // whose checkpoint holds the parts').
  void pullBroken();

 private:
  // Each array's values at `nodes` from the part of their owner into the whole model's.
  using FromTo = std::pair<const std::vector<double>*, std::vector<double>*>;
  void pull(const std::vector<Index>& nodes, std::initializer_list<FromTo> arrays);
  Model& whole_;
  Model& part_;
  const Communicator& comm_;
  std::vector<int> node_rank_;
  std::vector<Index> local_of_, crack_local_;  // whole model -> part (kNone: not held)
  bool masses_ = false;
  // Scratch, kept between steps: no allocation once large enough.
  std::vector<double> mine_, all_;
  std::vector<int> counts_, cursor_;
  std::vector<Index> broken_;
  long broken_step_ = -1;  // the step broken_ is of
};

}  // namespace crackle
