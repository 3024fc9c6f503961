#pragma once
// Sneddon's pressurised crack: the volume between the faces of an interface group and the
// opening at its centre, averaged from a time on, against 2 pi p a^2 / E' and 4 p a / E'
// (physics.md section 16): summary["verification"] of the run.
#include "crackle/process.hpp"

namespace crackle::verification {

class SneddonProbe final : public Monitor {
 public:
  static constexpr const char* kType = "sneddon_probe";
  static std::string doc();
  static ParamSpec validParams();
  explicit SneddonProbe(const Params& p);
  bool setup(Model& m, RunContext& ctx) override;
  void afterStep(Model& m, RunContext& ctx) override;
  void finish(Model& m, RunContext& ctx, nlohmann::json& summary) override;
  void saveState(StateWriter& w) const override;
  void loadState(StateReader& r) override;

 private:
  template <class Self, class Visit>
  static void stateFields(Self& self, Visit&& visit);  // the checkpointed members (state.hpp)
  Params p_;
  std::vector<Index> elements_;
  Index centre_a_ = kNone, centre_b_ = kNone;  // the node pair at the crack's centre vertex
  double nx_ = 0, ny_ = 0;                     // the crack's normal
  double half_length_ = 0, plane_modulus_ = 0;
  double volume_sum_ = 0, opening_sum_ = 0;
  long samples_ = 0;
};

}  // namespace crackle::verification
