// Verification scenes of configs/verification/fracture_* through the kernel.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "scene_fixture.hpp"

TEST_CASE("bedding tension: the bar breaks on the bedding plane only, in Mode I, at P/H = f_t") {
  const double height = 0.01, f_t = 3e6, x_bedding = 0.02;
  auto scene =
      scene_fixture::load("configs/verification/fracture_bedding_tension.yaml", "out_fracture_bedding_tension");
  crackle::Simulation& sim = *scene->sim;
  const crackle::Model& m = sim.model();
  const auto pulled = scene_fixture::groupNodes(m, "right");

  // The bar's pull P per metre: minus the internal force on the driven nodes.
  double peak = 0.0;
  crackle::Model scratch;
  for (long k = 0; k < scene->max_steps; ++k) {
    sim.step(scene->ctx);
    if (k % 5) continue;
    const double P = -scene_fixture::internalForce(m, pulled, scratch)[0];
    peak = std::max(peak, P);
    if (P < 0.05 * peak) break;  // separated
  }
  MESSAGE("peak mean stress " << peak / height / 1e6 << " MPa, broken " << sim.brokenCount());
  CHECK(peak / height == doctest::Approx(f_t).epsilon(0.05));

  const crackle::CrackElements& ce = m.cracks;
  long broken = 0, on_bedding = 0;
  double broken_length = 0.0;
  for (crackle::Index e = 0; e < ce.size(); ++e) {
    if (!ce.broken[e]) continue;
    ++broken;
    const auto& c = ce.nodes[e];
    const bool on_plane = std::abs(m.nodes.X[c[0]] - x_bedding) < 1e-9 && std::abs(m.nodes.X[c[1]] - x_bedding) < 1e-9;
    if (on_plane && ce.interface[e] == crackle::Interface::Bedding &&
        std::string(crackle::toString(ce.mode[e])) == crackle::toString(crackle::FailureMode::ModeI)) {
      ++on_bedding;
      broken_length += ce.length0[e];
    }
  }
  CHECK(broken > 0);
  CHECK(on_bedding == broken);
  CHECK(broken_length == doctest::Approx(height).epsilon(1e-9));

  // The fracture_energy_probe: the work the bedding's tractions did on its broken elements per
  // unit length is G_I plus the pre-peak energy (2/3) f_t o_p of each, o_p = 2 h f_t / p_n
  // (p_n = 10 E), both lost when the element breaks.
  const double G_I = 5.0, p_n = 10.0 * 30e9;
  double pre_peak = 0.0;
  for (crackle::Index e = 0; e < ce.size(); ++e)
    if (ce.broken[e]) pre_peak += ce.length0[e] * (2.0 / 3.0) * f_t * (2.0 * ce.h[e] * f_t / p_n);
  pre_peak /= broken_length;
  nlohmann::json summary;
  for (const auto& p : sim.processes()) p->finish(sim.model(), scene->ctx, summary);
  REQUIRE(summary.contains("verification"));
  const double measured = summary["verification"]["measured"].get<double>();
  MESSAGE("fracture energy " << measured << " J/m^2 against G_I + pre-peak = " << G_I + pre_peak);
  CHECK(summary["verification"]["quantity"] == "fracture_energy");
  CHECK(measured == doctest::Approx(G_I + pre_peak).epsilon(1e-3));
}
