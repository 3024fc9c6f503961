// d_value: correlation dimension from the correlation integral, 2-D or 3-D.
#include "seismicity.hpp"

namespace crackle::seismicity {

std::string DValuePost::doc() {
  return "Fractal correlation dimension D: slope of log C(r) against log r over an automatic or a given "
         "scaling range, in the catalogue's dimensions (2-D, or 3-D when z is known).";
}

ParamSpec DValuePost::validParams() {
  ParamSpec s(doc());
  const DValueOptions d;
  s.realOptional("r_min", "m", "smallest radius of the fit (default: automatic)").above(0.0);
  s.realOptional("r_max", "m", "largest radius of the fit (default: automatic)").above(0.0);
  s.integer("min_pairs", d.min_pairs, "automatic r_min: where this many pairs lie below").atLeast(1);
  s.real("c_max", d.c_max, "", "automatic r_max: the last radius with C(r) at most this").above(0.0).atMost(1.0);
  s.integer("radii", 60, "log-spaced radii of the correlation integral").atLeast(8);
  s.integer("max_points", 20000, "beyond this many events, a seeded random sample of them").atLeast(100);
  s.gives(kDValueResult);
  return s;
}

nlohmann::json DValuePost::run(PostContext& ctx) {
  const Catalog& c = ctx.events;
  const std::span<const double> z = c.dimensions == 3 ? std::span<const double>(c.z) : std::span<const double>();
  const CorrelationIntegral ci =
      correlationIntegral(c.x, c.y, z, static_cast<int>(p_.integer("radii")), p_.integer("max_points"));
  DValueOptions o;
  if (p_.has("r_min")) o.r_min = p_.real("r_min");
  if (p_.has("r_max")) o.r_max = p_.real("r_max");
  o.min_pairs = p_.integer("min_pairs");
  o.c_max = p_.real("c_max");
  const DValueResult r = dValue(ci, o);
  return {{"D", r.D},
          {"r_min", r.r_min},
          {"r_max", r.r_max},
          {"n_pairs", r.n_pairs},
          {"r2", r.r2},
          {"n_fit", r.n_fit},
          {"intercept", r.intercept},
          {"range", r.automatic ? "automatic" : "given"},
          {"dimensions", ci.dimensions},
          {"n_points", ci.n_points},
          {"curve", {{"r", ci.r}, {"C", ci.C}}}};
}

}  // namespace crackle::seismicity
