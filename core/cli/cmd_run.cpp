#include <boost/program_options.hpp>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "crackle/checkpoint.hpp"
#include "crackle/runner.hpp"
#include "errors.hpp"
#include "limit_options.hpp"
#include "parse.hpp"

namespace po = boost::program_options;

namespace crackle::cli {

int cmdRun(int argc, char** argv) {
  return guarded([&] {
    std::string scene_file, out, restart;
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
        "stop as on SIGTERM at this step (rounded up to the energy check's interval), for tests");
    limit_options.addTo(opts, "a run");
    po::variables_map vm;
    if (!parseCommandLine(argc, argv, opts, scene_file, "crackle run", vm)) return 0;
    if (scene_file.empty()) throw InputError(Place{"crackle run"}, "no scene file given (crackle run SCENE.yaml)");
    if (ro.checkpoint_steps < 0 || ro.checkpoint_minutes < 0 || ro.stop_after_steps < 0)
      throw InputError(Place{"crackle run"},
                       "--checkpoint-steps, --checkpoint-minutes and --stop-after-steps take "
                       "a number >= 0");
    const SceneLimits& limits = limit_options.parsed();
    if (out.empty()) out = (std::filesystem::path("out") / std::filesystem::path(scene_file).stem()).string();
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
    OutputFolder folder(out, inputs, in_place);
    if (!restart.empty()) stageRestart(restart, folder.path());
    PluginLoader loader;
    auto scene = loadScene(scene_file, sets, folder.path(), loader, limits);  // every check, before the first step
    ro.out_dir = folder.path();
    ro.quiet = vm.count("quiet") > 0;
    ro.threads = threads;
    ro.fixed_threads = vm.count("fixed-threads") > 0;
    ro.restart = !restart.empty();
    nlohmann::json summary;
    try {
      summary = runScene(*scene, ro);
      scene.reset();  // the processes close their files
      folder.commit();
    } catch (const Interrupted& e) {
      scene.reset();
      folder.keep();
      std::cerr << "crackle: " << e.what() << "\ncrackle: continue with: crackle run " << scene_file << " --out " << out
                << " --restart " << folder.path() << " (and the same --set options)\n";
      return e.exitCode();
    } catch (const std::exception&) {
      folder.keep();  // what the run wrote, for a look
      std::cerr << "crackle: the run stopped: what it wrote is in " << folder.path()
                << (std::filesystem::exists(folder.target()) ? " (" + folder.target() + " is as it was)" : "") << "\n";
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
