#pragma once
// Post-processing of a microseismic catalogue: a pipeline of post-processor plugins.
// (Owned by the microseismicity work; the entry point below is what `crackle run` and
// `crackle post` call.)
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace YAML {
class Node;
}

namespace crackle {

// Post-processes a finished run folder (its events.csv, summary.json, results) with the
// pipeline `pipeline` (a YAML sequence of {name, type, ...}; a null node means the default
// pipeline), written to `out_dir`. `file` names where the pipeline came from, for messages.
// Returns the `post` object of summary.json, and fills `clustered_count` when clustering ran.
nlohmann::json postProcessRun(const std::string& run_dir, const YAML::Node& pipeline,
                              const std::string& file, const std::string& out_dir,
                              long& clustered_count);

}  // namespace crackle
