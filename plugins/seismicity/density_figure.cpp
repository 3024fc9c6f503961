// density_figure: density of failures against time with the dividing minima, and the fluid
// pressure when the run folder has fluid_pressure.csv (PNG; the seed's Fig. 3).
#include <algorithm>
#include <filesystem>

#include "seismicity.hpp"

namespace crackle::seismicity {

std::string DensityFigure::doc() {
  return "PNG of the density of failure times (diffusion KDE) of one fracture, or of the whole "
         "population, with its dividing minima and the fluid pressure when fluid_pressure.csv exists.";
}

ParamSpec DensityFigure::validParams() {
  ParamSpec s(doc());
  s.integer("fracture", -1, "fracture id (-1: the largest one clustered, else the whole population)");
  s.string("file", "", "PNG file name (default: <name>.png)");
  s.string("title", "", "figure title");
  s.integer("points", 2000, "density samples drawn").atLeast(10);
  return s;
}

nlohmann::json DensityFigure::run(PostContext& ctx) {
  const PostState& st = ctx.state;
  long fracture = p_.integer("fracture");
  if (fracture < 0 && !st.fracture_kde.empty()) {
    std::size_t best = 0;  // the fracture with the most events
    for (const auto& [f, k] : st.fracture_kde) {
      const auto n = static_cast<std::size_t>(std::count(st.fracture.begin(), st.fracture.end(), f));
      if (n > best) {
        best = n;
        fracture = f;
      }
    }
  }
  std::vector<double> times;
  std::vector<long> segment;
  KdeResult own;
  const KdeResult* kde = nullptr;
  if (fracture >= 0) {
    const auto it = st.fracture_kde.find(fracture);
    if (it == st.fracture_kde.end())
      throw InputError(p_.place("fracture"), "fracture " + std::to_string(fracture) +
                                                 " has no density (run "
                                                 "kde_temporal_clustering with method: kde first)");
    kde = &it->second;
    for (std::size_t i = 0; i < st.raw.size(); ++i)
      if (st.fracture[i] == fracture) {
        times.push_back(st.raw.time[i]);
        segment.push_back(st.segment[i]);
      }
  } else {
    times = ctx.events.time;
    own = diffusionKde(times);
    segment = splitAtMinima(own, times);
    kde = &own;
  }
  // The part of the grid around the data, thinned to at most `points` samples.
  const auto [t_lo, t_hi] = std::minmax_element(times.begin(), times.end());
  const double pad = 0.1 * (*t_hi - *t_lo);
  std::vector<double> t_grid, d_grid, minima;
  std::vector<std::size_t> inside;
  for (std::size_t j = 0; j < kde->centres.size(); ++j)
    if (kde->centres[j] >= *t_lo - pad && kde->centres[j] <= *t_hi + pad) inside.push_back(j);
  const std::size_t stride = std::max<std::size_t>(1, inside.size() / static_cast<std::size_t>(p_.integer("points")));
  for (std::size_t k = 0; k < inside.size(); k += stride) {
    t_grid.push_back(kde->centres[inside[k]]);
    d_grid.push_back(kde->density[inside[k]]);
  }
  for (std::size_t m : kde->minima)
    if (kde->centres[m] > *t_lo && kde->centres[m] < *t_hi) minima.push_back(kde->centres[m]);
  const std::string png = p_.string("file").empty() ? ctx.name + ".png" : p_.string("file");
  nlohmann::json data = {{"times", times},   {"segment", segment},          {"t", t_grid},         {"density", d_grid},
                         {"minima", minima}, {"title", p_.string("title")}, {"fracture", fracture}};
  const auto pressure = std::filesystem::path(st.run_dir) / "fluid_pressure.csv";
  if (!st.run_dir.empty() && std::filesystem::exists(pressure)) data["pressure_csv"] = pressure.string();
  ctx.runScript("density.py", {writeFigureInput(ctx, ctx.name, data), ctx.outPath(png)});
  const std::size_t listed = std::min<std::size_t>(minima.size(), 50);
  return {{"file", png},
          {"fracture", fracture},
          {"n_minima", minima.size()},
          {"minima_s", std::vector<double>(minima.begin(), minima.begin() + static_cast<long>(listed))},
          {"bandwidth_s", kde->bandwidth}};
}

}  // namespace crackle::seismicity
