// Catalogue readers: default columns, mappings, missing values, duplicates, refused input.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "crackle/catalog.hpp"
#include "crackle/error.hpp"

using namespace crackle;

namespace {
std::string writeFile(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(CRACKLE_BINARY_DIR) / "tests" / "seismicity_tmp";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

// The message of the InputError thrown by reading `path`.
std::string refusal(const std::string& path, const CatalogMapping& m = {}) {
  CatalogReport rep;
  try {
    readCatalogCsv(path, m, rep);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}
}  // namespace

TEST_CASE("catalogue in the default columns, with a NaN row skipped and a duplicate counted") {
  const std::string p = writeFile("default.csv",
                                  "time_s,x_m,y_m,magnitude\n"
                                  "0.5,1,2,-1.5\n"
                                  "0.7,NaN,2,-1.2\n"
                                  "0.9,3,4,\n"
                                  "1.0,5,6,-2.0\n"
                                  "1.0,5,6,-2.0\n");
  CatalogReport rep;
  const Catalog c = readCatalogCsv(p, CatalogMapping{}, rep);
  CHECK(rep.rows == 5);
  CHECK(rep.skipped_rows == 2);
  CHECK(rep.duplicates == 1);
  REQUIRE(rep.duplicate_lines.size() == 1);
  CHECK(rep.duplicate_lines[0] == 6);
  REQUIRE(c.size() == 3);
  CHECK(c.dimensions == 2);
  CHECK(c.time[1] == 1.0);
  CHECK(c.magnitude[0] == -1.5);
  CHECK(c.energy[0] == doctest::Approx(std::pow(10.0, 1.5 * -1.5 + 4.8)).epsilon(1e-14));
}

TEST_CASE("catalogue with a date-time over six columns and renamed columns") {
  const std::string p = writeFile("field.csv",
                                  "EventID,Year,Month,Day,Hour,minute,second,Easting (m),Northing (m),TVD (m),MW\n"
                                  "1,2016,10,31,23,59,59.5,100,200,3000,-0.2\n"
                                  "2,2016,11,1,0,0,1.25,110,190,3010,  NaN\n"
                                  "3,2016,11,1,0,0,2.0,120,180,3020,0.4\n");
  CatalogMapping m;
  m.datetime = {"Year", "Month", "Day", "Hour", "minute", "second"};
  m.x = "Easting (m)";
  m.y = "Northing (m)";
  m.z = "TVD (m)";
  m.magnitude = "MW";
  CatalogReport rep;
  const Catalog c = readCatalogCsv(p, m, rep);
  REQUIRE(c.size() == 2);
  CHECK(rep.skipped_rows == 1);
  CHECK(c.dimensions == 3);
  CHECK(c.time[0] == 0.0);
  CHECK(c.time[1] == doctest::Approx(2.5).epsilon(1e-12));  // across midnight and a month
  CHECK(c.z[1] == 3020.0);
  CHECK(c.magnitude[1] == 0.4);
}

TEST_CASE("catalogue with energies only converts them by Gutenberg's relation") {
  const std::string p = writeFile("energy.csv", "time_s,x_m,y_m,energy_J\n0,0,0,63095.734448\n1,1,1,1e3\n");
  CatalogReport rep;
  const Catalog c = readCatalogCsv(p, CatalogMapping{}, rep);
  CHECK(c.magnitude[0] == doctest::Approx(0.0).epsilon(1e-9));
  CHECK(c.magnitude[1] == doctest::Approx((3.0 - 4.8) / 1.5).epsilon(1e-12));
}

TEST_CASE("catalogue errors name the file, line and column") {
  const std::string missing = writeFile("missing.csv", "time_s,x_m,magnitude\n0,1,2\n");
  const std::string msg1 = refusal(missing);
  CHECK(msg1.find(missing + ":1:1: error: missing column 'y_m'") != std::string::npos);

  const std::string empty = writeFile("empty.csv", "time_s,x_m,y_m,magnitude\n");
  CHECK(refusal(empty).find(empty + ":") != std::string::npos);
  CHECK(refusal(empty).find("empty catalogue") != std::string::npos);
  const std::string blank = writeFile("blank.csv", "");
  CHECK(refusal(blank).find("empty catalogue") != std::string::npos);

  const std::string text = writeFile("text.csv", "time_s,x_m,y_m,magnitude\n0,1,2,-1\n0.1,1,abc,-1\n");
  CHECK(refusal(text).find(text + ":3:7: error: column 'y_m': 'abc' is not a number") != std::string::npos);

  const std::string ragged = writeFile("ragged.csv", "time_s,x_m,y_m,magnitude\n0,1,2\n");
  CHECK(refusal(ragged).find(ragged + ":2:1: error: expected 4 fields, found 3") != std::string::npos);
}

TEST_CASE("events.csv round trip keeps every column") {
  Catalog c;
  Event e;
  e.id = 7;
  e.time = 1.25e-3;
  e.x = 0.1;
  e.y = -0.2;
  e.energy = 3.5e-4;
  e.magnitude = magnitudeFromEnergy(e.energy);
  e.mode = FailureMode::Mixed;
  e.damage_I = 0.6;
  e.damage_II = 0.8;
  e.interface = Interface::Bedding;
  e.element = 12;
  e.vertex_1 = 3;
  e.vertex_2 = 4;
  e.length = 0.01;
  c.push(e);
  c.has_mesh = true;
  const std::string p = writeFile("events.csv", "");
  writeEventsCsv(p, c);
  CatalogReport rep;
  const Catalog r = readEventsCsv(p, rep);
  REQUIRE(r.size() == 1);
  CHECK(r.id[0] == 7);
  CHECK(r.time[0] == e.time);
  CHECK(r.magnitude[0] == e.magnitude);
  CHECK(std::string(modeName(r.mode[0])) == "I-II");
  CHECK(std::string(interfaceName(r.interface[0])) == "bedding");
  CHECK(r.vertex_1[0] == 3);
  CHECK(r.vertex_2[0] == 4);
  CHECK(r.length[0] == 0.01);
  CHECK(r.has_mesh);
}
