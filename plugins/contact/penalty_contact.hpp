#pragma once
// `penalty_contact`: the contact stage of a scene (see docs/contact.md).
#include <string>
#include <vector>

#include "contact_engine.hpp"
#include "crackle/process.hpp"

namespace crackle::contact {

class PenaltyContact final : public Contact {
 public:
  static constexpr const char* kType = "penalty_contact";
  static std::string doc();
  static ParamSpec validParams();
  explicit PenaltyContact(const Params& p);

  bool setup(Model& m, RunContext& ctx) override;
  double stableTimeStep(const Model& m, std::string& who) const override;
  double worstStableTimeStep(const Model& m, std::string& who) const override;
  void addForces(Model& m) override;
  void afterStep(Model& m, RunContext& ctx) override;
  void finish(Model& m, RunContext& ctx, nlohmann::json& summary) override;
  double externalWork() const override { return engine_.work(); }
  void saveState(StateWriter& w) const override { engine_.save(w); }
  void loadState(StateReader& r) override { engine_.load(r); }
  // Split, every rank runs the whole model's contact alike (docs/mpi.md, "Contact and the fluid across ranks").
  bool runsAcrossRanks() const override { return true; }
  bool runsOnWholeModel() const override { return true; }

  const Engine& engine() const { return engine_; }

 private:
  long activePairsAcrossRanks() const;  // on this rank: the pairs whose slave it owns
  Settings settings_;
  bool normal_given_ = false, tangential_given_ = false;
  std::vector<std::string> surfaces_;
  Place surfaces_place_, block_place_;
  Engine engine_{Settings{}};
  WholeReplica* replica_ = nullptr;  // split: the whole model the engine works on
};

}  // namespace crackle::contact
