#include "fluid_record.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

namespace crackle::fluid {

namespace {
constexpr int kColumns = 6;
}

FluidRecord::~FluidRecord() { close(); }

void FluidRecord::setup(Model& m, const RunContext& ctx) {
  series_ = m.series.size();
  m.series.push_back({"fluid", {"time_s", "pressure_Pa", "rate_m2_s", "injected_m2", "cavity_m2", "wet_elements"}, {}});
  if (ctx.out_dir.empty()) return;
  std::filesystem::create_directories(ctx.out_dir);
  path_ = (std::filesystem::path(ctx.out_dir) / "fluid_pressure.csv").string();
  file_ = std::fopen(path_.c_str(), "w");
  if (!file_) throw std::runtime_error(path_ + ": cannot write");
  std::fputs("time_s,pressure_Pa,rate_m2_s,injected_m2,cavity_m2,wet_elements\n", file_);
}

void FluidRecord::schedule(const RunContext& ctx) {
  if (every_ > 0.0) return;
  every_ = ctx.end_time / 200.0;
  if (ctx.output_every > 0.0) every_ = std::min(every_, ctx.output_every);
  if (!(every_ > 0.0)) every_ = std::numeric_limits<double>::infinity();
  next_ = every_;
}

bool FluidRecord::due(double time, bool force) {
  if (!force && time < next_ - 1e-9 * every_) return false;
  if (every_ > 0.0) next_ = every_ * (std::floor(time / every_ + 1e-9) + 1.0);
  return true;
}

void FluidRecord::write(Model& m, const Row& r) {
  const double row[kColumns] = {r.time, r.pressure, r.rate, r.injected, r.cavity, static_cast<double>(r.wet_elements)};
  std::vector<double>& rows = m.series[series_].rows;
  rows.insert(rows.end(), row, row + kColumns);
  ++records_;
  if (file_) {
    std::fprintf(file_, "%.10g,%.10g,%.10g,%.10g,%.10g,%ld\n", row[0], row[1], row[2], row[3], row[4],
                 static_cast<long>(r.wet_elements));
    std::fflush(file_);  // a stopped run keeps its history
  }
}

double FluidRecord::lastTime(const Model& m) const {
  const std::vector<double>& rows = m.series[series_].rows;
  return rows.empty() ? -std::numeric_limits<double>::infinity() : rows[rows.size() - kColumns];
}

void FluidRecord::close() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
}

template <class Self, class Visit>
void FluidRecord::stateFields(Self& self, Visit&& visit) {
  visit("record_every", self.every_);
  visit("record_next", self.next_);
  visit("records", self.records_);
  visit.file("fluid_pressure_csv", self.file_, self.path_);
}

void FluidRecord::save(StateWriter& w) const { stateFields(*this, SaveFields{w}); }
void FluidRecord::load(StateReader& r) { stateFields(*this, LoadFields{r}); }

}  // namespace crackle::fluid
