// crackle: FDEM simulation of hydraulic fracturing and its microseismicity.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "crackle/plugin.hpp"
#include "crackle/runner.hpp"

namespace {

void usage(std::ostream& os) {
  os << "crackle " << crackle::version() << ": FDEM simulation of hydraulic fracturing and microseismicity\n\n"
     << "usage: crackle COMMAND [options]   (crackle COMMAND --help for each)\n\n"
     << "commands:\n"
     << "  run SCENE.yaml      run a scene (--out DIR, --set KEY=VALUE, --threads N, --quiet)\n"
     << "  check SCENE.yaml    validate a scene and its pipeline without running it\n"
     << "  plugins [NAME]      list the plugin types found, with their parameters (--json)\n"
     << "  post RUN_DIR        post-process a finished run; or --catalog FILE.csv\n"
     << "  bench               the performance benchmark (--json, --threads N, --size S)\n"
     << "  sweep SWEEP.yaml    run a scene over parameter values: metrics in sweep.csv, sweep.png\n"
     << "  view RUN_DIR        pictures of a run: PNG snapshots, a frame strip, an MP4 movie\n";
}

}  // namespace

namespace {

int dispatch(int argc, char** argv) {
  if (argc < 2) {
    usage(std::cerr);
    return 2;
  }
  const std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    usage(std::cout);
    return 0;
  }
  if (cmd == "--version") {
    std::cout << "crackle " << crackle::version() << "\n";
    return 0;
  }
  // Each command sees its own name as argv[0].
  if (cmd == "run") return crackle::cli::cmdRun(argc - 1, argv + 1);
  if (cmd == "check") return crackle::cli::cmdCheck(argc - 1, argv + 1);
  if (cmd == "plugins") return crackle::cli::cmdPlugins(argc - 1, argv + 1);
  if (cmd == "post") return crackle::cli::cmdPost(argc - 1, argv + 1);
  if (cmd == "bench") return crackle::cli::cmdBench(argc - 1, argv + 1);
  if (cmd == "sweep") return crackle::cli::cmdSweep(argc - 1, argv + 1);
  if (cmd == "view") return crackle::cli::cmdView(argc - 1, argv + 1);
  std::cerr << "crackle: error: unknown command '" << cmd << "'\n";
  usage(std::cerr);
  return 2;
}

}  // namespace

namespace {

// OpenMP threads that reach a barrier first spin before they sleep. libgomp's default, 300 000
// spins (0.1 to 1 ms), makes every barrier of a step wait out the time slice of a thread whose core
// another process has taken: a two-thread run beside one busy process ran 6 times slower than on one
// thread (docs/performance.md, "A loaded machine"). libgomp reads its spin count from the
// environment only, when it is loaded, so crackle sets a short one and starts itself again, unless
// the user has chosen (OMP_WAIT_POLICY or GOMP_SPINCOUNT set). If exec fails it runs on unchanged.
void preferShortSpinning(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  if (setenv("GOMP_SPINCOUNT", crackle::kDefaultSpinCount, 1) != 0) return;
  // By its own path, not /proc/self/exe, so that the process keeps its name (ps, pkill crackle).
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return;
  self[n] = '\0';
  execv(self, argv);
}

}  // namespace

int main(int argc, char** argv) {
  preferShortSpinning(argv);
  const int status = dispatch(argc, argv);
  if (status == 1) {
    // A failed command (a write error) leaves without the libraries' exit handlers: HDF5 1.10
    // can crash in its own at-exit close of a file that it could not write (HDFGroup/hdf5#2496).
    // The results writer never closes such a file; this guards the other HDF5 writers too.
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    std::_Exit(status);
  }
  return status;
}
