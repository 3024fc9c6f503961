#pragma once
// The wet cavity of a lumped fluid driver (physics.md section 10): the source (a hole's edges,
// or the crack elements of an interface group) and every crack element that is open to flow
// (broken, or with `opened` damaged past its peak) and connected to a wet one through a shared
// mesh vertex. It measures its volume from the current geometry and presses its faces.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "crackle/error.hpp"
#include "crackle/model.hpp"
#include "crackle/state.hpp"

namespace crackle::fluid {

enum class WetWhen : std::uint8_t { Broken, Opened };

class WetCavity {
 public:
  // Finds the source group (boundary edges and/or crack elements of that name) and wets it,
  // then every open crack element connected to it. Throws InputError at `where` for an unknown
  // group (with did-you-mean) or a source that encloses nothing.
  void setup(const Model& m, const std::string& source, WetWhen when, const Place& where);
  // Several sources (a well's clusters), each the crack elements of an interface group: source k
  // wets its own, and every element wetted after carries the source whose fluid reached it
  // first (cluster()).
  void setup(const Model& m, const std::vector<std::string>& sources, WetWhen when, const Place& where);

  // Wets the open crack elements connected to the cavity (a chain of them in one call).
  // Returns how many joined; `joined_volume` gets their volume at joining, `joined_broken` how
  // many of them the crack laws broke (pre-existing fractures not counted).
  Index grow(const Model& m, double& joined_volume, Index& joined_broken);

  // Current volume (m^2 per metre): the source's enclosed area, each wet element's area between
  // its faces (at least zero) plus its initial aperture times its length. With `gradient`, also
  // dV/dx per cavity node into gx(), gy() (the force per unit pressure on each node).
  double volume(const Model& m, bool gradient);
  // Adds p dV/dx to the nodes' forces (call volume(m, true) first in the same step). The
  // pressure pushes wet faces that have closed too (their area counts as zero): that is how
  // fluid opens a closed fracture again.
  void addForces(Model& m, double p) const;
  // sum_i |dV/dx_i|^2 / m_i over the cavity's nodes (after volume(m, true)): the fluid's
  // stiffness K/V times this is the square of its highest frequency.
  double stiffnessSum(const Model& m) const;

  // For a driver with a pressure per element (fracture_flow): the source's own part. The wet
  // list starts with the source's crack elements (sourceCracks() of them); the source's mesh
  // vertices are where the network meets the well.
  Index sourceCracks() const { return source_start_.back(); }
  // Source k's crack elements are wetList()[sourceStart(k) .. sourceStart(k + 1)).
  Index sourceStart(std::size_t k) const { return source_start_[k]; }
  // The source a mesh vertex of a source belongs to (0 with one source), or -1: where the
  // network meets that source's inlet.
  int sourceOf(Index v) const { return source_vertex_[static_cast<std::size_t>(v)] - 1; }
  // The source whose fluid reached a wet crack element first, -1 for a dry one.
  int cluster(Index crack) const { return cluster_[static_cast<std::size_t>(crack)]; }
  double sourceArea(const Model& m) const;         // the area the source's free edges enclose
  void addSourceForces(Model& m, double p) const;  // p on the source's free edges (and mouths)

  Index wetElements() const { return static_cast<Index>(wet_list_.size()); }
  bool isWet(Index crack) const { return wet_[static_cast<std::size_t>(crack)] == 1; }  // 2: on the frontier
  const std::vector<Index>& wetList() const { return wet_list_; }
  // The nodes the cavity presses (the source's and the wet elements'): whose positions volume()
  // reads and whose forces addForces() adds.
  const std::vector<Index>& cavityNodes() const { return cavity_nodes_; }
  // A checkpoint: what grow() changes (the source and the vertex map come from setup()).
  void save(StateWriter& w) const;
  void load(const StateReader& r);

 private:
  template <class Self, class Visit>
  static void stateFields(Self& self, Visit&& visit);  // the checkpointed members (state.hpp)
  // setup()'s phases.
  void indexCracksByVertex(const Model& m, Index n_vertices);
  void start(const Model& m, WetWhen when);
  Index addSourceCracks(const Model& m, const std::string& source, int k, std::vector<Index>& vertices);
  void addSourceEdges(const Model& m, Index bgroup, Index n_vertices, std::vector<Index>& vertices);
  [[noreturn]] static void refuseSource(const Model& m, const std::string& source, const Place& where);
  bool open(const Model& m, Index c) const;
  void wet(const Model& m, Index c, int cluster, std::vector<Index>& frontier_vertices);
  void addNode(Index n);
  void visit(const Model& m, std::vector<Index>& vertices, Index& joined, double& joined_volume);
  double elementVolume(const Model& m, Index c) const;

  WetWhen when_ = WetWhen::Broken;
  std::vector<std::array<Index, 2>> source_edges_;      // boundary node pairs, solid on the left
  std::vector<std::array<Index, 2>> mouths_;            // from one wall edge's end to the next one's start
  std::vector<Index> wet_list_;                         // wet crack elements, in joining order
  std::vector<std::uint8_t> wet_, wet_vertex_;          // per crack element, per mesh vertex
  std::vector<Index> vertex_start_, vertex_cracks_;     // mesh vertex -> crack elements (CSR)
  std::vector<Index> frontier_;                         // dry crack elements on a wet vertex
  std::vector<Index> cavity_nodes_, slot_;              // nodes the fluid presses; node -> slot or kNone
  std::vector<double> gx_, gy_;                         // dV/dx per slot
  Index joined_broken_ = 0;                             // within the current grow()
  std::vector<Index> source_start_{0};                  // each source's first entry in wet_list_
  std::vector<std::int32_t> source_vertex_;             // per mesh vertex: 1 + its source, 0 none
  std::vector<std::int32_t> cluster_, vertex_cluster_;  // per crack element, per mesh vertex: -1 dry
};

}  // namespace crackle::fluid
