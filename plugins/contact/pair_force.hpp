#pragma once
// One candidate pair's contact, the two passes of Engine::computePairForces: where the slave
// is against the face (penetration, end weight, coordinate), then the forces on the slave and
// on the face's two nodes. Always inlined: they run once per pair and step in the engine's loop,
// where a call would cost a tenth of the contact stage.
#include <algorithm>
#include <cmath>

#include "contact_engine.hpp"

namespace crackle::contact::pair {

// Pass 1 for pair k, the slave at (px, py): its penetration, end weight and face coordinate (a
// zero weight when out of reach). True when the pair touched in the last step and is now past
// the contact band (deeper than the depth, within the face's span): it went through the face.
[[gnu::always_inline]] inline bool measure(const Faces& f, const Nodes& nd, Pairs& P, Index k, double px, double py,
                                           double ramp) {
  const Index e = P.face[k], a = f.n0[e], b = f.n1[e];
  const double ax = nd.x(a), ay = nd.y(a);
  const double tx = nd.x(b) - ax, ty = nd.y(b) - ay;
  const double dx = px - ax, dy = py - ay;
  // Most candidates are out of reach: on the outer side of the face's line, deeper than the
  // depth (with the gap), or beyond an end's ramp. Tested without a root or a division on
  // c = pen_0 L (pen_0: penetration without the gap) and d = along L.
  const double len2 = tx * tx + ty * ty;
  const double c = dy * tx - dx * ty, d = dx * tx + dy * ty, reach = f.depth[e] + f.gap[e] + P.offset[k];
  const bool beyond_start = d < 0.0 && d * d >= ramp * ramp * len2;
  const bool beyond_end = d > len2 && (d - len2) * (d - len2) >= ramp * ramp * len2;
  const bool open = c <= 0.0 && f.gap[e] >= 0.0;
  if (open) P.offset[k] = 0.0;  // the start overlap is gone
  if (open || (c > 0.0 && c * c >= reach * reach * len2) || beyond_start || beyond_end) {
    P.weight[k] = 0.0;
    return P.active[k] && !open && !beyond_start && !beyond_end;
  }
  const double len = std::sqrt(len2);
  const double along = d / len;
  // Penetration past the face's gap; outward normal (ty, -tx)/L.
  const double pen_start = c / len - f.gap[e];
  // The start overlap only shrinks, and only while the pair is open past it (no force then).
  if (pen_start < P.offset[k]) P.offset[k] = std::max(pen_start, 0.0);
  const double pen = pen_start - P.offset[k];
  const double w = contactWeight(along, len, ramp);
  const bool touching = w > 0.0 && pen > 0.0 && pen < f.depth[e];
  const bool through = P.active[k] && w > 0.0 && pen >= f.depth[e];
  P.pen[k] = touching ? pen : 0.0;
  P.weight[k] = touching ? w : 0.0;
  P.xi[k] = along / len;
  return through;
}

// The forces -k G(pen) grad w of the end weight w = c1(a) c2(L - a): dw/da on the slave and,
// with the turn of the face (da/dx_1 = -t - d_perp / L, da/dx_2 = d_perp / L, d_perp = -pen_0 n)
// and its length (dL/dx_1 = -t, dL/dx_2 = t), on the face's nodes. Without them a node pressed
// at an end and let go further in gains k G dw each time.
struct WeightForces {
  double slave_t;             // on the slave, along the tangent
  double f0x, f0y, f1x, f1y;  // on the face's nodes n0, n1
};
inline WeightForces endWeightForces(double kg, double along, double len, double ramp, double pen0, double ex,
                                    double ey) {
  const double in_start = (along + ramp) / (2.0 * ramp), in_end = (len - along + ramp) / (2.0 * ramp);
  const double c1 = std::clamp(in_start, 0.0, 1.0), c2 = std::clamp(in_end, 0.0, 1.0);
  const double dc1 = in_start > 0.0 && in_start < 1.0 ? 0.5 / ramp : 0.0;
  const double dc2 = in_end > 0.0 && in_end < 1.0 ? 0.5 / ramp : 0.0;
  const double dw_da = dc1 * c2 - c1 * dc2, dw_dl = c1 * dc2;
  const double nx = ey, ny = -ex;                // outward normal
  const double turn = -kg * dw_da * pen0 / len;  // the d_perp / L terms, along n: n0 +, n1 -
  return {-kg * dw_da, kg * (dw_da + dw_dl) * ex + turn * nx, kg * (dw_da + dw_dl) * ey + turn * ny,
          -kg * dw_dl * ex - turn * nx, -kg * dw_dl * ey - turn * ny};
}

// Coulomb friction: the stick spring's force along the face on the slave, capped at `limit`
// (mu f_n); past it the pair slips and its anchor moves along with the slave.
inline double frictionForce(Pairs& P, Index k, double kt, double xi, double len, double limit) {
  if (!P.active[k]) P.anchor[k] = xi;  // first touch: the spring starts unstretched
  double stick = kt * (P.anchor[k] - xi) * len;
  if (std::abs(stick) > limit) {
    stick = std::copysign(limit, stick);
    P.anchor[k] = xi + stick / (kt * len);
  }
  return stick;
}

// The pair law's constants, by value: read through a reference they would be loaded again
// after every store into the pairs' arrays.
struct PairLaw {
  double normal_penalty, tangential_penalty, friction;  // Pa, Pa, -
  double ramp;                                          // half-width of the end ramps (m)
};

// Pass 2 for pair k: the forces on the slave (stiffness `slave_stiffness`, the tributary length
// over the element size) and on the face's nodes, kept in P for the assembly and the work.
[[gnu::always_inline]] inline void force(const Faces& f, const Nodes& nd, Pairs& P, Index k, double slave_stiffness,
                                         const PairLaw s) {
  const double ramp = s.ramp;
  if (!(P.weight[k] > 0.0)) {
    P.active[k] = 0;
    P.fx[k] = P.fy[k] = 0.0;
    return;
  }
  const Index e = P.face[k];
  const double tx = nd.x(f.n1[e]) - nd.x(f.n0[e]), ty = nd.y(f.n1[e]) - nd.y(f.n0[e]);
  const double len = std::sqrt(tx * tx + ty * ty);
  const double ex = tx / len, ey = ty / len;  // unit tangent; normal is (ey, -ex)
  const double pen = P.pen[k], depth = f.depth[e], xi = P.xi[k];
  // The normal force derives from the potential k w(a) G(pen): past half the depth it fades to
  // zero at the depth, so that no pair ever switches on (or off) under load.
  const double kn = s.normal_penalty * slave_stiffness;
  const bool shallow = pen < 0.5 * depth;
  const double fade = shallow ? 1.0 : 2.0 * (1.0 - pen / depth);
  const double potential =
      shallow ? 0.5 * pen * pen : pen * pen * (1.0 - 2.0 * pen / (3.0 * depth)) - depth * depth / 24.0;
  const double fn = kn * P.weight[k] * fade * pen;  // > 0, pushes the slave out
  // The conservative part is the gradient of k w(a, L) G(pen) with respect to all three nodes.
  // Normal: the face's nodes share -f_n by the (unclamped) coordinate xi, exactly.
  const double pen0 = pen + f.gap[e] + P.offset[k];  // the geometric depth behind the line
  const WeightForces wf = endWeightForces(kn * potential, xi * len, len, ramp, pen0, ex, ey);
  const double nx = ey, ny = -ex;  // outward normal
  double ft = wf.slave_t;
  double stick = 0.0;
  if (s.tangential_penalty > 0.0) {
    // Not weighted: near an end the Coulomb limit mu f_n goes to zero by itself.
    stick = frictionForce(P, k, s.tangential_penalty * slave_stiffness, xi, len, s.friction * fn);
    ft += stick;
  }
  P.active[k] = 1;
  // Friction is not a potential: its reaction goes to the face's nodes by the coordinate,
  // clamped to the face (beyond an end, the end node takes it).
  const double xc = std::clamp(xi, 0.0, 1.0);
  P.fx[k] = fn * nx + ft * ex;
  P.fy[k] = fn * ny + ft * ey;
  P.f0x[k] = -(1.0 - xi) * fn * nx + wf.f0x - (1.0 - xc) * stick * ex;
  P.f0y[k] = -(1.0 - xi) * fn * ny + wf.f0y - (1.0 - xc) * stick * ey;
  P.f1x[k] = -xi * fn * nx + wf.f1x - xc * stick * ex;
  P.f1y[k] = -xi * fn * ny + wf.f1y - xc * stick * ey;
}

}  // namespace crackle::contact::pair
