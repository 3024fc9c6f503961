// crack_break: every crack element that breaks is one raw event (physics.md section 11), with
// its seismic source once the jump across it has settled (moment_tensor.hpp).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "crackle/bulk_law.hpp"
#include "crackle/communicator.hpp"
#include "crackle/moment_tensor.hpp"
#include "crackle/state.hpp"
#include "seismicity.hpp"

namespace crackle::seismicity {

namespace {
// Mean jump u_b - u_a over the two end pairs of crack element e.
void jumpOf(const Model& m, Index e, double& jx, double& jy) {
  const auto [a1, a2, b1, b2] = m.cracks.nodes[e];
  const Nodes& n = m.nodes;
  jx = 0.5 * (n.ux[b1] - n.ux[a1] + n.ux[b2] - n.ux[a2]);
  jy = 0.5 * (n.uy[b1] - n.uy[a1] + n.uy[b2] - n.uy[a2]);
}
}  // namespace

std::string CrackBreak::doc() {
  return "Each breaking crack element is one raw event: time, element centre, mode with D_I and D_II, "
         "kinetic energy of its four nodes times the thickness, Gutenberg magnitude, interface, and its "
         "seismic source: the moment tensor of the jump across it gained over the source window "
         "(mean over the window's second half), scalar moment, Mw, ISO/DC/CLVD and 2-D stress drop. "
         "Appended to events.csv once the window has passed.";
}

ParamSpec CrackBreak::validParams() {
  ParamSpec s(doc());
  s.real("thickness", 1.0, "m", "out-of-plane thickness for energies in J (default: the scene's thickness)").above(0.0);
  s.realOptional("source_window", "s",
                 "time after the break over which the jump settles; the source takes the jump gained by then "
                 "(its mean over the window's second half). Default: 4 L / c_s of the element")
      .atLeast(0.0);
  s.realOptional("source_width", "m",
                 "out-of-plane extent W of a source (M0 = W times the moment per metre). Default: a circular "
                 "source of diameter L, W = pi L / 4 (L: the element's, or the rupture's, length)")
      .above(0.0);
  return s;
}

CrackBreak::CrackBreak(const Params& p)
    : thickness_(p.given("thickness") ? p.real("thickness") : 0.0),
      window_(p.has("source_window") ? p.real("source_window") : -1.0),
      width_(p.has("source_width") ? p.real("source_width") : -1.0),
      magnitude_min_(std::numeric_limits<double>::infinity()),
      magnitude_max_(-std::numeric_limits<double>::infinity()) {}

CrackBreak::~CrackBreak() {
  if (file_) std::fclose(file_);
}

bool CrackBreak::setup(Model& model, RunContext& ctx) {
  comm_ = ctx.comm;
  // Nothing can break; on a split model another rank's part may hold crack elements, and rank 0
  // writes everyone's events.
  if (model.cracks.size() == 0 && !comm_) return false;
  for (const PerforationCluster& c : model.clusters) cluster_names_.push_back(c.name);
  if (!(thickness_ > 0.0)) thickness_ = model.thickness;
  buffer_.reserve(1 << 16);
  pending_.reserve(1024);
  if (ctx.out_dir.empty() || (comm_ && comm_->rank() != 0)) return model.cracks.size() > 0;
  std::filesystem::create_directories(ctx.out_dir);  // setup may run before the kernel's writer
  path_ = (std::filesystem::path(ctx.out_dir) / "events.csv").string();
  file_ = std::fopen(path_.c_str(), "w");
  if (!file_) throw std::runtime_error(path_ + ": cannot write");
  const std::string header = eventsCsvHeader(false, false, !cluster_names_.empty());
  std::fwrite(header.data(), 1, header.size(), file_);
  std::fflush(file_);
  return model.cracks.size() > 0;
}

void CrackBreak::emit(Pending& p, const Model& model, bool truncated) {
  Event& ev = p.event;
  if (p.mu > 0.0) {
    double jx = 0.0, jy = 0.0;
    if (p.samples > 0) {
      jx = p.sum_x / static_cast<double>(p.samples);
      jy = p.sum_y / static_cast<double>(p.samples);
    } else {  // the run ended before the window's second half: the jump it has
      jumpOf(model, ev.element, jx, jy);
    }
    jx -= p.jump0_x;
    jy -= p.jump0_y;
    const double L = ev.length;
    const MomentTensor mt = momentTensor(L, p.lambda, p.mu, p.nx, p.ny, jx, jy);
    setSource(ev, mt, width_ > 0.0 ? width_ : circularSourceWidth(L));
    const double nu = 0.5 * p.lambda / (p.lambda + p.mu);
    ev.stress_drop = stressDrop2D(std::hypot(jx, jy), L, p.mu, nu);
    ++with_source_;
    ++mode_table_[static_cast<int>(ev.mode)][static_cast<int>(sourceMode(ev.dc))];
    if (truncated) ++truncated_;
  }
  if (comm_) {  // events.csv is written at the end, every rank's in the serial run's order
    ev.element = model.partition.crack_global[static_cast<std::size_t>(ev.element)];
    split_events_.push_back(ev);
    return;
  }
  appendEventsCsvRow(buffer_, ev, false, false, cluster_names_.empty() ? nullptr : &cluster_names_);
}

// The cluster whose fluid reached it first, by the end of its window (a fracture's tip breaks
// just ahead of the fluid, which reaches it steps later).
void CrackBreak::takeCluster(Pending& p, const Model& model) {
  const auto e = static_cast<std::size_t>(p.event.element);
  if (e < model.crack_cluster.size()) p.event.cluster = model.crack_cluster[e];
}

void CrackBreak::writeBuffer() {
  if (file_ && !buffer_.empty()) {
    std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
    std::fflush(file_);  // a stopped run keeps every event so far
  }
  buffer_.clear();
}

void CrackBreak::afterStep(Model& model, RunContext& ctx) {
  const Nodes& n = model.nodes;
  const CrackElements& c = model.cracks;
  if (ctx.broke_this_step)
    for (const Index e : *ctx.broke_this_step) {
      if (comm_ && !model.partition.crack_owned[static_cast<std::size_t>(e)]) continue;  // its owner's event
      Pending p;
      Event& ev = p.event;
      ev.id = ++count_;
      ev.time = std::isfinite(c.t_break[e]) && c.t_break[e] > 0.0 ? c.t_break[e] : model.time;
      double kinetic = 0.0, cx = 0.0, cy = 0.0;
      for (const Index i : c.nodes[e]) {
        kinetic += 0.5 * n.mass[i] * (n.vx[i] * n.vx[i] + n.vy[i] * n.vy[i]);
        cx += 0.25 * n.x(i);
        cy += 0.25 * n.y(i);
      }
      ev.x = cx;
      ev.y = cy;
      ev.energy = kinetic * thickness_;
      ev.magnitude = ev.energy > 0.0 ? magnitudeFromEnergy(ev.energy) : kNaN;
      ev.mode = c.mode[e];
      ev.damage_I = c.damage_I[e];
      ev.damage_II = c.damage_II[e];
      ev.interface = c.interface[e];
      ev.element = e;
      ev.vertex_1 = c.vertex[e][0];
      ev.vertex_2 = c.vertex[e][1];
      ev.length = c.length0[e];
      p.t_end = model.time;  // no source: its window ends now
      energy_sum_ += ev.energy;
      if (std::isfinite(ev.magnitude)) {
        magnitude_min_ = std::min(magnitude_min_, ev.magnitude);
        magnitude_max_ = std::max(magnitude_max_, ev.magnitude);
      }
      // The elastic moduli of triangle A's material (c_p, c_s, rho) and the reference normal
      // out of A; a model without them (built by hand) gets no source.
      const Index ta = static_cast<std::size_t>(e) < c.tri_a.size() ? c.tri_a[e] : kNone;
      const BulkLaw* law = ta != kNone ? model.materials[model.triangles.material[ta]].law : nullptr;
      if (law) {
        const double rho = law->density(), cs = law->sWaveSpeed(), cp = law->pWaveSpeed();
        p.mu = rho * cs * cs;
        p.lambda = rho * cp * cp - 2.0 * p.mu;
        const auto [a1, a2, b1, b2] = c.nodes[e];
        const double tx = n.X[a2] - n.X[a1], ty = n.Y[a2] - n.Y[a1], len = std::hypot(tx, ty);
        p.nx = ty / len;
        p.ny = -tx / len;
        const auto& tri = model.triangles.nodes[ta];
        const double gx = (n.X[tri[0]] + n.X[tri[1]] + n.X[tri[2]]) / 3.0,
                     gy = (n.Y[tri[0]] + n.Y[tri[1]] + n.Y[tri[2]]) / 3.0;
        if (p.nx * (0.5 * (n.X[a1] + n.X[a2]) - gx) + p.ny * (0.5 * (n.Y[a1] + n.Y[a2]) - gy) < 0.0) {
          p.nx = -p.nx;
          p.ny = -p.ny;
        }
        jumpOf(model, e, p.jump0_x, p.jump0_y);
        const double window = window_ >= 0.0 ? window_ : 4.0 * ev.length / cs;
        p.t_end = model.time + window;
        p.t_half = model.time + 0.5 * window;
      }
      pending_.push_back(p);
    }
  // Sample the jumps of the pending events over their windows (the step that reaches a window's
  // end is its last), and write those whose window has passed, in id order: an event waiting
  // behind an earlier one with a longer window takes nothing more.
  std::size_t done = 0;
  for (Pending& p : pending_) {
    if (!(model.time - model.dt < p.t_end)) continue;
    if (p.mu > 0.0 && model.time >= p.t_half) {
      double jx, jy;
      jumpOf(model, p.event.element, jx, jy);
      p.sum_x += jx;
      p.sum_y += jy;
      ++p.samples;
    }
    if (model.time >= p.t_end) takeCluster(p, model);
  }
  while (done < pending_.size() && model.time >= pending_[done].t_end) emit(pending_[done++], model, false);
  if (done > 0) pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(done));
  writeBuffer();
}

void CrackBreak::finish(Model& model, RunContext&, nlohmann::json& summary) {
  for (Pending& p : pending_) {  // the run ended inside their windows
    if (model.time < p.t_end) takeCluster(p, model);
    emit(p, model, true);
  }
  pending_.clear();
  if (comm_) gatherEvents();
  writeBuffer();
  if (file_) {
    std::fclose(file_);
    file_ = nullptr;
  }
  nlohmann::json d = {{"events", count_}, {"energy_J", energy_sum_}, {"thickness_m", thickness_}};
  if (std::isfinite(magnitude_min_)) d["magnitude_range"] = {magnitude_min_, magnitude_max_};
  if (!path_.empty()) d["file"] = "events.csv";
  if (with_source_ > 0) {
    // The crack law's mode against the source's class (dc <= 0.1 tensile, >= 0.9 shear).
    nlohmann::json table = nlohmann::json::object();
    long agree = 0, classified = 0;
    for (int law = 1; law < 4; ++law)
      for (int src = 1; src < 4; ++src) {
        const long k = mode_table_[law][src];
        if (k == 0) continue;
        table[std::string(modeName(static_cast<FailureMode>(law))) + " -> " + modeName(static_cast<FailureMode>(src))] =
            k;
        classified += k;
        if (law == src) agree += k;
      }
    d["sources"] = {{"events", with_source_},
                    {"window", window_ >= 0.0 ? nlohmann::json(window_) : nlohmann::json("4 L / c_s")},
                    {"width", width_ > 0.0 ? nlohmann::json(width_) : nlohmann::json("pi L / 4")},
                    {"cut_short_by_the_end", truncated_},
                    {"law_mode_to_source_mode", table},
                    {"agreement", classified > 0 ? static_cast<double>(agree) / static_cast<double>(classified) : 0.0}};
  }
  summary["event_detector"] = d;
}

void CrackBreak::gatherEvents() {
  // Each rank detected its own crack elements' events; in the serial run's order (by step, then
  // crack element) they are the serial run's, numbered anew. The sums follow that order too.
  std::string mine(reinterpret_cast<const char*>(split_events_.data()), split_events_.size() * sizeof(Event));
  const std::vector<std::string> all = comm_->gather(mine, 0);
  long counts[2 + 16] = {truncated_, with_source_};
  for (int i = 0; i < 16; ++i) counts[2 + i] = mode_table_[i / 4][i % 4];
  comm_->sum(counts, 18);
  truncated_ = counts[0];
  with_source_ = counts[1];
  for (int i = 0; i < 16; ++i) mode_table_[i / 4][i % 4] = counts[2 + i];
  split_events_.clear();
  for (const std::string& part : all) {
    const std::size_t n = part.size() / sizeof(Event);
    const std::size_t at = split_events_.size();
    split_events_.resize(at + n);
    std::memcpy(static_cast<void*>(split_events_.data() + at), part.data(), n * sizeof(Event));
  }
  std::sort(split_events_.begin(), split_events_.end(),
            [](const Event& a, const Event& b) { return a.time != b.time ? a.time < b.time : a.element < b.element; });
  count_ = static_cast<long>(split_events_.size());
  energy_sum_ = 0.0;
  magnitude_min_ = std::numeric_limits<double>::infinity();
  magnitude_max_ = -std::numeric_limits<double>::infinity();
  long id = 0;
  for (Event& ev : split_events_) {
    ev.id = ++id;
    energy_sum_ += ev.energy;
    if (std::isfinite(ev.magnitude)) {
      magnitude_min_ = std::min(magnitude_min_, ev.magnitude);
      magnitude_max_ = std::max(magnitude_max_, ev.magnitude);
    }
    if (file_) appendEventsCsvRow(buffer_, ev, false, false, cluster_names_.empty() ? nullptr : &cluster_names_);
  }
  split_events_.clear();
}

template <class Self, class Visit>
void CrackBreak::stateFields(Self& self, Visit&& visit) {
  visit("count", self.count_);
  visit("energy_sum", self.energy_sum_);
  visit("magnitude_min", self.magnitude_min_);
  visit("magnitude_max", self.magnitude_max_);
  visit.file("events_csv", self.file_, self.path_);
  visit("pending", self.pending_);
  visit("truncated", self.truncated_);
  visit("with_source", self.with_source_);
  visit("mode_table", self.mode_table_);
  visit("split_events", self.split_events_);  // a split run's, written at the end
}

void CrackBreak::saveState(StateWriter& w) const { stateFields(*this, SaveFields{w}); }
void CrackBreak::loadState(StateReader& r) { stateFields(*this, LoadFields{r}); }

}  // namespace crackle::seismicity
