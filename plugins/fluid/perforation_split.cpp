#include "perforation_split.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace crackle::fluid {

double PerforationSplit::friction(double rho, double H, double cd, long n, double d) {
  const double nd2 = static_cast<double>(n) * d * d;
  return 8.0 * rho * H * H / (std::numbers::pi * std::numbers::pi * cd * cd * nd2 * nd2);
}

// Q_i and dQ_i/dp_w at p_w: with x = p_w - p_i' the friction drop, x + a_i Q_i = r_i :=
// p_w - p_i - a_i F_i and Q_i = sign(x) sqrt(|x| / c_i); s = sqrt|x| solves s^2 + b s = |r|,
// b = a_i / sqrt(c_i), in the form without cancellation.
double PerforationSplit::clusterRate(std::size_t i, double well, const double* p, const double* a, const double* F,
                                     double& slope) const {
  const double r = well - p[i] - a[i] * F[i], rc = root_c_[i], b = b_[i];
  const double root = std::sqrt(b * b + 4.0 * std::abs(r));
  const double s = 2.0 * std::abs(r) / (b + root);
  slope = 1.0 / (rc * root);  // ds/d|r| = 1 / (2 s + b) = 1 / root
  return std::copysign(s / rc, r);
}

// sqrt(c_i) and b_i for the solve's iterations (c and a are fixed within a solve).
void PerforationSplit::prepare(const double* a) {
  root_c_.resize(coefficient.size());
  b_.resize(coefficient.size());
  for (std::size_t i = 0; i < coefficient.size(); ++i) {
    root_c_[i] = std::sqrt(coefficient[i]);
    b_[i] = a[i] / root_c_[i];
  }
}

void PerforationSplit::resize(std::size_t k) {
  coefficient.resize(k, 0.0);
  rate.resize(k, 0.0);
  inlet_pressure.resize(k, 0.0);
  injected.resize(k, 0.0);
  max_rate.resize(k, 0.0);
  gain_.resize(k, 0.0);
}

void PerforationSplit::step(double h, double K, bool rate_control, double value, const double* volume,
                            const double* pressure, double* flux) {
  const std::size_t k = coefficient.size();
  for (std::size_t i = 0; i < k; ++i) gain_[i] = K * h / volume[i];
  if (rate_control) solveRate(value, pressure, gain_.data(), flux);
  else solvePressure(value, pressure, gain_.data(), flux);
  for (std::size_t i = 0; i < k; ++i) {
    flux[i] += rate[i];
    inlet_pressure[i] = well_pressure - coefficient[i] * rate[i] * std::abs(rate[i]);
    injected[i] += h * rate[i];
    max_rate[i] = std::max(max_rate[i], rate[i]);
  }
}

void PerforationSplit::solvePressure(double well, const double* p, const double* a, const double* F) {
  rate.resize(coefficient.size());
  prepare(a);
  well_pressure = well;
  double slope = 0.0;
  for (std::size_t i = 0; i < coefficient.size(); ++i) rate[i] = clusterRate(i, well, p, a, F, slope);
}

void PerforationSplit::solveRate(double total, const double* p, const double* a, const double* F) {
  const std::size_t k = coefficient.size();
  rate.resize(k);
  prepare(a);
  // A bracket: below every cluster's own level all rates are <= 0; above it by c_i Q^2 + a_i Q
  // each takes at least Q.
  double lo = p[0] - a[0] * F[0], hi = lo, margin = 0.0;
  for (std::size_t i = 0; i < k; ++i) {
    const double level = p[i] + a[i] * F[i];
    lo = std::min(lo, level);
    hi = std::max(hi, level);
    margin = std::max(margin, coefficient[i] * total * total + a[i] * std::abs(total));
  }
  hi += margin;
  lo -= margin;
  double x = std::clamp(well_pressure, lo, hi);  // the last sub-step's: usually within a Newton step
  for (int it = 0; it < 200; ++it) {
    double sum = 0.0, dsum = 0.0, slope = 0.0;
    for (std::size_t i = 0; i < k; ++i) {
      rate[i] = clusterRate(i, x, p, a, F, slope);
      sum += rate[i];
      dsum += slope;
    }
    const double f = sum - total;
    if (std::abs(f) <= 1e-14 * std::abs(total) || hi - lo <= 1e-15 * std::max(std::abs(hi), std::abs(lo))) break;
    (f > 0.0 ? hi : lo) = x;
    const double newton = x - f / dsum;
    x = newton > lo && newton < hi ? newton : 0.5 * (lo + hi);
  }
  well_pressure = x;
}

}  // namespace crackle::fluid
