// Diffusion kernel density estimate (Botev, Grotowski, Kroese 2010), as physics.md section 13.
// The grid is cell-centred: 2^k bins of width R/2^k, so that DCT-II / DCT-III (FFTW REDFT10 /
// REDFT01) are exact inverses and the density sums to 1 times the bin width.
#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "crackle/post.hpp"

namespace crackle {

namespace {

// The terms of the fixed-point map with their logarithms, taken once per estimate.
struct Spectrum {
  std::vector<double> I, log_I, log_A;
  Spectrum(std::span<const double> i, std::span<const double> a) {
    for (std::size_t k = 0; k < i.size(); ++k) {
      if (!(a[k] > 0.0)) continue;  // a zero coefficient adds nothing
      I.push_back(i[k]);
      log_I.push_back(std::log(i[k]));
      log_A.push_back(std::log(a[k]));
    }
  }
};

// f_s(t) = (1/2) pi^(2s) sum I^s A exp(-I pi^2 t), summed in logs so that I^s never overflows.
double functional(int s, double t, const Spectrum& sp) {
  const double pi2 = std::numbers::pi * std::numbers::pi;
  double sum = 0.0;
  for (std::size_t k = 0; k < sp.I.size(); ++k) sum += std::exp(s * sp.log_I[k] + sp.log_A[k] - sp.I[k] * pi2 * t);
  return 0.5 * std::pow(std::numbers::pi, 2 * s) * sum;
}

double residual(double t, double n_data, const Spectrum& sp) {
  constexpr int l = 7;
  double f = functional(l, t, sp);
  for (int s = l - 1; s >= 2; --s) {
    double odd_product = 1.0;
    for (int j = 1; j <= 2 * s - 1; j += 2) odd_product *= j;
    const double K0 = odd_product / std::sqrt(2.0 * std::numbers::pi);
    const double c = (1.0 + std::pow(2.0, -(s + 0.5))) / 3.0;
    const double t_s = std::pow(2.0 * c * K0 / (n_data * f), 2.0 / (3.0 + 2.0 * s));
    f = functional(s, t_s, sp);
  }
  const double xi = std::pow(2.0 * n_data * std::sqrt(std::numbers::pi) * f, -0.4);
  return t - xi;
}

// Bisection on a bracket [lo, hi] with a sign change of f; to round-off in t.
template <class F>
double bisect(F&& f, double lo, double hi) {
  double flo = f(lo);
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double fm = f(mid);
    if ((fm < 0) == (flo < 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// Botev's search: brackets [0, tol] growing to 0.1; the map is negative near 0 and grows.
std::optional<double> fixedPointRoot(double n_data, const Spectrum& sp) {
  auto f = [&](double t) { return residual(t, n_data, sp); };
  const double n_clamped = std::clamp(n_data, 50.0, 1050.0);
  double tol = 1e-12 + 0.01 * (n_clamped - 50.0) / 1000.0;
  const double t_lo = 1e-14;
  for (;;) {
    const double f_lo = f(t_lo), f_hi = f(tol);
    if (std::isfinite(f_lo) && std::isfinite(f_hi) && (f_lo < 0) != (f_hi < 0)) return bisect(f, t_lo, tol);
    if (tol >= 0.1) return std::nullopt;
    tol = std::min(2.0 * tol, 0.1);
  }
}

// The data's share in each bin of width dx from grid_min (the last bin takes the top), added to
// prop (zeros).
void binProportions(std::span<const double> data, double grid_min, double dx, std::vector<double>& prop) {
  const std::size_t n = prop.size();
  for (double v : data) {
    auto j = static_cast<std::size_t>((v - grid_min) / dx);
    prop[std::min(j, n - 1)] += 1.0;
  }
  for (double& p : prop) p /= static_cast<double>(data.size());
}

// a = DCT-II (REDFT10) of the proportions: 2 sum x cos(...), Botev's a_k for k >= 1 and 2 a_0.
void forwardDct(std::vector<double>& prop, std::vector<double>& a) {
  fftw_plan fwd = fftw_plan_r2r_1d(static_cast<int>(prop.size()), prop.data(), a.data(), FFTW_REDFT10,
                                   FFTW_ESTIMATE | FFTW_PRESERVE_INPUT);
  fftw_execute(fwd);
  fftw_destroy_plan(fwd);
}

// Silverman's rule of thumb as a dimensionless t: h = 0.9 min(sd, IQR/1.34) N^-1/5 in data
// units, over the grid range R.
double silvermanTStar(std::span<const double> data, double R) {
  std::vector<double> all(data.begin(), data.end());
  std::sort(all.begin(), all.end());
  const double count = static_cast<double>(all.size());
  const double mean = std::accumulate(all.begin(), all.end(), 0.0) / count;
  double var = 0.0;
  for (double v : all) var += (v - mean) * (v - mean);
  const double sd = std::sqrt(var / count);
  const double iqr = all[3 * all.size() / 4] - all[all.size() / 4];
  const double spread = iqr > 0 ? std::min(sd, iqr / 1.34) : sd;
  const double h = 0.9 * spread * std::pow(count, -0.2);
  return (h / R) * (h / R);
}

// t* from the fixed point over the distinct data values, or Silverman's when the map has no
// root (out.fallback); and the bandwidth in data units.
void chooseBandwidth(std::span<const double> data, const std::vector<double>& a, double R, KdeResult& out) {
  const std::size_t n = a.size();
  std::vector<double> I(n - 1), A(n - 1);
  for (std::size_t k = 1; k < n; ++k) {
    I[k - 1] = static_cast<double>(k) * static_cast<double>(k);
    A[k - 1] = a[k] * a[k];
  }
  std::vector<double> sorted(data.begin(), data.end());
  std::sort(sorted.begin(), sorted.end());
  const auto n_unique = static_cast<double>(std::unique(sorted.begin(), sorted.end()) - sorted.begin());
  if (auto root = fixedPointRoot(n_unique, Spectrum(I, A))) {
    out.t_star = *root;
  } else {
    out.fallback = true;
    out.t_star = silvermanTStar(data, R);
  }
  out.bandwidth = std::sqrt(out.t_star) * R;
}

// The smoothed density on the bin centres. REDFT01 of (REDFT10 .* exp / 2) is 2^k times the
// smoothed proportions; `a` is scaled in place, `smooth` (of its size) takes the REDFT01.
void smoothDensity(std::vector<double>& a, std::vector<double>& smooth, double R, double dx, KdeResult& out) {
  const std::size_t n = a.size();
  const double pi2 = std::numbers::pi * std::numbers::pi;
  for (std::size_t k = 0; k < n; ++k) {
    const double kk = static_cast<double>(k) * static_cast<double>(k);
    a[k] *= 0.5 * std::exp(-kk * pi2 * out.t_star / 2.0);
  }
  fftw_plan inv = fftw_plan_r2r_1d(static_cast<int>(n), a.data(), smooth.data(), FFTW_REDFT01, FFTW_ESTIMATE);
  fftw_execute(inv);
  fftw_destroy_plan(inv);
  out.centres.resize(n);
  out.density.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    out.centres[j] = out.grid_min + (static_cast<double>(j) + 0.5) * dx;
    out.density[j] = smooth[j] / R;
  }
}

// Local minima with depth: accepted when below (1 - min_depth) of the peaks on both sides,
// the left peak counted from the previous accepted minimum.
std::vector<std::size_t> deepMinima(const std::vector<double>& d, double min_depth) {
  const std::size_t n = d.size();
  std::vector<std::size_t> candidates, minima;
  for (std::size_t j = 1; j + 1 < n; ++j)
    if (d[j] < d[j - 1] && d[j] <= d[j + 1]) candidates.push_back(j);
  std::size_t left_start = 0;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const std::size_t j = candidates[c];
    const std::size_t right_end = c + 1 < candidates.size() ? candidates[c + 1] : n - 1;
    const double left_peak =
        *std::max_element(d.begin() + static_cast<long>(left_start), d.begin() + static_cast<long>(j) + 1);
    const double right_peak =
        *std::max_element(d.begin() + static_cast<long>(j), d.begin() + static_cast<long>(right_end) + 1);
    if (d[j] < (1.0 - min_depth) * std::min(left_peak, right_peak)) {
      minima.push_back(j);
      left_start = j;
    }
  }
  return minima;
}

// The minima that divide data: the lowest one between each pair of occupied bins.
std::vector<std::size_t> dividingMinima(const std::vector<std::size_t>& minima, const std::vector<double>& d,
                                        const std::vector<double>& prop) {
  const std::size_t n = d.size();
  std::vector<std::size_t> occupied;
  for (std::size_t j = 0; j < n; ++j)
    if (prop[j] > 0.0) occupied.push_back(j);
  std::vector<std::size_t> dividing;
  std::size_t next = 0;
  for (std::size_t b = 0; b + 1 < occupied.size(); ++b) {
    std::size_t best = n;
    for (; next < minima.size() && minima[next] < occupied[b + 1]; ++next)
      if (minima[next] > occupied[b] && (best == n || d[minima[next]] < d[best])) best = minima[next];
    if (best != n) dividing.push_back(best);
  }
  return dividing;
}

}  // namespace

double kdeFixedPointResidual(double t, double n_data, std::span<const double> I, std::span<const double> A) {
  return residual(t, n_data, Spectrum(I, A));
}

KdeResult diffusionKde(std::span<const double> data, int grid_power, double min_depth) {
  if (data.empty()) throw std::invalid_argument("diffusionKde: no data");
  if (grid_power < 2 || grid_power > 24) throw std::invalid_argument("diffusionKde: grid_power out of [2, 24]");
  KdeResult out;
  const auto [lo_it, hi_it] = std::minmax_element(data.begin(), data.end());
  const double lo = *lo_it, hi = *hi_it, range = hi - lo;
  if (!(range > 0.0)) {  // one distinct value: a single cluster, nothing to smooth
    out.grid_min = lo;
    out.grid_max = hi;
    out.centres = {lo};
    out.density = {1.0};
    return out;
  }
  out.grid_min = lo - range / 2;
  out.grid_max = hi + range / 2;
  const double R = out.grid_max - out.grid_min;
  const std::size_t n = std::size_t{1} << grid_power;
  const double dx = R / static_cast<double>(n);

  std::vector<double> prop(n, 0.0), a(n), smooth(n);
  binProportions(data, out.grid_min, dx, prop);
  {
    // FFTW keeps its twiddle tables after a plan is destroyed, until fftw_cleanup(): a plugin
    // library unloaded at exit would leave them unreachable (LeakSanitizer reports them). Both
    // plans here are destroyed before the cleanup, which frees the tables; the next KDE builds
    // them again (FFTW_ESTIMATE: microseconds).
    struct Cleanup {
      ~Cleanup() { fftw_cleanup(); }
    } cleanup;
    forwardDct(prop, a);
    chooseBandwidth(data, a, R, out);
    smoothDensity(a, smooth, R, dx, out);
  }
  out.minima = dividingMinima(deepMinima(out.density, min_depth), out.density, prop);
  return out;
}

std::vector<long> splitAtMinima(const KdeResult& kde, std::span<const double> data) {
  std::vector<long> raw(data.size(), 0);
  if (kde.centres.size() > 1) {
    const double dx = (kde.grid_max - kde.grid_min) / static_cast<double>(kde.centres.size());
    for (std::size_t i = 0; i < data.size(); ++i) {
      const auto bin = std::min(static_cast<std::size_t>((data[i] - kde.grid_min) / dx), kde.centres.size() - 1);
      raw[i] = std::lower_bound(kde.minima.begin(), kde.minima.end(), bin) - kde.minima.begin();
    }
  }
  // Renumber so that empty segments (minima in gaps without data) do not count.
  std::vector<long> used(kde.minima.size() + 1, -1);
  for (long r : raw) used[static_cast<std::size_t>(r)] = 1;
  long next = 0;
  for (long& u : used)
    if (u == 1) u = next++;
  for (long& r : raw) r = used[static_cast<std::size_t>(r)];
  return raw;
}

}  // namespace crackle
