#include "fracture_energy_probe.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "crackle/crack_law.hpp"
#include "verification_block.hpp"

namespace crackle::verification {

std::string FractureEnergyProbe::doc() {
  return "Measures the fracture energy: the work the tractions of a crack law did on its broken elements "
         "(the law keeps it with track_work: true), divided by their reference length, against the expected "
         "energy per unit area (G_I of a Mode I crack). Writes summary.json's 'verification'.";
}

ParamSpec FractureEnergyProbe::validParams() {
  ParamSpec s(doc());
  s.stringRequired("law", "crack-law group: 'rock' for cracks.law, or an interface's group name");
  s.realRequired("expected", "J/m^2", "the closed form's energy per unit area of crack, e.g. G_I").above(0);
  return s;
}

FractureEnergyProbe::FractureEnergyProbe(const Params& p) : p_(p) {}

bool FractureEnergyProbe::setup(Model& m, RunContext&) {
  std::vector<std::string> names;
  for (const auto& g : m.crack_laws) names.push_back(g.name);
  const std::string& law = p_.string("law");
  group_ = kNone;
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == law) group_ = static_cast<Index>(i);
  if (group_ == kNone) {
    const std::string near = didYouMean(law, names);
    throw InputError(p_.place("law"),
                     "no crack-law group '" + law + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  }
  double probe = 0.0;
  const auto& g = m.crack_laws[static_cast<size_t>(group_)];
  if (!g.batches.empty() && !g.law->fractureWork(m, g.batches.front(), probe))
    throw InputError(p_.place("law"), "fracture_energy_probe: crack law '" + law +
                                          "' does not keep the work of its tractions; give it track_work: true");
  return true;
}

void FractureEnergyProbe::finish(Model& m, RunContext&, nlohmann::json& summary) {
  const auto& g = m.crack_laws[static_cast<size_t>(group_)];
  double work = 0.0, length = 0.0;
  long broken = 0;
  for (const Range& r : g.batches) {
    double w = 0.0;
    g.law->fractureWork(m, r, w);
    work += w;
    for (Index e = r.begin; e < r.end; ++e)
      if (m.cracks.broken[e]) {
        length += m.cracks.length0[e];
        ++broken;
      }
  }
  if (broken == 0)
    throw std::runtime_error("fracture_energy_probe: no crack element of law '" + g.name +
                             "' broke (lengthen time.end, or load harder)");
  summary["verification"] = verificationBlock("fracture_energy", work / length, p_.real("expected"), "J/m^2",
                                              {{"broken_elements", broken}, {"broken_length_m", length}});
}

}  // namespace crackle::verification
