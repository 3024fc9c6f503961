#pragma once
// The yardstick of `crackle bench`'s elastic case: the same physics (neo-Hookean
// constant-strain triangles with viscous damping, lumped mass, central differences) written as
// one plain loop over plain arrays, the way a researcher's own script would: no registries,
// plugins, tiles, stage clocks or stability checks, and, like the framework, no stress kept
// (only the forces). The framework's elastic case is compared
// with it per triangle-step.
#include <array>
#include <vector>

#include "crackle/mesh_data.hpp"

namespace crackle::cli {

class BareElasticLoop {
 public:
  // Same material as the bench: E, nu, density, damping ratio; the same smooth initial velocity.
  BareElasticLoop(const MeshData& mesh, double E, double nu, double density, double damping, double size);
  double stableTimeStep() const;
  void run(long steps, double dt);
  long triangles() const { return static_cast<long>(tri_.size()); }

 private:
  std::vector<double> X_, Y_, ux_, uy_, vx_, vy_, fx_, fy_, inv_mass_;
  std::vector<std::array<int, 3>> tri_;
  std::vector<std::array<double, 4>> grad_;  // inverse reference edge matrix
  std::vector<double> area_, h_;
  double lambda_, mu_, damp_, c_p_, xi_;
};

}  // namespace crackle::cli
