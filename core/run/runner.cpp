#include "crackle/runner.hpp"

#include "crackle/split_run.hpp"
#include "crackle/thread_adapter.hpp"

#include <fcntl.h>
#include <omp.h>
#include <signal.h>
#include <stdio.h>  // renameat2, RENAME_EXCHANGE
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "crackle/checkpoint.hpp"
#include "crackle/energy_balance.hpp"
#include "crackle/error.hpp"
#include "crackle/output.hpp"
#include "crackle/plugin.hpp"

namespace crackle {
namespace fs = std::filesystem;

namespace {

// Runnable threads of other processes, from /proc/stat's procs_running (which counts this
// process's own thread): the least of a few samples 10 ms apart, so that a build's short jobs
// between two commands are not taken for a busy core. -1 when it cannot be read.
int otherRunnable() {
  int least = -1;
  for (int k = 0; k < 3; ++k) {
    if (k > 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::ifstream f("/proc/stat");
    std::string key;
    int running = -1;
    while (f >> key)
      if (key == "procs_running") {
        f >> running;
        break;
      }
    if (running < 1) return -1;
    least = least < 0 ? running - 1 : std::min(least, running - 1);
  }
  return least;
}

}  // namespace

ThreadChoice chooseThreads(int requested) {
  const int cores = std::max(1, omp_get_num_procs());
  ThreadChoice c;
  const char* env = std::getenv("OMP_NUM_THREADS");
  const long from_env = env ? std::strtol(env, nullptr, 10) : 0;
  const long asked = requested > 0 ? requested : from_env;
  std::ostringstream note;
  if (asked > 0) {
    c.threads = c.most = static_cast<int>(std::min<long>(asked, cores));
    if (asked > cores)
      note << asked << " threads asked for (" << (requested > 0 ? "--threads" : "OMP_NUM_THREADS") << "), " << cores
           << " cores: " << c.threads << " threads";
  } else {
    c.threads = c.most = cores;
    const int others = otherRunnable();
    if (others > 0 && cores > 1) {
      c.threads = std::max(1, cores - others);
      note << others << " of " << cores << " cores busy with other processes: " << c.threads
           << (c.threads == 1 ? " thread" : " threads") << " to start, up to " << cores
           << " while more step faster (--threads N to choose)";
    }
  }
  c.note = note.str();
  return c;
}

int setThreads(int n) {
  // Always set it: Gmsh sets OpenMP's thread count to 1 when it initialises.
  omp_set_num_threads(n > 0 ? std::min(n, std::max(1, omp_get_num_procs())) : chooseThreads(0).threads);
  return omp_get_max_threads();
}

std::string openmpWaitPolicy() {
  std::string out;
  for (const char* name : {"OMP_WAIT_POLICY", "GOMP_SPINCOUNT"})
    if (const char* v = std::getenv(name)) {
      if (!out.empty()) out += ' ';
      out.append(name).append("=").append(v);
    }
  return out.empty() ? "libgomp's default" : out;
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
       cap(C.interface) + cap(C.group) + cap(C.aperture0) + cap(C.damage_I) + cap(C.damage_II) + cap(C.damage) +
       cap(C.broken) + cap(C.mode) + cap(C.t_break);
  b += cap(m.boundary.nodes) + cap(m.boundary.tri) + cap(m.boundary.group);
  return b;
}

namespace {

using Clock = std::chrono::steady_clock;

// A progress bar on a terminal, plain periodic lines otherwise, nothing when quiet.
class Progress {
 public:
  // `total` is the scene's step plan, which grows when the automatic step shrinks.
  Progress(bool quiet, const long& total)
      : quiet_(quiet), tty_(isatty(STDOUT_FILENO) == 1), total_(total), start_(Clock::now()) {}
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
                  "##############################", width - filled, "..............................", 100 * frac, step,
                  total_, t, wall, eta);
      if (force) std::printf("\n");
    } else {
      std::printf("step %ld/%ld (%.1f%%) t = %.6g s wall %.1f s left %.1f s\n", step, total_, 100 * frac, t, wall, eta);
    }
    std::fflush(stdout);
  }

 private:
  bool quiet_, tty_;
  const long& total_;
  Clock::time_point start_, last_{};
};

// The automatic step shrank (faces joined contact: Simulation::followStableStep): the steps left
// to time.end at the new step. A run of time.steps keeps its count.
void replanSteps(Scene& S, const Model& m) {
  if (S.time.integer("steps") == 0)
    S.max_steps = m.step + static_cast<long>(std::ceil((S.end_time - m.time) / m.dt - 1e-9));
}

}  // namespace

namespace {

// Data rows (non-blank lines after the header) of a CSV file.
long csvDataRows(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  long rows = -1;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) ++rows;
  return std::max(rows, 0L);
}

}  // namespace

namespace {

// SIGINT and SIGTERM while the loop runs: the loop stops at its next checkpoint step, writes a
// checkpoint and closes its files. A second signal ends the process at once (SA_RESETHAND).
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void onStopSignal(int sig) { g_stop_signal = sig; }

class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction a {};
    a.sa_handler = onStopSignal;
    sigemptyset(&a.sa_mask);
    a.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &a, &old_int_);
    sigaction(SIGTERM, &a, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  static int received() { return g_stop_signal; }

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

}  // namespace

namespace {

// The field outputs: one at the start and at every output.every (their clock the output stage's).
// A split run (docs/mpi.md): rank 0 writes the mesh and the constant fields (gathered to it once)
// and each output's group, and every rank writes the values it owns into it through parallel
// HDF5; in a build without parallel HDF5 the fields are gathered to rank 0, which writes them.
class FieldOutputs {
 public:
  FieldOutputs(const Scene& S, const RunOptions& options, const RunnerState& resumed)
      : sim_(*S.sim),
        whole_(S.whole.get()),
        comm_(S.comm),
        path_((std::filesystem::path(options.out_dir) / "results.h5").string()),
        every_(S.output_every),
        last_(resumed.last_output),
        next_(resumed.next_output) {
    const Model& m = sim_.model();
    if (every_ <= 0) return;
    on_ = true;
    if (S.comm) {
      gathered_ = std::make_unique<GatheredFields>(m, whole_, S.output_fields, *S.comm);
      gathered_->gather();  // the constant fields, which the writer writes with the mesh
      if (writesFieldsInParallel()) parallel_ = std::make_unique<ParallelFields>(m, S.output_fields, *S.comm);
    }
    const Model& written = whole_ ? *whole_ : m;
    if (!S.comm || S.comm->rank() == 0)
      writer_ = options.restart
                    ? std::make_unique<ResultsWriter>(options.out_dir, written, S.output_fields, resumed.outputs)
                    : std::make_unique<ResultsWriter>(options.out_dir, written, S.output_fields);
    if (options.restart) return;
    write(false);
    next_ = every_;
  }
  void atStep() {
    if (!on_ || sim_.model().time < next_ - 1e-12 * every_) return;
    write();
    next_ += every_;
  }
  void atEnd() {  // the final state, unless just written
    if (on_ && sim_.model().time > last_) write();
  }
  // The series the processes added in finish(), then results.h5 closed.
  void close() {
    if (writer_) withWritten([&](const Model& w) { writer_->writeSeries(w); });
    writer_.reset();
  }
  RunnerState state() const { return {next_, last_, writer_ ? writer_->outputs() : 0L}; }

 private:
  // Calls f with the model results.h5 is written from: the run's, or on a split run rank 0's
  // whole model at the part's time, lent the part's series (every rank records them whole).
  template <class F>
  void withWritten(F f) {
    Model& m = sim_.model();
    if (!whole_) return f(m);
    whole_->time = m.time;
    whole_->step = m.step;
    whole_->dt = m.dt;
    struct Lent {  // given back however f ends (a failed write stops the run, which reads them)
      Model &from, &to;
      ~Lent() { std::swap(from.series, to.series); }
    } lent{m, *whole_};
    std::swap(m.series, whole_->series);
    f(*whole_);
  }
  void write(bool gather = true) {
    const auto t0 = Clock::now();
    if (parallel_) {
      std::string group;  // rank 0 makes the output's datasets, every rank writes its values
      if (writer_) withWritten([&](const Model& w) { group = writer_->beginOutput(w); });
      comm_->broadcast(group, 0);
      parallel_->write(path_, group);
      if (writer_) withWritten([&](const Model& w) { writer_->finishOutput(w); });
    } else {
      if (gathered_ && gather) gathered_->gather();
      if (writer_) withWritten([&](const Model& w) { writer_->write(w); });
    }
    last_ = sim_.model().time;
    sim_.stageSeconds()[static_cast<size_t>(Stage::Output)] += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  Simulation& sim_;
  Model* whole_;
  const Communicator* comm_;
  std::string path_;  // results.h5
  double every_, last_, next_;
  bool on_ = false;
  std::unique_ptr<GatheredFields> gathered_;
  std::unique_ptr<ParallelFields> parallel_;
  std::unique_ptr<ResultsWriter> writer_;
};

// Checkpoints and stops (a signal, --stop-after-steps) fall on a step where the energy balance
// begins a check: its open check is then the one a restart begins again, and the run continues
// bit for bit. Returns the signal that stops the run there (0: go on).
class Checkpoints {
 public:
  Checkpoints(const Scene& S, const RunOptions& options, const EnergyBalance& energy, long energy_every)
      : S_(S), options_(options), energy_(energy), every_(energy_every), last_(Clock::now()) {}
  int atStep(const FieldOutputs& outputs) {
    const long step = S_.sim->model().step;
    if (step % every_ != 0) return 0;
    int stop = 0;
    if (options_.stop_after_steps > 0 && step >= options_.stop_after_steps) stop = SIGTERM;
    if (StopSignals::received()) stop = StopSignals::received();
    bool due = (options_.checkpoint_steps > 0 && step % options_.checkpoint_steps < every_) ||
               (options_.checkpoint_minutes > 0 &&
                std::chrono::duration<double>(Clock::now() - last_).count() >= 60.0 * options_.checkpoint_minutes);
    if (S_.comm) {
      // Every rank writes its part's checkpoint at the same step, and stops there: a signal or
      // the clock that one rank saw counts for all (a signal that two ranks saw, rank 0's).
      due = S_.comm->any(due);
      double signal[1] = {static_cast<double>(stop ? stop : 1000)};
      S_.comm->min(signal, 1);
      stop = signal[0] < 1000 ? static_cast<int>(signal[0]) : 0;
    }
    if (stop || due) {
      writeCheckpoint(options_.out_dir, S_, outputs.state(), energy_);
      last_ = Clock::now();
    }
    return stop;
  }

 private:
  const Scene& S_;
  const RunOptions& options_;
  const EnergyBalance& energy_;
  long every_;
  Clock::time_point last_;
};

// What the run reports of itself (summary.json's run part); the processes add theirs.
nlohmann::json runSummary(const Scene& S, const ThreadChoice& choice, const EnergyBalance& energy) {
  const Simulation& sim = *S.sim;
  const Model& m = sim.model();
  nlohmann::json summary;
  summary["scene"] = S.file;
  summary["steps"] = m.step;
  summary["dt_s"] = m.dt;
  summary["stable_dt_s"] = S.stable_dt;
  summary["dt_origin"] = S.user_dt ? "scene" : "automatic";
  summary["simulated_time_s"] = m.time;
  summary["threads"] = choice.threads;
  if (!choice.note.empty()) summary["threads_note"] = choice.note;
  summary["openmp_wait"] = openmpWaitPolicy();
  const Partition& part = m.partition;
  long broken[2] = {0, 0};  // all, and (split) those whose nodes two ranks own
  for (Index c = 0; c < m.cracks.size(); ++c) {
    if (!m.cracks.broken[c] || m.cracks.interface[c] == Interface::PreExisting) continue;
    if (part.split() && !part.crack_owned[c]) continue;
    ++broken[0];
    const auto& n = m.cracks.nodes[c];
    broken[1] += part.split() && std::any_of(n.begin(), n.end(), [&](Index i) { return !m.owns(i); });
  }
  if (S.comm) S.comm->sum(broken, 2);
  summary["counts"] = {{"nodes", part.split() ? part.global_nodes : m.nodes.size()},
                       {"triangles", part.split() ? part.global_triangles : m.triangles.size()},
                       {"crack_elements", part.split() ? part.global_cracks : m.cracks.size()},
                       {"broken_crack_elements", broken[0]}};
  if (S.comm)
    summary["ranks"] = {
        {"count", S.comm->size()},
        {"ghost_nodes", S.partition.ghost_nodes},
        {"crack_elements_on_two_ranks", S.partition.shared_cracks},
        {"broken_on_borders", broken[1]},
        {"work_imbalance", S.partition.imbalance},
        {"fields_written", writesFieldsInParallel() ? "by every rank, parallel HDF5" : "by rank 0, gathered"}};
  summary["energy_J_per_m"] = {{"kinetic", sim.kineticEnergy()}, {"strain", sim.strainEnergy()}};
  summary["energy_balance"] = energy.summary();
  summary["stages"] = sim.activeStages();
  return summary;
}

// The detector appends events.csv as the run goes; a row it could not write (a full disk)
// would otherwise pass for fewer events, or for a bad catalogue in the post-processing.
void checkEventsFile(const nlohmann::json& summary, const fs::path& events_csv) {
  if (!(summary.contains("event_detector") && summary["event_detector"].value("file", "") == "events.csv" &&
        summary["event_detector"].contains("events") && summary["event_detector"]["events"].is_number()))
    return;
  const long expected = summary["event_detector"]["events"].get<long>(), rows = csvDataRows(events_csv);
  if (rows != expected)
    throw std::runtime_error(events_csv.string() + ": cannot write: it holds " + std::to_string(rows) + " of the " +
                             std::to_string(expected) + " events the run detected (is the disk full?)");
}

// The post-processing, a plugin library's stage (none: the run ends without it), into summary.
void postProcess(const Scene& S, const RunOptions& options, const fs::path& events_csv, nlohmann::json& summary) {
  const PostRunStage* post_stage = Registry::instance().postRunStage();
  if (!post_stage || !fs::exists(events_csv)) return;
  long clustered = 0;
  try {
    summary["post"] = post_stage->run(options.out_dir, S.root["post"], S.file, options.out_dir, clustered);
  } catch (const InputError& e) {
    // The pipeline was validated with the scene: what is left to go wrong is the catalogue
    // this run wrote, which is not the user's input.
    std::string why = e.what();
    if (!e.diagnostics().empty()) why = e.diagnostics().front().str();
    throw std::runtime_error(events_csv.string() + ": written by this run but cannot be read back (" + why + ")");
  }
  summary["events"]["clustered"] = clustered;
}

// After the loop: the processes' finish() into the summary, results.h5 closed, events.csv
// checked against the detector's count, and the post-processing (a stopped run's waits until
// it ends), its clock the events stage's.
void finishRun(Scene& S, const RunOptions& options, FieldOutputs& outputs, int stop, nlohmann::json& summary) {
  Simulation& sim = *S.sim;
  Model& m = sim.model();
  bool has_detector = false;
  S.ctx.stopped = stop != 0;
  for (const auto& p : sim.processes()) {
    p->finish(m, S.ctx, summary);
    has_detector |= p->stage() == Stage::Events;
  }
  outputs.close();
  const long raw = sim.brokenCount();  // collective on a split run
  summary["events"] = {{"raw", has_detector ? raw : 0}, {"clustered", 0}};
  summary["post"] = nlohmann::json::object();
  if (S.comm && S.comm->rank() != 0) return;  // a split run's other ranks: rank 0 writes
  const fs::path events_csv = fs::path(options.out_dir) / "events.csv";
  checkEventsFile(summary, events_csv);
  const auto t_post = Clock::now();
  if (!stop) postProcess(S, options, events_csv, summary);  // a stopped run is post-processed when it ends
  sim.stageSeconds()[static_cast<size_t>(Stage::Events)] +=
      std::chrono::duration<double>(Clock::now() - t_post).count();
}

nlohmann::json stageSummary(const Simulation& sim) {
  nlohmann::json stages;
  for (size_t s = 0; s < static_cast<size_t>(Stage::Count); ++s)
    stages[toString(static_cast<Stage>(s))] = sim.stageSeconds()[s];
  return stages;
}

// Where and why the run stopped, for summary.json.
nlohmann::json interruption(const Model& m, const RunOptions& options, int stop) {
  nlohmann::json out = {{"signal", stop == SIGINT ? "SIGINT" : "SIGTERM"},
                        {"step", m.step},
                        {"time_s", m.time},
                        {"checkpoint", kCheckpointName}};
  if (options.stop_after_steps > 0 && !StopSignals::received()) out["signal"] = "--stop-after-steps";
  return out;
}

}  // namespace

nlohmann::json runScene(Scene& S, const RunOptions& options) {
  const bool writes = !S.comm || S.comm->rank() == 0;  // a split run's rank 0 writes the run's files
  if (writes) fs::create_directories(options.out_dir);
  const ThreadChoice choice = chooseThreads(options.threads);
  // The adapter sets OpenMP's count (after Gmsh, which sets it to 1 when it initialises).
  ThreadAdapter::Settings adapt = ThreadAdapter::fromEnvironment();
  if (options.fixed_threads) adapt.mode = ThreadAdapter::Mode::Fixed;
  ThreadAdapter adapter(options.fixed_threads ? choice.threads : choice.most, choice.threads, adapt);
  if (!choice.note.empty() && !options.quiet) std::cout << "crackle: " << choice.note << "\n";
  Simulation& sim = *S.sim;
  Model& m = sim.model();
  const auto start = Clock::now();

  // A restart: the stopped run's files are back in the run folder, and its checkpoint is
  // checked against this scene before anything is read.
  const fs::path checkpoint = fs::path(options.out_dir) / checkpointName(S);
  RunnerState resumed;
  if (options.restart) {
    if (writes) unstageRestart(options.out_dir);
    if (S.comm) S.comm->any(false);  // the other ranks read their checkpoints once rank 0 has put them back
    agreeAcrossRanks(S.comm, S.file, [&] {
      if (!fs::exists(checkpoint))
        throw InputError(Place{checkpoint.string()},
                         "no checkpoint of this rank: the stopped run had fewer ranks; restart on as many as it had");
      checkCheckpointScene(checkpoint.string(), S);
    });
    resumed = readCheckpoint(checkpoint.string(), S);
  }
  FieldOutputs outputs(S, options, resumed);
  // Built on the restored state: it begins its first check there, as the stopped run did at
  // the checkpoint's step (a multiple of energy_every).
  const long energy_every = std::max(1L, S.guards.integer("energy_every"));
  EnergyBalance energy(sim, {S.guards.real("energy_tolerance"), energy_every});
  if (options.restart) readCheckpointBalance(checkpoint.string(), S, energy);
  const fs::path energy_csv = fs::path(options.out_dir) / "energy.csv";
  Progress progress(options.quiet || !writes, S.max_steps);
  const StopSignals signals;  // mpirun passes SIGINT and SIGTERM to every rank
  Checkpoints checkpoints(S, options, energy, energy_every);

  // The loop: a step (forces, velocities, positions, detectors: Simulation::step), the energy
  // guard, the field outputs, the progress line, checkpoints and stops.
  int stop = 0;
  try {
    double planned_dt = m.dt;
    for (long k = m.step; k < S.max_steps && !stop; ++k) {
      sim.step(S.ctx);
      adapter.afterStep();
      if (m.dt != planned_dt) {
        replanSteps(S, m);
        planned_dt = m.dt;
      }
      energy.afterStep(S.max_steps - k - 1);
      outputs.atStep();
      progress.update(m.step, m.time);
      if (k + 1 < S.max_steps) stop = checkpoints.atStep(outputs);
    }
  } catch (const InstabilityError&) {
    // The balance up to the stop is part of the diagnosis (the fields' last frame is the last
    // state written before it).
    if (writes) writeFileChecked(energy_csv.string(), energy.csv());
    throw;
  }
  outputs.atEnd();
  progress.update(m.step, m.time, true);

  nlohmann::json summary = runSummary(S, choice, energy);
  summary["threads_used"] = adapter.summary();
  finishRun(S, options, outputs, stop, summary);
  summary["wall_time_s"] = std::chrono::duration<double>(Clock::now() - start).count();
  summary["stage_seconds"] = stageSummary(sim);
  if (S.comm) {
    // Each rank's time in the exchange: the least is about what the messages cost, the rest of
    // the most is waiting for a slower rank.
    double halo[2] = {sim.stageSeconds()[static_cast<size_t>(Stage::Halo)], 0.0};
    halo[1] = -halo[0];
    S.comm->min(halo, 2);
    summary["ranks"]["halo_seconds_least"] = halo[0];
    summary["ranks"]["halo_seconds_most"] = -halo[1];
  }
  summary["bytes"] = modelBytes(m);
  if (stop) summary["interrupted"] = interruption(m, options, stop);
  if (writes) {
    writeFileChecked(energy_csv.string(), energy.csv());
    writeFileChecked((fs::path(options.out_dir) / "summary.json").string(), summary.dump(2) + "\n");
  }
  if (stop) {
    std::ostringstream s;
    s << "interrupted (" << summary["interrupted"]["signal"].get<std::string>() << ") at step " << m.step
      << ", t = " << m.time << " s, after writing " << checkpoint.string();
    throw Interrupted(stop, s.str());
  }
  // A finished run has no use for its last checkpoint.
  std::error_code ec;
  fs::remove(checkpoint, ec);
  if (S.comm) S.comm->any(false);  // every rank's is gone before rank 0 renames the folder
  return summary;
}

void writeFileChecked(const std::string& path, const std::string& text) {
  auto fail = [&](int err) { throw std::runtime_error(path + ": cannot write: " + std::strerror(err)); };
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) fail(errno);
  if (std::fwrite(text.data(), 1, text.size(), f) != text.size() || std::fflush(f) != 0) {
    const int err = errno;
    std::fclose(f);
    fail(err);
  }
  if (std::fclose(f) != 0) fail(errno);
}

// --- The output folder -------------------------------------------------------------------

namespace {

// In OUT.partial while a command writes it: "crackle PID". Removed just before the rename.
const char* kPartialMark = ".crackle-partial";

// `p` as an absolute path without `.`, `..` or symbolic links in its existing part.
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
  if (ec) r = fs::absolute(p).lexically_normal();
  if (!r.has_filename() && r.has_parent_path() && r != r.root_path()) r = r.parent_path();
  return r;
}

// Whether `inner` is `outer` or lies below it (both resolved).
bool within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

// A folder that a crackle command finished: a run's or a post's (summary.json) or a sweep's
// (sweep.csv). Those are the only non-empty folders that are replaced.
bool writtenByCrackle(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "summary.json", ec) || fs::is_regular_file(dir / "sweep.csv", ec);
}

bool isEmptyFolder(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir, ec) && fs::is_empty(dir, ec) && !ec;
}

// The process id in a staging folder's mark, 0 when there is none.
long markedProcess(const fs::path& dir) {
  std::ifstream in(dir / kPartialMark);
  std::string word;
  long pid = 0;
  if (in >> word >> pid && word == "crackle") return pid;
  return 0;
}

// A live crackle process of that id (an id reused by another program does not count).
bool processAlive(long pid) {
  if (pid <= 0 || pid == static_cast<long>(getpid())) return false;  // ours: left by an earlier one
  if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM) return false;
  std::ifstream comm("/proc/" + std::to_string(pid) + "/comm");
  std::string name;
  return !(comm >> name) || name.rfind("crackle", 0) == 0;
}

void mark(const fs::path& staging) {
  writeFileChecked((staging / kPartialMark).string(), "crackle " + std::to_string(getpid()) + "\n");
}

void checkReplaceable(const fs::path& target, const std::string& shown) {
  std::error_code ec;
  const fs::file_status st = fs::status(target, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st))
    throw InputError(Place{shown}, "the output folder exists and is not a folder; choose another --out");
  if (!isEmptyFolder(target) && !writtenByCrackle(target))
    throw InputError(Place{shown},
                     "the output folder is not empty and no crackle command wrote it (it holds no "
                     "summary.json or sweep.csv); crackle replaces only a folder of its own results: "
                     "choose another --out, or remove the folder first");
}

std::string reason(const std::error_code& ec) { return ec.message(); }

}  // namespace

OutputFolder::OutputFolder(const std::string& out, const std::vector<std::string>& inputs, bool resume) {
  fs::path p = fs::path(out).lexically_normal();
  if (!p.empty() && !p.has_filename()) p = p.parent_path();  // "out/x/" -> "out/x"
  const std::string shown = p.string();
  if (p.empty() || p == "." || p == ".." || p.filename() == "." || p.filename() == ".." || p == p.root_path())
    throw InputError(Place{out.empty() ? std::string("--out") : out},
                     "not a folder crackle can write its results into "
                     "(it would replace the folder itself); name a "
                     "folder, e.g. --out out/run1");
  std::error_code ec;
  // A link to a folder: its target is replaced, and the link stays.
  if (fs::is_symlink(p, ec)) p = resolved(p);
  const fs::path abs = resolved(p);
  if (within(resolved(fs::current_path()), abs))
    throw InputError(Place{shown}, "the output folder holds the working folder; choose another --out");
  for (const std::string& input : inputs) {
    if (input.empty()) continue;
    if (within(resolved(input), abs))
      throw InputError(Place{shown}, "the output folder holds '" + input +
                                         "', which this command reads, and would be replaced; choose another --out");
  }
  checkReplaceable(p, shown);

  target_ = p.string();
  staging_ = target_ + ".partial";
  const fs::path staging(staging_);
  if (fs::exists(fs::symlink_status(staging, ec))) {
    const long pid = markedProcess(staging);
    if (pid > 0 && processAlive(pid))
      throw InputError(Place{staging_}, "crackle process " + std::to_string(pid) +
                                            " is writing this folder now (for --out " + shown +
                                            "); wait for it, or choose another --out");
    if (!fs::is_directory(fs::symlink_status(staging, ec)) || (pid == 0 && !isEmptyFolder(staging)))
      throw InputError(Place{staging_}, "is in the way of the output folder " + shown +
                                            " (crackle writes there first) and is not crackle's; remove it");
    if (resume) {
      keep_ = true;  // the stopped run's files and checkpoint outlive a failed restart
      mark(staging);
      return;
    }
    fs::remove_all(staging, ec);  // what a stopped command left
    if (ec) throw std::runtime_error(staging_ + ": cannot remove the folder a stopped run left: " + reason(ec));
  }
  if (resume)
    throw InputError(Place{staging_}, "there is no stopped run of --out " + shown +
                                          " to continue (crackle run writes it there and keeps it when stopped)");
  fs::create_directories(staging, ec);
  if (ec || !fs::is_directory(staging))
    throw std::runtime_error(staging_ + ": cannot create the folder: " + (ec ? reason(ec) : "not a folder"));
  mark(staging);
}

OutputFolder::~OutputFolder() {
  if (committed_ || keep_ || staging_.empty()) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputFolder::commit() {
  const fs::path staging(staging_), target(target_);
  try {
    checkReplaceable(target, target_);  // it may have changed while the command ran
  } catch (...) {
    keep_ = true;  // the results stay where they are
    throw;
  }
  std::error_code ec;
  fs::remove(staging / kPartialMark, ec);
  auto fail = [&](const std::string& what, int err) {
    keep_ = true;
    try {
      mark(staging);
    } catch (const std::exception&) {
    }
    throw std::runtime_error(staging_ + ": cannot rename to " + target_ + ": " + what + std::strerror(err) +
                             " (the results are in " + staging_ + ")");
  };
  // No OUT, or an empty one: a plain rename (POSIX replaces an empty folder).
  if (!fs::exists(fs::symlink_status(target, ec)) || isEmptyFolder(target)) {
    if (::rename(staging_.c_str(), target_.c_str()) == 0) {
      committed_ = true;
      return;
    }
    if (errno != ENOTEMPTY && errno != EEXIST) fail("", errno);
  }
  // An earlier OUT: swapped with the new one in one step, then removed.
  std::string old = staging_;
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
    if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) fail("", errno);
    // A file system without exchange: the earlier OUT moves aside first.
    old = target_ + ".replaced." + std::to_string(getpid());
    if (::rename(target_.c_str(), old.c_str()) != 0) fail("cannot move the earlier folder aside: ", errno);
    if (::rename(staging_.c_str(), target_.c_str()) != 0) {
      const int err = errno;
      ::rename(old.c_str(), target_.c_str());
      fail("", err);
    }
  }
  committed_ = true;
  fs::remove_all(old, ec);
  if (ec) std::cerr << "crackle: warning: " << old << ": cannot remove the replaced results: " << reason(ec) << "\n";
}

}  // namespace crackle
