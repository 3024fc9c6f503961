#include "fluid_record.hpp"

#include <filesystem>
#include <stdexcept>
#include <vector>

namespace crackle::fluid {

std::size_t beginFluidRecord(Model& m, const std::string& out_dir, std::string& path, std::FILE*& file) {
  const std::size_t series = m.series.size();
  m.series.push_back({"fluid", {"time_s", "pressure_Pa", "rate_m2_s", "injected_m2", "cavity_m2", "wet_elements"}, {}});
  if (!out_dir.empty()) {
    std::filesystem::create_directories(out_dir);
    path = (std::filesystem::path(out_dir) / "fluid_pressure.csv").string();
    file = std::fopen(path.c_str(), "w");
    if (!file) throw std::runtime_error(path + ": cannot write");
    std::string header;
    for (const std::string& column : m.series[series].columns) {
      if (!header.empty()) header += ',';
      header += column;
    }
    header += '\n';
    std::fputs(header.c_str(), file);
  }
  return series;
}

void appendFluidRow(Model& m, std::size_t series, std::FILE* file, const FluidRow& row) {
  std::vector<double>& rows = m.series[series].rows;
  rows.insert(rows.end(), row.begin(), row.end());
  if (file) {
    std::fprintf(file, "%.10g,%.10g,%.10g,%.10g,%.10g,%ld\n", row[0], row[1], row[2], row[3], row[4],
                 static_cast<long>(row[5]));
    std::fflush(file);
  }
}

}  // namespace crackle::fluid
