#include <boost/program_options.hpp>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "crackle/checkpoint.hpp"
#include "crackle/mpi_ranks.hpp"
#include "crackle/runner.hpp"
#include "errors.hpp"
#include "limit_options.hpp"
#include "parse.hpp"

namespace po = boost::program_options;

namespace crackle::cli {

namespace {

// A split run's failure on one rank (docs/mpi.md): the others may wait for it in a collective
// call, so after its message every rank's process ends with the failure's exit status.
[[noreturn]] void abortRanks(const Communicator& comm, int status) {
  std::cerr.flush();
  comm.abort(status);
  std::_Exit(status);  // abort() does not return; the compiler cannot see that through the virtual call
}

// A split run's rank other than 0: its part of the scene, in the run folder rank 0 made (its
// checkpoints go there; rank 0 writes every other file).
int runOtherRank(const std::string& scene_file, const std::vector<std::string>& sets, const SceneLimits& limits,
                 bool metis, RunOptions ro, const Communicator& comm) {
  if (comm.any(false)) return 2;  // rank 0 could not make the output folder: it says why
  comm.broadcast(ro.out_dir, 0);
  ro.quiet = true;  // rank 0 tells the run's progress and notes
  PluginLoader loader;
  std::unique_ptr<Scene> scene;
  try {
    scene = loadScene(scene_file, sets, "", loader, limits, {&comm, metis});
  } catch (const InputError&) {
    // The same input fails the same way on every rank, and rank 0 says why; what a rank refused
    // of its own part (its memory) it has said itself.
    return 2;
  }
  try {
    runScene(*scene, ro);
  } catch (const Interrupted& e) {
    return e.exitCode();  // every rank stopped at the same step, each after writing its checkpoint
  } catch (const InputError&) {
    return 2;  // its checkpoint refused, said by agreeAcrossRanks; every rank has agreed to stop
  } catch (const std::exception& e) {
    const bool unstable = dynamic_cast<const InstabilityError*>(&e) != nullptr;
    std::cerr << "crackle: rank " << comm.rank() << ": error: " << (unstable ? "numerically unstable: " : "")
              << e.what() << "\n";
    abortRanks(comm, unstable ? 3 : 1);
  }
  return 0;
}

}  // namespace

int cmdRun(int argc, char** argv) {
  // MPI for the command's life when an MPI launcher started it (mpirun -np N crackle run ...):
  // each rank runs its part of the scene, rank 0 writes (docs/mpi.md).
  const MpiRanks ranks;
  const Communicator* comm = ranks.comm();
  if (launchedByMpi() && !builtWithMpi())
    std::cerr << "crackle: warning: started by an MPI launcher, but this crackle was built without MPI "
                 "(-DCRACKLE_MPI=ON): every rank runs the whole scene\n";
  return guarded([&] {
    std::string scene_file, out, restart, partition = "curve";
    std::vector<std::string> sets;
    int threads = 0;
    RunOptions ro;
    LimitOptions limit_options;
    ro.checkpoint_minutes = 30.0;
    po::options_description opts("crackle run SCENE.yaml [options]");
    opts.add_options()("help,h", "this help")("out,o", po::value(&out), "output folder (default out/<scene stem>)")(
        "set", po::value(&sets)->composing(), "override a key by its dotted path: --set fluid.rate=2e-4")(
        "threads,t", po::value(&threads),
        "OpenMP threads at most (default: all cores; the cores other processes leave free at the start); fewer while "
        "fewer step faster")("fixed-threads", "keep the thread count chosen at the start")("quiet,q",
                                                                                           "no progress output")(
        "restart", po::value(&restart),
        "continue the stopped run in this folder (its checkpoint.h5), with the same scene and --set options; "
        "usually OUT.partial, which it then continues in place")(
        "checkpoint-steps", po::value(&ro.checkpoint_steps), "write checkpoint.h5 every this many steps (0: never)")(
        "checkpoint-minutes", po::value(&ro.checkpoint_minutes),
        "write checkpoint.h5 every this many minutes of wall time (default 30; 0: never)")(
        "stop-after-steps", po::value(&ro.stop_after_steps),
        "stop as on SIGTERM at this step (rounded up to the energy check's interval), for tests")(
        "partition", po::value(&partition),
        "under mpirun: how the triangles go to the ranks, 'curve' (runs along the space-filling curve, the "
        "default) or 'metis' (METIS's split of their graph: fewer ghosts at many ranks; docs/mpi.md)");
    limit_options.addTo(opts, "a run");
    po::variables_map vm;
    if (!parseCommandLine(argc, argv, opts, scene_file, "crackle run", vm)) return 0;
    if (scene_file.empty()) throw InputError(Place{"crackle run"}, "no scene file given (crackle run SCENE.yaml)");
    if (ro.checkpoint_steps < 0 || ro.checkpoint_minutes < 0 || ro.stop_after_steps < 0)
      throw InputError(Place{"crackle run"},
                       "--checkpoint-steps, --checkpoint-minutes and --stop-after-steps take "
                       "a number >= 0");
    const SceneLimits& limits = limit_options.parsed();
    if (partition != "curve" && partition != "metis")
      throw InputError(Place{"--partition"}, "'" + partition + "' is not a split: 'curve' or 'metis'");
    const bool metis = partition == "metis";
    ro.quiet = vm.count("quiet") > 0;
    ro.threads = threads;
    ro.fixed_threads = vm.count("fixed-threads") > 0 || comm != nullptr;  // ranks step in lockstep: no probing
    ro.restart = !restart.empty();
    if (comm && comm->rank() != 0) return runOtherRank(scene_file, sets, limits, metis, ro, *comm);
    if (out.empty()) out = (std::filesystem::path("out") / std::filesystem::path(scene_file).stem()).string();
    // A split run's other ranks wait to hear whether rank 0 has its folder (and the stopped run's
    // files in it) before they begin.
    std::optional<OutputFolder> made;
    try {
      if (!restart.empty() && !std::filesystem::is_directory(restart))
        throw InputError(Place{restart},
                         "--restart: not a folder (give the stopped run's folder, e.g. " + out + ".partial)");
      if (!restart.empty()) requireCheckpoint(restart);  // before OUT.partial is touched
      // The run writes into OUT.partial and replaces OUT with it at the end: a run that fails
      // leaves an earlier OUT as it was (docs/geometry-and-output.md, "The output folder"). A
      // restart of OUT.partial itself continues it in place.
      std::error_code ec;
      const bool in_place = !restart.empty() && std::filesystem::equivalent(restart, out + ".partial", ec);
      std::vector<std::string> inputs{scene_file};
      if (!restart.empty() && !in_place) inputs.push_back(restart);
      made.emplace(out, inputs, in_place);
      if (!restart.empty()) stageRestart(restart, made->path());
    } catch (...) {
      if (comm) comm->any(true);
      throw;
    }
    OutputFolder& folder = *made;
    ro.out_dir = folder.path();
    if (comm) {
      comm->any(false);
      comm->broadcast(ro.out_dir, 0);
    }
    PluginLoader loader;
    auto scene = loadScene(scene_file, sets, folder.path(), loader, limits,
                           {comm, metis});  // every check, before the first step
    nlohmann::json summary;
    try {
      summary = runScene(*scene, ro);
      scene.reset();  // the processes close their files
      folder.commit();
    } catch (const Interrupted& e) {
      scene.reset();
      folder.keep();
      const std::string launcher = comm ? "mpirun -np " + std::to_string(comm->size()) + " " : "";
      std::cerr << "crackle: " << e.what() << "\ncrackle: continue with: " << launcher << "crackle run " << scene_file
                << " --out " << out << " --restart " << folder.path() << " (and the same --set options)\n";
      return e.exitCode();
    } catch (const InputError&) {
      folder.keep();  // a refused restart: every rank refuses together (runScene), none waits
      throw;
    } catch (const std::exception& e) {
      folder.keep();  // what the run wrote, for a look
      std::cerr << "crackle: the run stopped: what it wrote is in " << folder.path()
                << (std::filesystem::exists(folder.target()) ? " (" + folder.target() + " is as it was)" : "") << "\n";
      if (comm) {
        const bool unstable = dynamic_cast<const InstabilityError*>(&e) != nullptr;
        std::cerr << "crackle: error: " << (unstable ? "numerically unstable: " : "") << e.what() << "\n";
        abortRanks(*comm, unstable ? 3 : 1);
      }
      throw;
    }
    if (!ro.quiet)
      std::cout << "wrote " << out << "/summary.json: " << summary["steps"] << " steps, "
                << summary["counts"]["triangles"] << " triangles, " << summary["counts"]["broken_crack_elements"]
                << " broken crack elements, " << summary["wall_time_s"].get<double>() << " s\n";
    return summary.contains("post") ? reportFailedPost(summary["post"], out) : 0;
  });
}

}  // namespace crackle::cli
