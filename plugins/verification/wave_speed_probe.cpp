#include "wave_speed_probe.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "crackle/bulk_law.hpp"
#include "crackle/communicator.hpp"
#include "crackle/state.hpp"
#include "probe_material.hpp"
#include "verification_block.hpp"

namespace crackle::verification {

std::string WaveSpeedProbe::doc() {
  return "Measures the speed of a pulse between two probe lines x = probes[0] and x = probes[1]: the time of the "
         "peak of the mean velocity component of the nodes on each line (a parabola through the three samples "
         "around the largest), against c_p or c_s of a material. Writes summary.json's 'verification'.";
}

ParamSpec WaveSpeedProbe::validParams() {
  ParamSpec s(doc());
  s.stringRequired("material", "material whose closed-form wave speed is expected");
  s.choice("wave", "p", {"p", "s"}, "p: c_p = sqrt((lambda + 2 mu) / rho); s: c_s = sqrt(mu / rho)");
  s.choice("component", "x", {"x", "y"}, "velocity component sampled (x for a P-wave along x, y for an S-wave)");
  s.realListRequired("probes", "m", "x positions of the two probe lines, in the direction of travel").size(2);
  s.real("tolerance", 1e-6, "m", "nodes with |X - x| below this belong to a probe line").above(0);
  return s;
}

WaveSpeedProbe::WaveSpeedProbe(const Params& p)
    : p_(p),
      p_wave_(p.string("wave") == "p"),
      x_component_(p.string("component") == "x"),
      tolerance_(p.real("tolerance")) {
  const auto& x = p.realList("probes");
  if (!(x[1] > x[0]))
    throw InputError(p.place("probes"), "'probes' must be increasing: the pulse runs from the first to the second");
  probes_[0].x = x[0];
  probes_[1].x = x[1];
}

bool WaveSpeedProbe::setup(Model& m, RunContext& ctx) {
  comm_ = ctx.comm;
  const BulkLaw& law = probedMaterial(m, p_);
  expected_ = p_wave_ ? law.pWaveSpeed() : law.sWaveSpeed();
  for (auto& probe : probes_) {
    probe.nodes.clear();
    for (Index i = 0; i < m.nodes.size(); ++i)
      if (m.owns(i) && std::abs(m.nodes.X[i] - probe.x) < tolerance_) probe.nodes.push_back(i);
    probe.count = static_cast<long>(probe.nodes.size());
    if (comm_) comm_->sum(&probe.count, 1);
    if (probe.count == 0) {
      std::ostringstream s;
      s << "no node within " << tolerance_ << " m of the probe line x = " << probe.x
        << " m (embed a polyline there so that the mesh has nodes on it, or widen 'tolerance')";
      throw InputError(p_.place("probes"), s.str());
    }
  }
  return true;
}

std::array<double, 2> WaveSpeedProbe::meanVelocities(const Model& m) const {
  const double* v = x_component_ ? m.nodes.vx.data() : m.nodes.vy.data();
  std::array<double, 2> sums{0.0, 0.0};
  for (size_t k = 0; k < 2; ++k)
    for (Index i : probes_[k].nodes) sums[k] += v[i];
  if (comm_) comm_->sum(sums.data(), 2);
  for (size_t k = 0; k < 2; ++k) sums[k] = std::abs(sums[k]) / static_cast<double>(probes_[k].count);
  return sums;
}

void WaveSpeedProbe::afterStep(Model& m, RunContext&) {
  const double t = m.time - 0.5 * m.dt;  // velocities live at half steps
  const std::array<double, 2> means = meanVelocities(m);
  for (size_t k = 0; k < 2; ++k) {
    Probe& p = probes_[k];
    const double v = means[k];
    if (p.samples >= 2 && p.prev > p.prev2 && p.prev >= v && p.prev > p.peak) {
      // Vertex of the parabola through (t - 2dt, prev2), (t - dt, prev), (t, v).
      const double curvature = p.prev2 - 2.0 * p.prev + v;
      p.t_peak = p.t_prev + (curvature != 0.0 ? 0.5 * m.dt * (p.prev2 - v) / curvature : 0.0);
      p.peak = p.prev;
      p.found = true;
    }
    p.prev2 = p.prev;
    p.prev = v;
    p.t_prev = t;
    ++p.samples;
  }
}

void WaveSpeedProbe::finish(Model&, RunContext& ctx, nlohmann::json& summary) {
  if (ctx.stopped) return;  // measured at the end of the restart that continues the run
  for (const auto& p : probes_)
    if (!p.found) {
      std::ostringstream s;
      s << "wave_speed_probe: no velocity peak at x = " << p.x << " m before the end of the run (lengthen time.end)";
      throw std::runtime_error(s.str());
    }
  const double measured = (probes_[1].x - probes_[0].x) / (probes_[1].t_peak - probes_[0].t_peak);
  summary["verification"] = verificationBlock(p_wave_ ? "p_wave_speed" : "s_wave_speed", measured, expected_, "m/s",
                                              {{"probe_nodes", {probes_[0].count, probes_[1].count}},
                                               {"peak_times_s", {probes_[0].t_peak, probes_[1].t_peak}}});
}

template <class Self, class Visit>
void WaveSpeedProbe::stateFields(Self& self, Visit&& visit) {
  for (std::size_t i = 0; i < self.probes_.size(); ++i) {
    auto& p = self.probes_[i];
    const std::string key = "probe_" + std::to_string(i) + "_";
    visit(key + "prev", p.prev);
    visit(key + "prev2", p.prev2);
    visit(key + "t_prev", p.t_prev);
    visit(key + "peak", p.peak);
    visit(key + "t_peak", p.t_peak);
    visit(key + "samples", p.samples);
    visit(key + "found", p.found);
  }
}

void WaveSpeedProbe::saveState(StateWriter& w) const { stateFields(*this, SaveFields{w}); }
void WaveSpeedProbe::loadState(StateReader& r) { stateFields(*this, LoadFields{r}); }

}  // namespace crackle::verification
