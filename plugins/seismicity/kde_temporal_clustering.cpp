// kde_temporal_clustering: each fracture is divided at the local minima of the diffusion KDE
// of its failure times (or, with method: fixed, at gaps of at least `resolution`).
#include <map>

#include "seismicity.hpp"

namespace crackle::seismicity {

std::string KdeTemporalClustering::doc() {
  return "Divides each continuous fracture into sub-fractures at the local minima of the density "
         "of its failure times (diffusion KDE, Botev et al. 2010), or at gaps >= a fixed resolution.";
}

ParamSpec KdeTemporalClustering::validParams() {
  ParamSpec s(doc());
  s.choice("method", "kde", {"kde", "fixed"}, "kde: non-parametric bandwidth; fixed: a given time resolution");
  s.realOptional("resolution", "s", "fixed: breaks closer in time than this join one cluster").above(0.0);
  s.integer("grid_power", 14, "KDE grid of 2^k bins").atLeast(4).atMost(20);
  s.real("min_depth", 1e-6, "", "a minimum divides when below (1 - min_depth) times the peaks beside it")
      .atLeast(0.0)
      .below(1.0);
  return s;
}

nlohmann::json KdeTemporalClustering::run(PostContext& ctx) {
  PostState& st = ctx.state;
  if (ctx.clustered) throw InputError(ctx.place, "kde_temporal_clustering works on raw events (events: raw)");
  if (st.fracture.empty()) throw InputError("kde_temporal_clustering needs a spatial_clustering entry before it");
  TemporalOptions o;
  o.method = p_.string("method");
  if (o.method == "fixed") {
    if (!p_.has("resolution")) throw InputError(p_.where(), "method: fixed needs a resolution (s)");
    o.resolution = p_.real("resolution");
  }
  o.grid_power = static_cast<int>(p_.integer("grid_power"));
  o.min_depth = p_.real("min_depth");

  std::map<long, std::vector<std::size_t>> by_fracture;  // fracture -> raw rows
  for (std::size_t row : ctx.rows)
    if (st.fracture[row] >= 0) by_fracture[st.fracture[row]].push_back(row);
  st.segment.assign(st.raw.size(), -1);
  st.fracture_kde.clear();
  long next = 0, fallbacks = 0, largest = -1;
  std::size_t largest_size = 0;
  nlohmann::json bandwidths = nlohmann::json::array();
  for (const auto& [f, rows] : by_fracture) {
    std::vector<double> t;
    for (std::size_t r : rows) t.push_back(st.raw.time[r]);
    KdeResult kde;
    const std::vector<long> local = temporalClusters(t, o, &kde);
    long n_local = 0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      st.segment[rows[k]] = next + local[k];
      n_local = std::max(n_local, local[k] + 1);
    }
    next += n_local;
    fallbacks += kde.fallback;
    if (o.method == "kde") {
      if (rows.size() > largest_size) {
        largest_size = rows.size();
        largest = f;
      }
      if (bandwidths.size() < 100) bandwidths.push_back(kde.bandwidth);
      st.fracture_kde[f] = std::move(kde);
    }
  }
  nlohmann::json r = {{"fractures", by_fracture.size()}, {"segments", next}, {"method", o.method}};
  if (o.method == "kde") {
    r["kde_fallbacks"] = fallbacks;
    r["bandwidths_s"] = bandwidths;
    r["largest_fracture"] = largest;
  } else {
    r["resolution_s"] = o.resolution;
  }
  return r;
}

}  // namespace crackle::seismicity
