#pragma once
// A KGD fracture in the toughness-dominated regime: the half-length of the wet part of the
// interface groups at the end of the run against 0.932388 (E' Q t / K')^(2/3), and the fluid's
// pressure against 0.183074 (K'^4 / (E' Q t))^(1/3) (physics.md section 16).
#include "crackle/process.hpp"

namespace crackle::verification {

class KgdProbe final : public Monitor {
 public:
  static constexpr const char* kType = "kgd_probe";
  static std::string doc();
  static ParamSpec validParams();
  explicit KgdProbe(const Params& p);
  bool setup(Model& m, RunContext& ctx) override;
  void finish(Model& m, RunContext& ctx, nlohmann::json& summary) override;

 private:
  Params p_;
  std::vector<Index> elements_;
  double dx_ = 1, dy_ = 0, plane_modulus_ = 0;
};

}  // namespace crackle::verification
