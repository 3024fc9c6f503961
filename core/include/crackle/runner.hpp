#pragma once
// Runs a loaded scene to its end: time loop, field output, progress, summary.json, post.
#include <nlohmann/json.hpp>
#include <string>

#include "crackle/scene.hpp"

namespace crackle {

struct RunOptions {
  std::string out_dir;
  bool quiet = false;
  int threads = 0;  // 0: OpenMP's default
};

// Writes results.h5/.xdmf, events (through the scene's detectors), summary.json and the post
// results into options.out_dir. Returns the summary. Throws InstabilityError (exit 3).
nlohmann::json runScene(Scene& scene, const RunOptions& options);

// Bytes held by the model's registries (capacity), for `check` and the benchmark.
std::size_t modelBytes(const Model& m);

// Sets the number of OpenMP threads (0: leave the default). Returns the number in use.
int setThreads(int n);

}  // namespace crackle
