// Diffusion KDE: physics.md section 13 check values, normalisation, splitting, scale freedom.
#include <doctest/doctest.h>

#include <numeric>
#include <vector>

#include "crackle/post.hpp"
#include "synthetic.hpp"

using namespace crackle;

namespace {
std::vector<double> twoBursts(double scale) {
  test::Sampler s(7);
  std::vector<double> t;
  for (int i = 0; i < 40; ++i) t.push_back(scale * (1.0e-3 + 0.05e-3 * s.normal()));
  for (int i = 0; i < 40; ++i) t.push_back(scale * (2.0e-3 + 0.05e-3 * s.normal()));
  return t;
}
}  // namespace

TEST_CASE("KDE fixed-point map gives physics.md's check values to 1e-12") {
  std::vector<double> v50(50), v10(10);
  std::iota(v50.begin(), v50.end(), 1.0);
  std::iota(v10.begin(), v10.end(), 1.0);
  CHECK(kdeFixedPointResidual(0.01, 50, v50, v50) == doctest::Approx(0.009907622029396762).epsilon(1e-12));
  CHECK(kdeFixedPointResidual(0.07, 25, v10, v10) == doctest::Approx(0.06834229152571748).epsilon(1e-12));
}

TEST_CASE("KDE density integrates to 1 within 1e-6 and the bandwidth is plausible") {
  test::Sampler s(11);
  std::vector<double> x;
  for (int i = 0; i < 500; ++i) x.push_back(s.normal());
  const KdeResult k = diffusionKde(x);
  REQUIRE(k.density.size() == (1u << 14));
  CHECK_FALSE(k.fallback);
  const double dx = (k.grid_max - k.grid_min) / static_cast<double>(k.density.size());
  const double integral = std::accumulate(k.density.begin(), k.density.end(), 0.0) * dx;
  CHECK(integral == doctest::Approx(1.0).epsilon(1e-6));
  // Normal reference rule for N(0,1), N=500: 1.06 * 500^-0.2 = 0.30; the diffusion estimate
  // is of that order (it is not the same rule).
  CHECK(k.bandwidth > 0.15);
  CHECK(k.bandwidth < 0.5);
  // Unimodal data: no dividing minimum between the data.
  CHECK(splitAtMinima(k, x) == std::vector<long>(x.size(), 0));
}

TEST_CASE("KDE splits two bursts at the minimum between them") {
  const std::vector<double> t = twoBursts(1.0);
  const KdeResult k = diffusionKde(t);
  std::vector<long> expected(80, 0);
  std::fill(expected.begin() + 40, expected.end(), 1L);
  CHECK(splitAtMinima(k, t) == expected);
  REQUIRE_FALSE(k.minima.empty());
  // The dividing minimum lies between the bursts.
  bool between = false;
  for (std::size_t m : k.minima) between |= k.centres[m] > 1.2e-3 && k.centres[m] < 1.8e-3;
  CHECK(between);
}

TEST_CASE("KDE clusters do not change when time is multiplied by 1000") {
  const std::vector<double> t = twoBursts(1.0), t_ms = twoBursts(1000.0);
  const KdeResult a = diffusionKde(t), b = diffusionKde(t_ms);
  CHECK(a.t_star == doctest::Approx(b.t_star).epsilon(1e-9));
  CHECK(b.bandwidth == doctest::Approx(1000.0 * a.bandwidth).epsilon(1e-9));
  CHECK(splitAtMinima(a, t) == splitAtMinima(b, t_ms));
}

TEST_CASE("KDE on one repeated value is one cluster; fixed resolution splits at gaps >= h") {
  const std::vector<double> same(5, 3.0);
  CHECK(splitAtMinima(diffusionKde(same), same) == std::vector<long>(5, 0));
  TemporalOptions fixed;
  fixed.method = "fixed";
  fixed.resolution = 0.1;
  const std::vector<double> t = {0.0, 0.05, 0.3, 0.32, 0.41, 1.0};
  CHECK(temporalClusters(t, fixed) == std::vector<long>{0, 0, 1, 1, 1, 2});
}
