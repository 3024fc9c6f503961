#include "sneddon_probe.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>

#include "crackle/crack_geometry.hpp"
#include "crackle/state.hpp"
#include "probe_material.hpp"
#include "verification_block.hpp"

namespace crackle::verification {

std::string SneddonProbe::doc() {
  return "Measures a pressurised straight crack (an interface group): the area between its faces and the "
         "opening at its centre vertex, averaged over the steps from `from` on, against Sneddon's "
         "2 pi p a^2 / E' and 4 p a / E' (E' = E / (1 - nu^2) of the material, a half the group's length). "
         "Writes summary.json's 'verification' (quantity: volume).";
}

ParamSpec SneddonProbe::validParams() {
  ParamSpec s(doc());
  s.stringRequired("group", "edge group of the crack (an interface of the mesh)");
  s.realRequired("pressure", "Pa", "the pressure on the faces").above(0);
  s.string("material", "rock", "material around the crack (its elastic constants enter the closed form)");
  s.real("from", 0.0, "s", "time from which the measure is averaged (after the load has settled)").atLeast(0);
  return s;
}

SneddonProbe::SneddonProbe(const Params& p) : p_(p) {}

bool SneddonProbe::setup(Model& m, RunContext&) {
  plane_modulus_ = planeStrainModulus(probedMaterial(m, p_));

  Index group = kNone;
  for (std::size_t g = 0; g < m.interface_names.size(); ++g)
    if (m.interface_names[g] == p_.string("group")) group = static_cast<Index>(g);
  for (Index c = 0; c < m.cracks.size(); ++c)
    if (group != kNone && m.cracks.group[c] == group) elements_.push_back(c);
  if (elements_.empty())
    throw InputError(p_.place("group"), "sneddon_probe: no crack elements on group '" + p_.string("group") + "'");
  // The crack's ends are its two vertices farthest apart; its centre the vertex nearest their midpoint.
  const Nodes& N = m.nodes;
  double best = -1, x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  for (Index c : elements_)
    for (Index d : elements_)
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
          const Index a = m.cracks.nodes[c][i], b = m.cracks.nodes[d][j];
          const double l = std::hypot(N.X[b] - N.X[a], N.Y[b] - N.Y[a]);
          if (l > best) best = l, x0 = N.X[a], y0 = N.Y[a], x1 = N.X[b], y1 = N.Y[b];
        }
  half_length_ = 0.5 * best;
  nx_ = -(y1 - y0) / best;
  ny_ = (x1 - x0) / best;
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  double nearest = 1e300;
  for (Index c : elements_)
    for (int i = 0; i < 2; ++i) {
      const Index a = m.cracks.nodes[c][i];
      const double d = std::hypot(N.X[a] - cx, N.Y[a] - cy);
      if (d < nearest) nearest = d, centre_a_ = a, centre_b_ = m.cracks.nodes[c][2 + i];
    }
  return true;
}

void SneddonProbe::afterStep(Model& m, RunContext&) {
  if (m.time < p_.real("from")) return;
  const Nodes& N = m.nodes;
  for (Index c : elements_) volume_sum_ += crackArea(m, c);
  opening_sum_ += std::abs((N.ux[centre_b_] - N.ux[centre_a_]) * nx_ + (N.uy[centre_b_] - N.uy[centre_a_]) * ny_);
  ++samples_;
}

void SneddonProbe::finish(Model&, RunContext& ctx, nlohmann::json& summary) {
  if (ctx.stopped) return;  // measured at the end of the restart that continues the run
  if (samples_ == 0) throw std::runtime_error("sneddon_probe: the run ended before 'from'");
  const double p = p_.real("pressure"), a = half_length_, n = static_cast<double>(samples_);
  const double w_expected = 4 * p * a / plane_modulus_, w = opening_sum_ / n;
  summary["verification"] =
      verificationBlock("volume", volume_sum_ / n, 2 * std::numbers::pi * p * a * a / plane_modulus_, "m^2",
                        {{"half_length_m", a},
                         {"samples", samples_},
                         {"centre_opening_m", w},
                         {"centre_opening_expected_m", w_expected},
                         {"centre_opening_error", w / w_expected - 1}});
}

template <class Self, class Visit>
void SneddonProbe::stateFields(Self& self, Visit&& visit) {
  visit("volume_sum", self.volume_sum_);
  visit("opening_sum", self.opening_sum_);
  visit("samples", self.samples_);
}

void SneddonProbe::saveState(StateWriter& w) const { stateFields(*this, SaveFields{w}); }
void SneddonProbe::loadState(StateReader& r) { stateFields(*this, LoadFields{r}); }

}  // namespace crackle::verification
