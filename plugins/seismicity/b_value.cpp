// b_value: Gutenberg-Richter b by maximum likelihood, Mc, Shi-Bolt and Aki sigmas, a-value.
#include "seismicity.hpp"

namespace crackle::seismicity {

std::string BValuePost::doc() {
  return "Gutenberg-Richter b-value by maximum likelihood (Aki-Utsu, or Tinti-Mulargia), magnitude of "
         "completeness by maximum curvature (+correction), goodness-of-fit, b-stability or a fixed value.";
}

ParamSpec BValuePost::validParams() {
  ParamSpec s(doc());
  const BValueOptions d;
  s.real("bin", d.bin, "", "magnitude bin width dM; magnitudes are rounded to it").above(0.0);
  s.choice("method", d.method, {"utsu", "tinti_mulargia"}, "estimator: Aki-Utsu (bin-corrected) or Tinti-Mulargia");
  s.choice("mc", d.mc_method, {"maxc", "gft", "mbs", "fixed"},
           "magnitude of completeness: maximum curvature, goodness-of-fit, b-value stability, or mc_value");
  s.real("mc_correction", d.mc_correction, "", "added to the MAXC estimate (0 as in the seed; often 0.2)");
  s.realOptional("mc_value", "", "Mc for mc: fixed");
  s.real("gft_level", d.gft_level, "", "gft: percent of the cumulative FMD the fit must explain").above(0).atMost(100);
  s.real("mbs_window", d.mbs_window, "", "mbs: magnitude span over which b must be stable").above(0.0);
  s.integer("min_events", d.min_events, "fewer events at or above Mc: no b-value").atLeast(2);
  s.gives(kBValueResult);
  return s;
}

nlohmann::json BValuePost::run(PostContext& ctx) {
  BValueOptions o;
  o.bin = p_.real("bin");
  o.method = p_.string("method");
  o.mc_method = p_.string("mc");
  o.mc_correction = p_.real("mc_correction");
  if (o.mc_method == "fixed") {
    if (!p_.has("mc_value")) throw InputError(p_.place("mc"), "mc: fixed needs mc_value");
    o.mc_fixed = p_.real("mc_value");
  }
  o.gft_level = p_.real("gft_level");
  o.mbs_window = p_.real("mbs_window");
  o.min_events = p_.integer("min_events");
  const BValueResult r = bValue(ctx.events.magnitude, o);
  return {{"b", r.b},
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
}

}  // namespace crackle::seismicity
