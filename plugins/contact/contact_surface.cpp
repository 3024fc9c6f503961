#include "contact_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace crackle::contact {

double referenceAltitude(const Model& m, Index t) {
  const auto& v = m.triangles.nodes[t];
  const double x0 = m.nodes.X[v[0]], y0 = m.nodes.Y[v[0]];
  const double x1 = m.nodes.X[v[1]], y1 = m.nodes.Y[v[1]];
  const double x2 = m.nodes.X[v[2]], y2 = m.nodes.Y[v[2]];
  const double twice_area = std::abs((x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0));
  const double longest =
      std::max({std::hypot(x1 - x0, y1 - y0), std::hypot(x2 - x1, y2 - y1), std::hypot(x0 - x2, y0 - y2)});
  return twice_area / longest;
}

void Surface::reset(const Model& m, double max_depth, Index face_capacity, Index slave_capacity) {
  max_depth_ = max_depth;
  for (auto* v : {&faces_.n0, &faces_.n1, &faces_.tri}) {
    v->clear();
    v->reserve(static_cast<std::size_t>(face_capacity));
  }
  for (auto* v : {&faces_.depth, &faces_.gap}) {
    v->clear();
    v->reserve(static_cast<std::size_t>(face_capacity));
  }
  slaves_.node.clear();
  slaves_.node.reserve(static_cast<std::size_t>(slave_capacity));
  for (auto* v : {&slaves_.length, &slaves_.elem_size, &slaves_.stiffness, &slaves_.ux0, &slaves_.uy0}) {
    v->clear();
    v->reserve(static_cast<std::size_t>(slave_capacity));
  }
  slave_of_node_.assign(static_cast<std::size_t>(m.nodes.size()), kNone);
  crack_added_.assign(static_cast<std::size_t>(m.cracks.size()), 0);
}

Index Surface::slaveFor(Index node) {
  Index& s = slave_of_node_[node];
  if (s == kNone) {
    s = slaves_.count();
    slaves_.node.push_back(node);
    slaves_.length.push_back(0.0);
    slaves_.elem_size.push_back(std::numeric_limits<double>::infinity());
    slaves_.stiffness.push_back(0.0);
    slaves_.ux0.push_back(0.0);
    slaves_.uy0.push_back(0.0);
  }
  return s;
}

void Surface::addFace(const Model& m, Index p, Index q, Index t, double gap) {
  // Orient (p, q) as the triangle's own counter-clockwise order has it.
  const auto& v = m.triangles.nodes[t];
  int ip = -1, iq = -1;
  for (int i = 0; i < 3; ++i) {
    if (v[i] == p) ip = i;
    if (v[i] == q) iq = i;
  }
  if (ip < 0 || iq < 0 || ip == iq)
    throw std::logic_error("contact face (" + std::to_string(p) + ", " + std::to_string(q) +
                           ") is not an edge of triangle " + std::to_string(t));
  if ((ip + 1) % 3 != iq) std::swap(p, q);

  const double h = referenceAltitude(m, t);
  const double half_length = 0.5 * std::hypot(m.nodes.X[q] - m.nodes.X[p], m.nodes.Y[q] - m.nodes.Y[p]);
  faces_.n0.push_back(p);
  faces_.n1.push_back(q);
  faces_.tri.push_back(t);
  faces_.depth.push_back(max_depth_ * h);
  faces_.gap.push_back(gap);
  for (Index node : {p, q}) {
    const Index s = slaveFor(node);
    slaves_.length[s] += half_length;
    slaves_.elem_size[s] = std::min(slaves_.elem_size[s], h);
    slaves_.stiffness[s] = slaves_.length[s] / slaves_.elem_size[s];
  }
}

bool Surface::addCrackFaces(const Model& m, Index c) {
  if (crack_added_[c]) return false;
  crack_added_[c] = 1;
  const auto& n = m.cracks.nodes[c];
  const double gap = static_cast<size_t>(c) < m.cracks.aperture0.size() ? m.cracks.aperture0[c] : 0.0;
  addFace(m, n[0], n[1], m.cracks.tri_a[c], gap);
  addFace(m, n[2], n[3], m.cracks.tri_b[c], gap);
  return true;
}

template <class Self, class Visit>
void Surface::stateFields(Self& self, Visit&& visit) {
  auto& f = self.faces_;
  auto& sl = self.slaves_;
  visit("face_n0", f.n0);
  const long faces = static_cast<long>(f.n0.size());
  visit("face_n1", f.n1, faces);
  visit("face_tri", f.tri, faces);
  visit("face_depth", f.depth, faces);
  visit("face_gap", f.gap, faces);
  visit("slave_node", sl.node);
  const long slaves = static_cast<long>(sl.node.size());
  visit("slave_length", sl.length, slaves);
  visit("slave_elem_size", sl.elem_size, slaves);
  visit("slave_stiffness", sl.stiffness, slaves);
  visit("slave_ux0", sl.ux0, slaves);
  visit("slave_uy0", sl.uy0, slaves);
  visit("slave_of_node", self.slave_of_node_, static_cast<long>(self.slave_of_node_.size()));
  visit("crack_added", self.crack_added_, static_cast<long>(self.crack_added_.size()));
}

// Loaded into the vectors reset() reserved (StateReader::array keeps them), so that later additions still
// do not allocate.
void Surface::save(StateWriter& w) const { stateFields(*this, SaveFields{w}); }
void Surface::load(const StateReader& r) { stateFields(*this, LoadFields{r}); }

}  // namespace crackle::contact
