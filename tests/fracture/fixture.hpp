#pragma once
// The crack laws' tests: the SDK's two-triangle pair (crackle/sdk/law_pair.hpp: one crack
// element, no bulk law), parameters written as a scene writes them, and reference curves.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "crackle/params.hpp"
#include "crackle/sdk/law_pair.hpp"

namespace fixture {

using crackle::Index;
using crackle::sdk::kA1;
using crackle::sdk::kA2;
using crackle::sdk::kB1;
using crackle::sdk::kB2;
using crackle::sdk::makePair;
using crackle::sdk::Pair;

// Validated parameters of a law from a YAML mapping written as in a scene.
inline crackle::Params params(const crackle::ParamSpec& spec, const std::string& yaml) {
  crackle::Diagnostics diags;
  crackle::Params p = crackle::validate(spec, YAML::Load(yaml), "test", "law", diags);
  diags.throwIfAny();
  return p;
}

using crackle::sdk::impose;
using crackle::sdk::Traction;

// Reference curves written from physics.md independently of the plugin's code.
inline double zRef(double D) {
  const double a = 0.63, b = 1.8, c = 6.0;
  return (1.0 - (a + b - 1.0) / (a + b) * std::exp(D * (a + c * b) / ((a + b) * (1.0 - a - b)))) *
         (a * (1.0 - D) + b * std::pow(1.0 - D, c));
}
// integral_0^1 z by composite 5-point Gauss-Legendre on 400 panels (a different rule from the
// plugin's Romberg).
inline double zIntegralRef() {
  const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                       0.2369268850561891};
  const int panels = 400;
  const double half = 0.5 / panels;
  double sum = 0.0;
  for (int k = 0; k < panels; ++k)
    for (int i = 0; i < 5; ++i) sum += w[i] * half * zRef((2 * k + 1) * half + x[i] * half);
  return sum;
}

}  // namespace fixture
