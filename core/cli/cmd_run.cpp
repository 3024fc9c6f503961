#include <boost/program_options.hpp>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "crackle/runner.hpp"
#include "errors.hpp"
#include "parse.hpp"

namespace po = boost::program_options;

namespace crackle::cli {

int cmdRun(int argc, char** argv) {
  return guarded([&] {
    std::string scene_file, out;
    std::vector<std::string> sets;
    int threads = 0;
    po::options_description opts("crackle run SCENE.yaml [options]");
    opts.add_options()("help,h", "this help")("out,o", po::value(&out), "output folder (default out/<scene stem>)")(
        "set", po::value(&sets)->composing(), "override a key by its dotted path: --set fluid.rate=2e-4")(
        "threads,t", po::value(&threads), "OpenMP threads (default: all cores)")("quiet,q", "no progress output");
    po::variables_map vm;
    if (!parseCommandLine(argc, argv, opts, scene_file, "crackle run", vm)) return 0;
    if (scene_file.empty()) throw InputError(Place{"crackle run"}, "no scene file given (crackle run SCENE.yaml)");
    if (out.empty()) out = (std::filesystem::path("out") / std::filesystem::path(scene_file).stem()).string();
    // The run writes into OUT.partial and replaces OUT with it at the end: a run that fails
    // leaves an earlier OUT as it was (docs/geometry-and-output.md, "The output folder").
    OutputFolder folder(out, {scene_file});
    PluginLoader loader;
    auto scene = loadScene(scene_file, sets, folder.path(), loader);  // every check, before the first step
    RunOptions ro;
    ro.out_dir = folder.path();
    ro.quiet = vm.count("quiet") > 0;
    ro.threads = threads;
    nlohmann::json summary;
    try {
      summary = runScene(*scene, ro);
      scene.reset();  // the processes close their files
      folder.commit();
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
    return 0;
  });
}

}  // namespace crackle::cli
