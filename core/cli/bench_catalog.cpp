// crackle bench's catalogue case (see bench_catalog.hpp).
#include "bench_catalog.hpp"

#include <sys/wait.h>
#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <yaml-cpp/yaml.h>

#include "crackle/error.hpp"
#include "crackle/plugin.hpp"

namespace crackle::cli {
namespace {

// A line of /proc/self/status in bytes (VmRSS, VmHWM).
std::size_t statusBytes(const std::string& key) {
  std::ifstream f("/proc/self/status");
  std::string name;
  std::size_t kib = 0;
  while (f >> name) {
    if (name == key + ":") {
      f >> kib;
      return kib * 1024;
    }
    f.ignore(1 << 20, '\n');
  }
  return 0;
}

struct Measured {
  double seconds = 0;
  std::size_t events = 0, catalogue_bytes = 0, peak_growth = 0;
  int ok = 0;
};

}  // namespace

nlohmann::json benchCatalogRead(std::size_t rows) {
  namespace fs = std::filesystem;
  const fs::path file = fs::temp_directory_path() / ("crackle-bench-catalogue-" + std::to_string(getpid()) + ".csv");
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    if (!f) throw std::runtime_error("crackle bench: cannot write " + file.string());
    std::fputs("id,time_s,x_m,y_m,z_m,magnitude\n", f);
    // A stage's events: spread in time and space, magnitudes from -3 to 0 (not one duplicate).
    for (std::size_t i = 0; i < rows; ++i)
      std::fprintf(f, "%zu,%.6f,%.3f,%.3f,%.3f,%.2f\n", i + 1, 0.01 * static_cast<double>(i),
                   static_cast<double>((i * 7919) % 100003) * 0.01, static_cast<double>((i * 104729) % 99991) * 0.01,
                   2000.0 + static_cast<double>(i % 997) * 0.1, -3.0 + static_cast<double>(i % 301) * 0.01);
    std::fclose(f);
  }
  const auto file_bytes = fs::file_size(file);
  const PostRunStage* provider = Registry::instance().postRunStage();
  if (!provider || !provider->catalog) throw std::runtime_error("crackle bench: no post-processing plugin loaded");
  const PostRunStage& stage = *provider;
  const fs::path out = fs::temp_directory_path() / ("crackle-bench-catalogue-" + std::to_string(getpid()));
  fs::create_directories(out);
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("crackle bench: pipe failed");
  const pid_t child = fork();
  if (child == 0) {
    // The child's peak starts at what it holds now: its parent's pages, freed memory given back.
    close(fds[0]);
#ifdef __GLIBC__
    malloc_trim(0);
#endif
    Measured m;
    try {
      std::ofstream("/proc/self/clear_refs") << "5";  // resets VmHWM to VmRSS
      const std::size_t before = statusBytes("VmRSS");
      const auto t0 = std::chrono::steady_clock::now();
      // The post-processing plugin's stage with an empty pipeline: the catalogue read, nothing run.
      const nlohmann::json summary =
          stage.catalog(file.string(), YAML::Node(), YAML::Load("[]"), "crackle bench", [&] { return out.string(); });
      m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const std::size_t peak = statusBytes("VmHWM");
      m.events = summary["events"].get<std::size_t>();
      m.catalogue_bytes = summary["catalogue_bytes"].get<std::size_t>();
      m.peak_growth = peak > before ? peak - before : 0;
      m.ok = before > 0 && peak > 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "crackle bench: catalogue_read: %s\n", e.what());
    }
    const ssize_t w = write(fds[1], &m, sizeof m);
    _exit(w == static_cast<ssize_t>(sizeof m) ? 0 : 1);
  }
  close(fds[1]);
  Measured m;
  const ssize_t got = child > 0 ? read(fds[0], &m, sizeof m) : -1;
  close(fds[0]);
  int status = 0;
  if (child > 0) waitpid(child, &status, 0);
  fs::remove(file);
  fs::remove_all(out);
  if (got != static_cast<ssize_t>(sizeof m) || !m.ok)
    throw std::runtime_error("crackle bench: the catalogue case's child failed (no /proc/self/status?)");
  const double n = static_cast<double>(m.events);
  return {{"name", "catalogue_read"},
          {"events", m.events},
          {"file_bytes", file_bytes},
          {"wall_s", m.seconds},
          {"events_per_s", n / m.seconds},
          {"catalogue_bytes_per_event", static_cast<double>(m.catalogue_bytes) / n},
          {"peak_bytes_per_event", static_cast<double>(m.peak_growth) / n},
          {"peak_bytes_per_event_beyond_catalogue",
           (static_cast<double>(m.peak_growth) - static_cast<double>(m.catalogue_bytes)) / n}};
}

}  // namespace crackle::cli
