#pragma once
// A fluid driver's wet cavity on a run split across MPI ranks: the cavity is the whole model's
// (WholeReplica), measured and grown on every rank alike, and what it reads of the motion is
// pulled from the nodes' owners once a step (docs/mpi.md, "Contact and the fluid across ranks").
// Unsplit, every call is a no-op and scope() is the part itself.
#include <string>
#include <vector>

#include "crackle/process.hpp"
#include "crackle/whole_replica.hpp"
#include "wet_cavity.hpp"

namespace crackle::fluid {

class SplitCavity {
 public:
  // In the driver's setup, before the cavity's: the replica of a split run (null unsplit).
  // Returns the model the cavity is to be set up on (collective when split: the masses).
  Model& begin(Model& part, const RunContext& ctx);
  // After the cavity's setup: the broken crack elements it does not hold yet.
  void start(const WetCavity& cavity);
  bool split() const { return replica_ != nullptr; }
  // A driver's `wet: opened`, which does not run split yet (Process::refusesAcrossRanks).
  static bool refusesWet(const Params& driver, Place& where, std::string& why);
  // The model the cavity is measured on: the whole model when split, else the part.
  Model& scope(Model& part) const { return replica_ ? replica_->model() : part; }
  // The whole model's index of the part's crack element c (itself unsplit).
  Index crackOf(const Model& part, Index c) const {
    return replica_ ? part.partition.crack_global[static_cast<std::size_t>(c)] : c;
  }
  // Collective when split, once a step (a second call in the step does nothing): the positions of
  // the cavity's nodes and of every broken element not yet wet (grow() may take a chain of them).
  void pullGeometry(const Model& part, const WetCavity& cavity);
  // The elements that broke in the step, in the cavity's numbering: the kernel's list, or split
  // the whole model's (collective), which also joins the broken ones the cavity may take.
  const std::vector<Index>* brokeThisStep(const RunContext& ctx);
  // Around the driver's forces on the cavity's nodes: the part's sums lent to the whole model and
  // back, so that they add in the serial order.
  void lendForces(const WetCavity& cavity) const;
  void returnForces(const WetCavity& cavity) const;
  // After the driver's state is loaded from a checkpoint (collective when split): the whole
  // model's broken elements from the parts', and positions pulled at the next step.
  void afterLoad(const WetCavity& cavity);
  // The wet elements each rank owns (split only).
  std::vector<long> wetByRank(const WetCavity& cavity) const;
  // Split: each of the whole model's crack elements that the part holds into its numbering (kNone
  // where it does not), for what the driver writes back into the part (the events' clusters).
  Index localCrack(Index c) const { return replica_->localCrackOf(c); }

 private:
  WholeReplica* replica_ = nullptr;
  long pulled_step_ = -1;
  std::vector<Index> dry_broken_, read_;
};

}  // namespace crackle::fluid
