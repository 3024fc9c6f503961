// Compiled once per instruction set by Highway's foreach_target, with -ffp-contract=off (a * b + c
// stays two roundings, as in the scalar loop); neoHookeanForcesVector dispatches.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "neo_hookean_vector.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
// The include above compiles this file once per target.
#include <hwy/highway.h>

#include <algorithm>
#include <cmath>

#include "neo_hookean_vector.hpp"

HWY_BEFORE_NAMESPACE();
namespace crackle::elastic::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

namespace {

constexpr size_t kMaxLanes = HWY_MAX_BYTES / sizeof(double);

// One group of triangles, lane by lane: the nodal differences of u (and v), the reference
// gradient operator G, the size, area and initial stress; then the nodal forces.
struct Group {
  HWY_ALIGN double du[4][kMaxLanes];  // u1x - u0x, u2x - u0x, u1y - u0y, u2y - u0y
  HWY_ALIGN double dv[4][kMaxLanes];  // the same for v
  HWY_ALIGN double G[4][kMaxLanes], h[kMaxLanes], area0[kMaxLanes], s0[3][kMaxLanes];
  HWY_ALIGN double jm1[kMaxLanes], lnJ[kMaxLanes];
  HWY_ALIGN double f[4][kMaxLanes], fv[4][kMaxLanes];  // f1x, f1y, f2x, f2y: elastic and viscous
};

// The same inputs in vector lanes.
template <class V>
struct Inputs {
  V du[4], dv[4], G[4], h, area0, s0[3];
};

// The gradient of a nodal field: the scalar gradient()'s four sums.
template <class V>
struct Gradient {
  V xx, xy, yx, yy;
};
template <class V>
HWY_INLINE Gradient<V> gradient(const V (&diff)[4], const V (&G)[4]) {
  const V d1x = diff[0], d2x = diff[1], d1y = diff[2], d2y = diff[3];
  return {hn::Add(hn::Mul(d1x, G[0]), hn::Mul(d2x, G[1])), hn::Add(hn::Mul(d1x, G[2]), hn::Mul(d2x, G[3])),
          hn::Add(hn::Mul(d1y, G[0]), hn::Mul(d2y, G[1])), hn::Add(hn::Mul(d1y, G[2]), hn::Mul(d2y, G[3]))};
}

// The bulk stage's hot loop, W triangles at a time: gather, deformation gradient, stress,
// scatter. Kept in one body (its phases marked inside) so that what stays in vector registers
// from one phase to the next is in view where the loop is tuned.
template <bool kDamped, bool kPrestressed>
Index forces(Model& m, Range r, const NeoHookeanConstants& c) {
  const hn::ScalableTag<double> d;
  using V = hn::Vec<decltype(d)>;
  const Index W = static_cast<Index>(hn::Lanes(d));
  const Triangles& T = m.triangles;
  const double* __restrict ux = m.nodes.ux.data();
  const double* __restrict uy = m.nodes.uy.data();
  const double* __restrict vx = m.nodes.vx.data();
  const double* __restrict vy = m.nodes.vy.data();
  double* __restrict fx = m.nodes.fx.data();
  double* __restrict fy = m.nodes.fy.data();
  double* __restrict vfx = m.nodes.vfx.data();
  double* __restrict vfy = m.nodes.vfy.data();
  const V one = hn::Set(d, 1.0), two = hn::Set(d, 2.0), half = hn::Set(d, 0.5);
  const V lam = hn::Set(d, c.lambda), mu = hn::Set(d, c.mu), two_damp = hn::Set(d, 2 * c.damp);
  Group g;
  Index inverted = 0;
  for (Index t0 = r.begin; t0 < r.end; t0 += W) {
    const Index lanes = std::min(W, r.end - t0);
    // A full group whose triangles hold nodes base, base + 1, ... in order (FDEM's own nodes,
    // numbered along the triangles) is read and written as whole vectors: the same operations
    // on the same values as lane by lane, without the round trip through memory.
    const Index base = T.nodes[t0][0];
    bool contiguous = lanes == W;
    for (Index j = 0; contiguous && j < W; ++j) {
      const auto& n = T.nodes[t0 + j];
      contiguous = n[0] == base + 3 * j && n[1] == n[0] + 1 && n[2] == n[0] + 2;
    }
    Inputs<V> in{};
    if (contiguous) {
      // d1x, d2x, d1y, d2y of a nodal field: node 1 and node 2 less node 0.
      auto differences = [&](const double* px, const double* py, V(&out)[4]) {
        V x0, x1, x2, y0, y1, y2;
        hn::LoadInterleaved3(d, px + base, x0, x1, x2);
        hn::LoadInterleaved3(d, py + base, y0, y1, y2);
        out[0] = hn::Sub(x1, x0);
        out[1] = hn::Sub(x2, x0);
        out[2] = hn::Sub(y1, y0);
        out[3] = hn::Sub(y2, y0);
      };
      differences(ux, uy, in.du);
      if constexpr (kDamped) {
        differences(vx, vy, in.dv);
        in.h = hn::LoadU(d, &T.h[t0]);
      }
      hn::LoadInterleaved4(d, T.inv_ref[t0].data(), in.G[0], in.G[1], in.G[2], in.G[3]);
      in.area0 = hn::LoadU(d, &T.area0[t0]);
      if constexpr (kPrestressed) {
        in.s0[0] = hn::LoadU(d, &T.s0xx[t0]);
        in.s0[1] = hn::LoadU(d, &T.s0yy[t0]);
        in.s0[2] = hn::LoadU(d, &T.s0xy[t0]);
      }
    } else {
      // Lane by lane; the last group's lanes past the range hold zeros (H = 0, J = 1): computed,
      // not scattered.
      for (Index j = lanes; j < W; ++j) {
        for (int k = 0; k < 4; ++k) g.du[k][j] = g.dv[k][j] = g.G[k][j] = 0.0;
        g.h[j] = g.area0[j] = g.s0[0][j] = g.s0[1][j] = g.s0[2][j] = 0.0;
      }
      for (Index j = 0; j < lanes; ++j) {
        const Index t = t0 + j;
        const auto& n = T.nodes[t];
        g.du[0][j] = ux[n[1]] - ux[n[0]];
        g.du[1][j] = ux[n[2]] - ux[n[0]];
        g.du[2][j] = uy[n[1]] - uy[n[0]];
        g.du[3][j] = uy[n[2]] - uy[n[0]];
        if constexpr (kDamped) {
          g.dv[0][j] = vx[n[1]] - vx[n[0]];
          g.dv[1][j] = vx[n[2]] - vx[n[0]];
          g.dv[2][j] = vy[n[1]] - vy[n[0]];
          g.dv[3][j] = vy[n[2]] - vy[n[0]];
          g.h[j] = T.h[t];
        }
        for (int k = 0; k < 4; ++k) g.G[k][j] = T.inv_ref[t][k];
        g.area0[j] = T.area0[t];
        if constexpr (kPrestressed) {
          g.s0[0][j] = T.s0xx[t];
          g.s0[1][j] = T.s0yy[t];
          g.s0[2][j] = T.s0xy[t];
        }
      }
      for (int k = 0; k < 4; ++k) {
        in.du[k] = hn::Load(d, g.du[k]);
        in.G[k] = hn::Load(d, g.G[k]);
      }
      in.area0 = hn::Load(d, g.area0);
      // Only what this variant filled: the others' lanes were never written.
      if constexpr (kDamped) {
        for (int k = 0; k < 4; ++k) in.dv[k] = hn::Load(d, g.dv[k]);
        in.h = hn::Load(d, g.h);
      }
      if constexpr (kPrestressed)
        for (int k = 0; k < 3; ++k) in.s0[k] = hn::Load(d, g.s0[k]);
    }
    const V(&G)[4] = in.G;
    const Gradient<V> H = gradient(in.du, G);  // F = I + H
    const V Jm1 = hn::Sub(hn::Add(hn::Add(H.xx, H.yy), hn::Mul(H.xx, H.yy)), hn::Mul(H.xy, H.yx));
    const V J = hn::Add(one, Jm1);
    // ln J by std::log1p lane by lane, as the scalar loop; inverted triangles counted as there.
    hn::Store(Jm1, d, g.jm1);
    for (Index j = 0; j < W; ++j) g.lnJ[j] = std::log1p(g.jm1[j]);
    for (Index j = 0; j < lanes; ++j) inverted += !(1 + g.jm1[j] > 0);
    const V lnJ = hn::Load(d, g.lnJ);
    // Kirchhoff stress tau = mu (B - I) + lambda ln J I, with B - I = H + H^T + H H^T.
    const V bm00 = hn::Add(hn::Add(hn::Mul(two, H.xx), hn::Mul(H.xx, H.xx)), hn::Mul(H.xy, H.xy));
    const V bm11 = hn::Add(hn::Add(hn::Mul(two, H.yy), hn::Mul(H.yx, H.yx)), hn::Mul(H.yy, H.yy));
    const V bm01 = hn::Add(hn::Add(hn::Add(H.xy, H.yx), hn::Mul(H.xx, H.yx)), hn::Mul(H.xy, H.yy));
    const V lam_lnJ = hn::Mul(lam, lnJ);
    const V t00 = hn::Add(hn::Mul(mu, bm00), lam_lnJ), t11 = hn::Add(hn::Mul(mu, bm11), lam_lnJ);
    const V t01 = hn::Mul(mu, bm01);
    const V F00 = hn::Add(one, H.xx), F01 = H.xy, F10 = H.yx, F11 = hn::Add(one, H.yy);
    const V iJ = hn::Div(one, J);
    V sxx = hn::Mul(t00, iJ), syy = hn::Mul(t11, iJ), sxy = hn::Mul(t01, iJ);
    if constexpr (kPrestressed) {
      sxx = hn::Add(sxx, in.s0[0]);
      syy = hn::Add(syy, in.s0[1]);
      sxy = hn::Add(sxy, in.s0[2]);
    }
    // A grad_x N_i = A0 cof(F) grad_X N_i, cof(F) = J F^-T = [F11 -F10; -F01 F00].
    const V A0 = in.area0;
    const V c00 = F11, c01 = hn::Neg(F10), c10 = hn::Neg(F01), c11 = F00;
    const V a1x = hn::Mul(A0, hn::Add(hn::Mul(c00, G[0]), hn::Mul(c01, G[2])));
    const V a1y = hn::Mul(A0, hn::Add(hn::Mul(c10, G[0]), hn::Mul(c11, G[2])));
    const V a2x = hn::Mul(A0, hn::Add(hn::Mul(c00, G[1]), hn::Mul(c01, G[3])));
    const V a2y = hn::Mul(A0, hn::Add(hn::Mul(c10, G[1]), hn::Mul(c11, G[3])));
    // f1x, f1y, f2x, f2y of a stress; node 0 takes minus their sums.
    auto nodal = [&](V qxx, V qyy, V qxy, V(&out)[4]) {
      out[0] = hn::Neg(hn::Add(hn::Mul(qxx, a1x), hn::Mul(qxy, a1y)));
      out[1] = hn::Neg(hn::Add(hn::Mul(qxy, a1x), hn::Mul(qyy, a1y)));
      out[2] = hn::Neg(hn::Add(hn::Mul(qxx, a2x), hn::Mul(qxy, a2y)));
      out[3] = hn::Neg(hn::Add(hn::Mul(qxy, a2x), hn::Mul(qyy, a2y)));
    };
    V f[4], fv[4];
    nodal(sxx, syy, sxy, f);
    if constexpr (kDamped) {
      // Rate of deformation D = sym(Fdot F^-1); damping Kirchhoff stress J 2 eta D, 1/J in eta.
      const Gradient<V> Fd = gradient(in.dv, G);
      const V eta = hn::Mul(hn::Mul(two_damp, in.h), iJ);
      const V s00v = hn::Mul(eta, hn::Sub(hn::Mul(Fd.xx, F11), hn::Mul(Fd.xy, F10)));
      const V s11v = hn::Mul(eta, hn::Add(hn::Mul(hn::Neg(Fd.yx), F01), hn::Mul(Fd.yy, F00)));
      const V s01v = hn::Mul(hn::Mul(half, eta), hn::Add(hn::Add(hn::Mul(hn::Neg(Fd.xx), F01), hn::Mul(Fd.xy, F00)),
                                                         hn::Sub(hn::Mul(Fd.yx, F11), hn::Mul(Fd.yy, F10))));
      nodal(s00v, s11v, s01v, fv);
    }
    // Added as the scalar loop adds them: gx[n1] += q0, gx[n2] += q2, gx[n0] -= q0 + q2 (and y).
    // Contiguous triangles share no node: whole vectors. Otherwise lane by lane in triangle
    // order (the triangles of a group may share nodes).
    auto scatter = [&](const V(&q)[4], double(&lane)[4][kMaxLanes], double* __restrict gx, double* __restrict gy) {
      if (contiguous) {
        V x0, x1, x2, y0, y1, y2;
        hn::LoadInterleaved3(d, gx + base, x0, x1, x2);
        hn::LoadInterleaved3(d, gy + base, y0, y1, y2);
        hn::StoreInterleaved3(hn::Sub(x0, hn::Add(q[0], q[2])), hn::Add(x1, q[0]), hn::Add(x2, q[2]), d, gx + base);
        hn::StoreInterleaved3(hn::Sub(y0, hn::Add(q[1], q[3])), hn::Add(y1, q[1]), hn::Add(y2, q[3]), d, gy + base);
        return;
      }
      for (int k = 0; k < 4; ++k) hn::Store(q[k], d, lane[k]);
      for (Index j = 0; j < lanes; ++j) {
        const auto& n = T.nodes[t0 + j];
        gx[n[1]] += lane[0][j];
        gy[n[1]] += lane[1][j];
        gx[n[2]] += lane[2][j];
        gy[n[2]] += lane[3][j];
        gx[n[0]] -= lane[0][j] + lane[2][j];
        gy[n[0]] -= lane[1][j] + lane[3][j];
      }
    };
    scatter(f, g.f, fx, fy);
    if constexpr (kDamped) scatter(fv, g.fv, vfx, vfy);
  }
  return inverted;
}

}  // namespace

Index NeoHookeanForces(Model& m, Range r, const NeoHookeanConstants& c, bool damped, bool prestressed) {
  if (damped) return prestressed ? forces<true, true>(m, r, c) : forces<true, false>(m, r, c);
  return prestressed ? forces<false, true>(m, r, c) : forces<false, false>(m, r, c);
}

}  // namespace crackle::elastic::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace crackle::elastic {

HWY_EXPORT(NeoHookeanForces);

Index neoHookeanForcesVector(Model& m, Range r, const NeoHookeanConstants& c, bool damped, bool prestressed) {
  return HWY_DYNAMIC_DISPATCH(NeoHookeanForces)(m, r, c, damped, prestressed);
}

}  // namespace crackle::elastic
#endif
