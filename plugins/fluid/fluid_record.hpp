#pragma once
// The fluid record both drivers keep (docs/fluid.md, outputs): the `fluid` time series of
// results.h5 (time_s, pressure_Pa, rate_m2_s, injected_m2, cavity_m2, wet_elements) and the same
// rows in fluid_pressure.csv, one every `every` seconds of simulated time (default: the output
// interval, at most end / 200) and whenever a driver forces one (a change of the wet set, the end).
#include <cstdio>
#include <string>
#include <vector>

#include "crackle/model.hpp"
#include "crackle/process.hpp"
#include "crackle/state.hpp"

namespace crackle::fluid {

class FluidRecord {
 public:
  struct Row {
    double time, pressure, rate, injected, cavity;
    Index wet_elements;
  };

  FluidRecord() = default;
  FluidRecord(const FluidRecord&) = delete;
  FluidRecord& operator=(const FluidRecord&) = delete;
  ~FluidRecord();

  // `every` <= 0: the default interval, settled at the first step (schedule()).
  void setEvery(double every) { every_ = every; }
  // Adds the `fluid` series to the model and, with an output folder, opens fluid_pressure.csv;
  // `extra` names further columns (a stage's per-cluster rates and pressures).
  void setup(Model& m, const RunContext& ctx, const std::vector<std::string>& extra = {});
  // At each step before due(): at the first, the default interval from the run's end and outputs.
  void schedule(const RunContext& ctx);
  // Whether a row is due at `time` (or forced); if so the next one is scheduled.
  bool due(double time, bool force);
  void write(Model& m, const Row& row, const std::vector<double>& extra = {});
  // The time of the last row (-inf before any).
  double lastTime(const Model& m) const;
  void close();

  long records() const { return records_; }
  bool writesFile() const { return !path_.empty(); }
  void save(StateWriter& w) const;
  void load(StateReader& r);

 private:
  template <class Self, class Visit>
  static void stateFields(Self& self, Visit&& visit);  // the checkpointed members (state.hpp)
  double every_ = 0.0, next_ = 0.0;
  long records_ = 0;
  std::size_t series_ = 0, columns_ = 6;
  std::FILE* file_ = nullptr;
  std::string path_;
};

}  // namespace crackle::fluid
