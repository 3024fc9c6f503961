// The Brazilian disc scene (configs/brazilian_disc.yaml) through the kernel: the tensile stress
// at the centre at peak load, 2P/(pi D t), is within 15 % of the tensile strength, and the disc
// splits along the loaded (vertical) diameter, which the mesh embeds (see brazilian_disc.geo).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "scene_fixture.hpp"

TEST_CASE("Brazilian disc: peak load gives 2P/(pi D t) = f_t within 15 %, split along the loaded diameter") {
  const double radius = 0.025, f_t = 5e6;
  auto scene = scene_fixture::load("configs/brazilian_disc.yaml", "out_brazilian_disc");
  crackle::Simulation& sim = *scene->sim;
  const crackle::Model& m = sim.model();
  const auto top = scene_fixture::groupNodes(m, "top"), bottom = scene_fixture::groupNodes(m, "bottom");

  // Load P per metre: the mean of the two platens' reactions (the internal force on their nodes).
  double peak = 0.0;
  long peak_step = 0;
  // Sampled every 10 steps (0.27 us, during which the load changes by under 0.1 %).
  crackle::Model scratch;
  for (long k = 0; k < scene->max_steps; ++k) {
    sim.step(scene->ctx);
    if (k % 10) continue;
    const double P =
        0.5 * (scene_fixture::internalForce(m, top, scratch)[1] - scene_fixture::internalForce(m, bottom, scratch)[1]);
    if (P > peak) {
      peak = P;
      peak_step = k;
    }
    if (P < 0.2 * peak) break;  // past the peak: split through
  }
  const double sigma_centre = 2.0 * peak / (std::numbers::pi * 2.0 * radius * m.thickness);
  MESSAGE("peak load " << peak << " N/m at t = " << (static_cast<double>(peak_step) + 1) * m.dt
                       << " s; 2P/(pi D t) = " << sigma_centre / 1e6 << " MPa; broken " << sim.brokenCount());
  CHECK(sigma_centre == doctest::Approx(f_t).epsilon(0.15));

  // The split: it starts at the centre in Mode I, runs along x = 0 from y = -0.8 R to 0.8 R, and
  // nothing else breaks within 0.2 R of the centre line y = 0 (wedges from the arcs may form).
  const crackle::CrackElements& ce = m.cracks;
  auto centre = [&](crackle::Index e) {
    const auto& c = ce.nodes[e];
    return std::array<double, 2>{0.5 * (m.nodes.X[c[0]] + m.nodes.X[c[1]]) / radius,
                                 0.5 * (m.nodes.Y[c[0]] + m.nodes.Y[c[1]]) / radius};
  };
  crackle::Index first = crackle::kNone;
  std::vector<char> band_hit(16, 0);
  long off_axis_in_middle = 0;
  for (crackle::Index e = 0; e < ce.size(); ++e) {
    if (!ce.broken[e]) continue;
    if (first == crackle::kNone || ce.t_break[e] < ce.t_break[first]) first = e;
    const auto [x, y] = centre(e);
    if (std::abs(x) < 0.05) {
      const int band = static_cast<int>(std::floor((y + 0.8) / 0.1));
      if (band >= 0 && band < 16) band_hit[band] = 1;
    } else if (std::abs(y) < 0.2) {
      ++off_axis_in_middle;
    }
  }
  REQUIRE(first != crackle::kNone);
  CHECK(std::hypot(centre(first)[0], centre(first)[1]) < 0.1);
  CHECK(std::string(crackle::toString(ce.mode[first])) == crackle::toString(crackle::FailureMode::ModeI));
  CHECK(std::count(band_hit.begin(), band_hit.end(), 1) == 16);
  CHECK(off_axis_in_middle == 0);
}

TEST_CASE("brazilian_strength_probe: the peak load the kernel's forces give, as 2P/(pi D t)") {
  // The native-geometry scene of the accuracy study, coarse; the probe against this test's
  // own reading of the arcs' internal force (on a copy of the model, after every step).
  static crackle::PluginLoader loader = [] {
    crackle::PluginLoader l;
    l.loadDirectory(std::string(CRACKLE_BINARY_DIR) + "/lib/crackle");
    return l;
  }();
  const auto out = std::filesystem::path(CRACKLE_BINARY_DIR) / "tests" / "out_brazilian_probe";
  std::filesystem::create_directories(out);
  auto scene = crackle::loadScene(std::string(CRACKLE_SOURCE_DIR) + "/configs/verification/brazilian_disc.yaml",
                                  {"geometry.mesh.size=2.8 mm"}, out.string(), loader);
  crackle::Simulation& sim = *scene->sim;
  const crackle::Model& m = sim.model();
  const auto top = scene_fixture::groupNodes(m, "top"), bottom = scene_fixture::groupNodes(m, "bottom");
  crackle::Model scratch;
  double peak = 0.0;
  for (long k = 0; k < scene->max_steps; ++k) {
    sim.step(scene->ctx);
    const double P =
        0.5 * (scene_fixture::internalForce(m, top, scratch)[1] - scene_fixture::internalForce(m, bottom, scratch)[1]);
    peak = std::max(peak, P);
  }
  nlohmann::json summary;
  for (const auto& p : sim.processes()) p->finish(sim.model(), scene->ctx, summary);
  REQUIRE(summary.contains("verification"));
  const auto& v = summary["verification"];
  MESSAGE("probe " << v["measured"].get<double>() / 1e6 << " MPa, error " << v["error"].get<double>());
  CHECK(v["quantity"] == "brazilian_tensile_strength");
  CHECK(v["peak_load_N"].get<double>() == doctest::Approx(peak).epsilon(1e-9));
  CHECK(v["measured"].get<double>() ==
        doctest::Approx(2.0 * peak / (std::numbers::pi * 0.05 * m.thickness)).epsilon(1e-9));
  CHECK(std::abs(v["error"].get<double>()) < 0.15);
}
