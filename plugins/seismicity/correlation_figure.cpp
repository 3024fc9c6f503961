// correlation_figure: the correlation integral with the fitted range and slope (PNG).
#include "seismicity.hpp"

namespace crackle::seismicity {

std::string CorrelationFigure::doc() {
  return "PNG of the correlation integral C(r) of an earlier d_value entry, with its fit range and slope D.";
}

ParamSpec CorrelationFigure::validParams() {
  ParamSpec s(doc());
  s.string("d_value", "d_value", "name of the d_value entry to draw")
      .readsResult({"curve", "dimensions", "n_points", "r_min", "r_max", "intercept", "D", "r2", "range"});
  s.string("file", "", "PNG file name (default: <name>.png)");
  s.string("title", "", "figure title");
  return s;
}

nlohmann::json CorrelationFigure::run(PostContext& ctx) {
  const nlohmann::json& d = earlierResult(ctx, p_, "d_value");
  const std::string png = p_.string("file").empty() ? ctx.name + ".png" : p_.string("file");
  const nlohmann::json data = {{"d", d}, {"title", p_.string("title")}};
  ctx.runScript("correlation.py", {writeFigureInput(ctx, ctx.name, data), ctx.outPath(png)});
  return {{"file", png}};
}

}  // namespace crackle::seismicity
