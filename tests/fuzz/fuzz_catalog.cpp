// The catalogue readers (core/src/catalog_csv.cpp): any file is a catalogue or an InputError
// naming the file. Each input goes through the three ways a CSV is read: a run's events.csv,
// an external catalogue with the default columns, and one with date-time columns (ToC2ME's).
#include <cstdint>
#include <cstdlib>

#include "crackle/catalog.hpp"
#include "crackle/error.hpp"
#include "fuzz_input.hpp"

namespace {
void read(const std::string& path, const crackle::CatalogMapping* mapping) {
  crackle::CatalogReport report;
  try {
    const crackle::Catalog c =
        mapping ? crackle::readCatalogCsv(path, *mapping, report) : crackle::readEventsCsv(path, report);
    // Columns stay aligned: every column holds one value per event.
    const std::size_t n = c.size();
    if (c.x.size() != n || c.y.size() != n || c.magnitude.size() != n || c.energy.size() != n) std::abort();
  } catch (const crackle::InputError&) {
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = crackle::fuzz::writeInput(data, size, "catalog.csv");
  read(path, nullptr);
  const crackle::CatalogMapping plain;
  read(path, &plain);
  crackle::CatalogMapping dated;
  dated.datetime = {"Year", "Month", "Day", "Hour", "minute", "second"};
  dated.x = "Easting (m)";
  dated.y = "Northing (m)";
  dated.z = "TVD (m)";
  dated.magnitude = "MW";
  dated.duplicate_time = 0.01;
  dated.duplicate_distance = 1.0;
  read(path, &dated);
  return 0;
}
