// Gutenberg-Richter b-value by maximum likelihood (physics.md section 14). Magnitudes are
// rounded to the bin grid first and handled as integer bin indices, so that "M >= Mc" never
// depends on how 0.1 is rounded.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>

#include "crackle/error.hpp"
#include "crackle/post.hpp"

namespace crackle {

namespace {

long binIndex(double m, double bin) { return std::lround(m / bin); }

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

struct Fit {
  double b = 0, mean = 0, sigma = 0;
  long n = 0;
};

// b and Shi-Bolt sigma over the events with bin index >= k_mc.
Fit fitAbove(std::span<const double> binned, long k_mc, double bin, const std::string& method) {
  Fit f;
  double sum = 0.0;
  for (double m : binned)
    if (binIndex(m, bin) >= k_mc) {
      sum += m;
      ++f.n;
    }
  if (f.n < 2) return f;
  f.mean = sum / static_cast<double>(f.n);
  const double mc = static_cast<double>(k_mc) * bin;
  // Every event in the bin of Mc: no spread, and the estimators' 2 log10(e) / dM (8.69 at
  // dM 0.1) or infinity would be an artefact of the bin width, not a b-value.
  if (binIndex(f.mean, bin) == k_mc && std::abs(f.mean - mc) < 1e-9 * bin) {
    f.b = f.sigma = kNaN;
    return f;
  }
  if (method == "tinti_mulargia") f.b = std::log(1.0 + bin / (f.mean - mc)) / bin / std::numbers::ln10;
  else f.b = std::numbers::log10e / (f.mean - (mc - bin / 2.0));
  double ss = 0.0;
  for (double m : binned)
    if (binIndex(m, bin) >= k_mc) ss += (m - f.mean) * (m - f.mean);
  const double n = static_cast<double>(f.n);
  f.sigma = 2.30 * f.b * f.b * std::sqrt(ss / (n * (n - 1.0)));
  return f;
}

}  // namespace

double roundToBin(double m, double bin) { return static_cast<double>(binIndex(m, bin)) * bin; }

double mcMaxCurvature(std::span<const double> binned, double bin, double correction) {
  std::map<long, long> counts;
  for (double m : binned) ++counts[binIndex(m, bin)];
  long best = 0, best_count = -1;
  for (const auto& [k, c] : counts)
    if (c > best_count) {  // ties: the smaller magnitude
      best = k;
      best_count = c;
    }
  return static_cast<double>(best) * bin + correction;
}

double bMaxLikelihood(std::span<const double> binned, double mc, double bin, const std::string& method) {
  return fitAbove(binned, binIndex(mc, bin), bin, method).b;
}

namespace {

// The finite magnitudes rounded to the bin grid; none, or more than kMaxBins bins between the
// smallest and the largest, is an InputError before the work starts.
std::vector<double> binnedMagnitudes(std::span<const double> magnitudes, double bin) {
  std::vector<double> binned;
  binned.reserve(magnitudes.size());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double m : magnitudes)
    if (std::isfinite(m)) {
      lo = std::min(lo, m);
      hi = std::max(hi, m);
    }
  if (!(lo <= hi)) throw InputError("b-value: no magnitudes");
  // The FMD and the Mc searches go bin by bin: bound them before the work starts.
  if ((hi - lo) / bin + 1.0 > static_cast<double>(kMaxBins))
    throw InputError("b-value: magnitudes from " + number(lo) + " to " + number(hi) + " at bin " + number(bin) +
                     " make more than " + std::to_string(kMaxBins) + " bins: widen the bin");
  for (double m : magnitudes)
    if (std::isfinite(m)) binned.push_back(roundToBin(m, bin));
  return binned;
}

// The bin indices of the smallest and the largest magnitude.
struct BinRange {
  long lo = 0, hi = 0;
};

// The FMD into r (every bin from the smallest magnitude to the largest, empty ones included).
BinRange frequencyMagnitude(std::span<const double> binned, double bin, BValueResult& r) {
  std::map<long, long> counts;
  for (double m : binned) ++counts[binIndex(m, bin)];
  const BinRange k{counts.begin()->first, counts.rbegin()->first};
  for (long j = k.lo; j <= k.hi; ++j) {
    r.bin_magnitude.push_back(static_cast<double>(j) * bin);
    const auto it = counts.find(j);
    r.bin_count.push_back(it == counts.end() ? 0 : it->second);
  }
  return k;
}

// Wiemer and Wyss (2000): the lowest Mc whose GR fit explains gft_level percent of the
// cumulative FMD above it; else 90 percent; else k_maxc, and r.mc_method says so.
long mcGoodnessOfFit(std::span<const double> binned, const BValueOptions& o, BinRange range, long k_maxc,
                     BValueResult& r) {
  const long k_lo = range.lo, k_hi = range.hi;
  std::vector<std::pair<long, double>> residuals;
  for (long k = k_lo; k <= k_hi; ++k) {
    const Fit f = fitAbove(binned, k, o.bin, o.method);
    if (f.n < o.min_events || !std::isfinite(f.b)) break;
    const double a = std::log10(static_cast<double>(f.n)) + f.b * static_cast<double>(k) * o.bin;
    double diff = 0.0, total = 0.0;
    long cumulative = f.n;
    for (long j = k; j <= k_hi; ++j) {
      const double predicted = std::pow(10.0, a - f.b * static_cast<double>(j) * o.bin);
      diff += std::abs(static_cast<double>(cumulative) - predicted);
      total += static_cast<double>(cumulative);
      cumulative -= r.bin_count[static_cast<std::size_t>(j - k_lo)];
    }
    residuals.emplace_back(k, 100.0 - 100.0 * diff / total);
  }
  for (double level : {o.gft_level, 90.0})
    for (const auto& [k, R] : residuals)
      if (R >= level) {
        r.gft_residual = R;
        return k;
      }
  r.mc_method = "gft (no fit reached 90%: maxc)";
  return k_maxc;
}

// Cao and Gao (2002), Woessner and Wiemer (2005): the lowest Mc where the mean b over the
// next mbs_window lies within one Shi-Bolt sigma of b(Mc); else k_maxc, and r.mc_method says so.
long mcBValueStability(std::span<const double> binned, const BValueOptions& o, BinRange range, long k_maxc,
                       BValueResult& r) {
  const long window = std::max(1L, std::lround(o.mbs_window / o.bin));
  for (long k = range.lo; k <= range.hi; ++k) {
    const Fit f = fitAbove(binned, k, o.bin, o.method);
    if (f.n < o.min_events || !std::isfinite(f.b)) break;
    double sum = 0.0;
    long used = 0;
    for (long j = k; j < k + window; ++j) {
      const Fit g = fitAbove(binned, j, o.bin, o.method);
      if (g.n < 2 || !std::isfinite(g.b)) break;
      sum += g.b;
      ++used;
    }
    if (used == window && std::abs(sum / static_cast<double>(window) - f.b) <= f.sigma) return k;
  }
  r.mc_method = "mbs (not stable: maxc)";
  return k_maxc;
}

// The bin index of Mc by o.mc_method: maximum curvature, fixed, gft or mbs.
long chooseMc(std::span<const double> binned, const BValueOptions& o, BinRange range, BValueResult& r) {
  const double mc_maxc = mcMaxCurvature(binned, o.bin, o.mc_correction);
  const long k_maxc = binIndex(mc_maxc, o.bin);
  if (o.mc_method == "fixed")
    // Clamped to just outside the FMD, so that a far Mc means no events rather than overflow.
    return binIndex(std::clamp(o.mc_fixed, r.bin_magnitude.front() - o.bin, r.bin_magnitude.back() + o.bin), o.bin);
  if (o.mc_method == "gft") return mcGoodnessOfFit(binned, o, range, k_maxc, r);
  if (o.mc_method == "mbs") return mcBValueStability(binned, o, range, k_maxc, r);
  if (o.mc_method != "maxc")
    throw InputError("b-value: unknown mc method '" + o.mc_method + "' (maxc, gft, mbs, fixed)");
  return k_maxc;
}

}  // namespace

BValueResult bValue(std::span<const double> magnitudes, const BValueOptions& o) {
  if (!(o.bin > 0.0)) throw InputError("b-value: bin must be > 0");
  if (o.method != "utsu" && o.method != "tinti_mulargia")
    throw InputError("b-value: unknown method '" + o.method + "' (utsu, tinti_mulargia)");
  const std::vector<double> binned = binnedMagnitudes(magnitudes, o.bin);
  BValueResult r;
  r.method = o.method;
  r.mc_method = o.mc_method;
  const BinRange range = frequencyMagnitude(binned, o.bin, r);
  const long k_mc = chooseMc(binned, o, range, r);

  const Fit f = fitAbove(binned, k_mc, o.bin, o.method);
  r.mc = static_cast<double>(k_mc) * o.bin;
  if (f.n < std::max(2L, o.min_events))
    throw InputError("b-value: " + std::to_string(f.n) + " events at or above Mc = " + number(r.mc) +
                     ", need at least " + std::to_string(std::max(2L, o.min_events)) + ": b is not estimable");
  if (!std::isfinite(f.b))
    throw InputError("b-value: all " + std::to_string(f.n) + " events at or above Mc = " + number(r.mc) +
                     " lie in one bin of width " + number(o.bin) + ": with no magnitude spread b is not estimable");
  r.b = f.b;
  r.n = f.n;
  r.mean = f.mean;
  r.sigma_b = f.sigma;
  r.sigma_b_aki = f.b / std::sqrt(static_cast<double>(f.n));
  r.a = std::log10(static_cast<double>(f.n)) + f.b * r.mc;
  return r;
}

}  // namespace crackle
