#include "lumped_injection.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>

#include "fluid_input.hpp"

namespace crackle::fluid {

std::string LumpedInjection::doc() {
  return "Lumped fluid injection (the seed's driver): one pressure in the wet cavity, the source group "
         "plus every open crack element connected to it; rate control p = K_f (stored / V - 1) with the "
         "stored fluid growing by Q dt, or pressure control p = p(t); the pressure pushes every wet face. "
         "Writes fluid_pressure.csv and /series/fluid in results.h5.";
}

ParamSpec LumpedInjection::validParams() {
  ParamSpec s(doc());
  s.stringRequired("source", "edge group wetted from the start: a hole (with its perforations), or an interface group");
  s.realOptional("rate", "m^2/s",
                 "injected volume per metre of thickness per second (rate control); times `history`; at least 0 "
                 "(a driver injects: it has no fluid to withdraw)")
      .atLeast(0.0);
  s.realOptional("pressure", "Pa", "cavity pressure (pressure control); times `history`").atLeast(0.0);
  s.block("history", loads::TimeHistory::spec(), "factor on `rate` or `pressure` against time (stages, shut-in)", true);
  s.real("fluid_bulk_modulus", 2.2e9, "Pa",
         "bulk modulus K_f of the fluid (water: 2.2 GPa); at most 1e14 Pa (500 times steel's: the step falls as "
         "1 / sqrt(K_f))")
      .above(0.0)
      .atMost(1e14);
  s.choice(
      "wet", "broken", {"broken", "opened"},
      "which crack elements the fluid enters: broken ones, or also those opened past their peak (damaged in Mode I)");
  s.real("system_volume", 0.0, "m^2",
         "fluid volume outside the mesh per metre of thickness (wellbore, pipes and pump): adds storage to the cavity")
      .atLeast(0.0);
  s.choice("fill", "at_start", {"at_start", "at_pumping"},
           "at_start: the cavity holds the fluid, closed, from t = 0 (a cavity that shrinks meanwhile, e.g. a "
           "well being excavated, raises its pressure); at_pumping: the well stays open at zero pressure until "
           "`history` first turns the pump on, and the fluid's mass counts from then");
  s.realOptional("every", "s",
                 "time between rows of fluid_pressure.csv (default: the output interval, at most end / 200); "
                 "a row is also written at every change of the wet set")
      .above(0.0);
  return s;
}

LumpedInjection::LumpedInjection(const Params& p)
    : params_(p),
      rate_control_(p.has("rate")),
      value_(0.0),
      bulk_modulus_(p.real("fluid_bulk_modulus")),
      system_volume_(p.real("system_volume")),
      open_until_pumping_(p.string("fill") == "at_pumping"),
      history_(p.block("history")) {
  if (p.has("rate") == p.has("pressure"))
    throw InputError(p.has("rate") ? p.place("pressure") : p.where(),
                     "fluid: give exactly one of 'rate' (rate control) or 'pressure' (pressure control)");
  value_ = rate_control_ ? p.real("rate") : p.real("pressure");
  requireNonNegativeHistory(p);
  record_.setEvery(p.has("every") ? p.real("every") : 0.0);
}

LumpedInjection::~LumpedInjection() = default;

double LumpedInjection::pressureFor(double volume) const {
  return std::max(0.0, bulk_modulus_ * (stored_ / volume - 1.0));
}

bool LumpedInjection::refusesAcrossRanks(Place& where, std::string& why) const {
  return SplitCavity::refusesWet(params_, where, why);
}

bool LumpedInjection::setup(Model& part, RunContext& ctx) {
  const WetWhen when = params_.string("wet") == "opened" ? WetWhen::Opened : WetWhen::Broken;
  // Split: the whole model's cavity on every rank alike, its forces lent to the part's nodes.
  Model& m = ranks_.begin(part, ctx);
  cavity_.setup(m, params_.string("source"), when, params_.place("source"));
  ranks_.start(cavity_);
  volume0_ = cavity_.volume(m, true) + system_volume_;
  if (rate_control_ && !(volume0_ > 0.0))
    throw InputError(params_.place("source"),
                     "fluid: the cavity of '" + params_.string("source") +
                         "' starts with no volume, so rate control has nothing to fill; give the interface an "
                         "'aperture', or the driver a 'system_volume'");
  p_ = rate_control_ ? 0.0 : value_ * history_(m.time);
  stored_ = stored0_ = volume0_ * (1.0 + p_ / bulk_modulus_);
  last_volume_ = volume0_;
  start_stiffness_ = cavity_.stiffnessSum(m);  // after volume(m, true) above
  last_p_ = p_;

  // The part's crack elements, by their index in the model the cavity is on.
  const auto wet = [this, &part](Index c) { return cavity_.isWet(ranks_.crackOf(part, c)); };
  part.fields.push_back({FieldSource::On::Crack, "wet", 1, [wet, &part](std::vector<double>& out) {
                           for (Index c = 0; c < part.cracks.size(); ++c) out[static_cast<std::size_t>(c)] = wet(c);
                         }});
  part.fields.push_back({FieldSource::On::Crack, "fluid_pressure", 1, [this, wet, &part](std::vector<double>& out) {
                           for (Index c = 0; c < part.cracks.size(); ++c)
                             out[static_cast<std::size_t>(c)] = wet(c) ? p_ : 0.0;
                         }});
  record_.setup(part, ctx);
  record(part, true);
  return true;
}

// The fluid is a spring on the cavity's nodes: dp = -(K + p) dV / V, force p dV/dx, so its
// stiffness is rank one and its frequency is omega^2 = (K + p) / V * sum |dV/dx_i|^2 / m_i,
// here of the cavity at the start (addForces() checks it every step). Pressure control
// prescribes p: no stiffness.
double LumpedInjection::stableTimeStep(const Model&, std::string& who) const {
  if (!rate_control_) return std::numeric_limits<double>::infinity();
  const double v = volume0_;
  const double omega2 = (bulk_modulus_ + p_) / v * start_stiffness_;
  if (!(omega2 > 0.0)) return std::numeric_limits<double>::infinity();
  char text[160];
  std::snprintf(text, sizeof text, "fluid in the cavity of '%s' (K_f %.3g Pa, volume %.3g m^2)",
                params_.string("source").c_str(), bulk_modulus_, v);
  who = text;
  return 2.0 / std::sqrt(omega2);
}

void LumpedInjection::addForces(Model& part) {
  ranks_.pullGeometry(part, cavity_);
  Model& m = ranks_.scope(part);
  const double v = cavity_.volume(m, true) + system_volume_;
  const double factor = history_(m.time);
  if (open_until_pumping_ && factor == 0.0) {
    // The well is open: the cavity fills or drains at zero pressure, and nothing is counted
    // until the pump starts, from the cavity it then has.
    stored_ = stored0_ = volume0_ = v;
  } else {
    open_until_pumping_ = false;
  }
  if (rate_control_) {
    // The pressure at t_n is that of the fluid stored by t_n; what flows in over the step
    // enters the state of t_n+1.
    p_ = pressureFor(v);
    rate_ = value_ * factor;
    stored_ += rate_ * m.dt;
    injected_ += rate_ * m.dt;
    // A guard for what the step's estimate at the start could not foresee (a cavity that
    // closes under shut-in, say): stop with the cause rather than run on with garbage.
    const double omega2 = (bulk_modulus_ + p_) / v * cavity_.stiffnessSum(m);
    if (omega2 * m.dt * m.dt > 4.0) {
      char text[256];
      std::snprintf(text, sizeof text,
                    "fluid: at t = %.6g s the fluid in a cavity of %.3g m^2 needs a step below %.3g s (the step is "
                    "%.3g s); lower time.safety or fluid_bulk_modulus, or give a system_volume",
                    m.time, v, 2.0 / std::sqrt(omega2), m.dt);
      throw InstabilityError(text);
    }
  } else {
    p_ = value_ * factor;
    const double stored = v * (1.0 + p_ / bulk_modulus_);
    rate_ = m.dt > 0 ? (stored - stored_) / m.dt : 0.0;
    injected_ += stored - stored_;
    stored_ = stored;
  }
  if (have_last_) work_ += 0.5 * (p_ + last_p_) * (v - last_volume_ - joined_volume_);
  have_last_ = true;
  last_volume_ = v;
  last_p_ = p_;
  joined_volume_ = 0.0;
  if (p_ > max_p_) {
    max_p_ = p_;
    if (!grown_) {
      breakdown_p_ = p_;
      breakdown_t_ = m.time;
    }
  }
  ranks_.lendForces(cavity_);
  cavity_.addForces(m, p_);
  ranks_.returnForces(cavity_);
}

void LumpedInjection::afterStep(Model& part, RunContext& ctx) {
  record_.schedule(ctx);
  const std::vector<Index>* broke = ranks_.brokeThisStep(ctx);
  ranks_.pullGeometry(part, cavity_);
  Model& m = ranks_.scope(part);
  double joined_volume = 0.0;
  Index joined_broken = 0;
  const Index joined = cavity_.grow(m, joined_volume, joined_broken);
  joined_volume_ += joined_volume;
  // Breakdown: the peak before the first wet element breaks, or a broken one joins (with wet:
  // opened, damaged elements join earlier, while the pressure still rises).
  if (joined_broken > 0) grown_ = true;
  if (!grown_ && broke)
    for (Index e : *broke) grown_ = grown_ || cavity_.isWet(e);
  record(part, joined > 0);
}

void LumpedInjection::record(Model& part, bool force) {
  if (!record_.due(part.time, force)) return;
  // The row's state is the geometry after the step: the volume measured now, and under rate
  // control the pressure the stored fluid has in it.
  Model& m = ranks_.scope(part);
  const double v = cavity_.volume(m, false) + system_volume_;
  if (open_until_pumping_) stored_ = stored0_ = volume0_ = v;  // still open: at zero pressure
  const double p = rate_control_ ? pressureFor(v) : p_;
  if (rate_control_ && injected_ > 0.0) {
    // Mass balance against the geometry: injected = cavity change + compression. Cavitation
    // (stored fluid below the cavity's volume, p clamped at 0) shows here as a defect.
    const double change = v * (1.0 + p / bulk_modulus_) - stored0_;
    balance_error_ = std::max(balance_error_, std::abs(injected_ - change) / injected_);
  }
  record_.write(part, {m.time, p, rate_, injected_, v, cavity_.wetElements()});
}

void LumpedInjection::finish(Model& part, RunContext&, nlohmann::json& summary) {
  if (record_.lastTime(part) < part.time) record(part, true);  // the final state
  record_.close();
  const double v = cavity_.volume(ranks_.scope(part), false) + system_volume_;
  // Under pressure control the injected volume is what the balance makes it; with nothing
  // injected there is no balance to measure.
  const bool balanced = rate_control_ && injected_ > 0.0;
  nlohmann::json f = {{"type", kType},
                      {"control", rate_control_ ? "rate" : "pressure"},
                      {"source", params_.string("source")},
                      {"breakdown_pressure_Pa", grown_ ? nlohmann::json(breakdown_p_) : nlohmann::json()},
                      {"breakdown_time_s", grown_ ? nlohmann::json(breakdown_t_) : nlohmann::json()},
                      {"max_pressure_Pa", max_p_},
                      {"final_pressure_Pa", rate_control_ ? pressureFor(v) : p_},
                      {"injected_m2", injected_},
                      {"cavity_m2", v},
                      {"initial_cavity_m2", volume0_},
                      {"wet_elements", cavity_.wetElements()},
                      {"volume_balance_error", balanced ? nlohmann::json(balance_error_) : nlohmann::json()},
                      {"work_J_per_m", work_},
                      {"records", record_.records()}};
  if (record_.writesFile()) f["file"] = "fluid_pressure.csv";
  if (rate_control_ && !balanced) f["volume_balance_note"] = "nothing was injected: no balance to measure";
  // The wet elements each rank owns: a cavity across a border of the split has two or more.
  if (ranks_.split()) f["wet_elements_by_rank"] = ranks_.wetByRank(cavity_);
  summary["fluid"] = f;
}

template <class Self, class Visit>
void LumpedInjection::stateFields(Self& self, Visit&& visit) {
  visit("open_until_pumping", self.open_until_pumping_);
  visit("pressure", self.p_);
  visit("stored", self.stored_);
  visit("stored0", self.stored0_);
  visit("volume0", self.volume0_);
  visit("injected", self.injected_);
  visit("rate", self.rate_);
  visit("work", self.work_);
  visit("last_volume", self.last_volume_);
  visit("last_pressure", self.last_p_);
  visit("joined_volume", self.joined_volume_);
  visit("breakdown_pressure", self.breakdown_p_);
  visit("breakdown_time", self.breakdown_t_);
  visit("max_pressure", self.max_p_);
  visit("balance_error", self.balance_error_);
  visit("grown", self.grown_);
  visit("have_last", self.have_last_);
}

void LumpedInjection::saveState(StateWriter& w) const {
  cavity_.save(w);
  stateFields(*this, SaveFields{w});
  record_.save(w);
}

void LumpedInjection::loadState(StateReader& r) {
  cavity_.load(r);
  stateFields(*this, LoadFields{r});
  record_.load(r);
  ranks_.afterLoad(cavity_);
}

}  // namespace crackle::fluid
