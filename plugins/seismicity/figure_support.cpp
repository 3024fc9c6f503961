// Helpers shared by the post-processor types.
#include <fstream>

#include "seismicity.hpp"

namespace crackle::seismicity {

const nlohmann::json& earlierResult(const PostContext& ctx, const Params& p, const std::string& key) {
  const std::string& wanted = p.string(key);
  const auto it = ctx.state.results.find(wanted);
  if (it == ctx.state.results.end())
    throw InputError(p.place(key), "post." + ctx.name + ": no earlier pipeline entry named '" + wanted + "'");
  if (it->contains("error"))
    throw InputError(p.place(key), "post." + ctx.name + ": entry '" + wanted + "' has no result (" +
                                       (*it)["error"].get<std::string>() + ")");
  return *it;
}

std::string writeFigureInput(const PostContext& ctx, const std::string& stem, const nlohmann::json& data) {
  const std::string path = ctx.outPath(stem + ".plot.json");
  std::ofstream out(path);
  out << data.dump();
  if (!out) throw std::runtime_error(path + ": cannot write");
  return path;
}

}  // namespace crackle::seismicity
