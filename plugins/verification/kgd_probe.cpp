#include "kgd_probe.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>

#include "probe_material.hpp"
#include "verification_block.hpp"

namespace crackle::verification {

std::string KgdProbe::doc() {
  return "Measures a KGD hydraulic fracture: half the extent of the wet crack elements (the fluid driver's "
         "`wet` field) of the interface groups along their line at the end of the run, against the "
         "toughness-dominated 0.932388 (E' Q t / K')^(2/3), K' = 4 sqrt(2/pi) sqrt(E' G_I); and the last "
         "fluid pressure against 0.183074 (K'^4 / (E' Q t))^(1/3). Writes summary.json's 'verification' "
         "(quantity: half_length).";
}

ParamSpec KgdProbe::validParams() {
  ParamSpec s(doc());
  s.stringList("groups", {}, "edge groups of the fracture's path (the notch and the interface)");
  s.realRequired("rate", "m^2/s", "the injection rate Q per metre of thickness").above(0);
  s.realRequired("G_I", "J/m^2", "the interface's Mode I fracture energy").above(0);
  s.string("material", "rock", "material around the fracture (its elastic constants enter the closed form)");
  return s;
}

KgdProbe::KgdProbe(const Params& p) : p_(p) {
  if (p.stringList("groups").empty()) throw InputError(p.place("groups"), "kgd_probe: name the path's edge groups");
}

bool KgdProbe::setup(Model& m, RunContext&) {
  plane_modulus_ = planeStrainModulus(probedMaterial(m, p_));
  for (const std::string& name : p_.stringList("groups")) {
    const auto it = std::find(m.interface_names.begin(), m.interface_names.end(), name);
    if (it == m.interface_names.end()) throw InputError(p_.place("groups"), "kgd_probe: no edge group '" + name + "'");
    const Index g = static_cast<Index>(it - m.interface_names.begin());
    for (Index c = 0; c < m.cracks.size(); ++c)
      if (m.cracks.group[c] == g) elements_.push_back(c);
  }
  if (elements_.empty()) throw InputError(p_.place("groups"), "kgd_probe: the groups hold no crack elements");
  // The path's direction: from its lowest to its highest vertex along the longer extent.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (Index c : elements_)
    for (int i = 0; i < 2; ++i) {
      const Index n = m.cracks.nodes[c][i];
      x0 = std::min(x0, m.nodes.X[n]), x1 = std::max(x1, m.nodes.X[n]);
      y0 = std::min(y0, m.nodes.Y[n]), y1 = std::max(y1, m.nodes.Y[n]);
    }
  const double l = std::hypot(x1 - x0, y1 - y0);
  dx_ = (x1 - x0) / l;
  dy_ = (y1 - y0) / l;
  return true;
}

void KgdProbe::finish(Model& m, RunContext& ctx, nlohmann::json& summary) {
  if (ctx.stopped) return;  // measured at the end of the restart that continues the run
  const auto field =
      std::find_if(m.fields.begin(), m.fields.end(), [](const FieldSource& f) { return f.name == "wet"; });
  const auto series =
      std::find_if(m.series.begin(), m.series.end(), [](const TimeSeries& s) { return s.name == "fluid"; });
  if (field == m.fields.end() || series == m.series.end() || series->rows.size() < 6)
    throw std::runtime_error("kgd_probe: the scene has no fluid driver that offers a 'wet' field and a 'fluid' series");
  std::vector<double> wet(static_cast<std::size_t>(m.cracks.size()));
  field->fill(wet);
  double lo = 1e300, hi = -1e300;
  for (Index c : elements_) {
    if (wet[static_cast<std::size_t>(c)] == 0.0) continue;
    for (int i = 0; i < 2; ++i) {
      const Index n = m.cracks.nodes[c][i];
      const double s = m.nodes.X[n] * dx_ + m.nodes.Y[n] * dy_;
      lo = std::min(lo, s), hi = std::max(hi, s);
    }
  }
  if (!(hi > lo)) throw std::runtime_error("kgd_probe: no wet crack element on the path");
  const double Ep = plane_modulus_, Q = p_.real("rate"), t = m.time;
  const double Kp = 4 * std::sqrt(2 / std::numbers::pi) * std::sqrt(Ep * p_.real("G_I"));
  const double length = 0.932388 * std::pow(Ep * Q * t / Kp, 2.0 / 3.0);
  const double pressure = 0.183074 * std::cbrt(std::pow(Kp, 4) / (Ep * Q * t));
  const double p = series->rows[series->rows.size() - 5];
  summary["verification"] = verificationBlock(
      "half_length", 0.5 * (hi - lo), length, "m",
      {{"time_s", t}, {"pressure_Pa", p}, {"pressure_expected_Pa", pressure}, {"pressure_error", p / pressure - 1}});
}

}  // namespace crackle::verification
