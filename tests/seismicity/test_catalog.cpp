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

TEST_CASE("infinite times or magnitudes are refused at their field; a NaN stays a skipped missing value") {
  const std::string header = "time_s,x_m,y_m,magnitude\n0,1,2,-1\n";
  struct Case {
    std::string row, where;
  };
  const Case cases[] = {{"inf,1,2,-1", ":3:1: error: column 'time_s': 'inf' is not a finite number"},
                        {"1,1,2,-inf", ":3:7: error: column 'magnitude': '-inf' is not a finite number"},
                        {"1,1,2,Infinity", ":3:7: error: column 'magnitude': 'Infinity' is not a finite number"},
                        {"1,+inf,2,-1", ":3:3: error: column 'x_m': '+inf' is not a finite number"},
                        // NaN spelled as from_chars reads it, not as a missing value: a typo.
                        {"1,1,2,nan(1)", ":3:7: error: column 'magnitude': 'nan(1)' is not a finite number"},
                        {"1e400,1,2,-1", ":3:1: error: column 'time_s': '1e400' is not a number"}};
  for (const Case& c : cases) {
    const std::string p = writeFile("infinite.csv", header + c.row + "\n");
    CHECK_MESSAGE(refusal(p).find(p + c.where) != std::string::npos, refusal(p));
  }
  const std::string nan = writeFile("nan.csv", header + "1,1,2,NaN\n2,1,2,-0.5\n");
  CatalogReport rep;
  CHECK(readCatalogCsv(nan, CatalogMapping{}, rep).size() == 2);
  CHECK(rep.skipped_rows == 1);
}

TEST_CASE("magnitudes outside [-20, 12], read or from an energy, are refused at their field") {
  for (const std::string m : {"1e12", "1e300", "1e6", "-1e6", "12.5", "-20.1"}) {
    const std::string p = writeFile("huge.csv", "time_s,x_m,y_m,magnitude\n0,1,2,-1\n1,1,2," + m + "\n");
    CHECK_MESSAGE(refusal(p).find(p + ":3:7: error: column 'magnitude': magnitude " + m + " is outside [-20, 12]") !=
                      std::string::npos,
                  refusal(p));
  }
  // The bounds themselves are magnitudes.
  const std::string edge = writeFile("edge.csv", "time_s,x_m,y_m,magnitude\n0,1,2,-20\n1,1,2,12\n");
  CHECK(refusal(edge) == "accepted");
  // 1e300 J is magnitude (300 - 4.8) / 1.5 = 196.8.
  const std::string energy = writeFile("huge_energy.csv", "time_s,x_m,y_m,energy_J\n0,1,2,1e3\n1,1,2,1e300\n");
  CHECK_MESSAGE(refusal(energy).find(energy + ":3:7: error: column 'energy_J': 1e300 J is magnitude 196.8, outside "
                                              "[-20, 12]") != std::string::npos,
                refusal(energy));
}

TEST_CASE("a UTF-8 byte-order mark before the header is no part of the first column's name") {
  const std::string p = writeFile("bom.csv", "\xEF\xBB\xBFtime_s,x_m,y_m,magnitude\n0.5,1,2,-1.5\n1.5,3,4,-1\n");
  CatalogReport rep;
  const Catalog c = readCatalogCsv(p, CatalogMapping{}, rep);
  REQUIRE(c.size() == 2);
  CHECK(c.time[1] == 1.5);
  CHECK(c.magnitude[0] == -1.5);
}

TEST_CASE("a column the mapping reads given twice in the header is refused, naming both") {
  const std::string p = writeFile("twice.csv", "time_s,x_m,y_m,magnitude,x_m\n0,1,2,-1,5\n");
  CHECK_MESSAGE(refusal(p).find(p + ":1:26: error: columns 2 and 5 of the header are both named 'x_m' (at 1:8 and "
                                    "1:26): rename or remove one") != std::string::npos,
                refusal(p));
  // A repeated column that is not read is no ambiguity.
  const std::string unread = writeFile("twice_unread.csv", "time_s,x_m,y_m,magnitude,note,note\n0,1,2,-1,a,b\n");
  CHECK(refusal(unread) == "accepted");
}

TEST_CASE("impossible dates and times are refused at their field; leap days are kept") {
  CatalogMapping m;
  m.datetime = {"Y", "Mo", "D", "h", "mi", "s"};
  const std::string header = "Y,Mo,D,h,mi,s,x_m,y_m,magnitude\n2016,1,1,0,0,0,0,0,-1\n";
  struct Case {
    std::string date, where;
  };
  // Columns: Y at 1, Mo at 6, D at 6 + len(Mo) + 1, ...
  const Case cases[] = {{"2016,13,1,0,0,0", ":3:6: error: column 'Mo': 13 is not a month (1 to 12)"},
                        {"2016,0,1,0,0,0", ":3:6: error: column 'Mo': 0 is not a month (1 to 12)"},
                        {"2016,2,31,0,0,0", ":3:8: error: column 'D': 31 is not a day of 2016-02 (1 to 29)"},
                        {"2015,2,29,0,0,0", ":3:8: error: column 'D': 29 is not a day of 2015-02 (1 to 28)"},
                        {"1900,2,29,0,0,0", ":3:8: error: column 'D': 29 is not a day of 1900-02 (1 to 28)"},
                        {"2016,4,31,0,0,0", ":3:8: error: column 'D': 31 is not a day of 2016-04 (1 to 30)"},
                        {"2016,4,0,0,0,0", ":3:8: error: column 'D': 0 is not a day of 2016-04 (1 to 30)"},
                        {"2016,4,1,25,0,0", ":3:10: error: column 'h': 25 is not an hour (0 to 23)"},
                        {"2016,4,1,0,60,0", ":3:12: error: column 'mi': 60 is not a minute (0 to 59)"},
                        {"2016,4,1,0,0,61", ":3:14: error: column 's': 61 is not a second"},
                        {"2016,4,1,0,0,-1", ":3:14: error: column 's': -1 is not a second"},
                        {"2016,2.5,1,0,0,0", ":3:6: error: column 'Mo': 2.5 is not a whole month"},
                        {"0,4,1,0,0,0", ":3:1: error: column 'Y': 0 is not a year from 1 to 9999"},
                        // Beyond any integer (fuzz_catalog found the cast's undefined behaviour).
                        {"2016,1e49,1,0,0,0", ":3:6: error: column 'Mo': 1e49 is not a month (1 to 12)"},
                        {"1e300,1,1,0,0,0", ":3:1: error: column 'Y': 1e300 is not a year from 1 to 9999"}};
  for (const Case& c : cases) {
    const std::string p = writeFile("dates.csv", header + c.date + ",0,0,-1\n");
    CHECK_MESSAGE(refusal(p, m).find(p + c.where) != std::string::npos, refusal(p, m));
  }
  // 2016 and 2000 are leap years; 60.5 s is inside a leap second. 2016-01-01 to 2016-02-29 is
  // 59 days; 2000-02-29 is 5785 days before 2016-01-01.
  const std::string leap = writeFile("leap.csv", header + "2016,2,29,23,59,60.5,0,0,-1\n2000,2,29,0,0,0,0,0,-1\n");
  CatalogReport rep;
  const Catalog c = readCatalogCsv(leap, m, rep);
  REQUIRE(c.size() == 3);
  CHECK(c.time[1] - c.time[2] == doctest::Approx(5785.0 * 86400.0 + 59.0 * 86400.0 + 86400.0 + 0.5).epsilon(1e-15));
}

TEST_CASE("a directory given as the catalogue is refused: is a directory") {
  const std::string dir = std::filesystem::path(writeFile("probe.csv", "")).parent_path().string();
  CHECK(refusal(dir) == dir + ": error: is a directory, not a catalogue file");
}

TEST_CASE("the ToC2ME field catalogue still loads: 4083 events, none skipped, 10 duplicate candidates") {
  const std::filesystem::path file =
      std::filesystem::path(CRACKLE_SOURCE_DIR) / ".." / "shared" / "data" / "field" / "ToC2ME_Eaton2018_SRL.csv";
  REQUIRE_MESSAGE(std::filesystem::exists(file), file.string());
  CatalogMapping m;  // as docs/field/toc2me_post.yaml
  m.datetime = {"Year", "Month", "Day", "Hour", "minute", "second"};
  m.x = "Easting (m)";
  m.y = "Northing (m)";
  m.z = "TVD (m)";
  m.magnitude = "MW";
  m.duplicate_time = 5.0;
  m.duplicate_distance = 50.0;
  CatalogReport rep;
  const Catalog c = readCatalogCsv(file.string(), m, rep);
  CHECK(c.size() == 4083);
  CHECK(rep.skipped_rows == 0);
  CHECK(rep.duplicates == 10);
}
