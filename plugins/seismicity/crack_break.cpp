// crack_break: every crack element that breaks is one raw event (physics.md section 11).
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "crackle/state.hpp"
#include "seismicity.hpp"

namespace crackle::seismicity {

std::string CrackBreak::doc() {
  return "Each breaking crack element is one raw event: time, element centre, mode with D_I and D_II, "
         "kinetic energy of its four nodes times the thickness, Gutenberg magnitude, interface; "
         "appended to events.csv as the run goes.";
}

ParamSpec CrackBreak::validParams() {
  ParamSpec s(doc());
  s.real("thickness", 1.0, "m", "out-of-plane thickness for energies in J (default: the scene's thickness)")
      .above(0.0);
  return s;
}

CrackBreak::CrackBreak(const Params& p)
    : thickness_(p.given("thickness") ? p.real("thickness") : 0.0),
      magnitude_min_(std::numeric_limits<double>::infinity()),
      magnitude_max_(-std::numeric_limits<double>::infinity()) {}

CrackBreak::~CrackBreak() {
  if (file_) std::fclose(file_);
}

bool CrackBreak::setup(Model& model, RunContext& ctx) {
  if (model.cracks.size() == 0) return false;  // nothing can break
  if (!(thickness_ > 0.0)) thickness_ = model.thickness;
  buffer_.reserve(1 << 16);
  if (ctx.out_dir.empty()) return true;
  std::filesystem::create_directories(ctx.out_dir);  // setup may run before the kernel's writer
  path_ = (std::filesystem::path(ctx.out_dir) / "events.csv").string();
  file_ = std::fopen(path_.c_str(), "w");
  if (!file_) throw std::runtime_error(path_ + ": cannot write");
  const std::string header = eventsCsvHeader();
  std::fwrite(header.data(), 1, header.size(), file_);
  std::fflush(file_);
  return true;
}

void CrackBreak::afterStep(Model& model, RunContext& ctx) {
  if (!ctx.broke_this_step || ctx.broke_this_step->empty()) return;
  const Nodes& n = model.nodes;
  const CrackElements& c = model.cracks;
  buffer_.clear();
  for (const Index e : *ctx.broke_this_step) {
    Event ev;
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
    energy_sum_ += ev.energy;
    if (std::isfinite(ev.magnitude)) {
      magnitude_min_ = std::min(magnitude_min_, ev.magnitude);
      magnitude_max_ = std::max(magnitude_max_, ev.magnitude);
    }
    appendEventsCsvRow(buffer_, ev);
  }
  if (file_) {
    std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
    std::fflush(file_);  // a stopped run keeps every event so far
  }
}

void CrackBreak::finish(Model&, RunContext&, nlohmann::json& summary) {
  if (file_) {
    std::fclose(file_);
    file_ = nullptr;
  }
  nlohmann::json d = {{"events", count_}, {"energy_J", energy_sum_}, {"thickness_m", thickness_}};
  if (std::isfinite(magnitude_min_)) d["magnitude_range"] = {magnitude_min_, magnitude_max_};
  if (!path_.empty()) d["file"] = "events.csv";
  summary["event_detector"] = d;
}

void CrackBreak::saveState(StateWriter& w) const {
  w.value("count", count_);
  w.array("sums", std::vector<double>{energy_sum_, magnitude_min_, magnitude_max_});
  w.file("events_csv", file_);
}

void CrackBreak::loadState(StateReader& r) {
  r.value("count", count_);
  std::vector<double> sums;
  r.array("sums", sums, 3);
  energy_sum_ = sums[0];
  magnitude_min_ = sums[1];
  magnitude_max_ = sums[2];
  file_ = r.file("events_csv", path_, file_);
}

}  // namespace crackle::seismicity
