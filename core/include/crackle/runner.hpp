#pragma once
// Runs a loaded scene to its end: time loop, field output, progress, summary.json, post.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "crackle/scene.hpp"

namespace crackle {

struct RunOptions {
  std::string out_dir;
  bool quiet = false;
  int threads = 0;  // 0: OpenMP's default
  // Keep the count chosen at the start; otherwise the run takes fewer threads while fewer step
  // faster (a core another process took: ThreadAdapter).
  bool fixed_threads = false;
  // Checkpoints (checkpoint.hpp): every this many steps and/or minutes of wall time (0: never);
  // always on SIGINT or SIGTERM, which then end the run (Interrupted).
  long checkpoint_steps = 0;
  double checkpoint_minutes = 0.0;
  long stop_after_steps = 0;  // > 0: stop as on SIGTERM at that step (tests, debugging)
  // out_dir holds a stopped run's files in out_dir/.restart (stageRestart): continue it.
  bool restart = false;
};

// Writes results.h5/.xdmf, events (through the scene's detectors), summary.json and the post
// results into options.out_dir. Returns the summary. Throws InstabilityError (exit 3), and
// std::runtime_error naming the file when one cannot be written (exit 1): a full disk is
// never taken for bad input, nor for success.
nlohmann::json runScene(Scene& scene, const RunOptions& options);

// The output folder policy of `run`, `post --out` and `sweep` (docs/geometry-and-output.md,
// "The output folder"). A command writes into OUT.partial, a fresh folder beside OUT, and
// commit() renames it to OUT once every file is written. An earlier OUT is replaced wholly, and
// only if a crackle command wrote it (it holds summary.json or sweep.csv) or it is empty: OUT
// holds one command's complete results, never two commands' files mixed, and a command that
// fails leaves OUT as it was.
class OutputFolder {
 public:
  // Refuses (InputError, exit 2) an OUT that is a file, a non-empty folder that no crackle
  // command wrote, the working folder or one above it, or one that holds a file of `inputs`
  // (the scene, the run folder or catalogue being read). Removes a stale OUT.partial that a
  // stopped command left; refuses one that a live crackle process is writing or that is not
  // crackle's. Creates OUT.partial (cannot: std::runtime_error naming it, exit 1).
  // With `resume`, the OUT.partial a stopped run left is kept, to be continued (a restart),
  // and kept too when the command fails; without one there is nothing to resume (InputError).
  explicit OutputFolder(const std::string& out, const std::vector<std::string>& inputs = {}, bool resume = false);
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  // Removes OUT.partial unless committed or kept.
  ~OutputFolder();
  const std::string& path() const { return staging_; }   // OUT.partial: where to write
  const std::string& target() const { return target_; }  // OUT
  // Leaves OUT.partial in place if the command fails (a run stopped after it started stepping
  // keeps what it wrote, for a look; the next command into OUT removes it).
  void keep() { keep_ = true; }
  // OUT.partial becomes OUT (an earlier OUT swapped out and removed). Throws
  // std::runtime_error naming the folders when it cannot (OUT.partial is then left in place).
  void commit();

 private:
  std::string target_, staging_;
  bool committed_ = false, keep_ = false;
};

// Writes `text` to `path` and checks every step (open, write, close): std::runtime_error
// "PATH: cannot write: REASON" when one fails.
void writeFileChecked(const std::string& path, const std::string& text);

// Bytes held by the model's registries (capacity), for `check` and the benchmark.
std::size_t modelBytes(const Model& m);

// The spin count (GOMP_SPINCOUNT) crackle runs with unless the environment sets a wait policy.
inline constexpr const char* kDefaultSpinCount = "1000";

// The OpenMP thread count for a run, and why, when it is not what was asked for.
struct ThreadChoice {
  int threads = 1;
  int most = 1;      // the count asked for, or every core: what the run may go back up to
  std::string note;  // empty: as asked (or every core, none busy)
};
// `requested` > 0: that many (at most the cores). 0: OMP_NUM_THREADS if set (at most the cores),
// otherwise the cores that other runnable processes leave free (at least one).
ThreadChoice chooseThreads(int requested);

// Sets the number of OpenMP threads (0: as chooseThreads(0)). Returns the number in use.
int setThreads(int n);

// The OpenMP wait policy in force, for the summary: "GOMP_SPINCOUNT=1000" and the like.
std::string openmpWaitPolicy();

}  // namespace crackle
