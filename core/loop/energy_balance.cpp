#include "crackle/energy_balance.hpp"

#include "crackle/communicator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "crackle/crack_geometry.hpp"
#include "crackle/error.hpp"

namespace crackle {

namespace {
const std::vector<std::string> kColumns = {
    "step",     "time_s",   "kinetic",           "strain",        "cracks", "damping",
    "external", "residual", "relative_residual", "rayleigh_ratio"};
// (omega dt / 2)^2 of the velocity field above which it is taken for an unstable mode: 1 is the
// limit for a linear system; the margin is for the crack and contact springs' nonlinearity.
constexpr double kRayleighLimit = 1.1;
}  // namespace

EnergyBalance::EnergyBalance(Simulation& sim, const EnergyGuardSettings& settings) : sim_(sim), settings_(settings) {
  if (settings_.every < 1) settings_.every = 1;
  Model& m = sim_.model();
  series_ = m.series.size();
  m.series.push_back({"energy", kColumns, {}});
  bool complete = true;
  sim_.crackWork(complete);
  complete_ = complete;
}

void EnergyBalance::afterStep(long steps_left) {
  if (phase_ == 2) finish();
  else if (phase_ == 1) measure();
  // The first check, which measures the initial energy, begins after the first step: a
  // velocity prescribed from rest jumps in it, by an impulse whose work E(n) would pair with the
  // wrong half step. The last begins two steps before the end, to finish on the last step.
  const long step = sim_.model().step;
  if (phase_ == 0 && (step % settings_.every == 0 || step == 1 || steps_left == 2)) begin();
}

// What central differences conserve exactly for a linear system is
//     E(n) = (1/2) v(n-1/2).M v(n+1/2) + U(u(n)),
// and the change of (1/2) M v(n+1/2)^2 is exactly the work of every force through step n by the
// loop's rule, f(k) . (v(k-1/2) + v(k+1/2)) dt / 2, which is how the processes and the viscous
// forces count theirs; E(n) changes by that work less half of step n's, to second order. So the
// balance is E(n) + crack work through u(n) + damping - work, measured at step n + 1 (when
// v(n+1/2) and the work of step n's forces are known) from what was saved at step n (v(n-1/2),
// U(u(n)), the work through step n - 1).
//
// E(n) stays constant for a linear system even when the step is unstable (its kinetic part turns
// negative). What grows then is the velocity field's stiffness against the step: with the crack
// work through u(n+1), one step later, the check finishes at n + 2 and measures
//     X = (1/2) M v(n+1/2)^2 + (U(u(n)) + U(u(n+1))) / 2 + crack work's mean - step n's work / 2
//         - (the same in E(n))  =  dt^2/4 v(n+1/2).K v(n+1/2)  (linear, to second order),
// and the ratio (omega dt / 2)^2 = X / (M v(n+1/2)^2) is the velocity field's Rayleigh quotient
// against the limit 4 / dt^2: at most 1 for every mode of a stable step, above 1 for an unstable
// one as soon as it leads the motion.
void EnergyBalance::begin() {
  const Nodes& N = sim_.model().nodes;
  v0x_.assign(N.vx.begin(), N.vx.end());  // capacity kept: no allocation after the first check
  v0y_.assign(N.vy.begin(), N.vy.end());
  potential_n_ = sim_.strainEnergy() + sim_.prestressEnergy();
  work_before_.clear();
  for (const auto& p : sim_.processes()) work_before_.push_back(p->externalWork());
  if (const Communicator* comm = sim_.communicator(); comm && !work_before_.empty())
    comm->sum(work_before_.data(), static_cast<int>(work_before_.size()));
  damping_before_ = -sim_.viscousWork();
  begun_at_ = sim_.model().step;
  phase_ = 1;
}

void EnergyBalance::measure() {
  const Nodes& N = sim_.model().nodes;
  pending_.by_process.clear();
  pending_.external = 0.0;
  // The owned nodes' (all, unless split), then the processes' work, summed over the ranks at once.
  const Model& m = sim_.model();
  const Index owned = m.partition.split() ? m.partition.owned_nodes : N.size();
  double shadow = 0.0, half = 0.0;
  for (Index i = 0; i < owned; ++i) {
    shadow += N.mass[i] * (v0x_[i] * N.vx[i] + v0y_[i] * N.vy[i]);
    half += N.mass[i] * (N.vx[i] * N.vx[i] + N.vy[i] * N.vy[i]);
  }
  sums_.assign({shadow, half});
  for (const auto& p : sim_.processes()) sums_.push_back(p->externalWork());
  if (const Communicator* comm = sim_.communicator()) comm->sum(sums_.data(), static_cast<int>(sums_.size()));
  pending_.kinetic = 0.5 * sums_[0];
  half_kinetic_ = 0.5 * sums_[1];
  pending_.strain = potential_n_;
  potential_next_ = sim_.strainEnergy() + sim_.prestressEnergy();
  bool complete = true;
  pending_.cracks = sim_.crackWork(complete);  // through u(n)
  // The work through step n's forces, less half of that step's: E(n) pairs with the work at
  // n - 1/2 (its kinetic part is half a step behind (1/2) M v(n+1/2)^2); the halves left out are
  // what X below must not count as stiffness.
  const double damping = -sim_.viscousWork();
  // Less the viscous forces' share of what E(n) misses, dt/4 f_v . (v(n+1/2) - v(n-1/2)): as
  // large as the kinetic energy near a heavily damped step's limit (c dt -> 2); the processes'
  // share is second order for smooth loads.
  pending_.damping = 0.5 * (damping_before_ + damping) + sim_.viscousPairing();
  step_work_ = damping_before_ - damping;
  const auto& procs = sim_.processes();
  for (size_t i = 0; i < procs.size(); ++i) {
    const double w = sums_[2 + i], before = i < work_before_.size() ? work_before_[i] : w;
    pending_.by_process.push_back(0.5 * (before + w));
    pending_.external += pending_.by_process.back();
    step_work_ += w - before;
  }
  phase_ = 2;
}

void EnergyBalance::finish() {
  phase_ = 0;
  Model& m = sim_.model();
  const Terms& t = pending_;
  bool complete = true;
  const double cracks_next = sim_.crackWork(complete);
  const long step = begun_at_;
  const double time = m.time - 2.0 * m.dt;  // of step n
  const double total = t.kinetic + t.strain + t.cracks + t.damping - t.external;
  const double excess = half_kinetic_ - t.kinetic + 0.5 * (potential_next_ - t.strain) +
                        0.5 * (cracks_next - t.cracks) - 0.5 * step_work_ - sim_.viscousPairing();
  const double rayleigh = half_kinetic_ > 0.0 ? excess / (2.0 * half_kinetic_) : 0.0;
  double magnitude = half_kinetic_ + std::abs(t.strain) + std::abs(t.cracks) + std::abs(t.damping);
  for (double w : t.by_process) magnitude += std::abs(w);
  if (state_.checks == 0) state_.initial = total;
  magnitude += std::abs(state_.initial);
  state_.scale = std::max(state_.scale, magnitude);
  ++state_.checks;
  const double residual = total - state_.initial;
  const double relative = state_.scale > 0.0 ? residual / state_.scale : 0.0;
  state_.max_relative = std::max(state_.max_relative, std::abs(relative));
  state_.max_rayleigh = std::max(state_.max_rayleigh, rayleigh);
  last_ = t;
  last_residual_ = residual;
  last_relative_ = relative;
  last_rayleigh_ = rayleigh;
  auto& rows = m.series[series_].rows;
  for (double v : {static_cast<double>(step), time, t.kinetic, t.strain, t.cracks, t.damping, t.external, residual,
                   relative, rayleigh})
    rows.push_back(v);
  if (!state_.overlap_warned) warnOfOverlaps();

  // The residual counts only when every term is measured: without the crack laws' work, what
  // their elements store and release is missing by design, either way (a Mohr-Coulomb spring's
  // pre-peak stiffness follows the normal stress, so it can give back more than it took). A
  // velocity field stiffer than the step can follow is an unstable mode in any scene, once it
  // carries a share of the energy that matters.
  const bool created = complete_ && relative > settings_.tolerance;
  const bool lost = complete_ && relative < -settings_.tolerance;
  const bool too_stiff = rayleigh > kRayleighLimit && excess > settings_.tolerance * state_.scale;
  if (!created && !lost && !too_stiff) return;
  const Nodes& N = m.nodes;
  Index hot = 0;
  double hottest = -1.0;
  for (Index i = 0; i < N.size(); ++i) {
    if (!m.owns(i)) continue;  // a ghost is its owner's
    const double k = N.mass[i] * (N.vx[i] * N.vx[i] + N.vy[i] * N.vy[i]);
    if (!(k <= hottest)) {  // NaN counts as the hottest
      hottest = k;
      hot = i;
    }
  }
  std::ostringstream where;
  where.precision(4);
  where << (m.partition.split() ? m.partition.node_global[static_cast<std::size_t>(hot)] : hot) << " (" << N.x(hot)
        << ", " << N.y(hot) << ") m";
  std::string hot_node = where.str();
  if (const Communicator* comm = sim_.communicator()) {
    // Every rank stops here together (the terms are sums over the ranks): all name the node of
    // the rank that holds the hottest, in the whole model's numbering.
    const int rank = comm->rankOfMin(std::isnan(hottest) ? -std::numeric_limits<double>::infinity() : -hottest);
    comm->broadcast(hot_node, rank);
  }
  std::ostringstream s;
  s.precision(4);
  s << "energy balance: "
    << (too_stiff ? "the velocity field oscillates faster than the step can follow"
        : created ? "energy created"
                  : "energy lost")
    << " at step " << step << ", t = " << time << " s: residual " << residual << " J/m, " << 100.0 * relative
    << " % of the energy scale " << state_.scale << " J/m (tolerance " << 100.0 * settings_.tolerance
    << " %), (omega dt / 2)^2 of the velocity field " << rayleigh << " (stable: at most 1); kinetic " << t.kinetic
    << ", strain " << t.strain << ", cracks " << t.cracks << ", damping " << t.damping << ", external work "
    << t.external << ", initial " << state_.initial << " J/m; largest kinetic energy at node " << hot_node
    << ". The step is too large for the scene, or a plugin's forces are not what it reports; "
       "a smaller time.safety or dt tells which";
  throw InstabilityError(s.str());
}

void EnergyBalance::warnOfOverlaps() {
  const Model& m = sim_.model();
  for (const auto& p : sim_.processes())
    if (dynamic_cast<const Contact*>(p.get())) return;
  const CrackElements& C = m.cracks;
  const Partition& part = m.partition;
  long deep = 0;
  double first = std::numeric_limits<double>::infinity();  // the first's index in the whole model
  for (Index e = 0; e < C.size(); ++e)
    if (C.broken[e] && (!part.split() || part.crack_owned[e]) && measureCrack(m, e).opening < -0.5 * C.h[e]) {
      if (deep++ == 0) first = part.split() ? part.crack_global[e] : e;
    }
  if (const Communicator* comm = sim_.communicator()) {
    comm->sum(&deep, 1);
    comm->min(&first, 1);
  }
  if (deep == 0) return;
  state_.overlap_warned = true;
  std::ostringstream s;
  s << deep << " broken crack element(s) have faces overlapping by more than half their size (first: element "
    << static_cast<Index>(first) << ", step " << m.step << ", t = " << m.time
    << " s), and the scene has no 'contact' block: contact is off, so broken faces pass through each other";
  state_.warnings.push_back(s.str());
  if (!sim_.communicator() || sim_.communicator()->rank() == 0) std::cerr << "warning: " << s.str() << "\n";
}

nlohmann::json EnergyBalance::summary() const {
  nlohmann::json external = nlohmann::json::object();
  const auto& procs = sim_.processes();
  for (size_t i = 0; i < procs.size() && i < last_.by_process.size(); ++i) {
    const std::string name = procs[i]->typeName();
    external[name] = external.value(name, 0.0) + last_.by_process[i];
  }
  return {{"residual_J_per_m", last_residual_},
          {"relative_residual", last_relative_},
          {"max_relative_residual", state_.max_relative},
          {"rayleigh_ratio", last_rayleigh_},
          {"max_rayleigh_ratio", state_.max_rayleigh},
          {"tolerance", settings_.tolerance},
          {"scale_J_per_m", state_.scale},
          {"checks", state_.checks},
          {"every_steps", settings_.every},
          {"complete", complete_},
          {"initial", state_.initial},
          {"kinetic", last_.kinetic},
          {"strain", last_.strain},
          {"cracks", last_.cracks},
          {"damping", last_.damping},
          {"external_work", external},
          {"warnings", state_.warnings}};
}

std::string EnergyBalance::csv() const {
  std::string out;
  for (size_t c = 0; c < kColumns.size(); ++c) out += (c ? "," : "") + kColumns[c];
  out += "\n";
  const auto& rows = sim_.model().series[series_].rows;
  char buf[32];
  for (size_t r = 0; r + kColumns.size() <= rows.size(); r += kColumns.size()) {
    for (size_t c = 0; c < kColumns.size(); ++c) {
      if (c < 1) std::snprintf(buf, sizeof buf, "%ld", static_cast<long>(rows[r + c]));
      else std::snprintf(buf, sizeof buf, "%.9g", rows[r + c]);
      out += (c ? "," : "") + std::string(buf);
    }
    out += "\n";
  }
  return out;
}

}  // namespace crackle
