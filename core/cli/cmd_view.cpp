// crackle view RUN_DIR [--field F] [--time T | --every | --movie | --strip N] [--out DIR]:
// pictures of a finished (or stopped) run, drawn by share/crackle/view.py with the drawing code
// of the fracture_map_figure post-processor.
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/program_options.hpp>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "crackle/plugin.hpp"
#include "errors.hpp"
#include "parse.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace crackle::cli {

namespace {

// Runs python with `args`, no shell in between; the child dies with crackle. Its exit status.
int runPython(const std::string& python, std::vector<std::string> words) {
  words.insert(words.begin(), python);
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t child = fork();
  if (child == -1) throw std::runtime_error("crackle view: cannot start '" + python + "': " + std::strerror(errno));
  if (child == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(child, &status, 0) == -1)
    if (errno != EINTR)
      throw std::runtime_error(std::string("crackle view: lost the drawing process: ") + std::strerror(errno));
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// A double as text that reads back as the same value (std::to_string keeps 6 decimals).
std::string exact(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

}  // namespace

int cmdView(int argc, char** argv) {
  return guarded([&] {
    std::string run, out, field = "sigma_1";
    double time = 0.0, warp = 1.0;
    int strip = 0, width = 800, height = 500, fps = 8;
    po::options_description opts("crackle view RUN_DIR [options]");
    opts.add_options()("help,h", "this help")("field,f", po::value(&field), "field drawn beneath (default sigma_1)")(
        "time,t", po::value(&time), "the output nearest this time, in s (default: the last)")(
        "every", "every output, one PNG each")("movie", "every output as one movie, <field>.mp4 (ffmpeg)")(
        "gif", "with --movie: <field>.gif instead (no ffmpeg needed)")(
        "strip", po::value(&strip), "N outputs side by side in one PNG, <field>_strip.png")(
        "out,o", po::value(&out), "folder of the pictures (default RUN_DIR/view)")(
        "warp", po::value(&warp), "displacement scale of the drawn mesh (default 1: true scale)")(
        "width", po::value(&width), "picture width in pixels (default 800)")(
        "height", po::value(&height), "picture height in pixels (default 500)")("fps", po::value(&fps),
                                                                                "movie frames per second (default 8)");
    po::variables_map vm;
    if (!parseCommandLine(argc, argv, opts, run, "crackle view", vm)) {
      std::cout << "Draws the field on the deformed mesh, broken crack elements as lines coloured by mode\n"
                << "(red I, blue II, orange mixed), the wet network and the borehole (cyan) when there is\n"
                << "fluid, and the events so far as circles sized by energy. Writes view.json beside them.\n";
      return 0;
    }
    const Place where{"crackle view"};
    if (run.empty()) throw InputError(where, "no run folder given (crackle view RUN_DIR)");
    const fs::path h5 = fs::path(run) / "results.h5";
    if (!fs::is_regular_file(h5))
      throw InputError(where, h5.string() + ": no such file (is '" + run + "' a run's folder?)");
    const int choices = static_cast<int>(vm.count("time") + vm.count("every") + vm.count("movie") + vm.count("strip"));
    if (choices > 1) throw InputError(where, "give at most one of --time, --every, --movie, --strip");
    if (vm.count("gif") && !vm.count("movie")) throw InputError(where, "--gif goes with --movie");
    if (vm.count("strip") && (strip < 1 || strip > 12)) throw InputError(where, "--strip: 1 to 12 outputs");
    if (width < 100 || width > 8000 || height < 100 || height > 8000)
      throw InputError(where, "--width and --height: 100 to 8000 pixels");
    if (fps < 1 || fps > 60) throw InputError(where, "--fps: 1 to 60");
    if (!(warp >= 0.0)) throw InputError(where, "--warp: a scale of at least 0");
    if (out.empty()) out = (fs::path(run) / "view").string();
    if (fs::exists(out) && !fs::is_directory(out)) throw InputError(where, "--out " + out + ": not a folder");

    const std::string python = "/usr/bin/python3";
    const fs::path script = fs::path(shareDir()) / "view.py";
    if (!fs::exists(python))
      throw std::runtime_error("crackle view: " + python + " not found (needs python3 with matplotlib, h5py)");
    if (!fs::exists(script))
      throw std::runtime_error("crackle view: drawing script '" + script.string() + "' not found");
    std::vector<std::string> args{script.string(),
                                  run,
                                  out,
                                  "--field",
                                  field,
                                  "--warp",
                                  exact(warp),
                                  "--width",
                                  std::to_string(width),
                                  "--height",
                                  std::to_string(height),
                                  "--fps",
                                  std::to_string(fps)};
    if (vm.count("time") && !(std::isfinite(time) && time >= 0.0))
      throw InputError(Place{"--time"}, "'" + exact(time) + "' is not a time of the run (seconds, at least 0)");
    if (vm.count("time")) args.insert(args.end(), {"--time", exact(time)});
    if (vm.count("every")) args.push_back("--every");
    if (vm.count("strip")) args.insert(args.end(), {"--strip", std::to_string(strip)});
    if (vm.count("movie")) args.insert(args.end(), {"--movie", field + (vm.count("gif") ? ".gif" : ".mp4")});
    const int status = runPython(python, args);
    if (status == 2) throw InputError(where, "view.py refused the run or the field (its message is above)");
    if (status == 3)
      throw std::runtime_error("crackle view: matplotlib, numpy, h5py or ffmpeg is missing (its message is above)");
    if (status != 0)
      throw std::runtime_error("crackle view: view.py failed (exit status " + std::to_string(status) +
                               "); its message is above");
    return 0;
  });
}

}  // namespace crackle::cli
