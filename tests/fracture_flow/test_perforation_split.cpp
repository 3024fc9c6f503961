// The split of a well's rate between perforation clusters (perforation_split.hpp), alone: against
// the two-cluster balance solved by hand, the limits of high and low friction, and the implicit
// inlet's stability.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "perforation_split.hpp"

using crackle::fluid::PerforationSplit;

namespace {
PerforationSplit splitOf(std::vector<double> c) {
  PerforationSplit s;
  s.resize(c.size());
  s.coefficient = std::move(c);
  return s;
}
}  // namespace

TEST_CASE("perforation friction is 8 rho H^2 / (pi^2 C_d^2 n^2 d^4)") {
  // 6 perforations of 10 mm, C_d 0.8, water, a 20 m height: the handbook's coefficient.
  const double c = PerforationSplit::friction(1000.0, 20.0, 0.8, 6, 0.01);
  const double expected = 8.0 * 1000.0 * 400.0 / (std::numbers::pi * std::numbers::pi * 0.64 * 36.0 * 1e-8);
  CHECK(c == doctest::Approx(expected).epsilon(1e-14));
  // 0.02 m^3/s through them is 1e-3 m^2/s per metre over 20 m: dp = c Q^2, 1.41 MPa.
  CHECK(c * 1e-6 == doctest::Approx(1.4072e6).epsilon(1e-4));
}

TEST_CASE("two clusters at different pressures split the rate as the friction balance solved by hand") {
  // Equal friction c, inlet pressures p1 < p2, no storage effect (gain 0): c Q1^2 - c Q2^2 =
  // p2 - p1 and Q1 + Q2 = Q give Q1 - Q2 = (p2 - p1) / (c Q).
  const double c = 1e12, Q = 0.01, p[2] = {30e6, 32e6}, a[2] = {0, 0}, F[2] = {0, 0};
  PerforationSplit s = splitOf({c, c});
  s.solveRate(Q, p, a, F);
  const double q1 = 0.5 * (Q + (p[1] - p[0]) / (c * Q)), q2 = Q - q1;
  CHECK(s.rate[0] == doctest::Approx(q1).epsilon(1e-12));
  CHECK(s.rate[1] == doctest::Approx(q2).epsilon(1e-12));
  CHECK(s.well_pressure == doctest::Approx(p[0] + c * q1 * q1).epsilon(1e-12));
  CHECK(s.rate[0] + s.rate[1] == doctest::Approx(Q).epsilon(1e-13));
}

TEST_CASE("with unequal perforations each cluster's drop p_w - p_i is c_i Q_i^2 and the rates sum to Q") {
  const std::vector<double> c = {4e11, 1e12, 9e12};
  const double p[3] = {25e6, 26e6, 24e6}, a[3] = {0, 0, 0}, F[3] = {0, 0, 0}, Q = 0.03;
  PerforationSplit s = splitOf(c);
  s.solveRate(Q, p, a, F);
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    CHECK(s.well_pressure - p[i] ==
          doctest::Approx(c[static_cast<std::size_t>(i)] * s.rate[static_cast<std::size_t>(i)] *
                          s.rate[static_cast<std::size_t>(i)])
              .epsilon(1e-10));
    sum += s.rate[static_cast<std::size_t>(i)];
  }
  CHECK(sum == doctest::Approx(Q).epsilon(1e-13));
}

TEST_CASE(
    "a high perforation friction equalises the split (limited entry); at a low one the higher cluster flows back") {
  const double p[2] = {30e6, 33e6}, a[2] = {0, 0}, F[2] = {0, 0}, Q = 0.01;
  PerforationSplit high = splitOf({1e16, 1e16});
  high.solveRate(Q, p, a, F);
  CHECK(std::abs(high.rate[0] / Q - 0.5) < 0.01);  // 3 MPa apart against 250 GPa of friction
  // A low one: the higher cluster flows back into the well (p2 > p_w), c Q1^2 + c Q2^2 = p2 - p1
  // with Q2 = Q - Q1 < 0: 2 Q1^2 - 2 Q Q1 + Q^2 - dp / c = 0.
  const double c = 1e9, dp = p[1] - p[0];
  PerforationSplit low = splitOf({c, c});
  low.solveRate(Q, p, a, F);
  const double q1 = (2 * Q + std::sqrt(4 * Q * Q - 8 * (Q * Q - dp / c))) / 4;
  CHECK(low.rate[0] == doctest::Approx(q1).epsilon(1e-12));
  CHECK(low.rate[1] == doctest::Approx(Q - q1).epsilon(1e-12));
  CHECK(low.rate[1] < 0.0);
}

TEST_CASE("back flow: a cluster above the wellbore pressure gives fluid back, and the total still holds") {
  const double p[2] = {10e6, 40e6}, a[2] = {0, 0}, F[2] = {0, 0}, Q = 0.001;
  PerforationSplit s = splitOf({1e12, 1e12});
  s.solveRate(Q, p, a, F);
  CHECK(s.rate[1] < 0.0);
  CHECK(s.rate[0] + s.rate[1] == doctest::Approx(Q).epsilon(1e-12));
  CHECK(p[1] - s.well_pressure == doctest::Approx(1e12 * s.rate[1] * s.rate[1]).epsilon(1e-10));
}

TEST_CASE("pressure control: each cluster takes sqrt((p_w - p_i) / c_i)") {
  const double p[2] = {20e6, 21e6}, a[2] = {0, 0}, F[2] = {0, 0};
  PerforationSplit s = splitOf({1e12, 2e12});
  s.solvePressure(25e6, p, a, F);
  CHECK(s.rate[0] == doctest::Approx(std::sqrt(5e6 / 1e12)).epsilon(1e-12));
  CHECK(s.rate[1] == doctest::Approx(std::sqrt(4e6 / 2e12)).epsilon(1e-12));
}

TEST_CASE("inlets taken implicitly stay stable at a negligible friction and a sub-step far past their explicit limit") {
  // Two inlet cells of volume V, K = 2.2 GPa, friction 1 Pa s^2/m^4 (almost none): explicitly the
  // sqrt law's slope 1 / (2 sqrt(c dp)) would blow up near equal pressures. Fed at Q, the
  // pressures must rise together, monotonically, with the volume kept exactly.
  const double K = 2.2e9, V = 1e-3, Q = 0.01, h = 1e-3;
  PerforationSplit s = splitOf({1.0, 1.0});
  std::vector<double> stored = {V, 1.2 * V}, pressure(2), volume = {V, V}, flux(2);
  double injected = 0.0, last_gap = 1e300;
  for (int n = 0; n < 200; ++n) {
    for (int i = 0; i < 2; ++i)
      pressure[static_cast<std::size_t>(i)] = K * (stored[static_cast<std::size_t>(i)] / V - 1.0);
    flux = {0.0, 0.0};
    s.step(h, K, true, Q, volume.data(), pressure.data(), flux.data());
    for (int i = 0; i < 2; ++i) stored[static_cast<std::size_t>(i)] += h * flux[static_cast<std::size_t>(i)];
    injected += h * (flux[0] + flux[1]);
    const double gap = std::abs(K * (stored[1] - stored[0]) / V);
    CHECK(gap <= last_gap * (1.0 + 1e-12));  // no overshoot: the gap only closes
    last_gap = gap;
  }
  CHECK(last_gap < 1e3);  // 440 MPa apart at the start, within 1 kPa after
  CHECK(injected == doctest::Approx(200 * h * Q).epsilon(1e-12));
  CHECK(stored[0] + stored[1] - 2.2 * V == doctest::Approx(injected).epsilon(1e-12));
}
