#include "neo_hookean.hpp"

#include <array>
#include <cmath>
#include <limits>

#include "crackle/vector_loops.hpp"
#include "neo_hookean_vector.hpp"

namespace crackle::elastic {

namespace {

// The gradient of a nodal field (u, or v) over triangle `n` in the reference frame, uh * G with G
// the column-major inverse of the reference edge matrix: H = grad u (F = I + H, accurate at small
// strain and exact under translation: no X + u cancellation), or Fdot = grad v.
struct Gradient {
  double xx, xy, yx, yy;  // d(field_x)/dX, d(field_x)/dY, d(field_y)/dX, d(field_y)/dY
};
[[gnu::always_inline]] inline Gradient gradient(const double* fx, const double* fy, const std::array<Index, 3>& n,
                                                const std::array<double, 4>& G) {
  const double d1x = fx[n[1]] - fx[n[0]], d2x = fx[n[2]] - fx[n[0]];
  const double d1y = fy[n[1]] - fy[n[0]], d2y = fy[n[2]] - fy[n[0]];
  return {d1x * G[0] + d2x * G[1], d1x * G[2] + d2x * G[3], d1y * G[0] + d2y * G[1], d1y * G[2] + d2y * G[3]};
}

}  // namespace

std::string NeoHookean::doc() {
  return "Compressible neo-Hookean constant-strain triangle (plane strain) with viscous damping "
         "sigma_v = 2 eta D, eta = h xi sqrt(E rho).";
}

ParamSpec NeoHookean::validParams() {
  ParamSpec s(doc());
  s.realRequired("E", "Pa", "Young's modulus").above(0);
  s.realRequired("nu", "", "Poisson's ratio").atLeast(0).below(0.5);
  s.realRequired("density", "kg/m^3", "mass density").above(0);
  s.real("damping", 0.0, "", "viscous damping ratio xi (about 1: critical for the smallest element's highest mode)")
      .atLeast(0);
  return s;
}

NeoHookean::NeoHookean(const Params& p)
    : E_(p.real("E")), nu_(p.real("nu")), rho_(p.real("density")), xi_(p.real("damping")) {
  lambda_ = E_ * nu_ / ((1 + nu_) * (1 - 2 * nu_));
  mu_ = E_ / (2 * (1 + nu_));
}

double NeoHookean::pWaveSpeed() const { return std::sqrt((lambda_ + 2 * mu_) / rho_); }
double NeoHookean::sWaveSpeed() const { return std::sqrt(mu_ / rho_); }

// The element limit, viscous damping included. (The textbook (h / c_p) (sqrt(1 + xi^2) - xi)
// takes the highest mode's damping ratio to be xi; it is 2 to 3 xi, and that step is up to 2.9
// times too long for xi >= 10, unstable at safety 0.5.)
//
// Scheme. Simulation::step makes the forces from u(n) and the velocity it holds, v(n-1/2), then
// updates v and u: linearised, M (u+ - 2u + u-)/dt^2 + C (u - u-)/dt + K u = 0. Writing
// C (u - u-)/dt = C (u+ - u-)/(2 dt) - (dt/2) C (u+ - 2u + u-)/dt^2, it is central differences
// with a centred (dissipative) damping term on the mass M - (dt/2) C, stable when
//     M - (dt/2) C - (dt^2/4) K  is positive definite
// (then the discrete energy (1/2) w.(M - dt C/2 - dt^2 K/4) w / dt^2 + (1/2) ubar.K ubar, w = u+ - u,
// ubar = (u+ + u)/2, never grows). For one mode (mass m, spring k, dashpot d; omega^2 = k/m, rate
// c = d/m = 2 zeta omega): (dt^2/4) omega^2 + (dt/2) c < 1, i.e. dt < (2/omega)(sqrt(1 + zeta^2) -
// zeta) = 4 / (c + sqrt(c^2 + 4 omega^2)); heavily damped, dt -> 2/c = 2 m/d, not 2/omega.
// K, C and the lumped M (rho A0 / 3 per node and triangle) are sums over the elements, so the
// condition holds for the mesh when it holds for each element on its own share of the mass, and
// for the element when (dt^2/4) omega^2 + (dt/2) c <= 1 with omega^2 = lambda_max(M_e^-1 K_e) and
// c = lambda_max(M_e^-1 C_e).
//
// Damping rate. sigma_v = 2 eta D (no separate bulk viscosity): v.C_e v = 2 eta A |sym L|^2 with
// L = sum_i v_i (x) grad N_i. |sym L| <= |L| and |L|^2 <= lambda_max(N) sum_i |v_i|^2, where
// N = sum_i grad N_i grad N_i^T (2x2); both are equalities for the maximiser (L symmetric and of
// rank one), so c = 2 eta A lambda_max(N) / (rho A / 3) = 6 eta lambda_max(N) / rho exactly. With
// eta = h xi sqrt(E rho) and kappa = h^2 lambda_max(N) (h the smallest altitude, as in the force
// loop; kappa = 1.5 for equilateral and right isosceles triangles, in [1.5, 2) for any), the ratio
// of the highest mode is zeta = c / (2 omega) = (3/2) kappa xi sqrt(E / (lambda + 2 mu)) against
// omega = 2 c_p / h: 2.05 xi for nu = 0.25 and right isosceles triangles, up to 3 xi.
//
// Stiffness. omega = 2 c_p / h, the undamped limit h / c_p the kernel documents, kept so that
// the undamped step does not change (for a triangle on its own, unshared FDEM nodes and no springs,
// the exact 2 / omega_max is 0.67 to 0.94 of h / c_p, by shape and nu: covered by the safety
// factor; shared nodes lower omega_max). For xi >= 10 the c term sets the step, and the limit is
// the lone triangle's exact one within 0.2 % (tests/kernel/test_damped_step.cpp: stable at 0.98
// times it, unstable at 1.05 times it).
//
// The kernel combines this limit with the crack springs' as 1/dt^2 = sum 1/dt_i^2. A damping-set
// limit scales with the mass share as alpha, not sqrt(alpha), so that rule is not provably safe
// (for one mode on which both act it exceeds the limit by up to 15.5 %); measured on FDEM meshes
// with springs as stiff as the damped bulk, the threshold is 0.98 to 1.0 times the combined limit.
double NeoHookean::stableTimeStep(const Model& m, Range r, Index& critical) const {
  const double cp = pWaveSpeed();
  const double c_over_eta = 6.0 / rho_;  // c = 6 eta lambda_max(N) / rho
  const double eta_over_h = xi_ * std::sqrt(E_ * rho_);
  double best = std::numeric_limits<double>::infinity();
  const double* h = m.triangles.h.data();
  const std::array<double, 4>* G = m.triangles.inv_ref.data();
  for (Index t = r.begin; t < r.end; ++t) {
    const double omega = 2 * cp / h[t];
    double c = 0.0;
    if (xi_ > 0) {
      // grad N1 = (g00, g01), grad N2 = (g10, g11), grad N0 = -(grad N1 + grad N2).
      const double b1 = G[t][0], c1 = G[t][2], b2 = G[t][1], c2 = G[t][3], b0 = -(b1 + b2), c0 = -(c1 + c2);
      const double nxx = b0 * b0 + b1 * b1 + b2 * b2, nyy = c0 * c0 + c1 * c1 + c2 * c2;
      const double nxy = b0 * c0 + b1 * c1 + b2 * c2;
      const double lmax = 0.5 * (nxx + nyy) + std::hypot(0.5 * (nxx - nyy), nxy);
      c = c_over_eta * eta_over_h * h[t] * lmax;
    }
    // dt^2 omega^2 / 4 + dt c / 2 = 1, written without cancellation.
    const double dt = 4.0 / (c + std::sqrt(c * c + 4 * omega * omega));
    if (dt < best) {
      best = dt;
      critical = t;
    }
  }
  return best;
}

// One pass over the triangles of `r`, compiled for each combination of damping and initial
// stress, so that a scene without them reads and computes nothing for them. For each triangle
// it hands the Cauchy stress (elastic plus initial, and viscous) and F to
// `use(t, nodes, elastic, viscous, szz, F00, F01, F10, F11)`: the force loop turns them into
// nodal forces, the stress query stores their sum.
template <bool kDamped, bool kPrestressed, class Use>
Index NeoHookean::eachStress(const Model& m, Range r, Use&& use) const {
  const Nodes& N = m.nodes;
  const Triangles& T = m.triangles;
  // Every array through a local restrict pointer: the force stores then do not force the
  // compiler to reload the vectors' data pointers on each triangle.
  const double* __restrict ux = N.ux.data();
  const double* __restrict uy = N.uy.data();
  const double* __restrict vx = N.vx.data();
  const double* __restrict vy = N.vy.data();
  const std::array<Index, 3>* __restrict nodes = T.nodes.data();
  const std::array<double, 4>* __restrict inv_ref = T.inv_ref.data();
  const double* __restrict h = T.h.data();
  const double* __restrict s0xx = T.s0xx.data();
  const double* __restrict s0yy = T.s0yy.data();
  const double* __restrict s0xy = T.s0xy.data();
  const double damp = xi_ * std::sqrt(E_ * rho_);
  const double lam = lambda_, mu = mu_;
  Index inverted = 0;
  for (Index t = r.begin; t < r.end; ++t) {
    const auto& n = nodes[t];
    const Gradient H = gradient(ux, uy, n, inv_ref[t]);  // F = I + H
    const double H00 = H.xx, H01 = H.xy, H10 = H.yx, H11 = H.yy;
    const double Jm1 = H00 + H11 + H00 * H11 - H01 * H10;  // J - 1
    const double J = 1 + Jm1;
    // Counted without a branch: the step is refused anyway, the NaN forces never move a node.
    inverted += !(J > 0);
    const double lnJ = std::log1p(Jm1);
    // Kirchhoff stress tau = mu (B - I) + lambda ln J I, with B - I = H + H^T + H H^T.
    const double bm00 = 2 * H00 + H00 * H00 + H01 * H01;
    const double bm11 = 2 * H11 + H10 * H10 + H11 * H11;
    const double bm01 = H01 + H10 + H00 * H10 + H01 * H11;
    double t00 = mu * bm00 + lam * lnJ, t11 = mu * bm11 + lam * lnJ, t01 = mu * bm01;
    const double tzz = lam * lnJ;
    const double F00 = 1 + H00, F01 = H01, F10 = H10, F11 = 1 + H11;
    const double iJ = 1 / J;
    // Rate of deformation D = sym(Fdot F^-1); damping Kirchhoff stress J 2 eta D.
    double s00v = 0, s11v = 0, s01v = 0;
    if constexpr (kDamped) {
      const Gradient Fd = gradient(vx, vy, n, inv_ref[t]);
      const double Fd00 = Fd.xx, Fd01 = Fd.xy, Fd10 = Fd.yx, Fd11 = Fd.yy;
      // L = Fdot F^-1 with F^-1 = (1/J) [F11 -F01; -F10 F00]; the 1/J goes into eta.
      const double eta = 2 * damp * h[t] * iJ;
      s00v = eta * (Fd00 * F11 - Fd01 * F10);
      s11v = eta * (-Fd10 * F01 + Fd11 * F00);
      s01v = 0.5 * eta * ((-Fd00 * F01 + Fd01 * F00) + (Fd10 * F11 - Fd11 * F10));
    }
    // Cauchy stress, including the in-situ stress; the viscous part apart (the kernel
    // measures the work of viscous forces).
    double sxx = t00 * iJ, syy = t11 * iJ, sxy = t01 * iJ;
    if constexpr (kPrestressed) {
      sxx += s0xx[t];
      syy += s0yy[t];
      sxy += s0xy[t];
    }
    use(t, n, Stress{sxx, syy, sxy}, Stress{s00v, s11v, s01v}, tzz * iJ, F00, F01, F10, F11);
  }
  return inverted;
}

template <bool kDamped, bool kPrestressed>
Index NeoHookean::forces(Model& m, Range r) const {
  double* __restrict fx = m.nodes.fx.data();
  double* __restrict fy = m.nodes.fy.data();
  double* __restrict vfx = m.nodes.vfx.data();
  double* __restrict vfy = m.nodes.vfy.data();
  const std::array<double, 4>* __restrict inv_ref = m.triangles.inv_ref.data();
  const double* __restrict area0 = m.triangles.area0.data();
  return eachStress<kDamped, kPrestressed>(
      m, r,
      [&](Index t, const std::array<Index, 3>& n, const Stress& s, const Stress& v, double, double F00, double F01,
          double F10, double F11) {
        // f_i = -A sigma grad_x N_i with A grad_x N_i = A0 J F^-T grad_X N_i = A0 cof(F) grad_X N_i.
        const auto& G = inv_ref[t];
        const double g00 = G[0], g10 = G[1], g01 = G[2], g11 = G[3];
        const double A0 = area0[t];
        const double c00 = F11, c01 = -F10, c10 = -F01, c11 = F00;  // cof(F) = J F^-T
        // grad_X N1 = (g00, g01), grad_X N2 = (g10, g11).
        const double a1x = A0 * (c00 * g00 + c01 * g01), a1y = A0 * (c10 * g00 + c11 * g01);
        const double a2x = A0 * (c00 * g10 + c01 * g11), a2y = A0 * (c10 * g10 + c11 * g11);
        auto scatter = [&](const Stress& q, double* __restrict gx, double* __restrict gy) {
          const double f1x = -(q.xx * a1x + q.xy * a1y), f1y = -(q.xy * a1x + q.yy * a1y);
          const double f2x = -(q.xx * a2x + q.xy * a2y), f2y = -(q.xy * a2x + q.yy * a2y);
          gx[n[1]] += f1x;
          gy[n[1]] += f1y;
          gx[n[2]] += f2x;
          gy[n[2]] += f2y;
          gx[n[0]] -= f1x + f2x;
          gy[n[0]] -= f1y + f2y;
        };
        scatter(s, fx, fy);
        if constexpr (kDamped) scatter(v, vfx, vfy);
      });
}

Index NeoHookean::addForces(Model& m, Range r) const {
  const bool damped = xi_ > 0, prestressed = m.triangles.has_initial_stress;
  if (vectorLoops())
    return neoHookeanForcesVector(m, r, {lambda_, mu_, xi_ * std::sqrt(E_ * rho_)}, damped, prestressed);
  if (damped) return prestressed ? forces<true, true>(m, r) : forces<true, false>(m, r);
  return prestressed ? forces<false, true>(m, r) : forces<false, false>(m, r);
}

void NeoHookean::stress(const Model& m, Range r, double* out) const {
  auto store = [out](Index t, const std::array<Index, 3>&, const Stress& e, const Stress& v, double szz, double, double,
                     double, double) {
    double* s = out + 4 * static_cast<std::size_t>(t);
    s[0] = e.xx + v.xx;
    s[1] = e.yy + v.yy;
    s[2] = e.xy + v.xy;
    s[3] = szz;
  };
  const bool damped = xi_ > 0, prestressed = m.triangles.has_initial_stress;
  if (damped) prestressed ? eachStress<true, true>(m, r, store) : eachStress<true, false>(m, r, store);
  else prestressed ? eachStress<false, true>(m, r, store) : eachStress<false, false>(m, r, store);
}

double NeoHookean::strainEnergy(const Model& m, Range r) const {
  const Nodes& N = m.nodes;
  const Triangles& T = m.triangles;
  double total = 0;
  for (Index t = r.begin; t < r.end; ++t) {
    const Gradient H = gradient(N.ux.data(), N.uy.data(), T.nodes[t], T.inv_ref[t]);
    const double H00 = H.xx, H01 = H.xy, H10 = H.yx, H11 = H.yy;
    const double lnJ = std::log1p(H00 + H11 + H00 * H11 - H01 * H10);
    const double trBm2 = 2 * H00 + H00 * H00 + H01 * H01 + 2 * H11 + H10 * H10 + H11 * H11;
    // W = mu/2 (tr B - 2) - mu ln J + lambda/2 (ln J)^2, plane strain (B33 = 1).
    total += T.area0[t] * (0.5 * mu_ * trBm2 - mu_ * lnJ + 0.5 * lambda_ * lnJ * lnJ);
  }
  return total;
}

// The initial stress s0 (a Cauchy stress, tension positive) stores what the boundary tractions
// s0 n that hold it do: with A grad_x N_i = A0 cof(F) grad_X N_i and cof(F) = (1 + tr H) I - H^T
// in 2D, its power is A0 s0 : (Hdot cof(F)^T). From H = 0 that integrates to A0 (s0 : H + p0 det H)
// exactly for an isotropic s0 = p0 I (A0 p0 (J - 1)); a deviatoric s0 adds a path-dependent term
// of second order in H (a constant Cauchy stress is not conservative under finite rotation), far
// below the balance's tolerance at the strains of rock (s0 / E ~ 1e-3).
double NeoHookean::prestressEnergy(const Model& m, Range r) const {
  const Nodes& N = m.nodes;
  const Triangles& T = m.triangles;
  if (!T.has_initial_stress) return 0.0;
  double total = 0;
  for (Index t = r.begin; t < r.end; ++t) {
    const Gradient H = gradient(N.ux.data(), N.uy.data(), T.nodes[t], T.inv_ref[t]);
    const double H00 = H.xx, H01 = H.xy, H10 = H.yx, H11 = H.yy;
    const double p0 = 0.5 * (T.s0xx[t] + T.s0yy[t]);
    total += T.area0[t] * (T.s0xx[t] * H00 + T.s0yy[t] * H11 + T.s0xy[t] * (H01 + H10) + p0 * (H00 * H11 - H01 * H10));
  }
  return total;
}

}  // namespace crackle::elastic
