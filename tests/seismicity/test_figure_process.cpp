// The plotting process of a figure: run without a shell, waited for, and never left behind.
#include <doctest/doctest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "crackle/post_processor.hpp"

using namespace crackle;
namespace fs = std::filesystem;

namespace {
fs::path scratch() {
  const fs::path dir = fs::path(CRACKLE_BINARY_DIR) / "tests" / "seismicity_tmp" / "figure_process";
  fs::create_directories(dir);
  return dir;
}

// Runs share_dir/<script> as a figure would, with /bin/sh standing in for python.
void runFigure(const std::string& script, const std::vector<std::string>& args) {
  PostState st;
  st.python = "/bin/sh";
  st.share_dir = scratch().string();
  st.out_dir = scratch().string();
  const Catalog none;
  const std::vector<std::size_t> rows;
  PostContext ctx{st, none, rows, false, "fig", Place{}};
  ctx.runScript(script, args);
}

void writeScript(const std::string& name, const std::string& text) { std::ofstream(scratch() / name) << text; }

// Alive and not a zombie (a zombie is gone; only its reaping is left to its new parent).
bool running(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string pid_text, comm, state;
  if (!(stat >> pid_text >> comm >> state)) return false;
  return state != "Z" && state != "X";
}
}  // namespace

TEST_CASE("a figure's script runs with its arguments as they are, and its failure is an error") {
  const fs::path out = scratch() / "it's here.txt";  // a quote: no shell parses the arguments
  fs::remove(out);
  writeScript("echo.sh", "printf '%s' \"$2\" > \"$1\"\n");
  runFigure("echo.sh", {out.string(), "a b; $(no)"});
  std::ifstream in(out);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text == "a b; $(no)");
  writeScript("fail.sh", "exit 3\n");
  CHECK_THROWS_WITH_AS(runFigure("fail.sh", {}), doctest::Contains("fail.sh failed (exit status 3"),
                       std::runtime_error);
}

TEST_CASE("a plotting process does not outlive a crackle that is killed while it draws") {
  const fs::path pid_file = scratch() / "plotter.pid";
  fs::remove(pid_file);
  writeScript("sleeper.sh", "echo $$ > \"$1.tmp\" && mv \"$1.tmp\" \"$1\" && exec sleep 60\n");
  const pid_t crackle = fork();
  REQUIRE(crackle >= 0);
  if (crackle == 0) {  // stands in for crackle post, drawing a figure
    try {
      runFigure("sleeper.sh", {pid_file.string()});
    } catch (...) {
    }
    _exit(0);
  }
  using namespace std::chrono_literals;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (!fs::exists(pid_file) && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(10ms);
  REQUIRE(fs::exists(pid_file));
  pid_t plotter = 0;
  std::ifstream(pid_file) >> plotter;
  REQUIRE(plotter > 0);
  CHECK(running(plotter));
  kill(crackle, SIGKILL);  // as a timeout or an out-of-memory killer would
  waitpid(crackle, nullptr, 0);
  const auto grace = std::chrono::steady_clock::now() + 5s;
  while (running(plotter) && std::chrono::steady_clock::now() < grace) std::this_thread::sleep_for(10ms);
  const bool orphaned = running(plotter);
  if (orphaned) kill(plotter, SIGKILL);
  CHECK_FALSE(orphaned);
}
