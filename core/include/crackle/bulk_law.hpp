#pragma once
// A bulk constitutive law of constant-strain triangles. One instance per material; the kernel
// calls it once per batch (a contiguous range of triangles of one colour), never per element.
#include <string>
#include <vector>

#include "crackle/model.hpp"
#include "crackle/plugin.hpp"

namespace crackle {

class BulkLaw : public Object {
 public:
  static constexpr const char* kKind = "bulk_law";
  ~BulkLaw() override;
  virtual double density() const = 0;        // kg/m^3, for the lumped mass
  virtual double youngsModulus() const = 0;  // Pa, for penalties scaled to E and reports
  virtual double pWaveSpeed() const = 0;     // m/s, small-strain, for absorbing boundaries
  virtual double sWaveSpeed() const = 0;     // m/s
  // Largest stable step of each triangle in `r` (including the effect of damping); returns the
  // smallest and sets `critical` to its triangle.
  virtual double stableTimeStep(const Model& m, Range r, Index& critical) const = 0;
  // Adds the nodal forces of the triangles in `r` to nodes.fx/fy (and stores nothing else);
  // a law that is viscous() adds its viscous forces to nodes.vfx/vfy instead, whose work the
  // kernel measures for the energy balance. Returns the number of inverted triangles (J <= 0)
  // met, which the kernel treats as unstable.
  virtual Index addForces(Model& m, Range r) const = 0;
  // Whether addForces writes viscous (dissipative) forces into nodes.vfx/vfy.
  virtual bool viscous() const { return false; }
  // Stored elastic energy of the triangles in `r` (J per metre of thickness).
  virtual double strainEnergy(const Model& m, Range r) const = 0;
  // Potential of the initial (in-situ) stress over the displacement so far (J per metre): the
  // work its forces did, for the energy balance, which compares it with the work of the
  // boundary tractions that hold it. 0 for a law without initial stress.
  virtual double prestressEnergy(const Model&, Range) const { return 0.0; }
  // Cauchy stress of the triangles in `r` in the model's current state, in-situ stress and
  // damping included: out[4 t + k] = sxx, syy, sxy, szz (Pa, tension positive) for t in `r`.
  // Measured on demand (outputs, monitors): the force loop keeps no stress, which would be
  // four stores per triangle and step for the few steps that are written.
  virtual void stress(const Model& m, Range r, double* out) const = 0;
};

// The stress of every triangle of `m` (4 values each, as BulkLaw::stress) from the laws of
// the model's materials; `out` is resized. The laws must be attached (Simulation::initialise).
void triangleStress(const Model& m, std::vector<double>& out);

}  // namespace crackle
