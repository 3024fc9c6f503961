#pragma once
// A Mode I cohesive crack law over a replaceable softening curve (docs/physics.md section 4):
// traction rises as f_t (2 x - x^2), x = o / o_p, to the peak at o_p = 2 h f_t / p_n, then
// softens as f_t z(D), D = (o - o_p) / (o_r - o_p), with o_r - o_p = G_I / (f_t integral z) so
// that the softening branch dissipates exactly G_I; penalty p_n o / h in compression; shear an
// undamaged elastic penalty p_t s / h. A new softening law is a Curve: its z(D) (z(0) = 1,
// z(1) = 0, D in [0, 1]) and its integral over [0, 1]:
//
//   struct Linear {
//     double operator()(double D) const { return 1.0 - D; }
//     static double integral() { return 0.5; }
//   };
//   class MyLaw final : public crackle::fracture::CohesiveModeI<Linear> { ... kType, doc() ... };
//
// A curve with parameters of its own (an exponential law's decay, a bilinear law's kink)
// declares them and reads them; its integral may then depend on them:
//
//   struct Exponential {
//     static void declareParams(crackle::ParamSpec& s) { s.real("decay", 5, "", "k").above(0); }
//     explicit Exponential(const crackle::Params& p) : k(p.real("decay")) {}
//     double operator()(double D) const { ... }
//     double integral() const { ... }
//     double k;
//   };
#include <algorithm>
#include <type_traits>

#include "crackle/sdk/cohesive_law.hpp"

namespace crackle::fracture {

template <class Curve>
class CohesiveModeI : public CohesiveLaw {
 public:
  struct Point {
    double f_t, inv_softening_length;  // 1 / (o_r - o_p) = f_t integral z / G_I
    Curve curve;
    PointTraction operator()(double o, double s, const Stiffness& k, double reached) const {
      PointTraction q;
      const double o_p = 2.0 * f_t * k.c_n;  // = 2 h f_t / p_n
      q.d_I = std::max(0.0, (o - o_p) * inv_softening_length);
      q.damage = std::max(reached, std::min(1.0, q.d_I));
      q.sigma = cohesiveNormal(o, o * k.k_n * (0.5 / f_t), k.k_n, f_t, q.damage > 0.0 ? curve(q.damage) : 1.0);
      q.tau = k.k_t * s;
      return q;
    }
    FailureMode mode(double, double) const { return FailureMode::ModeI; }
  };

  // tensile_strength, G_I, the curve's own parameters (when it declares any), the penalties and
  // track_work.
  static void declareParams(ParamSpec& s) {
    s.realRequired("tensile_strength", "Pa", "f_t, peak normal traction").above(0);
    s.realRequired("G_I", "J/m^2", "Mode I fracture energy, dissipated by the softening branch").above(0);
    if constexpr (requires { Curve::declareParams(s); }) Curve::declareParams(s);
    declarePenalties(s);
    declareWorkTracking(s);
  }

  // A curve constructible from the parameters reads its own; another is taken as given.
  explicit CohesiveModeI(const Params& p) : CohesiveModeI(p, makeCurve(p)) {}
  CohesiveModeI(const Params& p, Curve curve) : CohesiveLaw(p) {
    point_.f_t = p.real("tensile_strength");
    point_.curve = curve;
    point_.inv_softening_length = point_.f_t * point_.curve.integral() / p.real("G_I");
  }
  const Point& point() const { return point_; }
  void addForces(Model& m, Range r, std::vector<Index>& broke) const override {
    addCrackForces(m, r, data_, point_, broke);
  }

 private:
  static Curve makeCurve(const Params& p) {
    if constexpr (std::is_constructible_v<Curve, const Params&>) return Curve(p);
    else return Curve{};
  }
  Point point_;
};

}  // namespace crackle::fracture
