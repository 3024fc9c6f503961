#include "crackle/simulation.hpp"

#include "crackle/communicator.hpp"
#include "stage_clock.hpp"
#include "tile_schedule.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>
#include <sstream>

#include <omp.h>

namespace crackle {
namespace {

using Clock = std::chrono::steady_clock;

// A loop runs on several threads only with at least this many chunks of work: below that, a
// parallel region (and, on a busy machine, waiting for a descheduled thread) costs more than
// it gives.
constexpr Index kMinParallelTasks = 4;

// The batches of `groups` (laws) inside `within`, in memory order.
template <class Groups, class Task>
std::vector<Task> tasksWithin(const Groups& groups, Range within) {
  std::vector<Task> out;
  for (size_t g = 0; g < groups.size(); ++g)
    for (const Range& b : groups[g].batches) {
      const Range part{std::max(b.begin, within.begin), std::min(b.end, within.end)};
      if (!part.empty()) out.push_back({static_cast<Index>(g), part});
    }
  std::sort(out.begin(), out.end(), [](const Task& x, const Task& y) { return x.range.begin < y.range.begin; });
  return out;
}

// Deterministic sum over nodes: per-chunk partial sums added in chunk order.
template <class F>
double chunkedSum(Index n, F f) {
  const Index nchunks = (n + kChunk - 1) / kChunk;
  std::vector<double> partial(nchunks, 0.0);
#pragma omp parallel for schedule(static) if (nchunks > 1)
  for (Index c = 0; c < nchunks; ++c) {
    double s = 0;
    for (Index i = c * kChunk; i < std::min<Index>(n, (c + 1) * kChunk); ++i) s += f(i);
    partial[c] = s;
  }
  double total = 0;
  for (double p : partial) total += p;
  return total;
}

// An energy of the bulk laws (strainEnergy, prestressEnergy) summed over the triangles each
// material counts (`batches(i)`), chunk by chunk in a fixed order.
template <class Batches>
double overBulk(const Model& m, const std::vector<std::shared_ptr<BulkLaw>>& bulk,
                double (BulkLaw::*energy)(const Model&, Range) const, Batches batches) {
  double total = 0;
  for (size_t i = 0; i < m.materials.size(); ++i)
    for (const Range& r : batches(i))
      for (Index s = r.begin; s < r.end; s += kChunk)
        total += (bulk[i].get()->*energy)(m, {s, std::min<Index>(s + kChunk, r.end)});
  return total;
}

// The runs of `batches` whose elements are flagged in `owned`.
std::vector<Range> ownedRuns(const std::vector<Range>& batches, const std::vector<std::uint8_t>& owned) {
  std::vector<Range> out;
  for (const Range& b : batches)
    for (Index i = b.begin; i < b.end;) {
      while (i < b.end && !owned[i]) ++i;
      const Index start = i;
      while (i < b.end && owned[i]) ++i;
      if (i > start) out.push_back({start, i});
    }
  return out;
}

}  // namespace

Simulation::Simulation() = default;
Simulation::~Simulation() {
  // Objects made by plugins go first, while the model that they may point into still exists.
  processes_.clear();
  crack_.clear();
  bulk_.clear();
}

void Simulation::setMaterials(std::vector<std::shared_ptr<BulkLaw>> laws) { bulk_ = std::move(laws); }
void Simulation::setCrackLaws(std::vector<std::shared_ptr<CrackLaw>> laws) { crack_ = std::move(laws); }
void Simulation::addProcess(std::shared_ptr<Process> p) { processes_.push_back(std::move(p)); }

void Simulation::initialise(RunContext& ctx) {
  Model& m = model_;
  if (bulk_.size() != m.materials.size()) throw std::logic_error("one bulk law per material is needed");
  for (size_t i = 0; i < m.materials.size(); ++i) m.materials[i].law = bulk_[i].get();
  if (crack_.size() != m.crack_laws.size()) throw std::logic_error("one crack law per crack-law group is needed");
  for (size_t i = 0; i < m.crack_laws.size(); ++i) m.crack_laws[i].law = crack_[i].get();

  std::fill(m.nodes.fx.begin(), m.nodes.fx.end(), 0.0);
  std::fill(m.nodes.fy.begin(), m.nodes.fy.end(), 0.0);
  // Viscous forces apart only where a law has them: an undamped scene pays nothing.
  const bool viscous = std::any_of(bulk_.begin(), bulk_.end(), [](const auto& b) { return b->viscous(); });
  const auto nn = static_cast<size_t>(m.nodes.size());
  m.nodes.vfx.assign(viscous ? nn : 0, 0.0);
  m.nodes.vfy.assign(viscous ? nn : 0, 0.0);
  viscous_partial_.assign(viscous ? 2 * ((nn + kChunk - 1) / kChunk) : 0, 0.0);
  viscous_work_ = 0.0;
  // Lumped mass: a third of each triangle's mass to each of its nodes.
  std::fill(m.nodes.mass.begin(), m.nodes.mass.end(), 0.0);
  Triangles& T = m.triangles;
  for (Index t = 0; t < T.size(); ++t) {
    const double share = bulk_[T.material[t]]->density() * T.area0[t] / 3.0;
    for (Index n : T.nodes[t]) m.nodes.mass[n] += share;
  }
  const Partition& part = m.partition;
  updated_nodes_ = part.split() ? part.owned_nodes : m.nodes.size();
  if (part.split()) {
    if (!comm_) throw std::logic_error("a split model needs its ranks (Simulation::setCommunicator)");
    exchangeMasses();  // a ghost's triangles are not all here
    counted_bulk_.clear();
    for (const auto& g : m.materials) counted_bulk_.push_back(ownedRuns(g.batches, part.triangle_owned));
    counted_cracks_.clear();
    for (const auto& g : m.crack_laws) counted_cracks_.push_back(ownedRuns(g.batches, part.crack_owned));
  }
  ctx.comm = part.split() ? comm_ : nullptr;
  ctx.replica = part.split() ? replica_ : nullptr;

  buildWorkLists();

  for (size_t l = 0; l < m.crack_laws.size(); ++l)
    for (const Range& r : m.crack_laws[l].batches) crack_[l]->setup(m, r);

  // A process with nothing to do in this scene is dropped: the scene pays nothing for it.
  // On a split model each rank sets up on its part: a process is kept if any rank keeps it, so
  // that every rank runs the same processes (their collective calls pair up).
  std::vector<std::shared_ptr<Process>> kept;
  for (auto& p : processes_) {
    const bool keep = p->setup(m, ctx);
    if (ctx.comm ? ctx.comm->any(keep) : keep) kept.push_back(p);
  }
  processes_ = std::move(kept);
  process_dts_.reserve(processes_.size());
  // After the processes' setup, which fills the initial stress.
  T.has_initial_stress = false;
  for (Index t = 0; t < T.size() && !T.has_initial_stress; ++t)
    T.has_initial_stress = T.s0xx[t] != 0.0 || T.s0yy[t] != 0.0 || T.s0xy[t] != 0.0;
  if (ctx.comm) T.has_initial_stress = ctx.comm->any(T.has_initial_stress);  // the same loop everywhere
  orderByStage();
  flow_of_.assign(processes_.size(), nullptr);
  for (std::size_t i = 0; i < processes_.size(); ++i)
    if (auto* f = dynamic_cast<FluidDriver*>(processes_[i].get()); f && f->hasFlow()) flow_of_[i] = f;
  ctx.broke_this_step = &broke_;
  dt_over_mass_.reserve(static_cast<size_t>(m.nodes.size()));
  initialised_ = true;
}

void Simulation::buildWorkLists() {
  Model& m = model_;
  const Triangles& T = m.triangles;
  // Per colour, per tile, the batches of each law inside the tile's ranges.
  std::vector<Model::Tile> tiles = m.tiles;
  std::vector<Range> colours = m.tile_colours;
  if (tiles.empty()) {
    // A model built by hand: everything in one tile, run serially.
    tiles = {{{0, T.size()}, {0, m.cracks.size()}}};
    colours = {{0, 1}};
  }
  tiles_.clear();
  std::vector<Index> colour_first(1, 0);  // per colour, its first tile in tiles_ (and their count)
  std::vector<Index> curve;               // per tile, its place along the space-filling curve
  size_t most_tiles = 0;
  Index largest_crack_run = kChunk;
  has_crack_tasks_ = false;
  for (const Range& colour : colours) {
    for (Index k = colour.begin; k < colour.end; ++k) {
      TileWork w{tasksWithin<decltype(m.materials), Task>(m.materials, tiles[k].triangles),
                 tasksWithin<decltype(m.crack_laws), Task>(m.crack_laws, tiles[k].cracks)};
      if (w.bulk.empty() && w.cracks.empty()) continue;
      has_crack_tasks_ |= !w.cracks.empty();
      largest_crack_run = std::max(largest_crack_run, tiles[k].cracks.size());
      tiles_.push_back(std::move(w));
      curve.push_back(static_cast<size_t>(k) < m.tile_curve.size() ? m.tile_curve[k] : k);
    }
    most_tiles = std::max(most_tiles, tiles_.size() - static_cast<size_t>(colour_first.back()));
    colour_first.push_back(static_cast<Index>(tiles_.size()));
  }
  // Each tile of the step has its own slots (its index in tiles_), so that one parallel region
  // runs every colour; a tile's breakages fit in its own list: no allocation in the loop.
  const Index all_tiles = static_cast<Index>(tiles_.size());
  std::vector<double> work(tiles_.size(), 0.0);  // elements: a triangle costs about a crack element
  for (size_t k = 0; k < tiles_.size(); ++k)
    for (const auto* part : {&tiles_[k].bulk, &tiles_[k].cracks})
      for (const Task& t : *part) work[k] += static_cast<double>(t.range.size());
  std::vector<Index> along(curve.size());  // the tiles in the curve's order
  std::iota(along.begin(), along.end(), Index{0});
  std::sort(along.begin(), along.end(), [&](Index a, Index b) { return curve[a] < curve[b]; });
  const auto& C = m.cracks;
  schedule_ = std::make_unique<TileSchedule>();
  schedule_->build(colour_first, m.nodes.size(), updated_nodes_, kChunk, work, along, [&](Index k, auto visit) {
    for (const Task& t : tiles_[k].bulk)
      for (Index e = t.range.begin; e < t.range.end; ++e)
        for (Index n : T.nodes[e]) visit(n);
    for (const Task& t : tiles_[k].cracks)
      for (Index e = t.range.begin; e < t.range.end; ++e)
        for (Index n : C.nodes[e]) visit(n);
  });
  parallel_tiles_ = static_cast<Index>(most_tiles) >= kMinParallelTasks;
  broke_per_task_.assign(static_cast<size_t>(all_tiles), {});
  for (auto& b : broke_per_task_) b.reserve(static_cast<size_t>(largest_crack_run));
  broke_.reserve(static_cast<size_t>(m.cracks.size()));
  inverted_per_task_.assign(static_cast<size_t>(all_tiles), 0);
  seconds_per_task_.assign(static_cast<size_t>(all_tiles), {0.0, 0.0});
}

namespace {

// One part of the stable limit (bulk, crack springs, a process) and what sets it.
struct Limit {
  double dt = std::numeric_limits<double>::infinity();
  std::string who;
};

// The parts add their stiffness on the same masses: by Weyl's inequality the largest frequency
// of the sum is at most the sum of the parts' largest frequencies squared, so 1/dt^2 = sum of
// 1/dt_i^2 is safe even where the parts' critical elements share nodes. Summed in the parts'
// order, from `start`.
double addInverseSquare(double start, double dt) { return std::isfinite(dt) ? start + 1.0 / (dt * dt) : start; }

}  // namespace

double Simulation::stableTimeStep(std::string& who, bool worst) const {
  double fixed = 0.0;
  return stableTimeStep(who, worst, fixed);
}

double Simulation::stableTimeStep(std::string& who, bool worst, double& fixed_inverse_square) const {
  const Model& m = model_;
  std::vector<Limit> parts;
  auto scan = [&](const auto& groups, const auto& laws, auto describe) {
    Limit part;
    for (size_t i = 0; i < groups.size(); ++i)
      for (const Range& r : groups[i].batches) {
        Index crit = kNone;
        const double dt = laws[i]->stableTimeStep(m, r, crit);
        if (dt < part.dt) {
          part.dt = dt;
          std::ostringstream s;
          describe(s, crit, groups[i].name);
          part.who = s.str();
        }
      }
    parts.push_back(part);
  };
  scan(m.materials, bulk_, [&](std::ostream& s, Index t, const std::string& name) {
    s << globalName("triangle", t) << " of material '" << name << "' (size h = " << m.triangles.h[t] << " m)";
  });
  scan(m.crack_laws, crack_, [&](std::ostream& s, Index c, const std::string& name) {
    s << globalName("crack element", c) << " (penalty spring of crack law '" << name << "')";
  });
  for (const auto& p : processes_) {
    Limit part;
    part.dt = worst ? p->worstStableTimeStep(m, part.who) : p->stableTimeStep(m, part.who);
    part.who = p->typeName() + ": " + part.who;
    parts.push_back(part);
  }
  if (m.partition.split()) {
    // Each part's limit over every rank, named by the rank that holds it.
    std::vector<double> dts;
    for (const Limit& part : parts) dts.push_back(part.dt);
    comm_->min(dts.data(), static_cast<int>(dts.size()));
    for (size_t i = 0; i < parts.size(); ++i) {
      const int holder = comm_->rankOfMin(parts[i].dt);
      comm_->broadcast(parts[i].who, holder);
      parts[i].dt = dts[i];
    }
  }
  double inverse_square = 0.0;
  const Limit* dominant = nullptr;
  int finite = 0;
  for (const Limit& part : parts) {
    inverse_square = addInverseSquare(inverse_square, part.dt);
    if (&part == &parts[1]) fixed_inverse_square = inverse_square;  // bulk and crack parts: fixed
    if (!std::isfinite(part.dt)) continue;
    ++finite;
    if (!dominant || part.dt < dominant->dt) dominant = &part;
  }
  if (!dominant) {
    who = "nothing";
    return std::numeric_limits<double>::infinity();
  }
  who = dominant->who;
  if (finite > 1) who += ", combined with the other stages' limits (1/dt^2 = sum of 1/dt_i^2)";
  return 1.0 / std::sqrt(inverse_square);
}

void Simulation::setTimeStep(double dt, const Place& where) {
  std::string who;
  const double limit = stableTimeStep(who, true);
  if (!(dt > 0)) throw InputError(where, "the time step must be positive");
  if (dt > limit) {
    std::ostringstream s;
    s << "time step " << dt << " s exceeds the stable limit " << limit << " s set by " << who
      << "; use a step of at most " << limit << " s, or leave 'dt' out for the automatic step";
    throw InputError(where, s.str());
  }
  model_.dt = dt;
  automatic_safety_ = 0.0;
}

double Simulation::setAutomaticTimeStep(double safety, std::string& who) {
  // The bulk and crack parts do not change: followStableStep starts from their sum as summed
  // here, so that unchanged process limits give this step to the bit.
  const double limit = stableTimeStep(who, false, fixed_inverse_square_);
  automatic_safety_ = safety;
  model_.dt = safety * limit;
  return limit;
}

void Simulation::followStableStep() {
  double inverse_square = fixed_inverse_square_;
  std::string who;
  std::vector<double>& dts = process_dts_;  // reserved in initialise(): no allocation in the step
  dts.clear();
  for (const auto& p : processes_) dts.push_back(p->stableTimeStep(model_, who));
  if (model_.partition.split() && !dts.empty()) comm_->min(dts.data(), static_cast<int>(dts.size()));
  for (double dt : dts) inverse_square = addInverseSquare(inverse_square, dt);
  if (inverse_square > 0.0) model_.dt = std::min(model_.dt, automatic_safety_ / std::sqrt(inverse_square));
}

// The processes run in the order of their Stage (process.hpp), the data flow's: contact, fluid,
// detectors, outputs, then loads and boundaries; within a stage, in the scene's order.
void Simulation::orderByStage() {
  std::stable_sort(processes_.begin(), processes_.end(), [](const auto& a, const auto& b) {
    return static_cast<int>(a->stage()) < static_cast<int>(b->stage());
  });
}

// One step, each line a stage in order (as LAMMPS' Verlet::run): the clock charges each stage
// the wall time since the previous one, so that no stage times itself.
void Simulation::step(RunContext& ctx) {
  StageClock clock(stage_seconds_);
  addTileForces(clock);     // bulk and crack-element forces, tile by tile; the broken elements
  addProcessForces(clock);  // processes_ in orderByStage's order, each fluid driver's flow after it
  integrate(clock);         // v += dt f / m, the constraints, u += dt v; t += dt
  for (const auto& p : processes_) {
    p->afterStep(model_, ctx);  // detectors and records: events, probes
    clock.lap(p->stage());
  }
  if (automatic_safety_ > 0.0) {
    const bool broke = !broke_.empty();
    if (model_.partition.split() ? comm_->any(broke) : broke) followStableStep();  // new faces may touch
  }
}

void Simulation::addProcessForces(StageClock& clock) {
  for (std::size_t i = 0; i < processes_.size(); ++i) {
    processes_[i]->addForces(model_);
    clock.lap(processes_[i]->stage());
    if (FluidDriver* f = flow_of_[i]) {
      f->advanceFlow(model_);
      clock.lap(Stage::FluidFlow);
    }
  }
}

void Simulation::integrate(StageClock& clock) {
  Model& m = model_;
  // The velocity update, the constraints and the position update in one parallel region (the
  // constraints, plugin code, on one thread between two barriers): a region each woke the
  // threads twice more a step.
  prepareRates();
  std::exception_ptr failed;
  double nonfinite = 0.0;
#pragma omp parallel if (m.nodes.size() >= kMinParallelTasks * kChunk)
  {
    const Range chunks = nodeChunks();
    updateVelocities(chunks);
#pragma omp barrier
#pragma omp single
    {
      sumViscousWork();
      clock.lap(Stage::Other);
      try {
        for (const auto& p : processes_) {
          p->constrain(m);
          clock.lap(p->stage());
        }
      } catch (...) {
        failed = std::current_exception();
      }
    }
    if (!failed) {
      const double dt = m.dt;
      const double* __restrict vx = m.nodes.vx.data();
      const double* __restrict vy = m.nodes.vy.data();
      double* __restrict ux = m.nodes.ux.data();
      double* __restrict uy = m.nodes.uy.data();
      const Index first = chunks.begin * kChunk, end = std::min(updated_nodes_, chunks.end * kChunk);
      // v - v is 0 for a finite v, NaN for an infinite or NaN one, and a sum of them 0 or NaN
      // in any order: a check that vectorises (std::isfinite kept the pass one node at a time).
      double mine = 0.0;
#pragma omp simd reduction(+ : mine)
      for (Index i = first; i < end; ++i) {
        ux[i] += dt * vx[i];
        uy[i] += dt * vy[i];
        const double s = vx[i] + vy[i];
        mine += s - s;
      }
#pragma omp atomic
      nonfinite += mine;
    }
  }
  if (failed) std::rethrow_exception(failed);
  m.time += m.dt;
  ++m.step;
  clock.lap(Stage::Other);
  if (m.partition.split()) exchangeHalo(clock);
  if (!(nonfinite == 0.0)) {
    std::ostringstream s;
    s << "non-finite velocity at step " << m.step << ", t = " << m.time << " s";
    throw InstabilityError(s.str());
  }
}

void Simulation::addTileForces(StageClock& clock) {
  // Forces start at zero: the velocity update of the previous step cleared them as it read
  // them (one pass over the nodes less), and initialise() cleared them before the first step.
  // Tile by tile (a tile's triangles, then its crack elements, whose nodes are then in cache),
  // colour by colour: no two tiles of a colour share a node. With crack elements, each tile
  // clocks its two parts.
  Model& m = model_;
  broke_.clear();
  const bool clock_tiles = has_crack_tasks_;
  // One parallel region for all colours, and no barrier between them: each thread runs its tiles
  // (tile_schedule.hpp: a stretch of the space-filling curve, colour by colour), each tile once
  // the tiles of earlier colours that share a node with it are done, and then moves the nodes its
  // tiles touched last (nodeChunks()), which are still in its cache. Handing tiles out one by one
  // (dynamic) let them wander between the cores: on example 1, two threads, the node passes took
  // 16.0 s against 10.2 s static, the whole run to 3 ms 1.17 times longer (paired runs).
  const int team = parallel_tiles_ ? omp_get_max_threads() : 1;
  TileSchedule& schedule = *schedule_;
  if (schedule.plannedThreads() != team) schedule.plan(team);
  schedule.startStep();
#pragma omp parallel if (parallel_tiles_) num_threads(team)
  {
    if (omp_get_num_threads() != team) {  // a smaller team than asked for (OMP_DYNAMIC, limits)
#pragma omp single
      schedule.plan(omp_get_num_threads());
    }
    const int me = omp_get_thread_num();
    for (const Index* k = schedule.begin(me); k != schedule.end(me); ++k) {
      const Index slot = *k;
      const TileWork& w = tiles_[slot];
      schedule.waitBefore(slot);
      const auto c0 = clock_tiles ? Clock::now() : Clock::time_point{};
      Index n = 0;
      for (const Task& t : w.bulk) n += bulk_[t.law]->addForces(m, t.range);
      inverted_per_task_[slot] = n;
      broke_per_task_[slot].clear();
      if (clock_tiles) {
        const auto c1 = Clock::now();
        for (const Task& t : w.cracks) crack_[t.law]->addForces(m, t.range, broke_per_task_[slot]);
        seconds_per_task_[slot] = {std::chrono::duration<double>(c1 - c0).count(),
                                   std::chrono::duration<double>(Clock::now() - c1).count()};
      }
      schedule.markDone(slot);
    }
  }
  Index inverted = 0;
  double bulk_seconds = 0.0, crack_seconds = 0.0;  // thread-seconds of each part of the tiles
  for (size_t k = 0; k < inverted_per_task_.size(); ++k) {
    inverted += inverted_per_task_[k];
    broke_.insert(broke_.end(), broke_per_task_[k].begin(), broke_per_task_[k].end());
    bulk_seconds += seconds_per_task_[k][0];
    crack_seconds += seconds_per_task_[k][1];
  }
  if (!broke_.empty()) {
    std::sort(broke_.begin(), broke_.end());
    if (!m.partition.split()) {
      broken_count_ += static_cast<long>(broke_.size());
    } else {
      for (Index c : broke_) broken_count_ += m.partition.crack_owned[c];  // once, on its owner
    }
  }
  if (has_crack_tasks_) {
    // The pass's wall time is shared between the bulk and crack stages in proportion to the
    // thread-seconds each part took.
    const double both = bulk_seconds + crack_seconds;
    clock.lapShared(Stage::Bulk, Stage::Cracks, both > 0 ? bulk_seconds / both : 1.0);
  } else {
    clock.lap(Stage::Bulk);
  }
  if (inverted > 0) {
    std::ostringstream s;
    s << inverted << " triangle(s) inverted (J <= 0) at step " << m.step << ", t = " << m.time
      << " s: the step is too large for the motion, or the loading is beyond what the mesh can take";
    throw InstabilityError(s.str());
  }
}

void Simulation::prepareRates() {
  // dt / m per node, once per time step size: a multiplication in the loop, not a division.
  const Nodes& N = model_.nodes;
  const Index nn = N.size();
  const double dt = model_.dt;
  if (dt == dt_of_rates_ && dt_over_mass_.size() == static_cast<size_t>(nn)) return;
  dt_over_mass_.resize(static_cast<size_t>(nn));
  for (Index i = 0; i < nn; ++i) dt_over_mass_[i] = dt / N.mass[i];
  dt_of_rates_ = dt;
}

Range Simulation::nodeChunks() const {
  const Index nchunks = (updated_nodes_ + kChunk - 1) / kChunk;
  const int team = omp_get_num_threads(), me = omp_get_thread_num();
  if (schedule_ && schedule_->plannedThreads() == team) return schedule_->chunks(me);
  return {nchunks * me / team, nchunks * (me + 1) / team};
}

void Simulation::updateVelocities(Range chunks) {
  // The calling thread's chunks of the nodes (nodeChunks()): every thread of integrate()'s region.
  Nodes& N = model_.nodes;
  const Index nn = std::min(updated_nodes_, chunks.end * kChunk);
  double* fx = N.fx.data();
  double* fy = N.fy.data();
  // Central differences: v(n+1/2) = v(n-1/2) + dt f/m.
  double* vx = N.vx.data();
  double* vy = N.vy.data();
  const double* dt_over_mass = dt_over_mass_.data();
  if (N.vfx.empty()) {
    for (Index i = chunks.begin * kChunk; i < nn; ++i) {
      const double a = dt_over_mass[i];
      vx[i] += a * fx[i];
      vy[i] += a * fy[i];
      fx[i] = fy[i] = 0.0;
    }
  } else {
    // Viscous forces join the others here, and their work f . (v(n-1/2) + v(n+1/2)) dt / 2 is
    // summed per fixed chunk of nodes, so that it does not depend on the thread count.
    double* vfx = N.vfx.data();
    double* vfy = N.vfy.data();
    // Also f . (v(n+1/2) - v(n-1/2)), for the energy balance's measure of step n (viscousPairing).
    double* partial = viscous_partial_.data();
    for (Index c = chunks.begin; c < chunks.end; ++c) {
      double w = 0.0, d = 0.0;
      // The work's sums in vector lanes (a fixed order for a given build, whatever the thread
      // count): one chain of additions per chunk made this pass wait on the adder's latency.
      const Index end = std::min<Index>(nn, (c + 1) * kChunk);
#pragma omp simd reduction(+ : w, d)
      for (Index i = c * kChunk; i < end; ++i) {
        const double a = dt_over_mass[i];
        const double gx = fx[i] + vfx[i], gy = fy[i] + vfy[i];
        const double v0x = vx[i], v0y = vy[i];
        vx[i] += a * gx;
        vy[i] += a * gy;
        w += vfx[i] * (v0x + vx[i]) + vfy[i] * (v0y + vy[i]);
        d += vfx[i] * (vx[i] - v0x) + vfy[i] * (vy[i] - v0y);
        fx[i] = fy[i] = vfx[i] = vfy[i] = 0.0;
      }
      partial[2 * c] = w;
      partial[2 * c + 1] = d;
    }
  }
}

void Simulation::sumViscousWork() {
  if (model_.nodes.vfx.empty()) return;
  const Index nchunks = static_cast<Index>(viscous_partial_.size()) / 2;
  double w = 0.0, d = 0.0;
  for (Index c = 0; c < nchunks; ++c) {
    w += viscous_partial_[2 * c];
    d += viscous_partial_[2 * c + 1];
  }
  viscous_work_ += 0.5 * model_.dt * w;
  viscous_pairing_ = 0.25 * model_.dt * d;
}

double Simulation::kineticEnergy() const {
  const Nodes& N = model_.nodes;
  const Index owned = model_.partition.split() ? model_.partition.owned_nodes : N.size();
  return sumOver(comm_,
                 chunkedSum(owned, [&](Index i) { return 0.5 * N.mass[i] * (N.vx[i] * N.vx[i] + N.vy[i] * N.vy[i]); }));
}

const std::vector<Range>& Simulation::countedBulk(size_t i) const {
  return model_.partition.split() ? counted_bulk_[i] : model_.materials[i].batches;
}
const std::vector<Range>& Simulation::countedCracks(size_t i) const {
  return model_.partition.split() ? counted_cracks_[i] : model_.crack_laws[i].batches;
}

double Simulation::strainEnergy() const {
  return sumOver(comm_,
                 overBulk(
                     model_, bulk_, &BulkLaw::strainEnergy, [&](size_t i) -> const auto& { return countedBulk(i); }));
}

double Simulation::prestressEnergy() const {
  if (!model_.triangles.has_initial_stress) return 0.0;
  return sumOver(
      comm_, overBulk(
                 model_, bulk_, &BulkLaw::prestressEnergy, [&](size_t i) -> const auto& { return countedBulk(i); }));
}

double Simulation::crackWork(bool& complete) const {
  double total = 0, incomplete = 0;
  for (size_t i = 0; i < model_.crack_laws.size(); ++i)
    for (const Range& r : countedCracks(i)) {
      double w = 0.0;
      if (crack_[i]->absorbedWork(model_, r, w)) total += w;
      else if (!r.empty()) incomplete = 1;
    }
  if (model_.partition.split()) {
    double both[2] = {total, incomplete};
    comm_->sum(both, 2);
    total = both[0];
    incomplete = both[1];
  }
  complete = incomplete == 0;
  return total;
}

double Simulation::viscousWork() const {
  return model_.partition.split() ? sumOver(comm_, viscous_work_) : viscous_work_;
}
double Simulation::viscousPairing() const {
  return model_.partition.split() ? sumOver(comm_, viscous_pairing_) : viscous_pairing_;
}

long Simulation::brokenCount() const {
  long n = broken_count_;
  if (model_.partition.split()) comm_->sum(&n, 1);
  return n;
}

std::string Simulation::globalName(const char* what, Index local) const {
  const Partition& p = model_.partition;
  Index i = local;
  if (p.split() && local != kNone) {
    const auto& map = std::string(what) == "triangle" ? p.triangle_global : p.crack_global;
    i = map[static_cast<size_t>(local)];
  }
  return std::string(what) + " " + std::to_string(i);
}

void Simulation::exchangeHalo(StageClock& clock) {
  // Each owned node the ghosts of other ranks follow: displacement and velocity. A ghost's
  // force, made here by the elements it shares with owned nodes, is its owner's business: cleared.
  const Partition& p = model_.partition;
  Nodes& N = model_.nodes;
  for (size_t k = 0; k < p.peers.size(); ++k) {
    double* out = halo_send_[k].data();
    for (Index i : p.send[k]) {
      *out++ = N.ux[i];
      *out++ = N.uy[i];
      *out++ = N.vx[i];
      *out++ = N.vy[i];
    }
  }
  comm_->exchange(p.peers, halo_send_, halo_receive_);
  const bool viscous = !N.vfx.empty();
  for (size_t k = 0; k < p.peers.size(); ++k) {
    const double* in = halo_receive_[k].data();
    for (Index i : p.receive[k]) {
      N.ux[i] = *in++;
      N.uy[i] = *in++;
      N.vx[i] = *in++;
      N.vy[i] = *in++;
      N.fx[i] = N.fy[i] = 0.0;
      if (viscous) N.vfx[i] = N.vfy[i] = 0.0;
    }
  }
  clock.lap(Stage::Halo);
}

void Simulation::exchangeMasses() {
  const Partition& p = model_.partition;
  Nodes& N = model_.nodes;
  std::vector<std::vector<double>> send(p.peers.size()), receive(p.peers.size());
  for (size_t k = 0; k < p.peers.size(); ++k) {
    for (Index i : p.send[k]) send[k].push_back(N.mass[i]);
    receive[k].resize(p.receive[k].size());
  }
  comm_->exchange(p.peers, send, receive);
  for (size_t k = 0; k < p.peers.size(); ++k)
    for (size_t j = 0; j < p.receive[k].size(); ++j) N.mass[p.receive[k][j]] = receive[k][j];
  // The motion's buffers, sized once: no allocation in the step.
  halo_send_.assign(p.peers.size(), {});
  halo_receive_.assign(p.peers.size(), {});
  for (size_t k = 0; k < p.peers.size(); ++k) {
    halo_send_[k].resize(4 * p.send[k].size());
    halo_receive_[k].resize(4 * p.receive[k].size());
  }
}

std::vector<std::string> Simulation::activeStages() const {
  std::vector<std::string> out{"bulk"};
  if (has_crack_tasks_) out.push_back("cracks");
  if (model_.partition.split()) out.push_back("halo");
  for (std::size_t i = 0; i < processes_.size(); ++i) {
    out.push_back(std::string(toString(processes_[i]->stage())) + ":" + processes_[i]->typeName());
    if (flow_of_.size() == processes_.size() && flow_of_[i])
      out.push_back(std::string(toString(Stage::FluidFlow)) + ":" + processes_[i]->typeName());
  }
  return out;
}

const char* toString(Stage s) {
  switch (s) {
    case Stage::Bulk: return "bulk";
    case Stage::Cracks: return "cracks";
    case Stage::Contact: return "contact";
    case Stage::Fluid: return "fluid";
    case Stage::FluidFlow: return "fluid_flow";
    case Stage::Events: return "events";
    case Stage::Output: return "output";
    case Stage::Other: return "other";
    case Stage::Halo: return "halo";
    case Stage::Count: break;
  }
  return "?";
}

}  // namespace crackle
