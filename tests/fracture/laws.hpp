#pragma once
// The three laws with one set of parameters, written as a scene would write them.
#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>

#include "fixture.hpp"
#include "mixed_mode.hpp"
#include "mode_II_slip_weakening.hpp"
#include "mode_I_cohesive.hpp"

namespace laws {

using namespace crackle::fracture;

constexpr double kFt = 5e6, kC = 12e6, kGI = 20.0, kGII = 80.0, kPn = 3e11, kPt = 2e11;
const double kTanPhi = std::tan(30.0 * std::numbers::pi / 180.0);

// Each law from the parameters it declares, written as in a scene.
template <class Law>
Law makeLaw(const std::string& penalties = "normal_penalty: 300 GPa, shear_penalty: 200 GPa") {
  std::string yaml;
  if constexpr (std::is_same_v<Law, ModeICohesive>)
    yaml = "{tensile_strength: 5 MPa, G_I: 20 J/m^2, " + penalties + "}";
  else if constexpr (std::is_same_v<Law, ModeIISlipWeakening>)
    yaml = "{cohesion: 12 MPa, friction_angle: 30 deg, G_II: 80 J/m^2, " + penalties + "}";
  else
    yaml =
        "{tensile_strength: 5 MPa, cohesion: 12 MPa, friction_angle: 30 deg, G_I: 20 J/m^2, "
        "G_II: 80 J/m^2, " +
        penalties + "}";
  return Law(fixture::params(Law::validParams(), yaml));
}

}  // namespace laws
