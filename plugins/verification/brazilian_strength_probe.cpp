#include "brazilian_strength_probe.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>

#include "crackle/communicator.hpp"
#include "crackle/state.hpp"
#include "verification_block.hpp"

namespace crackle::verification {

std::string BrazilianStrengthProbe::doc() {
  return "Measures the Brazilian (indirect) tensile strength: the peak of the load P = (F_top - F_bottom) / 2 "
         "that the disc's internal forces put on the nodes of the two loaded arcs (y components), as "
         "2P/(pi D t), against the given tensile strength. Writes summary.json's 'verification'.";
}

ParamSpec BrazilianStrengthProbe::validParams() {
  ParamSpec s(doc());
  s.stringList("arcs", {"top", "bottom"}, "boundary groups of the upper and the lower loading arc");
  s.realRequired("diameter", "m", "D, the disc's diameter").above(0);
  s.realRequired("tensile_strength", "Pa", "the rock's tensile strength f_t: the closed form's value").above(0);
  return s;
}

BrazilianStrengthProbe::BrazilianStrengthProbe(const Params& p)
    : p_(p), diameter_(p.real("diameter")), tensile_strength_(p.real("tensile_strength")) {
  if (p.stringList("arcs").size() != 2)
    throw InputError(p.place("arcs"), "'arcs' names two boundary groups: the upper and the lower loading arc");
}

bool BrazilianStrengthProbe::setup(Model& m, RunContext& ctx) {
  comm_ = ctx.comm;
  for (int k = 0; k < 2; ++k) {
    const std::string& name = p_.stringList("arcs")[static_cast<size_t>(k)];
    const Index g = m.boundaryGroup(name);
    if (g == kNone) {
      const std::string near = didYouMean(name, m.boundary_names);
      throw InputError(p_.place("arcs"),
                       "no boundary group '" + name + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
    auto& nodes = nodes_[static_cast<size_t>(k)];
    for (Index e = 0; e < m.boundary.size(); ++e)
      if (m.boundary.group[e] == g) nodes.insert(nodes.end(), m.boundary.nodes[e].begin(), m.boundary.nodes[e].end());
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  }
  peak_ = t_peak_ = last_ = 0.0;
  return true;
}

void BrazilianStrengthProbe::addForces(Model& m) {
  double sums[2] = {0.0, 0.0};  // top, bottom
  for (int k = 0; k < 2; ++k)
    for (Index n : nodes_[static_cast<size_t>(k)])
      if (m.owns(n)) sums[k] += m.nodes.fy[n];
  if (comm_) comm_->sum(sums, 2);     // a split run: the arcs' nodes over every rank
  last_ = 0.5 * (sums[0] - sums[1]);  // the disc pushes the upper arc up and the lower one down
  if (last_ > peak_) {
    peak_ = last_;
    t_peak_ = m.time;
  }
}

void BrazilianStrengthProbe::finish(Model& m, RunContext& ctx, nlohmann::json& summary) {
  if (ctx.stopped) return;  // measured at the end of the restart that continues the run
  if (!(peak_ > 0.0))
    throw std::runtime_error("brazilian_strength_probe: the arcs carried no compressive load (are they loaded?)");
  if (last_ > 0.5 * peak_)
    throw std::runtime_error(
        "brazilian_strength_probe: the load is still above half its peak at the end: the disc "
        "has not split yet (lengthen time.end)");
  const double measured = 2.0 * peak_ / (std::numbers::pi * diameter_ * m.thickness);
  summary["verification"] = verificationBlock("brazilian_tensile_strength", measured, tensile_strength_, "Pa",
                                              {{"peak_load_N", peak_}, {"peak_time_s", t_peak_}});
}

template <class Self, class Visit>
void BrazilianStrengthProbe::stateFields(Self& self, Visit&& visit) {
  visit("peak_load", self.peak_);
  visit("peak_time", self.t_peak_);
  visit("last_load", self.last_);
}

void BrazilianStrengthProbe::saveState(StateWriter& w) const { stateFields(*this, SaveFields{w}); }
void BrazilianStrengthProbe::loadState(StateReader& r) { stateFields(*this, LoadFields{r}); }

}  // namespace crackle::verification
