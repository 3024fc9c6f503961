#include "fracture_energy_probe.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "crackle/communicator.hpp"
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
  // Asked of no element: a law keeps its work or not wherever its elements are (a split run's
  // rank may hold none of them, and every rank must answer alike).
  if (!g.law->fractureWork(m, Range{}, probe))
    throw InputError(p_.place("law"), "fracture_energy_probe: crack law '" + law +
                                          "' does not keep the work of its tractions; give it track_work: true");
  return true;
}

void FractureEnergyProbe::finish(Model& m, RunContext& ctx, nlohmann::json& summary) {
  if (ctx.stopped) return;  // measured at the end of the restart that continues the run
  const auto& g = m.crack_laws[static_cast<size_t>(group_)];
  const Partition& part = m.partition;
  double sums[3] = {0.0, 0.0, 0.0};  // work, broken length, broken elements
  for (const Range& r : g.batches) {
    double w = 0.0;
    if (!part.split()) {
      g.law->fractureWork(m, r, w);
    } else {  // the owned elements only: a border element is held by two ranks
      for (Index e = r.begin; e < r.end; ++e) {
        double one = 0.0;
        if (part.crack_owned[static_cast<size_t>(e)] && g.law->fractureWork(m, {e, e + 1}, one)) w += one;
      }
    }
    sums[0] += w;
    for (Index e = r.begin; e < r.end; ++e)
      if (m.cracks.broken[e] && (!part.split() || part.crack_owned[static_cast<size_t>(e)])) {
        sums[1] += m.cracks.length0[e];
        sums[2] += 1.0;
      }
  }
  if (ctx.comm) ctx.comm->sum(sums, 3);
  const double work = sums[0], length = sums[1];
  const auto broken = static_cast<long>(sums[2]);
  if (broken == 0)
    throw std::runtime_error("fracture_energy_probe: no crack element of law '" + g.name +
                             "' broke (lengthen time.end, or load harder)");
  summary["verification"] = verificationBlock("fracture_energy", work / length, p_.real("expected"), "J/m^2",
                                              {{"broken_elements", broken}, {"broken_length_m", length}});
}

}  // namespace crackle::verification
