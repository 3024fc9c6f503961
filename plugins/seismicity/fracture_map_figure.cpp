// fracture_map_figure: events as circles sized by energy over the maximum principal stress
// of the last output in results.h5, when the run folder has one (PNG; the seed's Figs. 5, 7),
// drawn by scripts/fracture_drawing.py as `crackle view` draws.
#include <cmath>
#include <filesystem>
#include <fstream>

#include "seismicity.hpp"

namespace crackle::seismicity {

std::string FractureMapFigure::doc() {
  return "PNG map of the events as circles sized by energy over the maximum principal stress (sigma_1) "
         "on the deformed mesh of the last output in results.h5 when present, its colour scale clipped to "
         "the field's 1st and 99th percentiles, with the bedding planes and pre-existing fractures as thin "
         "grey traces (output field `interface`), the broken crack elements as lines coloured by mode "
         "(field `mode`) and the wet network and borehole when there is fluid (the drawing of `crackle "
         "view`). Its result gives the axes' place in the picture and the colour range (`layout`).";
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
  // The figure's layout (the axes in pixels, the data limits, the clipped colour range) into the
  // result, for a reader of summary.json and for the tests that look at the picture.
  const std::string layout = ctx.outPath(ctx.name + ".layout.json");
  data["layout"] = layout;
  ctx.runScript("fracture_map.py", {writeFigureInput(ctx, ctx.name, data), ctx.outPath(png)});
  nlohmann::json result = {{"file", png}, {"events_drawn", drawn}, {"background", data.contains("results_h5")}};
  std::ifstream in(layout);
  const nlohmann::json drawn_layout = nlohmann::json::parse(in, nullptr, false);
  in.close();
  std::filesystem::remove(layout);
  if (drawn_layout.is_object()) result["layout"] = drawn_layout;
  return result;
}

}  // namespace crackle::seismicity
