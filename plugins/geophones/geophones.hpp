#pragma once
// The geophones monitor: velocity or acceleration at receiver points, interpolated in the
// triangle that holds each (reference configuration: a receiver moves with the rock it is
// coupled to), sampled uniformly every `every` seconds by linear interpolation between steps.
// Recorded into the series /series/geophones of results.h5 and, at the end, one miniSEED file
// per receiver and component.
#include <array>
#include <string>
#include <vector>

#include "crackle/process.hpp"

namespace crackle::geophones {

class Geophones final : public Monitor {
 public:
  static constexpr const char* kType = "geophones";
  static std::string doc();
  static ParamSpec validParams();
  explicit Geophones(const Params& p);
  bool setup(Model& m, RunContext& ctx) override;
  void afterStep(Model& m, RunContext& ctx) override;
  void finish(Model& m, RunContext& ctx, nlohmann::json& summary) override;
  void saveState(StateWriter& w) const override;
  void loadState(StateReader& r) override;
  // On a split run each receiver is sampled by the rank that owns its triangle, and every rank
  // gets every sample (a sum over the ranks, the others adding -0: exact).
  bool runsAcrossRanks() const override { return true; }

 private:
  template <class Self, class Visit>
  static void stateFields(Self& self, Visit&& visit);  // the checkpointed members (state.hpp)
  struct Receiver {
    double x = 0, y = 0;
    std::string station;
    std::array<Index, 3> nodes{};
    std::array<double, 3> weights{};
    Index triangle = kNone;  // of the part (kNone: another rank's receiver)
  };
  // The receivers' current values (2 per receiver) into `out`, at the time they hold.
  void sample(const Model& m, std::vector<double>& out) const;

  Params p_;
  bool acceleration_;
  double every_;
  std::vector<Receiver> receivers_;
  std::size_t series_ = 0;
  // The last step's values and their time, to interpolate to the sample times; for acceleration
  // the velocity before them too.
  std::vector<double> now_, last_, velocity_last_;
  double t_last_ = 0.0;
  long next_sample_ = 0;
  const Communicator* comm_ = nullptr;  // a split run's ranks
};

}  // namespace crackle::geophones
