// b_value: Gutenberg-Richter b by maximum likelihood, Mc, Shi-Bolt and Aki sigmas, a-value.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>

#include "seismicity.hpp"

namespace crackle::seismicity {

namespace {

// b-positive (van der Elst 2021, JGR 126, e2020JB021027): b from the differences of consecutive
// magnitudes in time that are at least dM_c. Above any completeness, the differences of a
// Gutenberg-Richter catalogue have the exponential tail of the magnitudes themselves, and an
// incompleteness that drops small events (after large ones, or below an unknown Mc) does not
// bias it. Maximum likelihood on the tail: b+ = log10(e) / (mean(dM) - dM_c), sigma b+ / sqrt(n).
// crackle's magnitudes are continuous (not binned), so no bin correction.
struct BPositive {
  double b = 0, sigma_b = 0;
  long differences = 0;
};

BPositive bPositive(const Catalog& c, double dmc, long min_n, const Place& where) {
  std::vector<std::size_t> order(c.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return c.time[a] < c.time[b]; });
  double sum = 0.0;
  long n = 0;
  for (std::size_t k = 1; k < order.size(); ++k)
    if (const double dm = c.magnitude[order[k]] - c.magnitude[order[k - 1]]; dm >= dmc) {
      sum += dm;
      ++n;
    }
  if (n < min_n) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "b_value (method: b_positive): %ld consecutive differences of at least %g among %zu events, fewer "
                  "than min_events (%ld)",
                  n, dmc, c.size(), min_n);
    throw InputError(where, text);
  }
  BPositive r;
  r.differences = n;
  r.b = std::numbers::log10e / (sum / static_cast<double>(n) - dmc);
  r.sigma_b = r.b / std::sqrt(static_cast<double>(n));
  return r;
}

}  // namespace

std::string BValuePost::doc() {
  return "Gutenberg-Richter b-value by maximum likelihood (Aki-Utsu, Tinti-Mulargia, or b-positive from the "
         "differences "
         "of consecutive magnitudes), magnitude of completeness by maximum curvature (+correction), goodness-of-fit, "
         "b-stability or a fixed value.";
}

ParamSpec BValuePost::validParams() {
  ParamSpec s(doc());
  const BValueOptions d;
  s.real("bin", d.bin, "", "magnitude bin width dM; magnitudes are rounded to it").above(0.0);
  s.choice("method", d.method, {"utsu", "tinti_mulargia", "b_positive"},
           "estimator: Aki-Utsu (bin-corrected), Tinti-Mulargia, or b-positive (van der Elst 2021: insensitive to Mc; "
           "Mc and the FMD are still reported, and a is drawn through the count at Mc)");
  s.real("min_difference", 0.2, "", "b_positive: dM_c, the smallest difference of consecutive magnitudes kept")
      .above(0.0);
  s.choice("mc", d.mc_method, {"maxc", "gft", "mbs", "fixed"},
           "magnitude of completeness: maximum curvature, goodness-of-fit, b-value stability, or mc_value");
  s.real("mc_correction", d.mc_correction, "", "added to the MAXC estimate (0 as in the seed; often 0.2)");
  s.realOptional("mc_value", "", "Mc for mc: fixed");
  s.real("gft_level", d.gft_level, "", "gft: percent of the cumulative FMD the fit must explain").above(0).atMost(100);
  s.real("mbs_window", d.mbs_window, "", "mbs: magnitude span over which b must be stable").above(0.0);
  s.integer("min_events", d.min_events, "fewer events at or above Mc (b_positive: fewer differences): no b-value")
      .atLeast(2);
  s.gives(kBValueResult);
  return s;
}

nlohmann::json BValuePost::run(PostContext& ctx) {
  BValueOptions o;
  o.bin = p_.real("bin");
  const bool positive = p_.string("method") == "b_positive";
  o.method = positive ? "utsu" : p_.string("method");  // b-positive still reports the FMD and its Mc
  o.mc_method = p_.string("mc");
  o.mc_correction = p_.real("mc_correction");
  if (o.mc_method == "fixed") {
    if (!p_.has("mc_value")) throw InputError(p_.place("mc"), "mc: fixed needs mc_value");
    o.mc_fixed = p_.real("mc_value");
  }
  o.gft_level = p_.real("gft_level");
  o.mbs_window = p_.real("mbs_window");
  o.min_events = p_.integer("min_events");
  BValueResult r = bValue(ctx.events.magnitude, o);
  nlohmann::json extra = nlohmann::json::object();
  if (positive) {
    const BPositive bp = bPositive(ctx.events, p_.real("min_difference"), o.min_events, p_.place("method"));
    r.b = bp.b;
    r.sigma_b = r.sigma_b_aki = bp.sigma_b;
    r.a = std::log10(static_cast<double>(r.n)) + r.b * r.mc;  // the line through the count at Mc
    r.method = "b_positive";
    extra = {{"differences", bp.differences}, {"min_difference", p_.real("min_difference")}};
  }
  nlohmann::json out = {{"b", r.b},
                        {"sigma_b", r.sigma_b},
                        {"sigma_b_aki", r.sigma_b_aki},
                        {"mc", r.mc},
                        {"a", r.a},
                        {"n", r.n},
                        {"mean_magnitude", r.mean},
                        {"bin", o.bin},
                        {"method", r.method},
                        {"mc_method", r.mc_method},
                        {"fmd", {{"magnitude", r.bin_magnitude}, {"count", r.bin_count}}}};
  out.update(extra);
  return out;
}

}  // namespace crackle::seismicity
