// What a post-processor may use: output paths and the plotting scripts.
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <sys/wait.h>

#include "crackle/post_processor.hpp"

namespace crackle {

PostProcessor::~PostProcessor() = default;

std::string shareDir() {
  return (std::filesystem::path(executableDir()) / ".." / "share" / "crackle").lexically_normal().string();
}

std::string PostContext::outPath(const std::string& file_name) const {
  return (std::filesystem::path(state.out_dir) / file_name).string();
}

namespace {
std::string shellQuoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q.append("'\\''");
    else
      q.push_back(c);
  }
  q.push_back('\'');
  return q;
}
}  // namespace

void PostContext::runScript(const std::string& script, const std::vector<std::string>& args) const {
  namespace fs = std::filesystem;
  const std::string where = "post." + name + ": figure: ";
  if (!fs::exists(state.python))
    throw std::runtime_error(where + "python interpreter '" + state.python +
                             "' not found (PNG figures need python3 with matplotlib)");
  const fs::path path = fs::path(state.share_dir) / script;
  if (!fs::exists(path)) throw std::runtime_error(where + "plotting script '" + path.string() + "' not found");
  std::string command = shellQuoted(state.python) + " " + shellQuoted(path.string());
  for (const std::string& a : args) {
    command.push_back(' ');
    command += shellQuoted(a);
  }
  const int status = std::system(command.c_str());
  if (status == -1) throw std::runtime_error(where + "cannot start '" + state.python + "'");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(where + script + " failed (exit status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                             "; exit 3 means matplotlib or numpy is missing); its message is above");
}

}  // namespace crackle
