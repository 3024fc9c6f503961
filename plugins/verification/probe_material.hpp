#pragma once
// The material a probe's closed form takes its elastic constants from (its `material` key).
#include <string>
#include <vector>

#include "crackle/bulk_law.hpp"
#include "crackle/error.hpp"
#include "crackle/model.hpp"
#include "crackle/params.hpp"

namespace crackle::verification {

// The bulk law of the material named by `p`'s `material` key; an InputError at the key, with
// did-you-mean and the scene's materials, when there is none.
inline const BulkLaw& probedMaterial(const Model& m, const Params& p) {
  const std::string& material = p.string("material");
  std::vector<std::string> names;
  for (const auto& g : m.materials) {
    if (g.name == material) return *g.law;
    names.push_back(g.name);
  }
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  const std::string near = didYouMean(material, names);
  throw InputError(p.place("material"), "no material '" + material + "'" +
                                            (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                                            "; the scene has: " + known);
}

// Plane-strain E' = E / (1 - nu^2) = 4 mu (lambda + mu) / (lambda + 2 mu), from the law's
// small-strain wave speeds.
inline double planeStrainModulus(const BulkLaw& law) {
  const double rho = law.density(), mu = rho * law.sWaveSpeed() * law.sWaveSpeed();
  const double lambda = rho * law.pWaveSpeed() * law.pWaveSpeed() - 2 * mu;
  return 4 * mu * (lambda + mu) / (lambda + 2 * mu);
}

}  // namespace crackle::verification
