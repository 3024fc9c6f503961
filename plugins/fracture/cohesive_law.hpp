#pragma once
// What the three crack laws share: penalties (given, or a factor times the adjacent E), the
// orientation of each element's normal, the damage history, the penalty-spring time step.
#include "crack_kinematics.hpp"
#include "crackle/crack_law.hpp"

namespace crackle::fracture {

class CohesiveLaw : public CrackLaw {
 public:
  void setup(Model& m, Range r) override;
  // dt_k = 2 sqrt(m/k), k = max(p_n, p_t) L / h, m the smallest mass of the element's nodes:
  // each end spring has stiffness p L / (2h) between two masses, omega^2 <= 2k_end/m_min.
  double stableTimeStep(const Model& m, Range r, Index& critical) const override;

  // Per-element data after setup (read by tests and diagnostics).
  const CrackElementData& elementData() const { return data_; }

 protected:
  explicit CohesiveLaw(const Params& p);
  // Declares normal_penalty, shear_penalty and penalty_factor.
  static void declarePenalties(ParamSpec& spec);

  // Written by addForces, which is const in the interface: the damage reached is the law's own
  // state, one slot per element end, and each batch touches only its own elements.
  mutable CrackElementData data_;

 private:
  double normal_penalty_ = 0.0, shear_penalty_ = 0.0;  // 0: from penalty_factor
  double penalty_factor_ = 10.0;
};

}  // namespace crackle::fracture
