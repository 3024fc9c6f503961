#include "mode_II_slip_weakening.hpp"

#include <cmath>

namespace crackle::fracture {

std::string ModeIISlipWeakening::doc() {
  return "Mode II slip weakening: shear traction rises as f_s (2 |s|/s_p - (s/s_p)^2) to the "
         "Mohr-Coulomb peak f_s = c + sigma_n tan(phi) at s_p = 2 h f_s / p_t, then weakens as "
         "f_r + c z(D) to the residual friction f_r = sigma_n tan(phi) at s_r, with s_r - s_p "
         "chosen so that the weakening dissipates exactly G_II above friction. Normal: penalty "
         "p_n o / h in tension and compression (fails in shear only). Damage never heals.";
}

ParamSpec ModeIISlipWeakening::validParams() {
  ParamSpec s(doc());
  declareShearStrength(s);
  s.realRequired("G_II", "J/m^2", "Mode II fracture energy, dissipated above friction by the weakening").above(0);
  declarePenalties(s);
  declareWorkTracking(s);
  return s;
}

ModeIISlipWeakening::ModeIISlipWeakening(const Params& p) : CohesiveLaw(p) {
  point_.cohesion = p.real("cohesion");
  point_.tan_phi = std::tan(p.real("friction_angle"));
  point_.inv_softening_length = point_.cohesion * softeningIntegral() / p.real("G_II");
}

void ModeIISlipWeakening::addForces(Model& m, Range r, std::vector<Index>& broke) const {
  addCrackForces(m, r, data_, point_, broke);
}

}  // namespace crackle::fracture
