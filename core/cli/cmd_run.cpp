#include <boost/program_options.hpp>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "crackle/runner.hpp"
#include "errors.hpp"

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
    po::options_description hidden;
    hidden.add_options()("scene", po::value(&scene_file));
    po::options_description all;
    all.add(opts).add(hidden);
    po::positional_options_description pos;
    pos.add("scene", 1);
    po::variables_map vm;
    try {
      po::store(po::command_line_parser(argc, argv).options(all).positional(pos).run(), vm);
      po::notify(vm);
    } catch (const po::error& e) {
      throw InputError(Place{"crackle run"}, e.what());
    }
    if (vm.count("help")) {
      std::cout << opts << "\n";
      return 0;
    }
    if (scene_file.empty()) throw InputError(Place{"crackle run"}, "no scene file given (crackle run SCENE.yaml)");
    if (out.empty()) out = (std::filesystem::path("out") / std::filesystem::path(scene_file).stem()).string();
    PluginLoader loader;
    auto scene = loadScene(scene_file, sets, out, loader);
    RunOptions ro;
    ro.out_dir = out;
    ro.quiet = vm.count("quiet") > 0;
    ro.threads = threads;
    const auto summary = runScene(*scene, ro);
    if (!ro.quiet)
      std::cout << "wrote " << out << "/summary.json: " << summary["steps"] << " steps, "
                << summary["counts"]["triangles"] << " triangles, " << summary["counts"]["broken_crack_elements"]
                << " broken crack elements, " << summary["wall_time_s"].get<double>() << " s\n";
    return 0;
  });
}

}  // namespace crackle::cli
