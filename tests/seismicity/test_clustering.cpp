// Clustering: a fracture breaking in three bursts gives three equivalent events (seed 4.1);
// the pipeline runs it from a run folder through the plugin, with filters and validation.
#include <H5Cpp.h>
#include <doctest/doctest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "crackle/post_processor.hpp"
#include "plugin_fixture.hpp"

using namespace crackle;

namespace {
constexpr double kSize = 0.01;  // element length (m)

// Fracture A: 30 elements along y = 0 between vertices k, k+1, breaking in bursts of 12, 12, 6
// elements at 1, 2 and 3 ms (0.1 ms long); fracture B: 4 elements on vertices 100..104 at 2.5 ms,
// on a pre-existing interface.
Catalog threeBursts() {
  Catalog c;
  c.has_mesh = true;
  const int burst_of[30] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2};
  int rank[3] = {0, 0, 0};
  for (int k = 0; k < 30; ++k) {
    Event e;
    e.id = k + 1;
    const int b = burst_of[k];
    const int n_in = b == 2 ? 6 : 12;
    e.time = 1e-3 * (1 + b) + 0.1e-3 * rank[b]++ / (n_in - 1);
    e.x = (k + 0.5) * kSize;
    e.y = 0.0;
    e.energy = 1e-3 * (1 + k % 5);
    e.magnitude = magnitudeFromEnergy(e.energy);
    e.mode = k % 3 == 0 ? FailureMode::ModeII : FailureMode::ModeI;
    e.damage_I = k % 3 == 0 ? 0.0 : 1.0;
    e.damage_II = k % 3 == 0 ? 1.0 : 0.0;
    e.vertex_1 = k;
    e.vertex_2 = k + 1;
    e.element = k;
    e.length = kSize;
    c.push(e);
  }
  for (int k = 0; k < 4; ++k) {
    Event e;
    e.id = 31 + k;
    e.time = 2.5e-3 + 1e-5 * k;
    e.x = 1.0;
    e.y = 0.1 + k * kSize;
    e.energy = 2e-3;
    e.magnitude = magnitudeFromEnergy(e.energy);
    e.mode = FailureMode::ModeII;
    e.damage_I = 0.0;
    e.damage_II = 1.0;
    e.interface = Interface::PreExisting;
    e.vertex_1 = 100 + k;
    e.vertex_2 = 101 + k;
    e.length = kSize;
    c.push(e);
  }
  return c;
}

double energyOf(const Catalog& c, std::size_t from, std::size_t to) {
  double s = 0;
  for (std::size_t i = from; i < to; ++i) s += c.energy[i];
  return s;
}

std::string freshDir(const std::string& name) {
  const auto dir = std::filesystem::path(CRACKLE_BINARY_DIR) / "tests" / "seismicity_tmp" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace

TEST_CASE("three bursts on one fracture give three equivalent events") {
  const Catalog c = threeBursts();
  const std::vector<long> fracture = spatialClusters(c);
  for (int k = 0; k < 30; ++k) CHECK(fracture[static_cast<std::size_t>(k)] == 0);
  for (int k = 30; k < 34; ++k) CHECK(fracture[static_cast<std::size_t>(k)] == 1);

  std::vector<double> t(c.time.begin(), c.time.begin() + 30);
  std::vector<long> segment = temporalClusters(t, TemporalOptions{});
  segment.resize(34, 3);  // fracture B: one segment of its own
  for (int k = 0; k < 30; ++k) CHECK(segment[static_cast<std::size_t>(k)] == (k < 12 ? 0 : k < 24 ? 1 : 2));

  const EquivalentEvents eq = equivalentEvents(c, fracture, segment);
  REQUIRE(eq.events.size() == 4);  // in time order: bursts 1, 2, fracture B, burst 3
  const double t_first[4] = {1e-3, 2e-3, 2.5e-3, 3e-3};
  const std::size_t first_row[4] = {0, 12, 30, 24}, end_row[4] = {12, 24, 34, 30};
  for (std::size_t i = 0; i < 4; ++i) {
    CAPTURE(i);
    CHECK(eq.events.time[i] == doctest::Approx(t_first[i]).epsilon(1e-12));
    CHECK(eq.events.x[i] == c.x[first_row[i]]);
    CHECK(eq.events.y[i] == c.y[first_row[i]]);
    CHECK(eq.events.energy[i] == doctest::Approx(energyOf(c, first_row[i], end_row[i])).epsilon(1e-12));
    CHECK(eq.events.magnitude[i] == doctest::Approx(magnitudeFromEnergy(eq.events.energy[i])).epsilon(1e-12));
    CHECK(eq.n_elements[i] == static_cast<long>(end_row[i] - first_row[i]));
    CHECK(eq.t_end[i] == c.time[end_row[i] - 1]);
  }
  // Speed: summed length / duration; 12 elements of 1 cm over 0.1 ms = 1200 m/s.
  CHECK(eq.speed[0] == doctest::Approx(1200.0).epsilon(1e-9));
  CHECK(eq.speed[3] == doctest::Approx(600.0).epsilon(1e-9));
  // Energy-weighted mechanism of burst 1: mode II on k = 0, 3, 6, 9 with energies 1, 4, 2, 5 of 33 mJ.
  CHECK(eq.events.damage_II[0] == doctest::Approx(12.0 / 33.0).epsilon(1e-12));
  CHECK(std::string(modeName(eq.events.mode[0])) == "I-II");
  CHECK(std::string(modeName(eq.events.mode[2])) == "II");
}

TEST_CASE("three-burst clusters do not change with the unit of time") {
  const Catalog c = threeBursts();
  std::vector<double> t(c.time.begin(), c.time.begin() + 30), t_ms = t;
  for (double& v : t_ms) v *= 1000.0;
  CHECK(temporalClusters(t, TemporalOptions{}) == temporalClusters(t_ms, TemporalOptions{}));
}

TEST_CASE("the pipeline clusters a run folder's events.csv and filters populations") {
  test::loadSeismicityPlugin();
  const std::string run = freshDir("run_three_bursts");
  writeEventsCsv(run + "/events.csv", threeBursts());
  const YAML::Node pipeline = YAML::Load(
      "- {name: fractures, type: spatial_clustering}\n"
      "- {name: segments, type: kde_temporal_clustering}\n"
      "- {name: clusters, type: equivalent_events}\n"
      "- {name: b_dfn, type: b_value, events: raw, min_events: 2, filter: {interface: [pre_existing]}}\n"
      "- {name: b_all, type: b_value, min_events: 2}\n"
      "- {name: b_bedding, type: b_value, events: raw, filter: {interface: [bedding]}}\n");
  long clustered = -1;
  const nlohmann::json post = postProcessRun(run, pipeline, "test.yaml", run, clustered);
  CHECK(clustered == 4);
  CHECK(post["fractures"]["fractures"] == 2);
  CHECK(post["segments"]["segments"] == 4);
  CHECK(post["b_dfn"]["population"]["events"] == 4);
  CHECK(post["b_dfn"]["population"]["source"] == "raw");
  CHECK(post["b_all"]["population"]["source"] == "clustered");  // auto: after equivalent_events
  CHECK(post["b_bedding"]["population"]["events"] == 0);        // recorded, not fatal
  CHECK(post["b_bedding"]["error"] == "no events in this population");
  CatalogReport rep;
  const Catalog back = readCatalogCsv(run + "/clustered_events.csv", CatalogMapping{}, rep);
  REQUIRE(back.size() == 4);
  CHECK(back.time[1] == doctest::Approx(2e-3).epsilon(1e-12));
}

TEST_CASE("the pipeline refuses unknown keys and types with did-you-mean, all at once") {
  test::loadSeismicityPlugin();
  const std::string run = freshDir("run_bad_pipeline");
  writeEventsCsv(run + "/events.csv", threeBursts());
  const YAML::Node pipeline = YAML::Load(
      "- {name: b, type: b_value, bins: 0.1}\n"
      "- {name: d, type: d_valu}\n"
      "- {name: f, type: fmd_figure, filter: {interfaces: [bedding]}}\n");
  long clustered = 0;
  std::string msg;
  try {
    postProcessRun(run, pipeline, "bad.yaml", run, clustered);
  } catch (const InputError& e) {
    msg = e.what();
  }
  CHECK(msg.find("bad.yaml:1:") != std::string::npos);
  CHECK(msg.find("did you mean 'bin'") != std::string::npos);
  CHECK(msg.find("unknown post-processor type 'd_valu' (did you mean 'd_value'?)") != std::string::npos);
  CHECK(msg.find("did you mean 'interface'") != std::string::npos);
}

TEST_CASE("the FMD figure is a PNG, and results.h5 gets /events") {
  test::loadSeismicityPlugin();
  const std::string run = freshDir("run_fmd");
  writeEventsCsv(run + "/events.csv", threeBursts());
  { H5::H5File create(run + "/results.h5", H5F_ACC_TRUNC); }
  const YAML::Node pipeline =
      YAML::Load("- {name: b, type: b_value, min_events: 2}\n- {name: fmd, type: fmd_figure, b_value: b}\n");
  long clustered = 0;
  const nlohmann::json post = postProcessRun(run, pipeline, "fmd.yaml", run, clustered);
  std::ifstream png(run + "/fmd.png", std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  CHECK(std::string(magic + 1, 3) == "PNG");
  CHECK(post["fmd"]["file"] == "fmd.png");
  // In place, the run's results.h5 received the raw events.
  H5::H5File h5(run + "/results.h5", H5F_ACC_RDONLY);
  hsize_t n = 0;
  h5.openDataSet("/events/time_s").getSpace().getSimpleExtentDims(&n);
  CHECK(n == 34);
}

TEST_CASE("filter fracture: largest keeps the main fracture's events, raw or equivalent, and an id keeps its own") {
  test::loadSeismicityPlugin();
  const std::string run = freshDir("run_main_fracture");
  writeEventsCsv(run + "/events.csv", threeBursts());  // fracture 0: 30 events in 3 bursts; fracture 1: 4
  const YAML::Node pipeline = YAML::Load(
      "- {name: fractures, type: spatial_clustering}\n"
      "- {name: segments, type: kde_temporal_clustering}\n"
      "- {name: clusters, type: equivalent_events}\n"
      "- {name: main_raw, type: b_value, events: raw, min_events: 2, filter: {fracture: [largest]}}\n"
      "- {name: main, type: b_value, min_events: 2, filter: {fracture: [largest]}}\n"
      "- {name: dfn, type: b_value, events: raw, min_events: 2, filter: {fracture: [1]}}\n"
      "- {name: both, type: b_value, events: raw, min_events: 2, filter: {fracture: [0, 1]}}\n");
  long clustered = -1;
  const nlohmann::json post = postProcessRun(run, pipeline, "test.yaml", run, clustered);
  CHECK(post["main_raw"]["population"]["events"] == 30);
  CHECK(post["main_raw"]["population"]["filter"]["fracture_id"] == 0);
  CHECK(post["main"]["population"]["source"] == "clustered");
  CHECK(post["main"]["population"]["events"] == 3);  // the three bursts, not fracture 1's event
  CHECK(post["dfn"]["population"]["events"] == 4);
  CHECK(post["both"]["population"]["events"] == 34);

  // Fractures numbered among none of the events (a clustering of the bedding events, of which
  // there are none): `largest` keeps nothing, not the events outside every fracture.
  const YAML::Node none = YAML::Load(
      "- {name: fractures, type: spatial_clustering, filter: {interface: [bedding]}}\n"
      "- {name: main, type: b_value, events: raw, min_events: 2, filter: {fracture: [largest]}}\n");
  const nlohmann::json empty = postProcessRun(run, none, "test.yaml", run, clustered);
  CHECK(empty["main"]["population"]["events"] == 0);
  CHECK(empty["main"]["population"]["filter"]["fracture_id"] == -1);
}

TEST_CASE("filter fracture without a spatial_clustering before it, or with a bad id, is refused at check") {
  test::loadSeismicityPlugin();
  Diagnostics diags;
  validatePipeline(YAML::Load("- {name: d, type: d_value, filter: {fracture: [largest]}}\n"
                              "- {name: f, type: spatial_clustering}\n"
                              "- {name: b, type: b_value, filter: {fracture: [main, -1]}}\n"),
                   "post.yaml", diags);
  std::string all;
  for (const auto& d : diags.list()) all += d.str() + "\n";
  CHECK(all.find("post.yaml:1:") != std::string::npos);
  CHECK(all.find("post.d: 'filter.fracture' needs a spatial_clustering entry before it") != std::string::npos);
  CHECK(all.find("'main' is no fracture: give largest or an id of spatial_clustering's") != std::string::npos);
  CHECK(all.find("'-1' is no fracture") != std::string::npos);
}
