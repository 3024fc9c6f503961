#pragma once
// Kinematics and force assembly of 4-node crack elements (physics.md section 3), shared by the
// crack laws. Tractions are evaluated at the two ends of the element (nodal, Lobatto-type
// integration: each end pair a_k-b_k is one spring, which avoids the traction oscillations of
// Gauss integration in stiff interfaces) and integrated over the current edge length, half to
// each end. The frame is that of the current midline of the two faces: t along it, n out of A.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "crackle/model.hpp"
#include "crackle/sdk/cohesive_curves.hpp"

namespace crackle::fracture {

// Per-element data a law derives once in setup, indexed like Model::cracks.
struct CrackElementData {
  std::vector<Stiffness> stiffness;  // penalties over element size, and their inverses
  std::vector<std::int8_t> side;     // +1 when n = (t_y, -t_x) points out of A, -1 otherwise
  // Reference edge a1 -> a2 (= b1 -> b2: b1 starts on a1, b2 on a2). With it the loop reads
  // only displacements of the nodes, not their reference positions: two arrays fewer to gather.
  std::vector<std::array<double, 2>> edge0;
  std::vector<double> reached;  // damage reached at each end (2 per element), never falls
  // With track_work: the work done on each element so far (J per metre of thickness), and each
  // end's opening, slip and tractions of the last step (8 per element), for the trapezoid rule.
  bool track_work = false;
  std::vector<double> work, last;
};

// Displacement of node b relative to node a. Since b1 starts on a1 and b2 on a2, this is the
// separation of an end pair, and the current edges are the reference edge plus it: no
// reference coordinates enter, so large coordinates cancel nothing.
struct Separation {
  double x, y;
};
inline Separation relative(const double* __restrict ux, const double* __restrict uy, Index a, Index b) {
  return {ux[b] - ux[a], uy[b] - uy[a]};
}

// Adds the forces of the unbroken elements of `r` for a law whose point response is
// `law(o, s, stiffness, damage_reached) -> PointTraction` and whose failure mode is
// `law.mode(d_I, d_II)`; updates the elements' state and appends the ones that break.
// An element breaks when both ends have reached damage 1, and then carries no force.
template <bool kTrackWork, class PointLaw>
void crackForces(Model& m, Range r, CrackElementData& data, const PointLaw& law, std::vector<Index>& broke) {
  Nodes& nd = m.nodes;
  CrackElements& ce = m.cracks;
  double* fx = nd.fx.data();
  double* fy = nd.fy.data();
  const double* ux = nd.ux.data();
  const double* uy = nd.uy.data();
  for (Index e = r.begin; e < r.end; ++e) {
    if (ce.broken[e]) continue;
    const auto [a1, a2, b1, b2] = ce.nodes[e];
    const Separation d1 = relative(ux, uy, a1, b1), d2 = relative(ux, uy, a2, b2);
    // Midline edge vector: the mean of the two faces' current edges.
    const Separation ea = relative(ux, uy, a1, a2), eb = relative(ux, uy, b1, b2);
    const auto& e0 = data.edge0[e];
    const double ex = e0[0] + 0.5 * (ea.x + eb.x), ey = e0[1] + 0.5 * (ea.y + eb.y);
    const double length = std::sqrt(ex * ex + ey * ey);
    const double inv_length = 1.0 / length;
    const double tx = ex * inv_length, ty = ey * inv_length;
    const double side = data.side[e];
    const double nx = side * ty, ny = -side * tx;
    const Stiffness& k = data.stiffness[e];
    double* reached = data.reached.data() + 2 * static_cast<std::size_t>(e);

    const double o1 = d1.x * nx + d1.y * ny, s1 = d1.x * tx + d1.y * ty;
    const double o2 = d2.x * nx + d2.y * ny, s2 = d2.x * tx + d2.y * ty;
    const PointTraction q1 = law(o1, s1, k, reached[0]);
    const PointTraction q2 = law(o2, s2, k, reached[1]);
    if constexpr (kTrackWork) {
      // Trapezoid rule on traction against separation at each end, over half the edge each.
      double* last = data.last.data() + 8 * static_cast<std::size_t>(e);
      const double now[8] = {o1, s1, q1.sigma, q1.tau, o2, s2, q2.sigma, q2.tau};
      double dw = 0.0;
      for (int end = 0; end < 2; ++end) {
        const double* p = last + 4 * end;
        const double* q = now + 4 * end;
        dw += 0.5 * (p[2] + q[2]) * (q[0] - p[0]) + 0.5 * (p[3] + q[3]) * (q[1] - p[1]);
      }
      data.work[e] += 0.5 * length * dw;
      for (int i = 0; i < 8; ++i) last[i] = now[i];
    }
    // Damage is written only where there is some: an intact element (most of them, on most
    // steps) reads its state without writing it back, less memory traffic on large meshes.
    // Zero damage stays zero in the arrays, and damage never falls back to zero. Opening and
    // slip are not stored at all: measureCrack() measures them, broken elements included.
    if (q1.damage > 0.0 || q2.damage > 0.0) {
      reached[0] = q1.damage;
      reached[1] = q2.damage;
      ce.damage_I[e] = std::max(q1.d_I, q2.d_I);
      ce.damage_II[e] = std::max(q1.d_II, q2.d_II);
      ce.damage[e] = std::max(q1.damage, q2.damage);
    }
    if (q1.damage >= 1.0 && q2.damage >= 1.0) {
      // Broken from this step on: no cohesion, no penalty; the faces are contact's business.
      ce.broken[e] = 1;
      ce.mode[e] = law.mode(ce.damage_I[e], ce.damage_II[e]);
      ce.t_break[e] = m.time;
      broke.push_back(e);
      continue;
    }

    // Traction on B's face is -(sigma n + tau t); A gets the opposite.
    const double w = 0.5 * length;
    const double f1x = w * (q1.sigma * nx + q1.tau * tx), f1y = w * (q1.sigma * ny + q1.tau * ty);
    const double f2x = w * (q2.sigma * nx + q2.tau * tx), f2y = w * (q2.sigma * ny + q2.tau * ty);
    fx[a1] += f1x;
    fy[a1] += f1y;
    fx[b1] -= f1x;
    fy[b1] -= f1y;
    fx[a2] += f2x;
    fy[a2] += f2y;
    fx[b2] -= f2x;
    fy[b2] -= f2y;
  }
}

template <class PointLaw>
void addCrackForces(Model& m, Range r, CrackElementData& data, const PointLaw& law, std::vector<Index>& broke) {
  if (data.track_work) crackForces<true>(m, r, data, law, broke);
  else crackForces<false>(m, r, data, law, broke);
}

}  // namespace crackle::fracture
