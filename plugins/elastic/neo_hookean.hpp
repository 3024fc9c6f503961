#pragma once
#include "crackle/bulk_law.hpp"

namespace crackle::elastic {

// Compressible neo-Hookean constant-strain triangle in plane strain, with Y-Geo's viscous
// damping eta = h xi sqrt(E rho) (physics.md section 1). Exact under rigid rotation; equal to
// linear elasticity at small strain.
class NeoHookean final : public BulkLaw {
 public:
  static constexpr const char* kType = "neo_hookean";
  static std::string doc();
  static ParamSpec validParams();
  explicit NeoHookean(const Params& p);

  double density() const override { return rho_; }
  double youngsModulus() const override { return E_; }
  double pWaveSpeed() const override;
  double sWaveSpeed() const override;
  double stableTimeStep(const Model& m, Range r, Index& critical) const override;
  Index addForces(Model& m, Range r) const override;
  bool viscous() const override { return xi_ > 0; }
  double strainEnergy(const Model& m, Range r) const override;
  double prestressEnergy(const Model& m, Range r) const override;
  void stress(const Model& m, Range r, double* out) const override;

 private:
  struct Stress {
    double xx, yy, xy;
  };
  template <bool kDamped, bool kPrestressed, class Use>
  Index eachStress(const Model& m, Range r, Use&& use) const;
  template <bool kDamped, bool kPrestressed>
  Index forces(Model& m, Range r) const;
  double E_, nu_, rho_, xi_, lambda_, mu_;
};

}  // namespace crackle::elastic
