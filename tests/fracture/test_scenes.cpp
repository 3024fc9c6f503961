// Verification scenes of configs/verification/fracture_* through the kernel.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "scene_fixture.hpp"

TEST_CASE("bedding tension: the bar breaks on the bedding plane only, in Mode I, at P/H = f_t") {
  const double height = 0.01, f_t = 3e6, x_bedding = 0.02;
  auto scene = scene_fixture::load("configs/verification/fracture_bedding_tension.yaml", "out_fracture_bedding_tension");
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
}
