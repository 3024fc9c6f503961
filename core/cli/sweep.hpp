#pragma once
// crackle sweep's pieces shared by the local sweep (cmd_sweep.cpp) and the batch one, whose
// variants a scheduler runs (sweep_batch.cpp): the sweep file, its variants, sweep.csv.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "crackle/error.hpp"
#include "crackle/plugin.hpp"
#include "crackle/scene.hpp"
#include "limit_options.hpp"

namespace crackle::cli::sweep {

struct SweepParameter {
  std::string key;                  // dotted path into the scene
  std::vector<std::string> values;  // YAML text of each value, as --set takes it
  Place place;                      // of the key in the sweep file
};

struct SweepFile {
  std::string file, scene;
  bool zip = false;
  std::vector<SweepParameter> parameters;
};

// Each variant's values (one per parameter), its --set options and its label.
struct Variants {
  std::vector<std::vector<std::string>> values, sets;
  std::vector<std::string> labels;
};

// One row of sweep.csv: a variant's values, its status ("ok", "unstable: ...", "failed: ...",
// "missing: ...") and its summary.json.
struct Row {
  std::vector<std::string> values;
  std::string status = "ok";
  nlohmann::json summary;
};

// The command line of crackle sweep.
struct SweepOptions {
  std::string sweep_file, out;
  int threads = 0;
  LimitOptions limit_options;
  long max_variants = 1000;
  bool quiet = false;
  std::string emit;     // "slurm" or "list": write the variants' commands instead of running them
  std::string collect;  // a folder of emitted variants to gather into sweep.csv
};

SweepFile readSweep(const std::string& file, long max_variants);
void refuseTooManyVariants(const SweepFile& S, long max_variants, const SceneLimits& limits, PluginLoader& loader);
Variants describeVariants(const SweepFile& S);
// Every variant checked as `crackle check` would, and what they write together against the
// free disk, before anything is written.
void checkVariants(const SweepFile& S, const Variants& V, const SweepOptions& o, PluginLoader& loader,
                   const SceneLimits& limits);
// Written after each variant, so that a sweep stopped half way keeps what it ran.
void writeCsv(const std::string& path, const SweepFile& S, const std::vector<Row>& rows);
// The figure is a convenience: a missing python or matplotlib is reported, not fatal.
void plot(const std::string& csv, const std::string& png, const std::string& shown_png, bool quiet);

// The batch sweep (sweep_batch.cpp): `--emit slurm|list` writes OUT/commands.txt (one
// `crackle run` per variant), OUT/sweep.json (what --collect needs) and, for slurm, a job-array
// script OUT/sweep.slurm; `--collect DIR` gathers the finished variants into DIR/sweep.csv and
// sweep.png, naming those missing or failed (exit 1 then).
int emitSweep(const SweepFile& S, const Variants& V, const SweepOptions& o);
int collectSweep(const std::string& dir, bool quiet);

}  // namespace crackle::cli::sweep
