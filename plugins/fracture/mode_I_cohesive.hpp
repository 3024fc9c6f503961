#pragma once
// Mode I cohesive crack (physics.md section 4): Munjiza's pre-peak curve and Evans-Marathe
// softening in tension, penalty in compression; shear is an undamaged elastic penalty.
#include "cohesive_law.hpp"

namespace crackle::fracture {

class ModeICohesive final : public CohesiveLaw {
 public:
  static constexpr const char* kType = "mode_I_cohesive";
  static std::string doc();
  static ParamSpec validParams();
  explicit ModeICohesive(const Params& p);

  struct Point {
    double f_t, inv_softening_length;  // o_r - o_p = G_I / (f_t integral z)
    PointTraction operator()(double o, double s, const Stiffness& k, double reached) const {
      PointTraction q;
      const double o_p = 2.0 * f_t * k.c_n;  // = 2 h f_t / p_n
      q.d_I = std::max(0.0, (o - o_p) * inv_softening_length);
      q.damage = std::max(reached, std::min(1.0, q.d_I));
      q.sigma = cohesiveNormal(o, o * k.k_n * (0.5 / f_t), k.k_n, f_t, softening(q.damage));
      q.tau = k.k_t * s;
      return q;
    }
    FailureMode mode(double, double) const { return FailureMode::ModeI; }
  };
  const Point& point() const { return point_; }

  void addForces(Model& m, Range r, std::vector<Index>& broke) const override;

 private:
  Point point_;
};

}  // namespace crackle::fracture
