#include "crackle/crack_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace crackle {

CrackMeasure measureCrack(const Model& m, Index e) {
  const Nodes& n = m.nodes;
  const auto [a1, a2, b1, b2] = m.cracks.nodes[e];
  // Differences of reference positions plus differences of displacements: no cancellation of
  // large coordinates.
  auto dx = [&](Index p, Index q) { return (n.X[q] - n.X[p]) + (n.ux[q] - n.ux[p]); };
  auto dy = [&](Index p, Index q) { return (n.Y[q] - n.Y[p]) + (n.uy[q] - n.uy[p]); };
  const double ex = 0.5 * (dx(a1, a2) + dx(b1, b2)), ey = 0.5 * (dy(a1, a2) + dy(b1, b2));
  const double length = std::hypot(ex, ey);
  const double tx = ex / length, ty = ey / length;
  // The side of A: its third node lies opposite the outward normal.
  Index third = kNone;
  for (Index v : m.triangles.nodes[m.cracks.tri_a[e]])
    if (v != a1 && v != a2) third = v;
  const double side = third != kNone && (ex * dy(a1, third) - ey * dx(a1, third)) < 0.0 ? -1.0 : 1.0;
  const double nx = side * ty, ny = -side * tx;
  const double sx = 0.5 * (dx(a1, b1) + dx(a2, b2)), sy = 0.5 * (dy(a1, b1) + dy(a2, b2));
  return {sx * nx + sy * ny, sx * tx + sy * ty};
}

double crackArea(const Model& m, Index e) {
  const Nodes& n = m.nodes;
  const auto [a1, a2, b1, b2] = m.cracks.nodes[e];
  // A lies left of a1 -> a2, so an opening runs clockwise: the shoelace sum of the diagonals'
  // cross product comes out negative.
  const double d1x = n.x(b2) - n.x(a1), d1y = n.y(b2) - n.y(a1);
  const double d2x = n.x(b1) - n.x(a2), d2y = n.y(b1) - n.y(a2);
  return std::max(-0.5 * (d1x * d2y - d1y * d2x), 0.0);
}

}  // namespace crackle
