#pragma once
// A constitutive law of 4-node crack elements. One instance per crack-law group (intact rock,
// each bedding plane set, ...); the kernel calls it once per batch of one colour.
#include <vector>

#include "crackle/model.hpp"
#include "crackle/plugin.hpp"

namespace crackle {

class CrackLaw : public Object {
 public:
  static constexpr const char* kKind = "crack_law";
  ~CrackLaw() override;
  // Once, after the mesh is built: derive per-element quantities (o_p, o_r, ...).
  virtual void setup(Model& m, Range r) = 0;
  // Penalty-spring limit of the elements in `r`; returns the smallest, sets `critical`.
  virtual double stableTimeStep(const Model& m, Range r, Index& critical) const = 0;
  // Adds the forces of the unbroken elements in `r`, updates their state, and appends the
  // index of each element that breaks in this step to `broke` (in index order).
  virtual void addForces(Model& m, Range r, std::vector<Index>& broke) const = 0;
  // The work its tractions did on the broken elements of `r` over their history (J per metre
  // of thickness): what breaking them dissipated, as a broken element holds no elastic energy.
  // False when the law does not keep it (the default: it costs memory traffic every step).
  virtual bool fractureWork(const Model&, Range, double& /*joules*/) const { return false; }
  // The work its tractions did on every element of `r` over the run (J per metre): what the
  // elements store plus what they dissipated, for the energy balance. False when not kept.
  virtual bool absorbedWork(const Model&, Range, double& /*joules*/) const { return false; }
};

}  // namespace crackle
