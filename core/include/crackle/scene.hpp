#pragma once
// A scene file: validated as a whole (every error of the file reported together), then turned
// into a Simulation with the plugins it names.
#include <yaml-cpp/yaml.h>
#include <memory>
#include <string>
#include <vector>

#include "crackle/mesh_data.hpp"
#include "crackle/params.hpp"
#include "crackle/partition.hpp"
#include "crackle/plugin.hpp"
#include "crackle/simulation.hpp"
#include "crackle/whole_replica.hpp"

namespace crackle {

struct Scene {
  std::string file, dir, stem;
  YAML::Node root;
  Params time, output, guards;
  MeshData mesh;
  std::unique_ptr<Simulation> sim;
  RunContext ctx;
  double end_time = 0.0;
  long max_steps = 0;         // 0: until end_time
  double output_every = 0.0;  // 0: no field output
  std::vector<std::string> output_fields;
  double record_bytes = 0.0;  // the geophone records' memory to the end (estimate)
  Place record_place;         // the key of the costliest record (a monitor's `every`)
  double stable_dt = 0.0;
  std::string stable_who;
  bool user_dt = false;
  std::vector<std::string> plugin_libraries;
  // A run split across MPI ranks (docs/mpi.md): its ranks, and on rank 0 how the split cuts the
  // model (for the summary) and the whole model, whose mesh results.h5 is written over.
  const Communicator* comm = nullptr;
  PartitionStats partition;
  std::unique_ptr<Model> whole;
  // With a process that runsOnWholeModel(), every rank keeps the whole model, lent to it here.
  std::unique_ptr<WholeReplica> replica;
};

// Applies a `--set key.path=value` override (value parsed as YAML) to `root`, read from `file`.
// Only the path named changes (an anchor's other aliases keep their value); errors in the
// value are placed at the option (within a NotedPlaces scope). A path through a value, or an
// index past a list's end, is an InputError at the option.
void applyOverride(YAML::Node& root, const std::string& assignment, const std::string& file);

// What a scene may ask of the machine before it is refused (exit 2, with the estimate): the
// steps to its end (`--max-steps` raises the limit) and the memory of the model and the records
// it keeps (`--max-memory`; 0: half the machine's physical memory).
struct SceneLimits {
  static constexpr long kDefaultMaxSteps = 10'000'000;  // 75 times the longest committed scene
  long max_steps = kDefaultMaxSteps;
  double max_memory_bytes = 0.0;
  double max_disk_bytes = 0.0;  // 0: the space free where the run writes
};

// What a run will write, in bytes (upper bounds where the run decides): results.h5's field
// outputs and mesh, events.csv and /events if every crack element broke once, the geophone
// records (results.h5 and miniSEED).
struct DiskEstimate {
  double fields = 0.0, outputs = 0.0, per_output = 0.0;
  double events = 0.0, records = 0.0;
  double total() const { return fields + events + records; }
  // What the run writes whatever happens (the events' bound aside): what the limits refuse.
  double written() const { return fields + records; }
};
DiskEstimate estimateDisk(const Scene& scene);
// The bytes free to this user on the file system that holds `dir` (or its nearest existing
// parent; "" is the working folder); infinity when it cannot be asked.
double freeDiskBytes(const std::string& dir);
// Refuses (InputError at the key that costs the most) a run whose written() exceeds the limit:
// --max-disk, or the space free in `out_dir`. The events' bound is reported.
void checkRunDisk(const Scene& scene, const SceneLimits& limits, const std::string& out_dir);

// Half the machine's physical memory: the default memory limit.
double defaultMemoryLimit();
// A --max-memory value: a number of bytes with an optional unit (K, M, G, T or KiB ... TiB:
// powers of 1024; B). Anything else is an InputError at the option.
double parseMemorySize(const std::string& text, const std::string& option = "--max-memory");
// "1.5 GiB", "300 MiB", ...
std::string formatBytes(double bytes);
// The wall time of `steps` steps of the model on one core, at about 25 ns per element and step
// (docs/accuracy.md), and a duration as "12 s", "3.5 hours", "699 days", "2 years".
double estimatedWallSeconds(double steps, const Model& m);
std::string formatDuration(double seconds);

// Loads plugins (default places plus the scene's plugins.paths), validates every block,
// meshes the geometry and builds the simulation, with `out_dir` as the run's folder.
// Throws InputError with all of the file's diagnostics.
// How a run is split across MPI ranks (docs/mpi.md).
struct RankSplit {
  const Communicator* comm = nullptr;  // two ranks or more; null: not split
  bool metis = false;                  // METIS's split of the triangles' graph, not the curve's
};

// With split.comm, each rank builds its part of the model (partition.hpp); a process that does
// not run across ranks is refused at its block. Only rank 0 writes: the other ranks' processes
// get no output folder.
std::unique_ptr<Scene> loadScene(const std::string& file, const std::vector<std::string>& overrides,
                                 const std::string& out_dir, PluginLoader& loader, const SceneLimits& limits = {},
                                 const RankSplit& split = {});

// The core blocks' declarations, for validation and docs.
ParamSpec timeSpec();
ParamSpec outputSpec();
ParamSpec guardsSpec();
ParamSpec cracksSpec();

}  // namespace crackle
