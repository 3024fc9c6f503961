// waveform_location on traces with known sources: STA/LTA picks, grid-search location, and the
// one-to-one comparison with the catalogue (detected fraction against magnitude).
#include <H5Cpp.h>
#include <doctest/doctest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "crackle/catalog.hpp"
#include "crackle/post.hpp"
#include "crackle_test.hpp"
#include "picking.hpp"

using namespace crackle;

namespace {
void writeSeries(H5::Group& g, const std::string& name, const std::vector<std::string>& columns,
                 const std::vector<double>& rows) {
  const hsize_t dims[2] = {rows.size() / columns.size(), columns.size()};
  H5::DataSet ds = g.createDataSet(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(2, dims));
  ds.write(rows.data(), H5::PredType::NATIVE_DOUBLE);
  std::string joined;
  for (const auto& c : columns) joined += (joined.empty() ? "" : ",") + c;
  H5::StrType type(H5::PredType::C_S1, joined.size());
  ds.createAttribute("columns", type, H5::DataSpace(H5S_SCALAR)).write(type, joined);
}
}  // namespace

TEST_CASE("STA/LTA picks a pulse's onset within one sample") {
  std::vector<double> e(1000, 0.0);
  for (int i = 400; i < 420; ++i) e[i] = std::pow(std::sin(M_PI * (i - 400 + 0.5) / 20.0), 4);
  const std::vector<double> picks = geophones::staLtaPicks(e, 0.0, 1e-6, geophones::StaLtaOptions{});
  REQUIRE(picks.size() == 1);
  CHECK(std::abs(picks[0] - 400e-6) <= 1e-6);
}

TEST_CASE("waveform_location finds two known sources within 5 mm and 2 us, and misses the one without waves") {
  test::loadPlugins();
  const auto dir = std::filesystem::path(CRACKLE_BINARY_DIR) / "tests" / "geophones_tmp" / "location";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // Eight receivers on the edges of [0, 1]^2 m; c = 3651 m/s; sources (0.3, 0.6) at 0.2 ms and
  // (0.7, 0.25) at 1.4 ms radiate a radial sin^2 velocity pulse of 20 us, amplitude ~ d^-1/2.
  const double c = std::sqrt(36e9 / 2700.0), dt = 1e-6;
  const double rx[8] = {0, 0.5, 1, 1, 1, 0.5, 0, 0}, ry[8] = {0, 0, 0, 0.5, 1, 1, 1, 0.5};
  const double sx[2] = {0.3, 0.7}, sy[2] = {0.6, 0.25}, st[2] = {0.2e-3, 1.4e-3};
  const std::size_t n = 2500, width = 17;
  std::vector<double> rows(n * width, 0.0), where;
  for (int k = 0; k < 8; ++k) where.insert(where.end(), {rx[k], ry[k], c});
  for (std::size_t j = 0; j < n; ++j) {
    const double t = static_cast<double>(j) * dt;
    rows[j * width] = t;
    for (int k = 0; k < 8; ++k)
      for (int s = 0; s < 2; ++s) {
        const double d = std::hypot(rx[k] - sx[s], ry[k] - sy[s]), tau = t - st[s] - d / c;
        if (tau <= 0.0 || tau >= 20e-6) continue;
        const double a = std::pow(std::sin(M_PI * tau / 20e-6), 2) * 1e-3 / std::sqrt(d);
        rows[j * width + 1 + 2 * k] += a * (rx[k] - sx[s]) / d;
        rows[j * width + 2 + 2 * k] += a * (ry[k] - sy[s]) / d;
      }
  }
  std::vector<std::string> columns{"time_s"};
  for (int k = 0; k < 8; ++k) {
    columns.push_back("G" + std::to_string(k) + "_x");
    columns.push_back("G" + std::to_string(k) + "_y");
  }
  {
    H5::H5File f((dir / "results.h5").string(), H5F_ACC_TRUNC);
    H5::Group g = f.createGroup("/series");
    writeSeries(g, "geophones", columns, rows);
    writeSeries(g, "geophone_receivers", {"x_m", "y_m", "p_wave_speed_m_s"}, where);
  }
  // The model's catalogue: the two sources and a small event at 2.2 ms that radiated nothing here.
  Catalog cat;
  const double mag[3] = {-1.2, -2.3, -3.8};
  for (int i = 0; i < 3; ++i) {
    Event e;
    e.id = i + 1;
    e.time = i < 2 ? st[i] : 2.2e-3;
    e.x = i < 2 ? sx[i] : 0.5;
    e.y = i < 2 ? sy[i] : 0.5;
    e.magnitude = mag[i];
    e.energy = energyFromMagnitude(mag[i]);
    cat.push(e);
  }
  writeEventsCsv((dir / "events.csv").string(), cat);
  long clustered = -1;
  const nlohmann::json post = postProcessRun(
      dir.string(), YAML::Load("- {name: located, type: waveform_location, grid: 0.01 m, magnitude_bin: 1}"),
      "test.yaml", dir.string(), clustered);
  const nlohmann::json& r = post["located"];
  INFO(r.dump());
  CHECK(r["picks"] == 16);
  CHECK(r["located"] == 2);
  CHECK(r["matched"] == 2);
  CHECK(r["detected_fraction"].get<double>() == doctest::Approx(2.0 / 3.0).epsilon(1e-12));
  CHECK(r["place_error_m"]["max"].get<double>() <= 0.005);
  CHECK(r["time_error_s"]["max_abs"].get<double>() <= 2e-6);
  // Detectability: bins of one magnitude unit from -4: [-4, -3) 0 of 1, [-3, -2) 1 of 1, [-2, -1) 1 of 1.
  REQUIRE(r["detectability"].size() == 3);
  CHECK(r["detectability"][0]["detected"] == 0);
  CHECK(r["detectability"][1]["detected"] == 1);
  CHECK(r["detectability"][2]["detected"] == 1);
  std::ifstream located(dir / "located_events.csv");
  std::string header;
  std::getline(located, header);
  CHECK(header == "id,time_s,x_m,y_m,rms_s,stations,model_id,time_error_s,place_error_m");
}
