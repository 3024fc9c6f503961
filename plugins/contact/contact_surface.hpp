#pragma once
// The faces that take part in contact and the nodes that touch them (as slaves).
#include <cstdint>
#include <vector>

#include "crackle/model.hpp"
#include "crackle/state.hpp"

namespace crackle::contact {

// Edges that take part in contact, each oriented counter-clockwise around its own triangle, so
// that the outward normal of (n0 -> n1) is (t_y, -t_x)/|t| with t = x(n1) - x(n0).
struct Faces {
  std::vector<Index> n0, n1, tri;
  std::vector<double> depth;  // deepest penetration still treated as contact (m)
  std::vector<double> gap;    // closure before contact (m): the aperture of a partly open fracture
  Index size() const { return static_cast<Index>(n0.size()); }
};

// Nodes of faces. Each pushes against the faces of other triangles with a penalty spring of
// stiffness p * stiffness[k] (p in Pa, stiffness[k] = tributary length / element size).
struct Slaves {
  std::vector<Index> node;
  std::vector<double> length;     // half the reference length of each face through the node
  std::vector<double> elem_size;  // smallest altitude of the triangles of those faces
  std::vector<double> stiffness;  // length / elem_size
  std::vector<double> ux0, uy0;   // displacement at the last candidate search
  Index count() const { return static_cast<Index>(node.size()); }
};

// Smallest altitude of triangle t in the reference configuration.
double referenceAltitude(const Model& m, Index t);

class Surface {
 public:
  // Forgets every face; `max_depth` is the largest penetration treated as contact, as a fraction
  // of the element size. Capacities are reserved so that adding faces later does not allocate.
  void reset(const Model& m, double max_depth, Index face_capacity, Index slave_capacity);
  // Adds the edge (p, q) of triangle t (either order) as a face, and its nodes as slaves;
  // contact on it starts once a node is `gap` past it.
  void addFace(const Model& m, Index p, Index q, Index t, double gap = 0.0);
  // Adds both faces of crack element c, once (later calls for c do nothing). Returns whether
  // faces were added.
  bool addCrackFaces(const Model& m, Index c);

  const Faces& faces() const { return faces_; }
  const Slaves& slaves() const { return slaves_; }
  Slaves& slaves() { return slaves_; }
  Index slaveOf(Index node) const { return slave_of_node_[node]; }
  // A checkpoint: the faces and slaves in the order they were added (breakages add them).
  void save(StateWriter& w) const;
  void load(const StateReader& r);

 private:
  template <class Self, class Visit>
  static void stateFields(Self& self, Visit&& visit);  // the checkpointed members (state.hpp)
  Index slaveFor(Index node);
  double max_depth_ = 0.25;
  Faces faces_;
  Slaves slaves_;
  std::vector<Index> slave_of_node_;       // kNone when the node is on no face
  std::vector<std::uint8_t> crack_added_;  // per crack element
};

}  // namespace crackle::contact
