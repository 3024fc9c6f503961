#include "crackle/runner.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "crackle/output.hpp"
#include "crackle/post.hpp"

namespace crackle {
namespace fs = std::filesystem;

int setThreads(int n) {
  // Always set it: Gmsh sets OpenMP's thread count to 1 when it initialises.
  if (n <= 0) {
    const char* env = std::getenv("OMP_NUM_THREADS");
    n = env && std::atoi(env) > 0 ? std::atoi(env) : omp_get_num_procs();
  }
  omp_set_num_threads(n);
  return omp_get_max_threads();
}

template <class V>
static std::size_t cap(const V& v) {
  return v.capacity() * sizeof(typename V::value_type);
}

std::size_t modelBytes(const Model& m) {
  const Nodes& N = m.nodes;
  const Triangles& T = m.triangles;
  const CrackElements& C = m.cracks;
  std::size_t b = cap(N.X) + cap(N.Y) + cap(N.ux) + cap(N.uy) + cap(N.vx) + cap(N.vy) + cap(N.fx) + cap(N.fy) +
                  cap(N.mass) + cap(N.vertex);
  b += cap(T.nodes) + cap(T.inv_ref) + cap(T.area0) + cap(T.h) + cap(T.material) + cap(T.region) + cap(T.s0xx) +
       cap(T.s0yy) + cap(T.s0xy);
  b += cap(C.nodes) + cap(C.tri_a) + cap(C.tri_b) + cap(C.vertex) + cap(C.length0) + cap(C.h) + cap(C.law) +
       cap(C.interface) + cap(C.group) + cap(C.aperture0) + cap(C.damage_I) + cap(C.damage_II) +
       cap(C.damage) + cap(C.broken) + cap(C.mode) + cap(C.t_break);
  b += cap(m.boundary.nodes) + cap(m.boundary.tri) + cap(m.boundary.group);
  return b;
}

namespace {

using Clock = std::chrono::steady_clock;

// A progress bar on a terminal, plain periodic lines otherwise, nothing when quiet.
class Progress {
 public:
  Progress(bool quiet, long total) : quiet_(quiet), tty_(isatty(STDOUT_FILENO) == 1), total_(total), start_(Clock::now()) {}
  void update(long step, double t, bool force = false) {
    if (quiet_) return;
    const auto now = Clock::now();
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double since = std::chrono::duration<double>(now - last_).count();
    const double frac = total_ > 0 ? static_cast<double>(step) / static_cast<double>(total_) : 1.0;
    if (!force && since < (tty_ ? 0.25 : 5.0)) return;
    last_ = now;
    const double eta = frac > 0 ? wall * (1 - frac) / frac : 0.0;
    if (tty_) {
      const int width = 30, filled = static_cast<int>(frac * width);
      std::printf("\r[%.*s%.*s] %5.1f%%  step %ld/%ld  t = %.4g s  wall %.1f s  left %.1f s ", filled,
                  "##############################", width - filled, "..............................", 100 * frac,
                  step, total_, t, wall, eta);
      if (force) std::printf("\n");
    } else {
      std::printf("step %ld/%ld (%.1f%%) t = %.6g s wall %.1f s left %.1f s\n", step, total_, 100 * frac, t, wall, eta);
    }
    std::fflush(stdout);
  }

 private:
  bool quiet_, tty_;
  long total_;
  Clock::time_point start_, last_{};
};

}  // namespace

nlohmann::json runScene(Scene& S, const RunOptions& options) {
  fs::create_directories(options.out_dir);
  const int threads = setThreads(options.threads);
  Simulation& sim = *S.sim;
  Model& m = sim.model();
  const auto start = Clock::now();

  std::unique_ptr<ResultsWriter> writer;
  if (S.output_every > 0) writer = std::make_unique<ResultsWriter>(options.out_dir, m, S.output_fields);
  double last_output = -1.0;
  auto timed_output = [&] {
    const auto t0 = Clock::now();
    writer->write(m);
    last_output = m.time;
    sim.stageSeconds()[static_cast<size_t>(Stage::Output)] += std::chrono::duration<double>(Clock::now() - t0).count();
  };
  double next_output = 0;
  if (writer) {
    timed_output();
    next_output = S.output_every;
  }
  Progress progress(options.quiet, S.max_steps);
  for (long k = 0; k < S.max_steps; ++k) {
    sim.step(S.ctx);
    if (writer && m.time >= next_output - 1e-12 * S.output_every) {
      timed_output();
      next_output += S.output_every;
    }
    progress.update(m.step, m.time);
  }
  if (writer && m.time > last_output) timed_output();  // the final state, unless just written
  progress.update(m.step, m.time, true);

  nlohmann::json summary;
  summary["scene"] = S.file;
  summary["steps"] = m.step;
  summary["dt_s"] = m.dt;
  summary["stable_dt_s"] = S.stable_dt;
  summary["dt_origin"] = S.user_dt ? "scene" : "automatic";
  summary["simulated_time_s"] = m.time;
  summary["threads"] = threads;
  summary["counts"] = {{"nodes", m.nodes.size()},
                       {"triangles", m.triangles.size()},
                       {"crack_elements", m.cracks.size()},
                       {"broken_crack_elements", 0}};
  long broken = 0;
  for (Index c = 0; c < m.cracks.size(); ++c) broken += m.cracks.broken[c] && m.cracks.interface[c] != Interface::PreExisting;
  summary["counts"]["broken_crack_elements"] = broken;
  summary["energy_J_per_m"] = {{"kinetic", sim.kineticEnergy()}, {"strain", sim.strainEnergy()}};
  summary["stages"] = sim.activeStages();
  bool has_detector = false;
  for (const auto& p : sim.processes()) {
    p->finish(m, S.ctx, summary);
    has_detector |= p->stage() == Stage::Events;
  }
  if (writer) writer->writeSeries(m);  // rows the processes added in finish()
  writer.reset();  // closes results.h5

  long clustered = 0;
  summary["events"] = {{"raw", has_detector ? sim.brokenCount() : 0}, {"clustered", 0}};
  summary["post"] = nlohmann::json::object();
  const auto t_post = Clock::now();
  if (fs::exists(fs::path(options.out_dir) / "events.csv")) {
    summary["post"] = postProcessRun(options.out_dir, S.root["post"], S.file, options.out_dir, clustered);
    summary["events"]["clustered"] = clustered;
  }
  sim.stageSeconds()[static_cast<size_t>(Stage::Events)] += std::chrono::duration<double>(Clock::now() - t_post).count();
  summary["wall_time_s"] = std::chrono::duration<double>(Clock::now() - start).count();
  nlohmann::json stages;
  for (size_t s = 0; s < static_cast<size_t>(Stage::Count); ++s)
    stages[toString(static_cast<Stage>(s))] = sim.stageSeconds()[s];
  summary["stage_seconds"] = stages;
  summary["bytes"] = modelBytes(m);
  std::ofstream(fs::path(options.out_dir) / "summary.json") << summary.dump(2) << "\n";
  return summary;
}

}  // namespace crackle
