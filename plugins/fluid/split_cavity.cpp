#include "split_cavity.hpp"

namespace crackle::fluid {

// `wet: opened` would need the damage of every element the fluid may reach, gathered each step.
bool SplitCavity::refusesWet(const Params& driver, Place& where, std::string& why) {
  if (driver.string("wet") != "opened") return false;
  where = driver.place("wet");
  why = "wet: opened does not run across MPI ranks yet; use wet: broken, or run on one process";
  return true;
}

Model& SplitCavity::begin(Model& part, const RunContext& ctx) {
  replica_ = ctx.replica;
  if (!replica_) return part;
  return replica_->prepare();
}

void SplitCavity::start(const WetCavity& cavity) {
  if (!replica_) return;
  const Model& w = replica_->model();
  dry_broken_.clear();
  dry_broken_.reserve(static_cast<std::size_t>(w.cracks.size()));
  for (Index c = 0; c < w.cracks.size(); ++c)
    if (w.cracks.broken[c] && !cavity.isWet(c)) dry_broken_.push_back(c);
  pulled_step_ = -1;
}

void SplitCavity::pullGeometry(const Model& part, const WetCavity& cavity) {
  if (!replica_ || pulled_step_ == part.step) return;
  const Model& w = replica_->model();
  read_.assign(cavity.cavityNodes().begin(), cavity.cavityNodes().end());
  std::size_t kept = 0;
  for (Index c : dry_broken_)
    if (!cavity.isWet(c)) {
      dry_broken_[kept++] = c;
      for (Index n : w.cracks.nodes[static_cast<std::size_t>(c)]) read_.push_back(n);
    }
  dry_broken_.resize(kept);
  replica_->pullDisplacements(read_);
  pulled_step_ = part.step;
}

const std::vector<Index>* SplitCavity::brokeThisStep(const RunContext& ctx) {
  if (!replica_) return ctx.broke_this_step;
  const std::vector<Index>& broke = replica_->brokenThisStep(ctx.broke_this_step);
  dry_broken_.insert(dry_broken_.end(), broke.begin(), broke.end());
  return &broke;
}

void SplitCavity::lendForces(const WetCavity& cavity) const {
  if (replica_) replica_->lendForces(cavity.cavityNodes());
}

void SplitCavity::returnForces(const WetCavity& cavity) const {
  if (replica_) replica_->returnForces(cavity.cavityNodes());
}

void SplitCavity::afterLoad(const WetCavity& cavity) {
  if (!replica_) return;
  replica_->pullBroken();
  start(cavity);
}

std::vector<long> SplitCavity::wetByRank(const WetCavity& cavity) const {
  std::vector<long> by_rank(static_cast<std::size_t>(replica_->comm().size()), 0);
  for (Index c : cavity.wetList()) ++by_rank[static_cast<std::size_t>(replica_->crackRank(c))];
  return by_rank;
}

}  // namespace crackle::fluid
