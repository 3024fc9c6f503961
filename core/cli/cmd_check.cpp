#include <boost/program_options.hpp>
#include <iostream>

#include "commands.hpp"
#include "crackle/runner.hpp"
#include "crackle/split_run.hpp"
#include "errors.hpp"
#include "limit_options.hpp"
#include "parse.hpp"

namespace po = boost::program_options;

namespace crackle::cli {

int cmdCheck(int argc, char** argv) {
  return guarded([&] {
    std::string scene_file;
    std::vector<std::string> sets;
    int ranks = 1;
    po::options_description opts("crackle check SCENE.yaml [--set KEY=VALUE]...");
    LimitOptions limit_options;
    opts.add_options()("help,h", "this help")("set", po::value(&sets)->composing(), "override a key")(
        "ranks", po::value(&ranks),
        "check the scene for a run across this many MPI ranks (mpirun -np N): what does not run split is refused, "
        "and how the split cuts the model is reported");
    limit_options.addTo(opts, "a run");
    po::variables_map vm;
    if (!parseCommandLine(argc, argv, opts, scene_file, "crackle check", vm)) return 0;
    if (scene_file.empty()) throw InputError(Place{"crackle check"}, "no scene file given");
    if (ranks < 1) throw InputError(Place{"--ranks"}, "the number of ranks must be at least 1");
    PluginLoader loader;
    auto scene = loadScene(scene_file, sets, "", loader, limit_options.parsed());
    const Model& m = scene->sim->model();
    if (ranks > 1) {
      Diagnostics diags;
      refuseUnsplittable(scene->root, scene_file, scene->sim->processes(), diags);
      diags.throwIfAny();
    }
    std::cout << "scene " << scene_file << ": ok\n";
    std::cout << "pipeline:";
    for (const auto& s : scene->sim->activeStages()) std::cout << " " << s;
    std::cout << "\nmaterials:";
    for (const auto& g : m.materials) std::cout << " " << g.name << " (" << g.law->typeName() << ")";
    std::cout << "\ncrack laws:";
    if (m.crack_laws.empty()) std::cout << " none";
    for (const auto& g : m.crack_laws) std::cout << " " << g.name << " (" << g.law->typeName() << ")";
    std::cout << "\ncounts: " << m.nodes.size() << " nodes, " << m.triangles.size() << " triangles, " << m.cracks.size()
              << " crack elements, " << m.boundary.size() << " boundary edges\n";
    std::cout << "stable time step: " << scene->stable_dt << " s (set by " << scene->stable_who << ")\n";
    std::cout << "time step: " << m.dt << " s (" << (scene->user_dt ? "scene" : "automatic") << "), "
              << scene->max_steps << " steps to t = " << scene->end_time << " s\n";
    for (const std::string& note : m.notes) std::cout << note << "\n";
    // The energy balance stops a run whose residual exceeds its tolerance only when every term is
    // measured: a crack law without track_work leaves out what its elements dissipate.
    bool complete = true;
    scene->sim->crackWork(complete);
    if (!complete)
      std::cout << "energy balance: reported, not checked: a crack law keeps no work (track_work: false; "
                   "its cost in docs/stability.md)\n";
    if (ranks > 1) {
      // The split a run makes, and METIS's for comparison (docs/mpi.md, "The split").
      for (const bool curve : {true, false}) {
        const PartitionStats split =
            partitionStats(m, curve ? partitionAlongCurve(m, ranks) : partitionWithMetis(m, ranks), ranks);
        std::cout << (curve ? "split across " + std::to_string(ranks) + " ranks along the space-filling curve"
                            : "  (METIS would make")
                  << ": work imbalance " << split.imbalance << ", " << split.ghost_nodes << " ghost nodes ("
                  << split.ghost_nodes * 32 / 1024 << " KiB received a step), " << split.shared_cracks
                  << " crack elements computed on two ranks" << (curve ? "\n" : ")\n");
      }
    }
    std::cout << "memory estimate: " << modelBytes(m) / 1024 << " KiB ("
              << static_cast<double>(modelBytes(m)) / std::max<Index>(1, m.triangles.size()) << " bytes per triangle)";
    if (scene->record_bytes > 0.0) std::cout << ", geophone records " << formatBytes(scene->record_bytes);
    std::cout << "\n";
    const DiskEstimate disk = estimateDisk(*scene);
    std::cout << "disk estimate: " << formatBytes(disk.total()) << " (field outputs " << formatBytes(disk.fields);
    if (disk.outputs > 0) std::cout << ", " << disk.outputs << " of " << formatBytes(disk.per_output);
    std::cout << "; events up to " << formatBytes(disk.events);
    if (disk.records > 0.0) std::cout << "; geophone records " << formatBytes(disk.records);
    std::cout << "); " << formatBytes(freeDiskBytes("")) << " free here\n";
    return 0;
  });
}

}  // namespace crackle::cli
