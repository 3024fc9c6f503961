#pragma once
// The traction curves shared by the crack laws (physics.md sections 4-6; public in the SDK), as plain inline
// functions so that each law's loop inlines them.
#include <algorithm>
#include <cmath>

namespace crackle::fracture {

// Munjiza's fit of Evans and Marathe's softening curve, z(0) = 1, z(1) = 0, for D in [0, 1].
inline double softening(double D) {
  if (D <= 0.0) return 1.0;                     // intact: most elements on most steps, no exp
  constexpr double a = 0.63, b = 1.8, c = 6.0;  // (1 - D)^c is multiplied out below
  constexpr double shift = (a + b - 1.0) / (a + b);
  constexpr double rate = (a + c * b) / ((a + b) * (1.0 - a - b));
  const double r = 1.0 - D;
  const double r2 = r * r;
  return (1.0 - shift * std::exp(D * rate)) * (a * r + b * r2 * r2 * r2);
}

// integral_0^1 z(D) dD (about 0.3863), by Romberg integration to 1e-14, computed once. The
// softening lengths are G / (f * this), so that the softening branch dissipates exactly G.
double softeningIntegral();

// A softening curve as a component: z(D) and its integral over [0, 1]. A law templated on its
// curve (CohesiveModeI<Curve>) takes any type with these two members; this is Munjiza's.
struct MunjizaSoftening {
  double operator()(double D) const { return softening(D); }
  static double integral() { return softeningIntegral(); }
};

// Pre-peak hardening of the normal and shear curves: 2x - x^2 up to the peak (x = 1), 1 beyond.
inline double prePeak(double x) { return x < 1.0 ? x * (2.0 - x) : 1.0; }

// What a law gives at one integration point: tractions (tension and slip-resisting shear
// positive), the current damage measures and the damage reached (never below the one before).
struct PointTraction {
  double sigma = 0.0, tau = 0.0;
  double d_I = 0.0, d_II = 0.0;
  double damage = 0.0;
};

// Stiffnesses of one element's interface, set up once: penalty over element size (k = p / h,
// Pa/m) and its inverse (c = h / p), so that the per-step loop multiplies instead of dividing.
struct Stiffness {
  double k_n, k_t, c_n, c_t;
};

// Normal traction of a cohesive interface: penalty k_n o in compression, Munjiza's curve scaled
// by z(damage) in tension; `o_rel` is o / o_p.
inline double cohesiveNormal(double o, double o_rel, double k_n, double f_t, double z) {
  return o < 0.0 ? k_n * o : f_t * z * prePeak(o_rel);
}

// Shear traction of a slip-weakening interface: from the peak c + f_r down to the residual
// friction f_r as z falls; `s_rel` is |s| / s_p.
inline double slipWeakeningShear(double s, double s_rel, double cohesion, double f_r, double z) {
  const double magnitude = (f_r + cohesion * z) * prePeak(s_rel);
  return s < 0.0 ? -magnitude : magnitude;
}

}  // namespace crackle::fracture
