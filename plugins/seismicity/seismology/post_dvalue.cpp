// Correlation integral and correlation dimension (physics.md section 15).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numeric>
#include <random>

#include "crackle/error.hpp"
#include "crackle/post.hpp"

namespace crackle {

namespace {

struct Points {
  std::vector<double> x, y, z;  // z empty in 2-D
  std::size_t size() const { return x.size(); }
  double dist2(std::size_t i, std::size_t j) const {
    const double dx = x[i] - x[j], dy = y[i] - y[j];
    const double dz = z.empty() ? 0.0 : z[i] - z[j];
    return dx * dx + dy * dy + dz * dz;
  }
};

// Deterministic sample: Fisher-Yates driven by a fixed-seed mt19937_64 (whose output the
// standard fixes), so the same catalogue always gives the same D on every platform.
std::vector<std::size_t> sampleRows(std::size_t n, std::size_t keep) {
  std::vector<std::size_t> rows(n);
  std::iota(rows.begin(), rows.end(), std::size_t{0});
  if (keep >= n) return rows;
  std::mt19937_64 rng(20140574u);
  for (std::size_t i = 0; i < keep; ++i) {
    const std::size_t j = i + static_cast<std::size_t>(rng() % (n - i));
    std::swap(rows[i], rows[j]);
  }
  rows.resize(keep);
  std::sort(rows.begin(), rows.end());
  return rows;
}

}  // namespace

CorrelationIntegral correlationIntegral(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                                        int n_radii, long max_points) {
  if (x.size() != y.size() || (!z.empty() && z.size() != x.size()))
    throw std::invalid_argument("correlationIntegral: columns of different lengths");
  if (n_radii < 2) throw std::invalid_argument("correlationIntegral: n_radii < 2");
  bool three_d = !z.empty() && std::all_of(z.begin(), z.end(), [](double v) { return std::isfinite(v); });
  Points p;
  for (std::size_t i : sampleRows(x.size(), static_cast<std::size_t>(std::max(2L, max_points)))) {
    p.x.push_back(x[i]);
    p.y.push_back(y[i]);
    if (three_d) p.z.push_back(z[i]);
  }
  const std::size_t n = p.size();
  CorrelationIntegral ci;
  ci.dimensions = three_d ? 3 : 2;
  ci.n_points = static_cast<long>(n);
  ci.n_pairs = static_cast<long>(n * (n - 1) / 2);
  if (n < 3) throw InputError("D-value: needs at least 3 events, got " + std::to_string(n));

  const auto ni = static_cast<std::int64_t>(n);
  double d2_min = std::numeric_limits<double>::infinity(), d2_max = 0.0;
#pragma omp parallel for schedule(dynamic, 64) reduction(min : d2_min) reduction(max : d2_max)
  for (std::int64_t i = 0; i < ni; ++i)
    for (std::int64_t j = i + 1; j < ni; ++j) {
      const double d2 = p.dist2(static_cast<std::size_t>(i), static_cast<std::size_t>(j));
      if (d2 > 0.0) d2_min = std::min(d2_min, d2);
      d2_max = std::max(d2_max, d2);
    }
  if (std::isinf(d2_max)) {
    // Coordinates near the largest double (1.8e308): their squared distances are infinite.
    double far = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      far = std::max({far, std::abs(p.x[i]), std::abs(p.y[i]), p.z.empty() ? 0.0 : std::abs(p.z[i])});
    char text[320];
    std::snprintf(text, sizeof text,
                  "D-value: the distances between events overflow (coordinates up to %.3g m: their squares pass the "
                  "largest number, 1.8e308); are the coordinates in metres, and is each column the one meant?",
                  far);
    throw InputError(text);
  }
  if (!(d2_max > 0.0)) throw InputError("D-value: all events at one place");

  // Radius i = r_lo (r_hi/r_lo)^(i/(n_radii-1)); a pair counts for every radius >= its distance.
  const double log_lo = 0.5 * std::log(d2_min), log_hi = 0.5 * std::log(d2_max);
  const double step = (log_hi - log_lo) / (n_radii - 1);
  std::vector<long> counts(static_cast<std::size_t>(n_radii), 0);
#pragma omp parallel
  {
    std::vector<long> local(counts.size(), 0);
#pragma omp for schedule(dynamic, 64) nowait
    for (std::int64_t i = 0; i < ni; ++i)
      for (std::int64_t j = i + 1; j < ni; ++j) {
        const double d2 = p.dist2(static_cast<std::size_t>(i), static_cast<std::size_t>(j));
        long k = 0;
        if (d2 > 0.0 && step > 0.0)
          k = std::clamp(static_cast<long>(std::ceil((0.5 * std::log(d2) - log_lo) / step - 1e-9)), 0L,
                         static_cast<long>(n_radii) - 1);
        ++local[static_cast<std::size_t>(k)];
      }
#pragma omp critical
    for (std::size_t k = 0; k < counts.size(); ++k) counts[k] += local[k];
  }
  long cumulative = 0;
  for (int k = 0; k < n_radii; ++k) {
    cumulative += counts[static_cast<std::size_t>(k)];
    ci.r.push_back(std::exp(log_lo + step * k));
    ci.C.push_back(static_cast<double>(cumulative) / static_cast<double>(ci.n_pairs));
  }
  return ci;
}

DValueResult dValue(const CorrelationIntegral& ci, const DValueOptions& o) {
  DValueResult r;
  r.ci = ci;
  r.n_pairs = ci.n_pairs;
  r.automatic = !o.r_min && !o.r_max;
  // Automatic range: from the radius below which min_pairs pairs lie (sampling noise) to the
  // last radius with C <= c_max (beyond it the finite extent of the cloud bends the curve).
  double lo = o.r_min.value_or(0.0), hi = o.r_max.value_or(0.0);
  if (!o.r_min) {
    lo = ci.r.back();
    for (std::size_t k = 0; k < ci.r.size(); ++k)
      if (ci.C[k] * static_cast<double>(ci.n_pairs) >= static_cast<double>(o.min_pairs)) {
        lo = ci.r[k];
        break;
      }
  }
  if (!o.r_max) {
    hi = ci.r.front();
    for (std::size_t k = 0; k < ci.r.size(); ++k)
      if (ci.C[k] <= o.c_max) hi = ci.r[k];
  }
  const double tol = 1e-9;
  std::vector<double> lx, ly;
  for (std::size_t k = 0; k < ci.r.size(); ++k)
    if (ci.r[k] >= lo * (1 - tol) && ci.r[k] <= hi * (1 + tol) && ci.C[k] > 0.0) {
      lx.push_back(std::log10(ci.r[k]));
      ly.push_back(std::log10(ci.C[k]));
    }
  // Few events: min_pairs pairs lie below a radius only where C already exceeds c_max, so the
  // automatic rule gives r_min above r_max; say that rather than print an inverted range.
  if (r.automatic && lo > hi * (1 + tol))
    throw InputError("D-value: the automatic fit range is empty: " + std::to_string(o.min_pairs) + " of the " +
                     std::to_string(ci.n_pairs) + " pairs lie below r = " + std::to_string(lo) +
                     " m, beyond the last radius where C <= c_max = " + std::to_string(o.c_max) + " (" +
                     std::to_string(hi) +
                     " m); give r_min and r_max, lower min_pairs or raise c_max, or use more "
                     "events");
  if (lx.size() < 3)
    throw InputError("D-value: fewer than 3 radii with pairs in the fit range [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "] m; give r_min and r_max, or more events");
  const double m = static_cast<double>(lx.size());
  const double mx = std::accumulate(lx.begin(), lx.end(), 0.0) / m;
  const double my = std::accumulate(ly.begin(), ly.end(), 0.0) / m;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t k = 0; k < lx.size(); ++k) {
    sxx += (lx[k] - mx) * (lx[k] - mx);
    sxy += (lx[k] - mx) * (ly[k] - my);
    syy += (ly[k] - my) * (ly[k] - my);
  }
  r.D = sxy / sxx;
  r.intercept = my - r.D * mx;
  r.r2 = syy > 0 ? sxy * sxy / (sxx * syy) : 1.0;
  r.r_min = std::pow(10.0, lx.front());
  r.r_max = std::pow(10.0, lx.back());
  r.n_fit = static_cast<long>(lx.size());
  return r;
}

}  // namespace crackle
