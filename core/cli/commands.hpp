#pragma once
// Sub-commands of the `crackle` executable. Each returns the process exit status
// (0 ok, 2 bad input, 3 unstable, 1 other) and prints its own --help.
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace crackle::cli {
int cmdRun(int argc, char** argv);
int cmdCheck(int argc, char** argv);
int cmdPlugins(int argc, char** argv);
int cmdPost(int argc, char** argv);
int cmdBench(int argc, char** argv);
int cmdSweep(int argc, char** argv);
int cmdView(int argc, char** argv);
// summary.json's `post`: the entries that failed (`failed: true`, their error beside it) named
// on stderr, with where the others' results are; the exit status, 1 when one failed, else 0.
int reportFailedPost(const nlohmann::json& post, const std::string& out_dir);
}  // namespace crackle::cli
