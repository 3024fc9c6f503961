// crack_break detector on a hand-made model, and the /events group of results.h5.
#include <doctest/doctest.h>
#include <yaml-cpp/yaml.h>

#include <H5Cpp.h>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "crackle/catalog.hpp"
#include "crackle/process.hpp"
#include "plugin_fixture.hpp"

using namespace crackle;

namespace {
std::string freshDir(const std::string& name) {
  const auto dir = std::filesystem::path(CRACKLE_BINARY_DIR) / "tests" / "seismicity_tmp" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// Two crack elements on a strip of 6 nodes; node i at (i/2 * 0.1, i%2 * 0.1), displaced by 1 mm in x.
Model twoCracks() {
  Model m;
  m.nodes.resize(6);
  for (Index i = 0; i < 6; ++i) {
    m.nodes.X[i] = 0.1 * (i / 2);
    m.nodes.Y[i] = 0.1 * (i % 2);
    m.nodes.ux[i] = 1e-3;
    m.nodes.mass[i] = 2.0 + i;
    m.nodes.vx[i] = 0.5 * i;
    m.nodes.vy[i] = -0.25;
  }
  m.cracks.resize(2);
  m.cracks.nodes[0] = {0, 1, 2, 3};
  m.cracks.nodes[1] = {2, 3, 4, 5};
  m.cracks.vertex[0] = {10, 11};
  m.cracks.vertex[1] = {11, 12};
  m.cracks.length0 = {0.1, 0.1};
  m.cracks.mode = {FailureMode::ModeI, FailureMode::Mixed};
  m.cracks.damage_I = {1.0, 0.6};
  m.cracks.damage_II = {0.0, 0.8};
  m.cracks.interface = {Interface::IntactRock, Interface::Bedding};
  m.thickness = 1.0;
  m.time = 2.5e-3;
  return m;
}
}  // namespace

TEST_CASE("crack_break writes one event per broken element with its kinetic energy") {
  test::loadSeismicityPlugin();
  const TypeEntry* entry = Registry::instance().find(EventDetector::kKind, "crack_break");
  REQUIRE(entry != nullptr);
  Diagnostics diags;
  const Params p = validate(entry->params, YAML::Load("{thickness: 2 m}"), "scene.yaml", "events", diags);
  REQUIRE(diags.empty());
  auto detector = Registry::instance().create<EventDetector>("crack_break", p, "events");
  Model m = twoCracks();
  RunContext ctx;
  ctx.out_dir = freshDir("detector");
  std::vector<Index> broke;
  ctx.broke_this_step = &broke;
  REQUIRE(detector->setup(m, ctx));
  detector->afterStep(m, ctx);  // nothing broke
  broke = {1};
  detector->afterStep(m, ctx);
  nlohmann::json summary;
  detector->finish(m, ctx, summary);
  CHECK(summary["event_detector"]["events"] == 1);

  CatalogReport rep;
  const Catalog c = readEventsCsv(ctx.out_dir + "/events.csv", rep);
  REQUIRE(c.size() == 1);
  // Nodes 2..5: 0.5 m |v|^2 with m = 4..7, vx = 1, 1.5, 2, 2.5, vy = -0.25, times 2 m.
  double kinetic = 0.0;
  for (int i = 2; i < 6; ++i) kinetic += 0.5 * (2.0 + i) * (0.25 * i * i + 0.0625);
  CHECK(c.energy[0] == doctest::Approx(2.0 * kinetic).epsilon(1e-14));
  CHECK(c.magnitude[0] == doctest::Approx((std::log10(2.0 * kinetic) - 4.8) / 1.5).epsilon(1e-14));
  CHECK(c.time[0] == 2.5e-3);
  CHECK(c.x[0] == doctest::Approx(0.15 + 1e-3).epsilon(1e-14));  // centre of the current element
  CHECK(c.y[0] == doctest::Approx(0.05).epsilon(1e-14));
  CHECK(std::string(modeName(c.mode[0])) == "I-II");
  CHECK(c.damage_II[0] == 0.8);
  CHECK(std::string(interfaceName(c.interface[0])) == "bedding");
  CHECK(c.vertex_1[0] == 11);
  CHECK(c.vertex_2[0] == 12);
  CHECK(c.element[0] == 1);
  CHECK(c.length[0] == 0.1);
}

TEST_CASE("writeEventsH5 adds an /events group that reads back") {
  const std::string path = freshDir("h5") + "/results.h5";
  { H5::H5File create(path, H5F_ACC_TRUNC); }
  Catalog c;
  for (int i = 0; i < 3; ++i) {
    Event e;
    e.id = i + 1;
    e.time = 0.1 * i;
    e.energy = 1e-3 * (i + 1);
    e.magnitude = magnitudeFromEnergy(e.energy);
    e.mode = FailureMode::ModeII;
    c.push(e);
  }
  writeEventsH5(path, c);
  writeEventsH5(path, c);  // a second call replaces the group
  H5::H5File f(path, H5F_ACC_RDONLY);
  H5::DataSet ds = f.openDataSet("/events/energy_J");
  hsize_t n = 0;
  ds.getSpace().getSimpleExtentDims(&n);
  REQUIRE(n == 3);
  std::vector<double> energy(3);
  ds.read(energy.data(), H5::PredType::NATIVE_DOUBLE);
  CHECK(energy == c.energy);
  std::vector<std::uint8_t> mode(3);
  f.openDataSet("/events/mode").read(mode.data(), H5::PredType::NATIVE_UINT8);
  CHECK(mode[2] == static_cast<std::uint8_t>(FailureMode::ModeII));
}
