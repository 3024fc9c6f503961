// crackle bench: deterministic performance cases on structured plates (docs/performance.md).
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <yaml-cpp/yaml.h>
#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "bare_elastic_loop.hpp"
#include "bench_catalog.hpp"
#include "commands.hpp"
#include "crackle/discretise.hpp"
#include "crackle/energy_balance.hpp"
#include "crackle/process.hpp"
#include "crackle/runner.hpp"
#include "crackle/scene.hpp"
#include "crackle/simulation.hpp"
#include "crackle/structured_mesh.hpp"
#include "crackle/thread_adapter.hpp"
#include "crackle/vector_loops.hpp"
#include "errors.hpp"
#include "parse.hpp"
#include "peak_probe.hpp"

namespace po = boost::program_options;

namespace crackle::cli {
namespace {

// Resident memory of this process, bytes.
std::size_t residentBytes() {
  std::ifstream f("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  f >> pages >> resident;
  return resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

struct Case {
  std::string name;
  bool cracks;
  bool fragmenting;         // weak rock stretched and squeezed: breakage and contact active
  bool fluid = false;       // fluid injected into a central notch grows a hydraulic fracture
  bool geophones = false;   // 100 receivers sampled every 1 us (their cost: the events stage)
  bool flow = false;        // with viscous flow in the fracture (fracture_flow) instead of one pressure
  bool loaded = false;      // intact_fdem at 1e4 on one and on two threads beside a busy process
  bool scalar = false;      // the plugins' scalar loops, not their vectorised ones
  bool track_work = false;  // the crack laws keep their work (track_work: true)
};

// A process that keeps one core busy (a build's compiler, another user's job) while the loaded
// case runs: a child spinning until it is killed, or at the latest after ten minutes, or when the
// bench dies.
class BusyProcess {
 public:
  BusyProcess() {
    pid_ = fork();
    if (pid_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      alarm(600);
      volatile unsigned long spin = 0;
      for (;;) spin = spin + 1;
    }
  }
  ~BusyProcess() {
    if (pid_ <= 0) return;
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  BusyProcess(const BusyProcess&) = delete;
  BusyProcess& operator=(const BusyProcess&) = delete;

 private:
  pid_t pid_ = -1;
};

// A notch of four cells along the plate's middle line y = size / 2 (a grid line for even n):
// the fluid's source, a pre-existing fracture open by a tenth of a millimetre.
void addNotch(MeshData& mesh, double size, double h) {
  std::vector<Index> on;
  for (Index v = 0; v < static_cast<Index>(mesh.x.size()); ++v)
    if (std::abs(mesh.y[v] - 0.5 * size) < 1e-9 * h && std::abs(mesh.x[v] - 0.5 * size) <= 2.0 * h + 1e-9 * h)
      on.push_back(v);
  std::sort(on.begin(), on.end(), [&](Index a, Index b) { return mesh.x[a] < mesh.x[b]; });
  const Index group = static_cast<Index>(mesh.edge_group_names.size());
  mesh.edge_group_names.push_back("notch");
  for (std::size_t k = 0; k + 1 < on.size(); ++k) {
    mesh.edges.push_back({on[k], on[k + 1]});
    mesh.edge_group.push_back(group);
  }
}

template <class Base>
std::shared_ptr<Base> make(const std::string& type, const std::string& yaml) {
  Diagnostics d;
  const TypeEntry* e = Registry::instance().find(Base::kKind, type);
  if (!e) throw InputError(Registry::instance().unknownTypeMessage(Base::kKind, type));
  ParamSpec spec = e->params;
  Params p = validate(spec, YAML::Load(yaml), "<bench>", type, d);
  d.throwIfAny();
  return Registry::instance().create<Base>(type, p, "rock");
}

// One case at one size, set up and ready to step, with its timings so far.
struct Run {
  Simulation sim;
  RunContext ctx;
  std::unique_ptr<BareElasticLoop> bare;
  int threads = 1;
  bool scalar = false;  // the plugins' scalar loops
  Index triangles = 0;
  double h = 0.0;
  long steps = 0;
  double bytes_per_triangle = 0.0;
  double wall = 0.0, best_block = std::numeric_limits<double>::infinity();
  double bare_wall = 0.0, bare_best = std::numeric_limits<double>::infinity();
  // The per-step guard a run keeps on (the energy balance, at a scene's default settings), and
  // its own seconds: timed inside the same steps, its share does not depend on the machine's
  // phases as a comparison of two runs does.
  std::unique_ptr<EnergyBalance> guard;
  double guard_wall = 0.0;
  long done = 0;
  std::unique_ptr<ThreadAdapter> adapter;  // the loaded case's third run: the count as `crackle run` adapts it
};

// Timed in kBlocks equal blocks as well: on a shared machine the fastest block is the speed the
// code reaches, the whole run what a user saw.
constexpr long kBlocks = 20;

// The discretisation of the plate: one material; with cracks, intact-rock crack elements on
// every edge and, for the fluid case, the notch as a pre-existing fracture.
DiscretiseOptions plateOptions(const Case& c, const MeshData& mesh) {
  DiscretiseOptions opt;
  opt.material_names = {"rock"};
  opt.region_material = {0};
  if (c.cracks) {
    opt.crack_law_names = {"rock"};
    opt.region_crack_law = {0};
    opt.group_crack_law.assign(mesh.edge_group_names.size(), kNone);
    opt.group_interface.assign(mesh.edge_group_names.size(), Interface::IntactRock);
    if (c.fluid) {
      opt.group_crack_law.back() = kPreExistingLaw;
      opt.group_interface.back() = Interface::PreExisting;
      opt.group_aperture.assign(mesh.edge_group_names.size(), 0.0);
      opt.group_aperture.back() = 1e-4;
    }
  }
  return opt;
}

// The weak rock of the fragmenting and hydrofrac cases. Its fracture energies scale with the
// element size (0.5 and 2.5 J/m^2 at h = 1/71 m), so that the softening opening spans the same
// share of an element at every size: the same problem in element units, which breaks as far
// in as many steps.
std::shared_ptr<CrackLaw> weakRock(double h, const std::string& work) {
  const double scale = h * 71.0;
  return make<CrackLaw>("mixed_mode", "{tensile_strength: 2 MPa, cohesion: 6 MPa, friction_angle: 30 deg, G_I: " +
                                          std::to_string(0.5 * scale) + " J/m^2, G_II: " + std::to_string(2.5 * scale) +
                                          " J/m^2, penalty_factor: 10" + work + "}");
}

// The case's material, crack laws and processes.
void addPhysics(Simulation& sim, const Case& c, double h) {
  sim.setMaterials({make<BulkLaw>("neo_hookean", "{E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.1}")});
  const std::string work = c.track_work ? ", track_work: true" : "";
  if (c.fluid) {
    // The intact case's plate of weak rock under in-situ stress (sigma_yy = -2 MPa across the
    // notch, sigma_xx = -4 MPa along it; absorbing outer edges), water pumped into the notch at
    // Q = 1e-2 m^2/s per metre: the well pressurises, breaks down and drives a hydraulic fracture
    // along x that the confinement holds in the plate; closed broken faces touch through penalty
    // contact. The same scene for both drivers: hydrofrac (injection, one pressure) and
    // hydrofrac_flow (fracture_flow, water's viscosity along the fracture, its sub-steps in the
    // fluid_flow stage). Both at a fifth of water's bulk modulus, as the KGD
    // verification scene: at 2.2 GPa the spring of the fluid in a thin full element (K_f L /
    // (a m), docs/fluid.md) needs a step below the solid's. The confinement and the contact are
    // what keep it a hydraulic fracture: a free plate splits, its halves pushed apart with no
    // contact between the faces.
    sim.setCrackLaws({weakRock(h, work)});
    sim.addProcess(make<Load>("in_situ_stress", "{xx: -4 MPa, yy: -2 MPa, boundary: [outer]}"));
    sim.addProcess(make<Load>("absorbing_boundary", "{boundary: [outer]}"));
    sim.addProcess(make<Contact>("penalty_contact", "{friction: 0.6}"));
    const std::string fluid = "{source: notch, rate: 1e-2 m^2/s, fluid_bulk_modulus: 0.44 GPa";
    sim.addProcess(c.flow ? make<FluidDriver>("fracture_flow", fluid + ", viscosity: 1 mPa s}")
                          : make<FluidDriver>("injection", fluid + "}"));
  } else if (c.fragmenting) {
    // Weak rock that its initial velocity (below) breaks up, in tension and in shear; the
    // fragments collide and slide on each other through the contact stage.
    sim.setCrackLaws({weakRock(h, work)});
    sim.addProcess(make<Contact>("penalty_contact", "{friction: 0.6}"));
  } else if (c.cracks) {
    // Strong enough that nothing breaks: the intact FDEM cost.
    sim.setCrackLaws(
        {make<CrackLaw>("mixed_mode",
                        "{tensile_strength: 1 GPa, cohesion: 2 GPa, friction_angle: 30 deg, G_I: 1e5 J/m^2, "
                        "G_II: 1e5 J/m^2, penalty_factor: 10" +
                            work + "}")});
  }
  if (c.geophones)
    sim.addProcess(
        make<Monitor>("geophones", "{line: {from: [0.005, 0.5], to: [0.995, 0.5], count: 100}, every: 1 us}"));
}

// A smooth initial velocity field, so that every element deforms; the fluid case starts at rest.
// The fragmenting case's field has cells of 16 elements that alternately expand and contract, at
// 0.5 m/s (a stress of about rho c_p v = 5 MPa, 2.5 times the tensile strength): with the
// fracture energies scaled to h, the same problem in element units at every mesh size, in which
// about 5 % of the crack elements break within the first hundred steps and the fragments press
// and slide on each other, whatever the case's number of steps.
void setInitialVelocity(Model& m, const Case& c, double h, double size) {
  const double wavenumber = 2.0 * M_PI / (16.0 * h), amplitude = 0.5;
  for (Index i = 0; i < m.nodes.size() && !c.fluid; ++i) {
    const double X = m.nodes.X[i], Y = m.nodes.Y[i];
    if (c.fragmenting) {
      m.nodes.vx[i] = amplitude * std::sin(wavenumber * X) * std::cos(wavenumber * Y);
      m.nodes.vy[i] = amplitude * std::cos(wavenumber * X) * std::sin(wavenumber * Y);
    } else {
      m.nodes.vx[i] = 0.01 * std::sin(3.1 * X / size) * std::cos(2.3 * Y / size);
      m.nodes.vy[i] = 0.01 * std::cos(1.7 * X / size) * std::sin(2.9 * Y / size);
    }
  }
}

std::unique_ptr<Run> setUp(const Case& c, Index target_triangles, bool with_guard) {
  auto run = std::make_unique<Run>();
  Simulation& sim = run->sim;
  // Square plate of about target_triangles triangles (two per cell).
  // (an even number of cells for the fluid case, whose notch lies on the middle grid line).
  const Index n0 = static_cast<Index>(std::lround(std::sqrt(target_triangles / 2.0)));
  const Index n = c.fluid ? 2 * (n0 / 2) : n0;
  const double size = 1.0, h = size / n;
#ifdef __GLIBC__
  // Freed pages of the previous case back to the system: otherwise this case reuses them and
  // its growth of resident memory reads low.
  malloc_trim(0);
#endif
  const std::size_t rss0 = residentBytes();
  MeshData mesh = structuredRectangle(n, n, 0, 0, size, size);
  if (c.fluid) addNotch(mesh, size, h);
  const DiscretiseOptions opt = plateOptions(c, mesh);
  Model& m = sim.model();
  discretise(mesh, opt, m);
  // The elastic case runs beside the same physics as one plain loop, block for block.
  const std::size_t rss_before_bare = residentBytes();
  if (!c.cracks) run->bare = std::make_unique<BareElasticLoop>(mesh, 30e9, 0.25, 2700.0, 0.1, size);
  const std::size_t bare_bytes = residentBytes() - rss_before_bare;  // not the framework's
  mesh = MeshData{};
  addPhysics(sim, c, h);
  sim.initialise(run->ctx);
  std::string who;
  sim.setAutomaticTimeStep(0.5, who);
  const Index nt = m.triangles.size();
  // About 1e8 triangle-steps per case: 5-30 s at the speeds this machine reaches.
  const long steps = std::max<long>(20, static_cast<long>(1e8 / nt));
  setInitialVelocity(m, c, h, size);
  if (with_guard) run->guard = std::make_unique<EnergyBalance>(sim, EnergyGuardSettings{});
  const std::size_t rss1 = residentBytes();
  run->triangles = nt;
  run->scalar = c.scalar;
  run->h = h;
  run->steps = steps;
  run->bytes_per_triangle = static_cast<double>(rss1 - rss0 - bare_bytes) / nt;
  return run;
}

// Block b of kBlocks: its share of the steps, then as many of the bare loop.
void runBlock(Run& r, long b) {
  if (r.adapter) r.adapter->resume();
  else setThreads(r.threads);
  setVectorLoops(!r.scalar);
  auto seconds = [](auto t0) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const long n_b = r.steps * (b + 1) / kBlocks - r.steps * b / kBlocks;
  auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < n_b; ++k) {
    r.sim.step(r.ctx);
    if (r.adapter) r.adapter->afterStep();
    if (r.guard) {
      const auto g0 = std::chrono::steady_clock::now();
      r.guard->afterStep(r.steps - ++r.done);
      r.guard_wall += seconds(g0);
    }
  }
  const double w = seconds(t0);
  r.wall += w;
  r.best_block = std::min(r.best_block, w / static_cast<double>(n_b));
  if (r.bare) {
    t0 = std::chrono::steady_clock::now();
    r.bare->run(n_b, r.sim.model().dt);
    const double wb = seconds(t0);
    r.bare_wall += wb;
    r.bare_best = std::min(r.bare_best, wb / static_cast<double>(n_b));
  }
}

// Per triangle-step.
double bestCost(const Run& r) { return r.best_block / static_cast<double>(r.triangles); }
double wholeCost(const Run& r) { return r.wall / (static_cast<double>(r.triangles) * static_cast<double>(r.steps)); }

// The last row's wet_elements of the fluid series (0 without fluid).
double wetElements(const Model& m) {
  for (const auto& s : m.series)
    if (s.name == "fluid" && !s.rows.empty()) return s.rows.back();
  return 0.0;
}

// Floating-point operations and bytes per triangle-step of the loops every case runs, counted from
// the code (docs/performance.md, "Roofline"): a damped neo-Hookean triangle, an intact mixed-mode
// crack element, a node's two passes (velocity update with the viscous work, position update).
// Bytes: what each loop streams from its arrays once a step (the tiles' node data cached between
// the bulk and crack loops), not counting the contact, fluid and recording stages.
struct LoopCounts {
  double flops, bytes;
};
constexpr LoopCounts kDampedTriangle{160, 60}, kCrackElement{98, 82}, kNode{23, 216};

LoopCounts perTriangleStep(const Model& m) {
  const double nt = static_cast<double>(m.triangles.size());
  const double cracks = static_cast<double>(m.cracks.size()) / nt, nodes = static_cast<double>(m.nodes.size()) / nt;
  return {kDampedTriangle.flops + cracks * kCrackElement.flops + nodes * kNode.flops,
          kDampedTriangle.bytes + cracks * kCrackElement.bytes + nodes * kNode.bytes};
}

nlohmann::json report(const Case& c, const Run& r, const Run& smallest, const Run& first_threads, int threads,
                      const Ceilings& ceilings) {
  const Simulation& sim = r.sim;
  const Model& m = sim.model();
  const Index nt = r.triangles;
  nlohmann::json stages;
  for (size_t s = 0; s < static_cast<size_t>(Stage::Count); ++s)
    stages[toString(static_cast<Stage>(s))] = sim.stageSeconds()[s];
  long contact_active = 0;
  for (const auto& p : sim.processes()) contact_active += p->stage() == Stage::Contact;
  nlohmann::json result = {{"name", c.name},
                           {"contact_stage", contact_active > 0},
                           {"triangles", nt},
                           {"crack_elements", m.cracks.size()},
                           {"nodes", m.nodes.size()},
                           {"element_size_m", r.h},
                           {"threads", threads},
                           {"steps", r.steps},
                           {"wall_s", r.wall},
                           {"element_steps_per_s", 1.0 / wholeCost(r)},
                           {"best_block_element_steps_per_s", 1.0 / bestCost(r)},
                           {"bytes_per_triangle", r.bytes_per_triangle},
                           {"registry_bytes_per_triangle", static_cast<double>(modelBytes(m)) / nt},
                           {"broken_crack_elements", sim.brokenCount()},
                           {"wet_crack_elements", wetElements(m)},
                           {"stage_seconds", stages},
                           // The sizes of a case run their blocks in turn, in one process: these ratios do not
                           // mix phases of a noisy machine.
                           {"cost_vs_smallest_size", bestCost(r) / bestCost(smallest)},
                           {"whole_loop_cost_vs_smallest_size", wholeCost(r) / wholeCost(smallest)},
                           // Against the same size on the first --threads count, likewise.
                           {"speed_up", bestCost(first_threads) / bestCost(r)}};
  // The roofline: the fastest block's rate of the counted operations against one core's peak and
  // against the memory roof (the counted bytes at the measured bandwidth), per thread.
  const LoopCounts counts = perTriangleStep(m);
  const double gflops = counts.flops / bestCost(r) / 1e9 / threads;
  const double roof = std::min(ceilings.gflops, counts.flops / counts.bytes * ceilings.stream_gbps);
  result["roofline"] = {{"flops_per_triangle_step", counts.flops},
                        {"bytes_per_triangle_step", counts.bytes},
                        {"gflops_per_thread", gflops},
                        {"fraction_of_peak", gflops / ceilings.gflops},
                        {"fraction_of_roof", gflops / roof}};
  if (r.bare) {
    // Per triangle-step, fastest blocks against fastest blocks, measured in the same run.
    result["bare_loop_element_steps_per_s"] = static_cast<double>(nt) / r.bare_best;
    result["bare_loop_wall_s"] = r.bare_wall;
    result["cost_vs_bare_loop"] = r.best_block / r.bare_best;
  }
  if (r.guard) {
    result["guard_seconds"] = r.guard_wall;
    result["guard_cost_fraction"] = r.guard_wall / (r.wall - r.guard_wall);
    result["guard_energy_relative_residual"] = r.guard->summary().value("max_relative_residual", 0.0);
  }
  return result;
}

// A committed scene, run from its start to `until` seconds of simulated time in kBlocks blocks
// of steps, into a scratch folder (the guards of crackle run aside: the steps alone).
nlohmann::json benchScene(const std::string& name, const std::string& file, double until, int requested,
                          PluginLoader& loader) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("crackle-bench-" + std::to_string(getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  nlohmann::json result;
  {
    auto scene = loadScene(file, {}, dir.string(), loader);
    const int threads = setThreads(requested);
    Simulation& sim = *scene->sim;
    Model& m = sim.model();
    // Blocks of simulated time: the automatic step shrinks as elements break, so the steps to
    // `until` are counted as they are made.
    until = std::min(until, scene->end_time);
    long steps = 0;
    double wall = 0.0, best = std::numeric_limits<double>::infinity();
    for (long b = 0; b < kBlocks; ++b) {
      const double block_end = until * static_cast<double>(b + 1) / kBlocks;
      long n_b = 0;
      const auto t0 = std::chrono::steady_clock::now();
      for (; m.time < block_end - 1e-9 * m.dt && steps + n_b < scene->max_steps; ++n_b) sim.step(scene->ctx);
      const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      wall += w;
      steps += n_b;
      if (n_b > 0) best = std::min(best, w / static_cast<double>(n_b));
    }
    const double nt = static_cast<double>(m.triangles.size());
    nlohmann::json stages;
    for (size_t k = 0; k < static_cast<size_t>(Stage::Count); ++k)
      stages[toString(static_cast<Stage>(k))] = sim.stageSeconds()[k];
    result = {{"name", name},
              {"scene", file},
              {"triangles", m.triangles.size()},
              {"crack_elements", m.cracks.size()},
              {"threads", threads},
              {"dt_s", m.dt},
              {"steps", steps},
              {"simulated_time_s", m.time},
              {"scene_steps", scene->max_steps},
              {"wall_s", wall},
              {"ns_per_triangle_step", 1e9 * wall / (nt * static_cast<double>(steps))},
              {"best_block_ns_per_triangle_step", 1e9 * best / nt},
              {"broken_crack_elements", sim.brokenCount()},
              {"stage_seconds", stages}};
  }
  fs::remove_all(dir);
  return result;
}

// The command line of crackle bench.
struct BenchOptions {
  std::vector<int> thread_counts;
  std::string size = "default";
  std::vector<std::string> only;  // --case: empty for every case
  bool json = false;
  bool guards = true;
  std::vector<Index> sizes;  // the plates' triangles, by --size
  // Whether --case names `name`; with `by_default`, also when no --case was given.
  bool named(const std::string& name, bool by_default) const {
    return (by_default && only.empty()) || std::find(only.begin(), only.end(), name) != only.end();
  }
};

// Reads the command line into o; false after --help (printed), an InputError when it is wrong.
bool parseBenchOptions(int argc, char** argv, BenchOptions& o) {
  po::options_description opts(
      "crackle bench [--json] [--threads N]... [--size default|large|small] [--case NAME]... [--no-guards]");
  opts.add_options()("help,h", "this help")("json", "print the cases as JSON")(
      "threads,t", po::value(&o.thread_counts)->composing(),
      "OpenMP threads (default 1); given several times, each case runs with each count, their blocks "
      "in turn, so that speed-ups come from one run")("size", po::value(&o.size),
                                                      "small: 1e4 triangles; default: 1e4 and 1e5; large: also 1e6")(
      "case", po::value(&o.only)->composing(),
      "run only these cases (elastic, intact_fdem, fragmenting_contact, hydrofrac, hydrofrac_flow, "
      "elastic_geophones, loaded_machine, intact_fdem_scalar, *_track_work, catalogue_read); intact_fdem and "
      "intact_fdem_scalar (the "
      "plugins' scalar loops) and intact_fdem_track_work run their blocks in turn, as do hydrofrac, "
      "hydrofrac_flow and hydrofrac_track_work, fragmenting_contact and fragmenting_contact_track_work, and "
      "elastic and elastic_geophones; "
      "loaded_machine runs intact_fdem at 1e4 on 1 and 2 threads, and 2 adapting as crackle run does, beside a process "
      "it keeps busy; example1 "
      "(only when named) runs the seed's example 1 as committed to 2.5 ms, past its breakdown; catalogue_read "
      "reads a catalogue of 1e5, 1e6 or 1e7 events (small, default, large) and reports its peak memory")(
      "no-guards", "run without the energy balance guard, which a run keeps on (its cost is reported)");
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, opts), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw InputError(Place{"crackle bench"}, e.what());
  }
  checkThreadCounts(vm, "crackle bench");
  if (vm.count("help")) {
    std::cout << opts << "\n";
    return false;
  }
  o.json = vm.count("json") > 0;
  o.guards = !vm.count("no-guards");
  o.sizes = {10000, 100000};
  if (o.size == "small") o.sizes = {10000};
  else if (o.size == "large") o.sizes = {10000, 100000, 1000000};
  else if (o.size != "default") throw InputError(Place{"crackle bench"}, "--size is small, default or large");
  return true;
}

// The plate cases in groups. Cases of one group run their blocks in turn, so that their ratio
// comes from the same phases of the machine: the two fluid drivers on the same scene.
std::vector<std::vector<Case>> caseGroups() {
  return {{{"elastic", false, false}, {"elastic_geophones", false, false, false, true}},
          {{"intact_fdem", true, false},
           {"intact_fdem_scalar", true, false, false, false, false, false, true},
           {"intact_fdem_track_work", true, false, false, false, false, false, false, true}},
          {{"fragmenting_contact", true, true},
           {"fragmenting_contact_track_work", true, true, false, false, false, false, false, true}},
          {{"hydrofrac", true, false, true},
           {"hydrofrac_flow", true, false, true, false, true},
           {"hydrofrac_track_work", true, false, true, false, false, false, false, true}},
          {{"loaded_machine", true, false, false, false, false, true}}};
}

// A plate case's line of the text output.
void printCase(const nlohmann::json& r) {
  std::cout << r["name"].get<std::string>() << "  triangles " << r["triangles"] << "  crack elements "
            << r["crack_elements"] << "  threads " << r["threads"] << "  steps " << r["steps"] << "  wall "
            << r["wall_s"].get<double>() << " s  " << r["element_steps_per_s"].get<double>() / 1e6
            << " M triangle-steps/s  " << r["bytes_per_triangle"].get<double>() << " B/triangle";
  if (r.contains("whole_loop_vs_one_thread"))
    std::cout << "  time vs one thread " << r["whole_loop_vs_one_thread"].get<double>();
  if (r.contains("threads_used")) std::cout << "  (adaptive: steps at " << r["threads_used"]["steps_at"].dump() << ")";
  std::cout << "\n" << std::flush;
}

// The group's reports, with each case's ratios to the others of its group: runs holds the chosen
// cases one after the other, each by thread count, then size.
void reportGroup(const std::vector<const Case*>& chosen, const std::vector<std::unique_ptr<Run>>& runs,
                 std::size_t thread_counts, std::size_t sizes, const BenchOptions& o, const Ceilings& ceilings,
                 nlohmann::json& out) {
  const bool loaded = chosen.front()->loaded;
  const std::size_t per_case = thread_counts * sizes;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Case& c = *chosen[i / per_case];
    const std::size_t first = i - i % per_case, j = i % per_case;
    const Run& smallest = *runs[first + j - j % sizes];
    auto r = report(c, *runs[i], smallest, *runs[first + j % sizes], runs[i]->threads, ceilings);
    if (c.geophones && !chosen.front()->geophones)
      // Recording against the same plate without it, same size and thread count, fastest blocks.
      r["cost_vs_elastic"] = bestCost(*runs[i]) / bestCost(*runs[j]);
    if (c.track_work)
      // Keeping the crack laws' work (the energy balance complete) against not, fastest blocks.
      r["cost_vs_without_track_work"] = bestCost(*runs[i]) / bestCost(*runs[j]);
    if (c.scalar)
      // The vectorised loops' speed-up over these, on the same plate, size and thread count, fastest blocks.
      r["vector_speed_up"] = bestCost(*runs[i]) / bestCost(*runs[j]);
    if (loaded)
      // Whole loops (what a user waits for), two threads against one, beside the same busy process.
      r["whole_loop_vs_one_thread"] = wholeCost(*runs[i]) / wholeCost(*runs[first]);
    if (runs[i]->adapter) r["threads_used"] = runs[i]->adapter->summary();
    if (c.flow && chosen.front()->fluid && !chosen.front()->flow)
      // Against the lumped driver on the same scene, size and thread count, fastest blocks.
      r["cost_vs_injection"] = bestCost(*runs[i]) / bestCost(*runs[j]);
    if (!o.json) printCase(r);
    out.push_back(r);
  }
}

// One group's chosen cases. Every size and thread count of them is set up first, then they run
// their blocks in turn: ratios between them (size scaling, speed-up, one driver against the
// other) come from the same phases of the machine.
void benchGroup(const std::vector<const Case*>& chosen, const BenchOptions& o, const Ceilings& ceilings,
                nlohmann::json& out) {
  // The loaded case: one and two threads at 1e4 triangles, whatever was asked.
  const bool loaded = chosen.front()->loaded;
  // The third loaded run starts at two threads and adapts its count as `crackle run` does.
  const std::vector<int> group_threads = loaded ? std::vector<int>{1, 2, 2} : o.thread_counts;
  const std::vector<Index> group_sizes = loaded ? std::vector<Index>{10000} : o.sizes;
  std::vector<std::unique_ptr<Run>> runs;  // case by case, then thread count, then size
  for (const Case* c : chosen)
    for (int requested : group_threads)
      for (Index n : group_sizes) {
        const int threads = setThreads(requested);
        runs.push_back(setUp(*c, n, o.guards));
        runs.back()->threads = threads;
        if (loaded && runs.size() % group_threads.size() == 0) {
          ThreadAdapter::Settings s;  // the environment's CRACKLE_THREAD_ADAPT is for runs, not this case
          runs.back()->adapter = std::make_unique<ThreadAdapter>(threads, threads, s);
        }
      }
  {
    std::unique_ptr<BusyProcess> busy;
    if (loaded) busy = std::make_unique<BusyProcess>();
    for (long b = 0; b < kBlocks; ++b)
      for (auto& r : runs) runBlock(*r, b);
  }
  reportGroup(chosen, runs, group_threads.size(), group_sizes.size(), o, ceilings, out);
}

// Reading a field catalogue: its peak memory beyond the events, and its speed.
void benchCatalogue(const BenchOptions& o, nlohmann::json& out) {
  auto r = benchCatalogRead(o.size == "small" ? 100000 : o.size == "large" ? 10000000 : 1000000);
  if (!o.json)
    std::cout << "catalogue_read  events " << r["events"] << "  wall " << r["wall_s"].get<double>() << " s  "
              << r["events_per_s"].get<double>() / 1e6 << " M events/s  peak "
              << r["peak_bytes_per_event"].get<double>() << " B/event, "
              << r["peak_bytes_per_event_beyond_catalogue"].get<double>() << " beyond the catalogue's "
              << r["catalogue_bytes_per_event"].get<double>() << "\n"
              << std::flush;
  out.push_back(r);
}

// The seed's example 1 as committed, past its breakdown (2.33 ms), on each --threads count.
void benchExample1(const BenchOptions& o, PluginLoader& loader, nlohmann::json& out) {
  for (int requested : o.thread_counts) {
    auto r = benchScene("example1", std::string(CRACKLE_SOURCE_DIR) + "/configs/hydrofrac/example1_clustering.yaml",
                        2.5e-3, requested, loader);
    if (!o.json)
      std::cout << "example1  triangles " << r["triangles"] << "  threads " << r["threads"] << "  steps " << r["steps"]
                << " of " << r["scene_steps"] << "  wall " << r["wall_s"].get<double>() << " s  "
                << r["ns_per_triangle_step"].get<double>() << " ns per triangle-step\n"
                << std::flush;
    out.push_back(r);
  }
}

// The cases as JSON with the machine's ceilings, or the ceilings' line after the text output.
void printSummary(const BenchOptions& o, const Ceilings& ceilings, const nlohmann::json& out) {
  const nlohmann::json machine = {{"peak_gflops_per_core", ceilings.gflops},
                                  {"stream_GB_per_s_per_core", ceilings.stream_gbps},
                                  {"probe_target", ceilings.target}};
  if (o.json)
    std::cout << nlohmann::json{{"cases", out}, {"vector_target", vectorTarget()}, {"machine", machine}}.dump(2)
              << "\n";
  else
    std::cout << "vectorised loops: " << vectorTarget() << "; one core's peak " << ceilings.gflops
              << " GFlop/s, STREAM triad " << ceilings.stream_gbps << " GB/s\n";
}

}  // namespace

int cmdBench(int argc, char** argv) {
  return guarded([&] {
    BenchOptions o;
    if (!parseBenchOptions(argc, argv, o)) return 0;
    PluginLoader loader;
    loader.loadDefault();
    if (o.thread_counts.empty()) o.thread_counts = {1};
    const Ceilings ceilings = measureCeilings();
    const std::vector<std::vector<Case>> groups = caseGroups();
    nlohmann::json out = nlohmann::json::array();
    for (const auto& group : groups) {
      std::vector<const Case*> chosen;
      for (const Case& c : group)
        if (o.named(c.name, true)) chosen.push_back(&c);
      if (!chosen.empty()) benchGroup(chosen, o, ceilings, out);
    }
    if (o.named("catalogue_read", true)) benchCatalogue(o, out);
    if (o.named("example1", false)) benchExample1(o, loader, out);  // only when asked for
    setVectorLoops(true);
    printSummary(o, ceilings, out);
    return 0;
  });
}

}  // namespace crackle::cli
