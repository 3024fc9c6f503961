// seismogram_figure: the run's geophone traces as a PNG, with the catalogue's event times.
#include <filesystem>
#include <fstream>

#include "waveform_location.hpp"

namespace crackle::geophones {

std::string SeismogramFigure::doc() {
  return "PNG of the run's geophone traces (results.h5 /series/geophones), one per receiver, each normalised to "
         "its peak, with the times of the population's events (raw or equivalent) marked.";
}

ParamSpec SeismogramFigure::validParams() {
  ParamSpec s(doc());
  s.choice("component", "y", {"x", "y", "magnitude"}, "velocity component drawn, or |v|");
  s.real("start", 0.0, "s", "draw from this time on (after a loading transient), each trace normalised over it")
      .atLeast(0.0);
  s.string("file", "", "PNG file name (default: <name>.png)");
  s.string("title", "", "figure title");
  return s;
}

nlohmann::json SeismogramFigure::run(PostContext& ctx) {
  if (ctx.state.run_dir.empty())
    throw InputError(ctx.place, "seismogram_figure needs a run folder with geophone traces");
  const std::string h5 = (std::filesystem::path(ctx.state.run_dir) / "results.h5").string();
  if (!std::filesystem::exists(h5)) throw InputError(Place{h5}, "no results.h5 in the run folder");
  const std::string png = p_.string("file").empty() ? ctx.name + ".png" : p_.string("file");
  const nlohmann::json data = {{"results", std::filesystem::absolute(h5).string()},
                               {"component", p_.string("component")},
                               {"start", p_.real("start")},
                               {"title", p_.string("title")},
                               {"event_times", ctx.events.time}};
  const std::string input = ctx.outPath(ctx.name + ".plot.json");
  std::ofstream(input) << data.dump();
  ctx.runScript("seismograms.py", {input, ctx.outPath(png)});
  return {{"file", png}};
}

}  // namespace crackle::geophones
