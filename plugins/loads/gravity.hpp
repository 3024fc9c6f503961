#pragma once
// A uniform body force: gravity (or any constant acceleration) on the mass of the model.
#include <vector>

#include "crackle/process.hpp"

namespace crackle::loads {

// f = m g on every node (or on the share of its mass from the listed materials' triangles).
class Gravity final : public Load {
 public:
  static constexpr const char* kType = "gravity";
  static std::string doc();
  static ParamSpec validParams();
  explicit Gravity(const Params& p);
  bool setup(Model& m, RunContext&) override;
  void addForces(Model& m) override;
  void afterStep(Model& m, RunContext&) override;
  double externalWork() const override { return work_; }
  bool runsAcrossRanks() const override { return true; }
  void saveState(StateWriter& w) const override;
  void loadState(StateReader& r) override;

 private:
  template <class Self, class Visit>
  static void stateFields(Self& self, Visit&& visit);  // the checkpointed members (state.hpp)
  // sum of f . v over the loaded nodes: the power of the (constant) forces.
  double power(const Model& m) const;
  Params p_;
  double gx_, gy_;
  std::vector<Index> nodes_;
  std::vector<double> mass_;  // per loaded node: the mass gravity pulls on
  double work_ = 0.0, open_ = 0.0;
};

}  // namespace crackle::loads
