#include "mixed_mode.hpp"

#include <cmath>

#include "crackle/vector_loops.hpp"
#include "mixed_mode_vector.hpp"

namespace crackle::fracture {

std::string MixedMode::doc() {
  return "Coupled Mode I-II crack (the default): D_I = (o - o_p)/(o_r - o_p) and "
         "D_II = (|s| - s_p)/(s_r - s_p) combine into D = min(1, sqrt(D_I^2 + D_II^2)), which "
         "scales the tensile traction f_t z(D) and the cohesion in the shear strength "
         "f_r + c z(D), f_r = sigma_n tan(phi); the element breaks when D_I^2 + D_II^2 >= 1 at "
         "both ends. o_r - o_p = G_I/(f_t int z), s_r - s_p = G_II/(c int z). Penalty p_n o / h "
         "in compression. Damage never heals. Mode at failure from D_I and D_II.";
}

ParamSpec MixedMode::validParams() {
  ParamSpec s(doc());
  s.realRequired("tensile_strength", "Pa", "f_t, peak normal traction").above(0);
  declareShearStrength(s);
  s.realRequired("G_I", "J/m^2", "Mode I fracture energy").above(0);
  s.realRequired("G_II", "J/m^2", "Mode II fracture energy, above friction").above(0);
  declarePenalties(s);
  declareWorkTracking(s);
  return s;
}

MixedMode::MixedMode(const Params& p) : CohesiveLaw(p) {
  point_.f_t = p.real("tensile_strength");
  point_.cohesion = p.real("cohesion");
  point_.tan_phi = std::tan(p.real("friction_angle"));
  point_.inv_opening_length = point_.f_t * softeningIntegral() / p.real("G_I");
  point_.inv_slip_length = point_.cohesion * softeningIntegral() / p.real("G_II");
}

void MixedMode::addForces(Model& m, Range r, std::vector<Index>& broke) const {
  if (!data_.track_work && vectorLoops()) mixedModeForcesVector(m, r, data_, point_, broke);
  else addCrackForces(m, r, data_, point_, broke);
}

void mixedModeForcesScalar(Model& m, Range r, CrackElementData& data, const MixedMode::Point& law,
                           std::vector<Index>& broke) {
  crackForces<false>(m, r, data, law, broke);
}

}  // namespace crackle::fracture
