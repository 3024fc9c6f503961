// fracture_map_figure: events as circles sized by energy over the maximum principal stress
// of the last output in results.h5, when the run folder has one (PNG; the seed's Figs. 5, 7),
// drawn by scripts/fracture_drawing.py as `crackle view` draws.
#include <cmath>
#include <filesystem>

#include "seismicity.hpp"

namespace crackle::seismicity {

std::string FractureMapFigure::doc() {
  return "PNG map of the events as circles sized by energy over the maximum principal stress (sigma_1) "
         "on the deformed mesh of the last output in results.h5 when present, with the broken crack "
         "elements as lines coloured by mode and the wet network and borehole when there is fluid "
         "(the drawing of `crackle view`).";
}

ParamSpec FractureMapFigure::validParams() {
  ParamSpec s(doc());
  s.realOptional("m_min", "", "draw only events of at least this magnitude");
  s.string("field", "sigma_1", "triangle field of results.h5 drawn beneath");
  s.string("file", "", "PNG file name (default: <name>.png)");
  s.string("title", "", "figure title");
  return s;
}

nlohmann::json FractureMapFigure::run(PostContext& ctx) {
  const Catalog& c = ctx.events;
  const double m_min = p_.has("m_min") ? p_.real("m_min") : -INFINITY;
  nlohmann::json x = nlohmann::json::array(), y = x, energy = x, fracture = x;
  long drawn = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!(c.magnitude[i] >= m_min)) continue;
    x.push_back(c.x[i]);
    y.push_back(c.y[i]);
    energy.push_back(c.energy[i]);
    fracture.push_back(c.fracture_id[i]);
    ++drawn;
  }
  const std::string png = p_.string("file").empty() ? ctx.name + ".png" : p_.string("file");
  nlohmann::json data = {{"x", x},
                         {"y", y},
                         {"energy", energy},
                         {"fracture", fracture},
                         {"field", p_.string("field")},
                         {"title", p_.string("title")}};
  const auto h5 = std::filesystem::path(ctx.state.run_dir) / "results.h5";
  if (!ctx.state.run_dir.empty() && std::filesystem::exists(h5)) data["results_h5"] = h5.string();
  ctx.runScript("fracture_map.py", {writeFigureInput(ctx, ctx.name, data), ctx.outPath(png)});
  return {{"file", png}, {"events_drawn", drawn}, {"background", data.contains("results_h5")}};
}

}  // namespace crackle::seismicity
