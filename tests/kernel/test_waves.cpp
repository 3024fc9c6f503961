// Plane-strain wave speeds: a smooth velocity pulse driven into the end of a strip arrives at
// two probes; distance / time difference against c_p = sqrt((lambda + 2 mu)/rho), c_s = sqrt(mu/rho).
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "crackle/structured_mesh.hpp"
#include "crackle_test.hpp"

using namespace crackle;

namespace {

// Holds one displacement component of every node at zero: the plane wave's exact state.
class HoldComponent final : public Load {
 public:
  explicit HoldComponent(bool x) : x_(x) {}
  void constrain(Model& m) override {
    auto& v = x_ ? m.nodes.vx : m.nodes.vy;
    std::fill(v.begin(), v.end(), 0.0);
  }

 private:
  bool x_;
};

// Time of the peak of the mean velocity component of the nodes at x = probe, with a parabola
// through the three samples around the largest.
struct Probe {
  double x;
  std::vector<Index> nodes;
  double best = -1, t_best = 0, prev = 0, prev2 = 0, t_prev = 0;
  bool done = false;
};

double measureSpeed(bool p_wave) {
  const double E = 30e9, nu = 0.25, rho = 2700;
  const double L = 1.6, W = 0.08, h = 0.01;
  const Index nx = static_cast<Index>(std::lround(L / h)), ny = static_cast<Index>(std::lround(W / h));
  MeshData mesh = structuredRectangle(nx, ny, 0, 0, L, W);
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  const double c = p_wave ? std::sqrt((lambda + 2 * mu) / rho) : std::sqrt(mu / rho);
  const double duration = 32 * h / c;  // a pulse 32 elements long: dispersion well below 1 %
  auto drive = test::make<Load>("prescribed_velocity", std::string("{boundary: [left], ") + (p_wave ? "vx" : "vy") +
                                                           ": 0.01 m/s, history: {shape: half_sine, duration: " +
                                                           std::to_string(duration) + "}}");
  auto hold = std::make_shared<HoldComponent>(!p_wave);
  auto sim = test::makeSimulation(mesh, test::kRock, {drive, hold});
  Model& m = sim->model();
  std::vector<Probe> probes = {{0.4, {}}, {1.2, {}}};
  for (auto& p : probes)
    for (Index i = 0; i < m.nodes.size(); ++i)
      if (std::abs(m.nodes.X[i] - p.x) < 1e-9) p.nodes.push_back(i);
  RunContext ctx;
  const double t_end = (1.2 + 0.2) / c + duration;
  while (m.time < t_end) {
    sim->step(ctx);
    // Velocities are at half steps.
    const double t = m.time - 0.5 * m.dt;
    for (auto& p : probes) {
      double v = 0;
      for (Index i : p.nodes) v += p_wave ? m.nodes.vx[i] : m.nodes.vy[i];
      v /= static_cast<double>(p.nodes.size());
      if (!p.done && p.prev > p.prev2 && p.prev >= v && p.prev > 0.5 * 0.01) {
        // Parabolic peak through (t-2dt, prev2), (t-dt, prev), (t, v).
        const double denom = p.prev2 - 2 * p.prev + v;
        p.t_best = p.t_prev + 0.5 * m.dt * (p.prev2 - v) / denom;
        p.done = true;
      }
      p.prev2 = p.prev;
      p.prev = v;
      p.t_prev = t;
    }
  }
  REQUIRE(probes[0].done);
  REQUIRE(probes[1].done);
  const double measured = (probes[1].x - probes[0].x) / (probes[1].t_best - probes[0].t_best);
  MESSAGE((p_wave ? "P" : "S") << "-wave: measured " << measured << " m/s, closed form " << c << " m/s");
  return measured / c;
}

}  // namespace

TEST_CASE("a plane-strain P-wave travels at c_p within 2 %") {
  CHECK(measureSpeed(true) == doctest::Approx(1.0).epsilon(0.02));
}

TEST_CASE("a plane-strain S-wave travels at c_s within 3 %") {
  CHECK(measureSpeed(false) == doctest::Approx(1.0).epsilon(0.03));
}
