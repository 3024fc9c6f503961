// equivalent_events: one event per (fracture, segment), written to clustered_events.csv.
#include <cmath>

#include "seismicity.hpp"

namespace crackle::seismicity {

std::string EquivalentEventsPost::doc() {
  return "One equivalent event per temporal cluster of a fracture (seed section 4.1): first time and "
         "place, energy-weighted mechanism, summed energy and its magnitude, propagation speed.";
}

ParamSpec EquivalentEventsPost::validParams() {
  ParamSpec s(doc());
  s.string("file", "clustered_events.csv", "output file in the output folder");
  return s;
}

nlohmann::json EquivalentEventsPost::run(PostContext& ctx) {
  PostState& st = ctx.state;
  if (ctx.clustered) throw InputError(ctx.place, "equivalent_events works on raw events (events: raw)");
  if (st.fracture.empty()) throw InputError("equivalent_events needs a spatial_clustering entry before it");
  std::vector<long> fracture, segment;
  for (std::size_t row : ctx.rows) {
    fracture.push_back(st.fracture[row]);
    segment.push_back(st.segment.empty() ? 0 : st.segment[row]);  // no temporal step: one per fracture
  }
  EquivalentEvents eq = equivalentEvents(ctx.events, fracture, segment);
  writeClusteredCsv(ctx.outPath(p_.string("file")), eq);
  nlohmann::json speeds = nlohmann::json::array();
  for (std::size_t i = 0; i < eq.speed.size() && speeds.size() < 100; ++i)
    if (std::isfinite(eq.speed[i])) speeds.push_back(eq.speed[i]);
  const std::size_t n = eq.events.size();
  st.clustered = std::move(eq);
  return {{"events", n}, {"file", p_.string("file")}, {"speeds_m_s", speeds}};
}

}  // namespace crackle::seismicity
