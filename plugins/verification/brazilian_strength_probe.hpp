#pragma once
// The Brazilian test's indirect tensile strength: the peak of the load P that the two loading
// arcs carry, as the stress 2P/(pi D t) at the disc's centre, against the tensile strength of
// the rock: summary["verification"] of the run.
#include <array>
#include <vector>

#include "crackle/process.hpp"

namespace crackle::verification {

class BrazilianStrengthProbe final : public Monitor {
 public:
  static constexpr const char* kType = "brazilian_strength_probe";
  static std::string doc();
  static ParamSpec validParams();
  explicit BrazilianStrengthProbe(const Params& p);
  bool setup(Model& m, RunContext& ctx) override;
  // Reads the internal force on the arcs' nodes: in the events stage the force arrays hold the
  // bulk, crack and contact forces of the step, and no load has added to them yet.
  void addForces(Model& m) override;
  void finish(Model& m, RunContext& ctx, nlohmann::json& summary) override;
  void saveState(StateWriter& w) const override;
  void loadState(StateReader& r) override;
  bool runsAcrossRanks() const override { return true; }

 private:
  template <class Self, class Visit>
  static void stateFields(Self& self, Visit&& visit);  // the checkpointed members (state.hpp)
  Params p_;
  double diameter_, tensile_strength_;
  std::array<std::vector<Index>, 2> nodes_;  // of the top and the bottom arc
  double peak_ = 0.0, t_peak_ = 0.0, last_ = 0.0;
  const Communicator* comm_ = nullptr;  // a split run's ranks
};

}  // namespace crackle::verification
