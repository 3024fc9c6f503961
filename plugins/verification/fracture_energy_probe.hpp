#pragma once
// The energy that breaking crack elements dissipated, per unit area of new crack, against the
// fracture energy of their law: summary["verification"] of the run.
#include <vector>

#include "crackle/process.hpp"

namespace crackle::verification {

class FractureEnergyProbe final : public Monitor {
 public:
  static constexpr const char* kType = "fracture_energy_probe";
  static std::string doc();
  static ParamSpec validParams();
  explicit FractureEnergyProbe(const Params& p);
  bool setup(Model& m, RunContext& ctx) override;
  void finish(Model& m, RunContext& ctx, nlohmann::json& summary) override;
  // On a split run each element counts on the rank that owns it (to rounding: another order).
  bool runsAcrossRanks() const override { return true; }

 private:
  Params p_;
  Index group_ = kNone;  // into Model::crack_laws
};

}  // namespace crackle::verification
