#pragma once
// What the three crack laws share: penalties (given, or a factor times the adjacent E), the
// orientation of each element's normal, the damage history, the penalty-spring time step.
#include "crackle/crack_law.hpp"
#include "crackle/sdk/crack_kinematics.hpp"

namespace crackle::fracture {

class CohesiveLaw : public CrackLaw {
 public:
  void setup(Model& m, Range r) override;
  // dt_k = sqrt(2 m / k), k = max(p_n, p_t) L / h, m the smallest mass of the element's nodes.
  // Each end spring has stiffness k_end = p L / (2h), and a node is on at most two of them (the
  // two edges of its triangle at that vertex): Gershgorin's row bound omega^2 <= 4 k_end / m_min.
  // (A lone spring between two nodes would allow sqrt(2) times this step; a ring of them around
  // a mesh vertex does not, as a whole mesh run at 0.8 of the lone-spring step showed.)
  double stableTimeStep(const Model& m, Range r, Index& critical) const override;
  bool fractureWork(const Model& m, Range r, double& joules) const override;
  bool absorbedWork(const Model& m, Range r, double& joules) const override;
  // The damage reached at each end and, with track_work, the work and last step's values.
  void saveState(StateWriter& w) const override;
  void loadState(StateReader& r) override;

  // Per-element data after setup (read by tests and diagnostics).
  const CrackElementData& elementData() const { return data_; }

 protected:
  explicit CohesiveLaw(const Params& p);
  // Declares normal_penalty, shear_penalty and penalty_factor.
  static void declarePenalties(ParamSpec& spec);
  // Declares track_work.
  static void declareWorkTracking(ParamSpec& spec);
  // Declares cohesion and friction_angle, the Mohr-Coulomb strength of the shear laws.
  static void declareShearStrength(ParamSpec& spec);

  // Written by addForces, which is const in the interface: the damage reached is the law's own
  // state, one slot per element end, and each batch touches only its own elements.
  mutable CrackElementData data_;

 private:
  template <class Self, class Visit>
  static void stateFields(Self& self, Visit&& visit);  // the checkpointed members (state.hpp)
  double normal_penalty_ = 0.0, shear_penalty_ = 0.0;  // 0: from penalty_factor
  double penalty_factor_ = 10.0;
  bool track_work_ = false;
};

}  // namespace crackle::fracture
