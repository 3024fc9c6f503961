// Compiled once per instruction set by Highway's foreach_target (with -ffp-contract=off, so that
// a * b + c stays two roundings, as in the scalar loop); mixedModeForcesVector dispatches.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "mixed_mode_vector.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
// The include above compiles this file once per target.
#include <hwy/highway.h>

#include <array>
#include <cstdint>

#include "mixed_mode_vector.hpp"

HWY_BEFORE_NAMESPACE();
namespace crackle::fracture::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

namespace {

constexpr size_t kMaxLanes = HWY_MAX_BYTES / sizeof(double);

// One group's inputs, lane by lane: the end separations, the midline edge, the element's side,
// stiffnesses and damage reached.
struct Group {
  HWY_ALIGN double d1x[kMaxLanes], d1y[kMaxLanes], d2x[kMaxLanes], d2y[kMaxLanes];
  HWY_ALIGN double ex[kMaxLanes], ey[kMaxLanes], side[kMaxLanes];
  HWY_ALIGN double k_n[kMaxLanes], c_n[kMaxLanes], c_t[kMaxLanes];
  HWY_ALIGN double reached1[kMaxLanes], reached2[kMaxLanes];
  HWY_ALIGN double f1x[kMaxLanes], f1y[kMaxLanes], f2x[kMaxLanes], f2y[kMaxLanes];
  bool live[kMaxLanes];
  uint8_t scalar_bits[8];  // lanes that run the scalar loop, one bit each
};

// The same inputs in vector lanes.
template <class V>
struct Inputs {
  V d1x, d1y, d2x, d2y, ex, ey, side, k_n, c_n, c_t, reached1, reached2;
};

template <class D, class V = hn::Vec<D>>
struct Traction {
  V sigma, tau;
  hn::Mask<D> damaged;  // d_I > 0 or d_II > 0: the damage grows (not computed here)
};

// MixedMode::Point at one end for every lane, for lanes whose damage stays zero (z = 1, and no
// square root: D = sqrt(0 + 0) = 0): the scalar operations one for one. std::max(a, b) is
// (a < b ? b : a), written as such so that signed zeros and NaN come out as in the scalar loop.
template <class D, class V = hn::Vec<D>>
HWY_INLINE Traction<D> intactPoint(D d, const MixedMode::Point& law, V o, V s, V k_n, V c_n, V c_t) {
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0), two = hn::Set(d, 2.0);
  const V f_t = hn::Set(d, law.f_t), cohesion = hn::Set(d, law.cohesion);
  const V o_p = hn::Mul(hn::Mul(two, f_t), c_n);
  const auto compressed = hn::Lt(o, zero);
  const V compression = hn::IfThenElse(compressed, hn::Mul(hn::Neg(k_n), o), zero);
  const V f_r = hn::Mul(compression, hn::Set(d, law.tan_phi));
  const V s_p = hn::Mul(hn::Mul(two, hn::Add(cohesion, f_r)), c_t);
  const V abs_s = hn::Abs(s);
  const V d_I = hn::Mul(hn::Sub(o, o_p), hn::Set(d, law.inv_opening_length));
  const V d_II = hn::Mul(hn::Sub(abs_s, s_p), hn::Set(d, law.inv_slip_length));
  // prePeak(x) = x < 1 ? x (2 - x) : 1; z = 1, and f_t * 1 and cohesion * 1 are exact.
  auto prePeak = [&](V x) { return hn::IfThenElse(hn::Lt(x, one), hn::Mul(x, hn::Sub(two, x)), one); };
  const V o_rel = hn::Mul(hn::Mul(o, k_n), hn::Set(d, 0.5 / law.f_t));
  const V sigma = hn::IfThenElse(compressed, hn::Mul(k_n, o), hn::Mul(f_t, prePeak(o_rel)));
  const V magnitude = hn::Mul(hn::Add(f_r, cohesion), prePeak(hn::Div(abs_s, s_p)));
  const V tau = hn::IfThenElse(hn::Lt(s, zero), hn::Neg(magnitude), magnitude);
  return {sigma, tau, hn::Or(hn::Lt(zero, d_I), hn::Lt(zero, d_II))};
}

}  // namespace

void MixedModeForces(Model& m, Range r, CrackElementData& data, const MixedMode::Point& law,
                     std::vector<Index>& broke) {
  const hn::ScalableTag<double> d;
  using V = hn::Vec<decltype(d)>;
  const Index W = static_cast<Index>(hn::Lanes(d));
  Nodes& nd = m.nodes;
  const CrackElements& ce = m.cracks;
  double* __restrict fx = nd.fx.data();
  double* __restrict fy = nd.fy.data();
  const double* __restrict ux = nd.ux.data();
  const double* __restrict uy = nd.uy.data();
  const std::array<Index, 4>* __restrict nodes = ce.nodes.data();
  const std::uint8_t* __restrict broken = ce.broken.data();
  const std::array<double, 2>* __restrict edge0 = data.edge0.data();
  const std::int8_t* __restrict sides = data.side.data();
  const Stiffness* __restrict stiffness = data.stiffness.data();
  const double* __restrict reached = data.reached.data();
  const V zero = hn::Zero(d), half = hn::Set(d, 0.5);
  const hn::Rebind<std::int32_t, decltype(d)> d32;
  const hn::RebindToSigned<decltype(d)> di;
  const hn::Rebind<std::int8_t, decltype(d)> d8;
  Group g;
  Index e = r.begin;
  for (; e + W <= r.end; e += W) {
    bool all_live = true;
    for (Index j = 0; j < W; ++j) all_live &= !broken[e + j];
    Inputs<V> in{};
    if (all_live) {
      // Straight from the arrays into the lanes: the same differences and sums as the scalar
      // loop, without a round trip through memory (stores lane by lane read back as a vector
      // stall the load until they are written).
      hn::Vec<decltype(d32)> a1, a2, b1, b2;
      hn::LoadInterleaved4(d32, nodes[e].data(), a1, a2, b1, b2);
      const auto ia1 = hn::PromoteTo(di, a1), ia2 = hn::PromoteTo(di, a2), ib1 = hn::PromoteTo(di, b1),
                 ib2 = hn::PromoteTo(di, b2);
      const V xa1 = hn::GatherIndex(d, ux, ia1), xa2 = hn::GatherIndex(d, ux, ia2);
      const V xb1 = hn::GatherIndex(d, ux, ib1), xb2 = hn::GatherIndex(d, ux, ib2);
      const V ya1 = hn::GatherIndex(d, uy, ia1), ya2 = hn::GatherIndex(d, uy, ia2);
      const V yb1 = hn::GatherIndex(d, uy, ib1), yb2 = hn::GatherIndex(d, uy, ib2);
      in.d1x = hn::Sub(xb1, xa1);
      in.d1y = hn::Sub(yb1, ya1);
      in.d2x = hn::Sub(xb2, xa2);
      in.d2y = hn::Sub(yb2, ya2);
      V e0x, e0y;
      hn::LoadInterleaved2(d, edge0[e].data(), e0x, e0y);
      in.ex = hn::Add(e0x, hn::Mul(half, hn::Add(hn::Sub(xa2, xa1), hn::Sub(xb2, xb1))));
      in.ey = hn::Add(e0y, hn::Mul(half, hn::Add(hn::Sub(ya2, ya1), hn::Sub(yb2, yb1))));
      in.side = hn::PromoteTo(d, hn::PromoteTo(d32, hn::LoadU(d8, sides + e)));
      V k_t;
      hn::LoadInterleaved4(d, &stiffness[e].k_n, in.k_n, k_t, in.c_n, in.c_t);
      hn::LoadInterleaved2(d, reached + 2 * static_cast<size_t>(e), in.reached1, in.reached2);
    } else {
      // Gather, lane by lane, as the scalar loop computes them; a broken element's lane gets a
      // harmless unit edge and is neither read back nor scattered.
      bool any_live = false;
      for (Index j = 0; j < W; ++j) {
        const Index c = e + j;
        g.live[j] = !broken[c];
        if (!g.live[j]) {
          g.d1x[j] = g.d1y[j] = g.d2x[j] = g.d2y[j] = g.ey[j] = g.reached1[j] = g.reached2[j] = 0.0;
          g.ex[j] = g.side[j] = g.k_n[j] = g.c_n[j] = g.c_t[j] = 1.0;
          continue;
        }
        any_live = true;
        const auto [a1, a2, b1, b2] = nodes[c];
        g.d1x[j] = ux[b1] - ux[a1];
        g.d1y[j] = uy[b1] - uy[a1];
        g.d2x[j] = ux[b2] - ux[a2];
        g.d2y[j] = uy[b2] - uy[a2];
        const double eax = ux[a2] - ux[a1], eay = uy[a2] - uy[a1], ebx = ux[b2] - ux[b1], eby = uy[b2] - uy[b1];
        const auto& e0 = edge0[c];
        g.ex[j] = e0[0] + 0.5 * (eax + ebx);
        g.ey[j] = e0[1] + 0.5 * (eay + eby);
        g.side[j] = sides[c];
        const Stiffness& k = stiffness[c];
        g.k_n[j] = k.k_n;
        g.c_n[j] = k.c_n;
        g.c_t[j] = k.c_t;
        g.reached1[j] = reached[2 * static_cast<size_t>(c)];
        g.reached2[j] = reached[2 * static_cast<size_t>(c) + 1];
      }
      if (!any_live) continue;
      in = {hn::Load(d, g.d1x), hn::Load(d, g.d1y), hn::Load(d, g.d2x),      hn::Load(d, g.d2y),
            hn::Load(d, g.ex),  hn::Load(d, g.ey),  hn::Load(d, g.side),     hn::Load(d, g.k_n),
            hn::Load(d, g.c_n), hn::Load(d, g.c_t), hn::Load(d, g.reached1), hn::Load(d, g.reached2)};
    }
    const V ex = in.ex, ey = in.ey;
    const V length = hn::Sqrt(hn::Add(hn::Mul(ex, ex), hn::Mul(ey, ey)));
    const V inv_length = hn::Div(hn::Set(d, 1.0), length);
    const V tx = hn::Mul(ex, inv_length), ty = hn::Mul(ey, inv_length);
    const V side = in.side;
    const V nx = hn::Mul(side, ty), ny = hn::Mul(hn::Neg(side), tx);
    const V d1x = in.d1x, d1y = in.d1y, d2x = in.d2x, d2y = in.d2y;
    const V o1 = hn::Add(hn::Mul(d1x, nx), hn::Mul(d1y, ny)), s1 = hn::Add(hn::Mul(d1x, tx), hn::Mul(d1y, ty));
    const V o2 = hn::Add(hn::Mul(d2x, nx), hn::Mul(d2y, ny)), s2 = hn::Add(hn::Mul(d2x, tx), hn::Mul(d2y, ty));
    const V k_n = in.k_n, c_n = in.c_n, c_t = in.c_t;
    const auto q1 = intactPoint(d, law, o1, s1, k_n, c_n, c_t);
    const auto q2 = intactPoint(d, law, o2, s2, k_n, c_n, c_t);
    // An element with damage, reached before or growing now, runs the scalar loop, which softens,
    // records damage and breaks elements; in its place in element order, so that the forces add
    // up in the scalar loop's order.
    const auto intact = hn::And(hn::Le(in.reached1, zero), hn::Le(in.reached2, zero));
    const auto scalar = hn::Or(hn::Or(q1.damaged, q2.damaged), hn::Not(intact));
    const bool any_scalar = !hn::AllFalse(d, scalar);
    if (any_scalar) hn::StoreMaskBits(d, scalar, g.scalar_bits);
    const V w = hn::Mul(half, length);
    hn::Store(hn::Mul(w, hn::Add(hn::Mul(q1.sigma, nx), hn::Mul(q1.tau, tx))), d, g.f1x);
    hn::Store(hn::Mul(w, hn::Add(hn::Mul(q1.sigma, ny), hn::Mul(q1.tau, ty))), d, g.f1y);
    hn::Store(hn::Mul(w, hn::Add(hn::Mul(q2.sigma, nx), hn::Mul(q2.tau, tx))), d, g.f2x);
    hn::Store(hn::Mul(w, hn::Add(hn::Mul(q2.sigma, ny), hn::Mul(q2.tau, ty))), d, g.f2y);
    // Scattered in element order, as the scalar loop adds them (elements of a group share nodes).
    for (Index j = 0; j < W; ++j) {
      if (!all_live && !g.live[j]) continue;
      if (any_scalar && (g.scalar_bits[j / 8] >> (j % 8) & 1)) {
        mixedModeForcesScalar(m, {e + j, e + j + 1}, data, law, broke);
        continue;
      }
      const auto [a1, a2, b1, b2] = nodes[e + j];
      fx[a1] += g.f1x[j];
      fy[a1] += g.f1y[j];
      fx[b1] -= g.f1x[j];
      fy[b1] -= g.f1y[j];
      fx[a2] += g.f2x[j];
      fy[a2] += g.f2y[j];
      fx[b2] -= g.f2x[j];
      fy[b2] -= g.f2y[j];
    }
  }
  if (e < r.end) mixedModeForcesScalar(m, {e, r.end}, data, law, broke);
}

}  // namespace crackle::fracture::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace crackle::fracture {

HWY_EXPORT(MixedModeForces);

void mixedModeForcesVector(Model& m, Range r, CrackElementData& data, const MixedMode::Point& law,
                           std::vector<Index>& broke) {
  HWY_DYNAMIC_DISPATCH(MixedModeForces)(m, r, data, law, broke);
}

}  // namespace crackle::fracture
#endif
