#include "fluid_record.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

namespace crackle::fluid {

FluidRecord::~FluidRecord() { close(); }

void FluidRecord::setup(Model& m, const RunContext& ctx, const std::vector<std::string>& extra) {
  series_ = m.series.size();
  std::vector<std::string> columns{"time_s", "pressure_Pa", "rate_m2_s", "injected_m2", "cavity_m2", "wet_elements"};
  columns.insert(columns.end(), extra.begin(), extra.end());
  columns_ = columns.size();
  m.series.push_back({"fluid", columns, {}});
  if (ctx.out_dir.empty()) return;
  std::filesystem::create_directories(ctx.out_dir);
  path_ = (std::filesystem::path(ctx.out_dir) / "fluid_pressure.csv").string();
  file_ = std::fopen(path_.c_str(), "w");
  if (!file_) throw std::runtime_error(path_ + ": cannot write");
  std::string header;
  for (const std::string& c : columns) header += (header.empty() ? "" : ",") + c;
  std::fputs((header + "\n").c_str(), file_);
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

void FluidRecord::write(Model& m, const Row& r, const std::vector<double>& extra) {
  std::vector<double>& rows = m.series[series_].rows;
  const double row[6] = {r.time, r.pressure, r.rate, r.injected, r.cavity, static_cast<double>(r.wet_elements)};
  rows.insert(rows.end(), row, row + 6);
  rows.insert(rows.end(), extra.begin(), extra.end());
  ++records_;
  if (file_) {
    std::fprintf(file_, "%.10g,%.10g,%.10g,%.10g,%.10g,%ld", row[0], row[1], row[2], row[3], row[4],
                 static_cast<long>(r.wet_elements));
    for (double v : extra) std::fprintf(file_, ",%.10g", v);
    std::fputc('\n', file_);
    std::fflush(file_);  // a stopped run keeps its history
  }
}

double FluidRecord::lastTime(const Model& m) const {
  const std::vector<double>& rows = m.series[series_].rows;
  return rows.empty() ? -std::numeric_limits<double>::infinity() : rows[rows.size() - columns_];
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
