#include "brute_force.hpp"

#include <algorithm>
#include <cmath>

namespace contact_test {
using crackle::Index;

namespace {
bool onTriangle(const crackle::Model& m, Index node, Index tri) {
  const auto& v = m.triangles.nodes[tri];
  return std::find(v.begin(), v.end(), node) != v.end();
}
}  // namespace

PairList bruteCandidates(const crackle::Model& m, const crackle::contact::Engine& e) {
  const auto& f = e.surface().faces();
  const auto& sl = e.surface().slaves();
  PairList out;
  for (Index s = 0; s < sl.count(); ++s) {
    const Index node = sl.node[s];
    const double px = m.nodes.x(node), py = m.nodes.y(node);
    for (Index k = 0; k < f.size(); ++k) {
      if (onTriangle(m, node, f.tri[k])) continue;
      const double ax = m.nodes.x(f.n0[k]), ay = m.nodes.y(f.n0[k]);
      const double bx = m.nodes.x(f.n1[k]), by = m.nodes.y(f.n1[k]);
      // Distance to the segment: the nearest of the two ends and the foot of the perpendicular.
      const double tx = bx - ax, ty = by - ay, l = std::hypot(tx, ty);
      const double along = ((px - ax) * tx + (py - ay) * ty) / (l * l);
      double d = std::min(std::hypot(px - ax, py - ay), std::hypot(px - bx, py - by));
      if (along >= 0.0 && along <= 1.0) d = std::min(d, std::abs((px - ax) * ty - (py - ay) * tx) / l);
      if (d <= e.bufferDistance() + f.depth[k] + e.endRamp()) out.emplace_back(s, k);
    }
  }
  return out;
}

PairList bruteContacts(const crackle::Model& m, const crackle::contact::Engine& e) {
  const auto& f = e.surface().faces();
  const auto& sl = e.surface().slaves();
  PairList out;
  for (Index s = 0; s < sl.count(); ++s) {
    const Index node = sl.node[s];
    for (Index k = 0; k < f.size(); ++k) {
      if (onTriangle(m, node, f.tri[k])) continue;
      const double ax = m.nodes.x(f.n0[k]), ay = m.nodes.y(f.n0[k]);
      const double tx = m.nodes.x(f.n1[k]) - ax, ty = m.nodes.y(f.n1[k]) - ay;
      const double dx = m.nodes.x(node) - ax, dy = m.nodes.y(node) - ay;
      const double l = std::hypot(tx, ty);
      const double along = (dx * tx + dy * ty) / (l * l);
      const double pen = -(dx * ty - dy * tx) / l;  // outward normal (ty, -tx) / l
      // Within the face, or within the end ramps beyond its ends.
      const double a = along * l, r = e.endRamp();
      if (a > -r && a < l + r && pen > 0.0 && pen < f.depth[k]) out.emplace_back(s, k);
    }
  }
  return out;
}

PairList engineCandidates(const crackle::contact::Engine& e) {
  PairList out;
  const auto& p = e.pairs();
  for (Index k = 0; k < p.size(); ++k) out.emplace_back(p.slave[k], p.face[k]);
  return out;
}

PairList engineContacts(const crackle::contact::Engine& e) {
  PairList out;
  const auto& p = e.pairs();
  for (Index k = 0; k < p.size(); ++k)
    if (p.active[k]) out.emplace_back(p.slave[k], p.face[k]);
  return out;
}

}  // namespace contact_test
