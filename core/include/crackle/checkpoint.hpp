#pragma once
// checkpoint.h5: everything a run needs to continue bit for bit (docs/geometry-and-output.md,
// "Checkpoint and restart"): the kernel's state (nodes' u and v, time, step, dt, the crack
// elements' state, the time series), the runner's output schedule, and each plugin object's
// own state (Object::saveState), with what identifies the scene (its resolved YAML, the mesh,
// the plugin objects) so that a restart with another scene is refused.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "crackle/checksum.hpp"
#include "crackle/energy_balance.hpp"
#include "crackle/scene.hpp"

namespace crackle {

inline constexpr const char* kCheckpointName = "checkpoint.h5";
// A rank's checkpoint in the run folder: kCheckpointName (rank 0, or a run not split), and
// checkpoint.rank<k>.h5 for rank k of a split run (docs/mpi.md), each of its own part.
std::string checkpointName(const Scene& scene);

// What the runner itself carries from step to step.
struct RunnerState {
  double next_output = 0.0;   // simulated time of the next field output
  double last_output = -1.0;  // time of the last regular field output (-1: none)
  long outputs = 0;           // field outputs written so far
  long steps = 0;  // the steps planned to the end (Scene::max_steps; it grows when the automatic step shrinks)
};

// Writes DIR/checkpoint.h5 (through DIR/checkpoint.h5.tmp, renamed over the old one: a
// checkpoint is never half written), its header of checksums last. Throws std::runtime_error
// naming the file (exit 1).
void writeCheckpoint(const std::string& dir, const Scene& scene, const RunnerState& runner,
                     const EnergyBalance& energy);

// Refuses (InputError, exit 2) a checkpoint of another scene, naming what differs: the first
// key of the resolved scene whose value differs, the mesh's sizes or a node's position, or a
// plugin object; first verifyCheckpoint (its contents, files and build). Call after loadScene()
// (setup has run), before anything else changes.
void checkCheckpointScene(const std::string& file, const Scene& scene);

// Reads the state into the scene's model and plugin objects. Throws std::runtime_error naming
// the file and group for a damaged or foreign file.
RunnerState readCheckpoint(const std::string& file, Scene& scene);
// What the runner builds on the restored state: the energy balance's state, and the model's
// time series (the balance's own among them). Call after the EnergyBalance is made.
void readCheckpointBalance(const std::string& file, Scene& scene, EnergyBalance& energy);

// The restart's files (docs/geometry-and-output.md): before the scene is loaded (its plugins
// open their files in setup), the stopped run's files go to RUN_DIR/.restart: moved there when
// `source` is RUN_DIR itself (the OUT.partial a stopped run kept), copied from `source`
// otherwise. An earlier restart's RUN_DIR/.restart that was itself stopped is kept as it is.
void stageRestart(const std::string& source, const std::string& run_dir);
// Refuses (InputError) a --restart folder that holds no checkpoint.h5, or whose checkpoint fails
// verifyCheckpoint, before anything is written.
void requireCheckpoint(const std::string& source);
// Refuses (InputError, exit 2, naming the file) what is not a checkpoint that crackle wrote as
// it is, checking the header in its HDF5 user block before HDF5 reads anything: an empty file,
// one that is not HDF5 or has no crackle header, a truncated one (shorter than the header's
// length), one of another format, one whose datasets' bytes or HDF5 structure differ from the
// header's checksums (naming the first dataset that differs); then, with HDF5, one whose files
// appended to (events.csv, fluid_pressure.csv, ...) in `files_dir` are missing, shorter or
// changed in what they held at the checkpoint, and one that another crackle build wrote (a run
// continues bit for bit only on its own build). Changes nothing.
void verifyCheckpoint(const std::string& file, const std::string& files_dir);
// After the scene is loaded: the staged files replace what setup wrote.
void unstageRestart(const std::string& run_dir);

// A run ended early by SIGINT or SIGTERM (or --stop-after-steps) after writing its checkpoint,
// its last frame and summary.json: exit status 128 + signal (130, 143).
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& message) : std::runtime_error(message), signal_(signal) {}
  int signal() const { return signal_; }
  int exitCode() const { return 128 + signal_; }

 private:
  int signal_;
};

}  // namespace crackle
