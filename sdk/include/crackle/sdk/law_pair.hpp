#pragma once
// One crack element between two triangles, driven through a prescribed opening and slip: the
// smallest model a crack law runs on, for testing a law alone (crackle-law-test, the tree's
// tests). Triangles A and B share one edge of length L; the edge runs along (cos angle,
// sin angle); A lies on its right (n, out of A, is the tangent turned anticlockwise), B on its
// left; `reversed` lists the element's nodes from the other end, which must not matter.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "crackle/crack_law.hpp"
#include "crackle/model.hpp"

namespace crackle::sdk {

// Node indices: a1 a2 apexA b1 b2 apexB.
constexpr Index kA1 = 0, kA2 = 1, kB1 = 3, kB2 = 4;

struct Pair {
  Model m;
  double L, h, angle;
  double tx() const { return std::cos(angle); }
  double ty() const { return std::sin(angle); }
  double nx() const { return -std::sin(angle); }
  double ny() const { return std::cos(angle); }
};

inline Pair makePair(double L, double h, double angle = 0.0, bool reversed = false, double mass = 1.0) {
  Pair p{{}, L, h, angle};
  Model& m = p.m;
  const double c = std::cos(angle), s = std::sin(angle);
  // Local (along, across) coordinates, rotated by `angle`.
  const double local[6][2] = {{0, 0}, {L, 0}, {0.5 * L, -h}, {0, 0}, {L, 0}, {0.5 * L, h}};
  m.nodes.resize(6);
  for (Index i = 0; i < 6; ++i) {
    m.nodes.X[i] = c * local[i][0] - s * local[i][1];
    m.nodes.Y[i] = s * local[i][0] + c * local[i][1];
    m.nodes.mass[i] = mass;
  }
  m.triangles.resize(2);
  m.triangles.nodes[0] = {0, 2, 1};  // counter-clockwise: A below the edge
  m.triangles.nodes[1] = {3, 4, 5};
  m.triangles.h[0] = m.triangles.h[1] = h;
  m.cracks.resize(1);
  m.cracks.nodes[0] = reversed ? std::array<Index, 4>{kA2, kA1, kB2, kB1} : std::array<Index, 4>{kA1, kA2, kB1, kB2};
  m.cracks.tri_a[0] = 0;
  m.cracks.tri_b[0] = 1;
  m.cracks.length0[0] = L;
  m.cracks.h[0] = h;
  return p;
}

// Sets B's face nodes at opening o and slip s relative to A (both ends alike), evaluates the law
// and returns the traction (normal, shear) that B's face carries, from the nodal forces.
struct Traction {
  double sigma, tau;
};
inline Traction impose(Pair& p, const CrackLaw& law, double o, double s, std::vector<Index>& broke) {
  Nodes& n = p.m.nodes;
  for (Index b : {kB1, kB2}) {
    n.ux[b] = o * p.nx() + s * p.tx();
    n.uy[b] = o * p.ny() + s * p.ty();
  }
  std::fill(n.fx.begin(), n.fx.end(), 0.0);
  std::fill(n.fy.begin(), n.fy.end(), 0.0);
  law.addForces(p.m, {0, 1}, broke);
  // The force on B is -(sigma n + tau t) L/2 per end.
  const double fx = n.fx[kB1] + n.fx[kB2], fy = n.fy[kB1] + n.fy[kB2];
  return {-(fx * p.nx() + fy * p.ny()) / p.L, -(fx * p.tx() + fy * p.ty()) / p.L};
}

}  // namespace crackle::sdk
