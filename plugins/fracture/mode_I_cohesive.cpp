#include "mode_I_cohesive.hpp"

namespace crackle::fracture {

std::string ModeICohesive::doc() {
  return "Mode I cohesive crack: traction rises as f_t (2 o/o_p - (o/o_p)^2) to the peak at "
         "o_p = 2 h f_t / p_n, then softens as f_t z(D) to zero at o_r, with o_r - o_p chosen so "
         "that the softening dissipates exactly G_I; penalty p_n o / h in compression; shear is "
         "an elastic penalty p_t s / h that never damages. Damage never heals.";
}

ParamSpec ModeICohesive::validParams() {
  ParamSpec s(doc());
  s.realRequired("tensile_strength", "Pa", "f_t, peak normal traction").above(0);
  s.realRequired("G_I", "J/m^2", "Mode I fracture energy, dissipated by the softening branch").above(0);
  declarePenalties(s);
  declareWorkTracking(s);
  return s;
}

ModeICohesive::ModeICohesive(const Params& p) : CohesiveLaw(p) {
  point_.f_t = p.real("tensile_strength");
  point_.inv_softening_length = point_.f_t * softeningIntegral() / p.real("G_I");
}

void ModeICohesive::addForces(Model& m, Range r, std::vector<Index>& broke) const {
  addCrackForces(m, r, data_, point_, broke);
}

}  // namespace crackle::fracture
