// The wave_speed_probe monitor: its peak picking on a synthetic signal with a known answer, its
// refusals, and the P-wave scene of configs/verification against c_p.
#include <doctest/doctest.h>

#include <yaml-cpp/yaml.h>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "crackle/bulk_law.hpp"
#include "crackle/runner.hpp"
#include "crackle/scene.hpp"

using namespace crackle;

namespace {

const double kRockCp = std::sqrt(36e9 / 2700.0);  // lambda + 2 mu = 36 GPa for E = 30 GPa, nu = 0.25

// One loader for the whole executable: loadScene loads the default plugin places through it,
// and a second loader would register every type twice.
PluginLoader& plugins() {
  static PluginLoader loader = [] {
    PluginLoader l;
    l.loadDirectory(std::string(CRACKLE_BINARY_DIR) + "/lib/crackle");
    return l;
  }();
  return loader;
}

template <class Base>
std::shared_ptr<Base> make(const std::string& type, const std::string& yaml) {
  plugins();
  const TypeEntry* e = Registry::instance().find(Base::kKind, type);
  REQUIRE(e != nullptr);
  Diagnostics d;
  const Params p = validate(e->params, YAML::Load(yaml), "<test>", type, d);
  d.throwIfAny();
  return Registry::instance().create<Base>(type, p, type);
}

const char* kRock = "{E: 30 GPa, nu: 0.25, density: 2700 kg/m^3}";

// Two nodes on each of the lines x = 0 and x = 1 m, with the rock material of kRock.
struct ProbeModel {
  Model m;
  std::shared_ptr<BulkLaw> rock = make<BulkLaw>("neo_hookean", kRock);
  ProbeModel() {
    m.nodes.resize(4);
    m.nodes.X = {0.0, 0.0, 1.0, 1.0};
    m.nodes.Y = {0.0, 0.1, 0.0, 0.1};
    MaterialGroup g;
    g.name = "rock";
    g.law = rock.get();
    m.materials.push_back(g);
  }
};

std::unique_ptr<Scene> loadPWave(const std::vector<std::string>& sets, const std::string& out) {
  return loadScene(std::string(CRACKLE_SOURCE_DIR) + "/configs/verification/p_wave.yaml", sets, out, plugins());
}

// The whole run as `crackle run --quiet` does it, into `out`; returns summary.json's content.
nlohmann::json runQuietly(Scene& scene, const std::filesystem::path& out) {
  RunOptions ro;
  ro.out_dir = out.string();
  ro.quiet = true;
  return runScene(scene, ro);
}

}  // namespace

TEST_CASE("wave_speed_probe: parabolic pulses 1 ms apart give 1000 m/s to round-off") {
  ProbeModel pm;
  auto probe = make<Monitor>("wave_speed_probe", "{material: rock, probes: [0, 1 m]}");
  RunContext ctx;
  REQUIRE(probe->setup(pm.m, ctx));
  // Velocity pulses v = 1 - ((t - t0) / w)^2 (a parabola: the three-point vertex is exact),
  // at t0 = 0.41 ms on x = 0 and 1.41 ms on x = 1 m, sampled at half steps off the peaks.
  const double w = 0.2e-3, t_a = 0.41e-3, t_b = 1.41e-3;
  auto pulse = [&](double t, double t0) { return std::max(0.0, 1.0 - (t - t0) * (t - t0) / (w * w)); };
  pm.m.dt = 0.7e-5;
  for (long k = 0; k < 300; ++k) {
    pm.m.time = static_cast<double>(k + 1) * pm.m.dt;
    const double t = pm.m.time - 0.5 * pm.m.dt;
    const double va = pulse(t, t_a), vb = pulse(t, t_b);
    pm.m.nodes.vx = {va, va, vb, vb};
    pm.m.nodes.vy = {0.5, -0.5, 0.5, -0.5};  // the other component must not count
    probe->afterStep(pm.m, ctx);
  }
  nlohmann::json summary;
  probe->finish(pm.m, ctx, summary);
  const auto& v = summary["verification"];
  CHECK(v["quantity"] == "p_wave_speed");
  CHECK(v["measured"].get<double>() == doctest::Approx(1000.0).epsilon(1e-9));
  CHECK(v["expected"].get<double>() == doctest::Approx(kRockCp).epsilon(1e-12));
  CHECK(v["error"].get<double>() == doctest::Approx(1000.0 / kRockCp - 1.0).epsilon(1e-9));
  CHECK(v["abs_error"].get<double>() == doctest::Approx(1.0 - 1000.0 / kRockCp).epsilon(1e-9));
}

TEST_CASE("wave_speed_probe: an S-wave probe expects c_s and a run without a peak is an error") {
  ProbeModel pm;
  auto probe = make<Monitor>("wave_speed_probe", "{material: rock, wave: s, component: y, probes: [0, 1 m]}");
  RunContext ctx;
  REQUIRE(probe->setup(pm.m, ctx));
  pm.m.dt = 1e-6;
  pm.m.nodes.vx.assign(4, 0.0);
  pm.m.nodes.vy.assign(4, 0.0);
  for (long k = 0; k < 10; ++k) {
    pm.m.time = static_cast<double>(k + 1) * pm.m.dt;
    probe->afterStep(pm.m, ctx);
  }
  nlohmann::json summary;
  CHECK_THROWS_WITH_AS(probe->finish(pm.m, ctx, summary), doctest::Contains("no velocity peak at x = 0 m"),
                       std::runtime_error);
  CHECK(pm.rock->sWaveSpeed() == doctest::Approx(std::sqrt(12e9 / 2700.0)).epsilon(1e-12));
}

TEST_CASE("wave_speed_probe: a probe line without nodes and an unknown material are refused") {
  ProbeModel pm;
  RunContext ctx;
  auto off_line = make<Monitor>("wave_speed_probe", "{material: rock, probes: [0.5 m, 1 m]}");
  CHECK_THROWS_WITH_AS(off_line->setup(pm.m, ctx),
                       doctest::Contains("no node within 1e-06 m of the probe line x = 0.5 m"), InputError);
  auto granite = make<Monitor>("wave_speed_probe", "{material: rok, probes: [0, 1 m]}");
  CHECK_THROWS_WITH_AS(granite->setup(pm.m, ctx), doctest::Contains("no material 'rok' (did you mean 'rock'?)"),
                       InputError);
  CHECK_THROWS_WITH_AS(make<Monitor>("wave_speed_probe", "{material: rock, probes: [1 m, 0.5 m]}"),
                       doctest::Contains("'probes' must be increasing"), InputError);
}

TEST_CASE("configs/verification/p_wave.yaml at h = 10 mm measures c_p within 2 %") {
  const auto out = std::filesystem::path(CRACKLE_BINARY_DIR) / "tests" / "verification_p_wave";
  auto scene = loadPWave({"geometry.mesh.size=10mm"}, out.string());
  const auto summary = runQuietly(*scene, out);
  REQUIRE(summary.contains("verification"));
  const auto& v = summary["verification"];
  MESSAGE("P-wave at h = 10 mm: measured " << v["measured"].get<double>() << " m/s, c_p " << kRockCp << " m/s, "
                                           << summary["counts"]["triangles"] << " triangles, " << summary["steps"]
                                           << " steps");
  CHECK(v["expected"].get<double>() == doctest::Approx(kRockCp).epsilon(1e-12));
  CHECK(v["measured"].get<double>() == doctest::Approx(kRockCp).epsilon(0.02));
  CHECK(std::abs(v["error"].get<double>()) < 0.02);
  CHECK(std::filesystem::exists(out / "summary.json"));
}

TEST_CASE("the strip driven in y with x held on top and bottom measures c_s within 2 % at h = 10 mm") {
  // A plane S-wave: shear tractions on the long sides come from the fixed x, v_y is free.
  const auto out = std::filesystem::path(CRACKLE_BINARY_DIR) / "tests" / "verification_s_wave";
  auto scene = loadPWave({"geometry.mesh.size=10mm", "loads.0.vx=0", "loads.0.vy=0.01", "loads.1.x=true",
                          "loads.1.y=false", "monitors.0.wave=s", "monitors.0.component=y",
                          // c_s = 2108 m/s: the reflection from the free end reaches x = 1.2 m at 0.95 ms.
                          "time.end=0.8ms"},
                         out.string());
  const auto summary = runQuietly(*scene, out);
  REQUIRE(summary.contains("verification"));
  const auto& v = summary["verification"];
  const double c_s = std::sqrt(12e9 / 2700.0);  // mu = 12 GPa
  MESSAGE("S-wave at h = 10 mm: measured " << v["measured"].get<double>() << " m/s, c_s " << c_s << " m/s");
  CHECK(v["quantity"] == "s_wave_speed");
  CHECK(v["expected"].get<double>() == doctest::Approx(c_s).epsilon(1e-12));
  CHECK(v["measured"].get<double>() == doctest::Approx(c_s).epsilon(0.02));
}
