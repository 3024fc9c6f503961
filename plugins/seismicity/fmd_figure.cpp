// fmd_figure: frequency-magnitude distribution with the fitted GR line and Mc (PNG).
#include "seismicity.hpp"

namespace crackle::seismicity {

std::string FmdFigure::doc() {
  return "PNG of the frequency-magnitude distribution, non-cumulative and cumulative, with the fitted "
         "Gutenberg-Richter line and Mc of an earlier b_value entry.";
}

ParamSpec FmdFigure::validParams() {
  ParamSpec s(doc());
  s.string("b_value", "b_value", "name of the b_value entry to draw")
      .readsResult({"fmd", "mc", "a", "b", "sigma_b", "method", "mc_method", "bin", "n"});
  s.string("file", "", "PNG file name (default: <name>.png)");
  s.string("title", "", "figure title");
  return s;
}

nlohmann::json FmdFigure::run(PostContext& ctx) {
  const nlohmann::json& b = earlierResult(ctx, p_, "b_value");
  const std::string png = p_.string("file").empty() ? ctx.name + ".png" : p_.string("file");
  const nlohmann::json data = {{"b", b}, {"title", p_.string("title")}};
  ctx.runScript("fmd.py", {writeFigureInput(ctx, ctx.name, data), ctx.outPath(png)});
  return {{"file", png}};
}

}  // namespace crackle::seismicity
