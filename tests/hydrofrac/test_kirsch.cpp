// Kirsch (physics.md section 16) through the kernel: configs/verification/kirsch.yaml drills an
// uncased borehole (R = 0.1 m) into a plate under sigma_xx = -30 MPa, sigma_yy = -15 MPa
// (compression negative) by taking the wall's traction sigma_0 n away over 1 ms, while the outer
// edges carry sigma_0 n and absorb. At rest, the hoop stress at the wall is 3 sigma_yy - sigma_xx
// = -15 MPa on the x axis (theta = 0) and 3 sigma_xx - sigma_yy = -75 MPa on the y axis
// (theta = 90 deg, the larger compression).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "crackle/bulk_law.hpp"
#include "hydrofrac_fixture.hpp"

namespace {
constexpr double kR = 0.1, kSxx = -30e6, kSyy = -15e6;

// Kirsch's hoop stress around a traction-free hole: linear in the far field, so it holds in the
// scene's convention (tension positive) as written.
double kirschHoop(double r, double theta) {
  const double q = kR * kR / (r * r);
  return 0.5 * (kSxx + kSyy) * (1 + q) - 0.5 * (kSxx - kSyy) * (1 + 3 * q * q) * std::cos(2 * theta);
}

// Solves the n x n system a x = b (row-major, n <= 4) by Gaussian elimination with pivoting.
template <std::size_t N>
std::array<double, N> solve(std::array<std::array<double, N>, N> a, std::array<double, N> b) {
  for (std::size_t k = 0; k < N; ++k) {
    std::size_t p = k;
    for (std::size_t i = k + 1; i < N; ++i)
      if (std::abs(a[i][k]) > std::abs(a[p][k])) p = i;
    std::swap(a[k], a[p]);
    std::swap(b[k], b[p]);
    for (std::size_t i = k + 1; i < N; ++i) {
      const double f = a[i][k] / a[k][k];
      for (std::size_t j = k; j < N; ++j) a[i][j] -= f * a[k][j];
      b[i] -= f * b[k];
    }
  }
  std::array<double, N> x{};
  for (std::size_t k = N; k-- > 0;) {
    double s = b[k];
    for (std::size_t j = k + 1; j < N; ++j) s -= a[k][j] * x[j];
    x[k] = s / a[k][k];
  }
  return x;
}

struct WallReading {
  double extrapolated = 0.0;                   // the fit's value at r = R on the axis (Pa)
  double model_mean = 0.0, kirsch_mean = 0.0;  // over the first ring's triangles near the axis
  int fitted = 0, first_ring = 0;
};

// The hoop stress at the wall on the axis at angle `axis`, from the constant stress of the
// triangles (centroid at r, theta; hoop stress = the stress tensor's theta-theta component there).
// Method: a least-squares fit over the triangles with R < r < 1.3 R within 0.15 rad of the axis of
//   sigma_tt = a0 + a1 q + a2 q^2 + a3 dtheta^2,   q = R^2 / r^2,
// whose first three terms are the exact form of Kirsch's field on an axis and whose last takes
// the field's curvature across the window (cos 2 theta is even about either axis); the reading
// is a0 + a1 + a2, the fit at r = R, dtheta = 0. A second, fit-free reading: the mean over the
// triangles of the first ring (r < 1.1 R, within 0.08 rad) against the mean of Kirsch's field at
// their centroids.
WallReading wallHoop(const crackle::Model& m, const std::vector<double>& s, double axis) {
  std::array<std::array<double, 4>, 4> ata{};
  std::array<double, 4> atb{};
  WallReading w;
  for (crackle::Index t = 0; t < m.triangles.size(); ++t) {
    const auto [cx, cy] = hydrofrac::centroid(m, t);
    const double r = std::hypot(cx, cy), theta = std::atan2(cy, cx);
    const double d = std::remainder(theta - axis, std::numbers::pi);
    if (r > 1.3 * kR || std::abs(d) > 0.15) continue;
    const double c = std::cos(theta), sn = std::sin(theta);
    const double hoop = s[4 * t] * sn * sn + s[4 * t + 1] * c * c - 2 * s[4 * t + 2] * sn * c;
    const double q = kR * kR / (r * r);
    const std::array<double, 4> row{1.0, q, q * q, d * d};
    for (std::size_t i = 0; i < 4; ++i) {
      for (std::size_t j = 0; j < 4; ++j) ata[i][j] += row[i] * row[j];
      atb[i] += row[i] * hoop;
    }
    ++w.fitted;
    if (r < 1.1 * kR && std::abs(d) < 0.08) {
      w.model_mean += hoop;
      w.kirsch_mean += kirschHoop(r, theta);
      ++w.first_ring;
    }
  }
  REQUIRE(w.fitted >= 20);
  REQUIRE(w.first_ring >= 10);
  const auto a = solve(ata, atb);
  w.extrapolated = a[0] + a[1] + a[2];
  w.model_mean /= w.first_ring;
  w.kirsch_mean /= w.first_ring;
  return w;
}
}  // namespace

TEST_CASE(
    "Kirsch: at rest after excavation, the hoop stress at the borehole wall is within 5 % of "
    "3 sigma_h - sigma_H on the x axis and 3 sigma_H - sigma_h on the y axis") {
  auto scene = hydrofrac::load("configs/verification/kirsch.yaml", "out_kirsch");
  crackle::Simulation& sim = *scene->sim;
  const crackle::Model& m = sim.model();
  std::vector<double> s;
  // Two readings, at 0.75 and at 1 times the run's end (1.5 and 2 ms: 0.5 and 1 ms after the
  // excavation ends): the second is the test's, the first shows that the plate is at rest.
  const long quarter = scene->max_steps - scene->max_steps / 4;
  std::array<double, 2> before{};
  double peak_kinetic = 0.0;
  for (long k = 0; k < scene->max_steps; ++k) {
    sim.step(scene->ctx);
    if (k % 20 == 0) peak_kinetic = std::max(peak_kinetic, sim.kineticEnergy());
    if (k + 1 == quarter) {
      crackle::triangleStress(m, s);
      before = {wallHoop(m, s, 0.0).extrapolated, wallHoop(m, s, 0.5 * std::numbers::pi).extrapolated};
    }
  }
  crackle::triangleStress(m, s);
  const WallReading x_axis = wallHoop(m, s, 0.0), y_axis = wallHoop(m, s, 0.5 * std::numbers::pi);
  const double expect_x = 3 * kSyy - kSxx, expect_y = 3 * kSxx - kSyy;  // -15 MPa, -75 MPa
  MESSAGE("t = " << m.time << " s (" << m.step << " steps): wall hoop stress on the x axis "
                 << x_axis.extrapolated / 1e6 << " MPa (" << x_axis.fitted << " triangles; Kirsch " << expect_x / 1e6
                 << "), on the y axis " << y_axis.extrapolated / 1e6 << " MPa (" << y_axis.fitted << "; Kirsch "
                 << expect_y / 1e6 << "); first ring against Kirsch at its centroids: x "
                 << x_axis.model_mean / x_axis.kirsch_mean << ", y " << y_axis.model_mean / y_axis.kirsch_mean
                 << "; at 0.75 of the run: x " << before[0] / 1e6 << ", y " << before[1] / 1e6 << " MPa");
  CHECK(x_axis.extrapolated == doctest::Approx(expect_x).epsilon(0.05));
  CHECK(y_axis.extrapolated == doctest::Approx(expect_y).epsilon(0.05));
  CHECK(x_axis.model_mean == doctest::Approx(x_axis.kirsch_mean).epsilon(0.05));
  CHECK(y_axis.model_mean == doctest::Approx(y_axis.kirsch_mean).epsilon(0.05));
  // At rest: the reading no longer moves (0.5 % of the larger one), and the waves the drilling
  // sent out have left through the absorbing edges (kinetic energy under 2 % of its peak).
  MESSAGE("kinetic energy " << sim.kineticEnergy() << " J/m at the end, peak " << peak_kinetic << " J/m");
  CHECK(std::abs(x_axis.extrapolated - before[0]) < 0.005 * std::abs(expect_y));
  CHECK(std::abs(y_axis.extrapolated - before[1]) < 0.005 * std::abs(expect_y));
  CHECK(sim.kineticEnergy() < 0.02 * peak_kinetic);
}

TEST_CASE(
    "Kirsch: in_situ_stress on [outer] with absorbing_boundary on [outer] holds the far field: "
    "the stress beyond 10 R is sigma_0 within 2 % once the hole is drilled") {
  // The dashpots act on velocity only, so at rest the outer edges carry sigma_0 n alone; the
  // Kirsch perturbation at r = 10 R is a few per cent of the deviator near the axis and falls as
  // R^2 / r^2, so the test reads the triangles beyond 1.5 m, where it is below 0.5 %.
  auto scene = hydrofrac::load("configs/verification/kirsch.yaml", "out_kirsch_far", {"time.end=1.5 ms"});
  crackle::Simulation& sim = *scene->sim;
  const crackle::Model& m = sim.model();
  for (long k = 0; k < scene->max_steps; ++k) sim.step(scene->ctx);
  std::vector<double> s;
  crackle::triangleStress(m, s);
  std::array<double, 3> mean{};
  double area = 0.0;
  for (crackle::Index t = 0; t < m.triangles.size(); ++t) {
    const auto [cx, cy] = hydrofrac::centroid(m, t);
    if (std::max(std::abs(cx), std::abs(cy)) < 1.5) continue;
    const double a = m.triangles.area0[t];
    for (int k = 0; k < 3; ++k) mean[k] += a * s[4 * t + k];
    area += a;
  }
  for (double& v : mean) v /= area;
  MESSAGE("far field (|x| or |y| > 1.5 m): sxx " << mean[0] / 1e6 << ", syy " << mean[1] / 1e6 << ", sxy "
                                                 << mean[2] / 1e6 << " MPa");
  CHECK(mean[0] == doctest::Approx(kSxx).epsilon(0.02));
  CHECK(mean[1] == doctest::Approx(kSyy).epsilon(0.02));
  CHECK(std::abs(mean[2]) < 0.02 * std::abs(kSyy));
}
