#pragma once
// Measures a wave speed between two probe lines x = x_a and x = x_b, against the closed form
// c_p or c_s of a material: summary["verification"] of the run.
#include <array>
#include <vector>

#include "crackle/process.hpp"

namespace crackle::verification {

class WaveSpeedProbe final : public Monitor {
 public:
  static constexpr const char* kType = "wave_speed_probe";
  static std::string doc();
  static ParamSpec validParams();
  explicit WaveSpeedProbe(const Params& p);
  bool setup(Model& m, RunContext& ctx) override;
  void afterStep(Model& m, RunContext& ctx) override;
  void finish(Model& m, RunContext& ctx, nlohmann::json& summary) override;
  void saveState(StateWriter& w) const override;
  void loadState(StateReader& r) override;
  // On a split run each probe line's mean is over the ranks' owned nodes on it: to rounding.
  bool runsAcrossRanks() const override { return true; }

 private:
  template <class Self, class Visit>
  static void stateFields(Self& self, Visit&& visit);  // the checkpointed members (state.hpp)
  // The largest local maximum of |mean velocity| seen so far at one probe line, with the
  // last two samples that a parabola through three needs.
  struct Probe {
    double x = 0.0;
    std::vector<Index> nodes;  // this rank's
    long count = 0;            // on every rank
    double prev = 0.0, prev2 = 0.0, t_prev = 0.0;
    double peak = 0.0, t_peak = 0.0;
    long samples = 0;
    bool found = false;
  };
  // Both lines' |mean velocity| now.
  std::array<double, 2> meanVelocities(const Model& m) const;

  Params p_;
  bool p_wave_, x_component_;
  double tolerance_;
  double expected_ = 0.0;
  std::array<Probe, 2> probes_;
  const Communicator* comm_ = nullptr;  // a split run's ranks
};

}  // namespace crackle::verification
