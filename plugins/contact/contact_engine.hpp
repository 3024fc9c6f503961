#pragma once
// Node-to-face penalty contact with Coulomb friction, and its candidate search. Knows nothing of
// parameters or plugins, so that tests drive it on hand-built models.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "contact_surface.hpp"
#include "crackle/whole_replica.hpp"
#include "face_grid.hpp"

namespace crackle::contact {

struct Settings {
  double normal_penalty = 0.0;      // Pa: contact pressure = normal_penalty * penetration / h
  double tangential_penalty = 0.0;  // Pa: same form for the elastic part of friction
  double friction = 0.0;            // Coulomb coefficient mu_c
  double buffer = 0.5;              // search margin, fraction of the mean face length
  double max_depth = 0.25;          // deepest penetration treated as contact, fraction of h
  // A node that goes through a face (past max_depth in one step) stops the run (exit 3). Off
  // only for tests of the search, which move nodes by jumps no time step would make.
  bool stop_on_overrun = true;
  // Overlaps of the reference configuration are the mesh's (junctions of crossing fractures),
  // not compressions: the first search's pairs start from them. Off only for tests of the
  // search, whose reference configuration is a random scatter of fragments, not a mesh.
  bool reference_overlap_is_mesh = true;
};

// Candidate (slave, face) pairs, sorted by (slave, face), with the friction history of each.
struct Pairs {
  std::vector<Index> slave, face;
  std::vector<std::uint8_t> active;        // in contact in the last step
  std::vector<double> anchor;              // face coordinate at which the slave sticks
  std::vector<double> fx, fy;              // force on the slave in the last step
  std::vector<double> f0x, f0y, f1x, f1y;  // and on the face's nodes n0, n1 (the three sum to 0)
  std::vector<double> xi;                  // slave's coordinate on the face, this step (unclamped)
  std::vector<double> pen, weight;         // penetration and end weight, last step
  // Overlap a pair started with when a crack element's breakage created it (its faces, or the
  // slave, new): contact counts from there, so that the overlap the crack element's penalty
  // allowed does not appear as stored contact energy. It only shrinks, as the pair opens.
  std::vector<double> offset;
  Index size() const { return static_cast<Index>(slave.size()); }
  void clear();
  void reserve(std::size_t n);
  void push(Index s, Index f);
};

// Weight of a face's contact at arc length `a` along it (length `len`): 1 inside, ramping to 0
// over `ramp` on either side of each end. Across the joint of two collinear faces the weights
// add up to 1, and a slave sliding off a face's end is let go gradually, never at once.
inline double contactWeight(double a, double len, double ramp) {
  const double in_start = (a + ramp) / (2.0 * ramp), in_end = (len - a + ramp) / (2.0 * ramp);
  return std::clamp(in_start, 0.0, 1.0) * std::clamp(in_end, 0.0, 1.0);
}

class Engine {
 public:
  explicit Engine(const Settings& s) : s_(s) {}

  // Collects the faces that touch from the start: pre-existing and already broken crack
  // elements, and the boundary edges of `surface_groups`. Reserves room for every crack
  // element breaking, so that later additions do not allocate.
  void setup(const Model& m, const std::vector<Index>& surface_groups);
  // Whether anything can ever touch: faces now, or crack elements that may break.
  bool canTouch(const Model& m) const;
  // The two faces of each of these crack elements take part from the next step on.
  void addBroken(const Model& m, const std::vector<Index>& cracks);
  // Searches when needed, then adds the contact forces to nodes.fx/fy.
  void addForces(Model& m);
  // After the positions moved by dt * v: adds half the work of this step's contact forces
  // (the trapezoidal rule; the next addForces adds the other half with the new forces).
  void accumulateWork(const Model& m);
  double work() const { return work_; }  // J per metre, since setup
  // On a split run the engine works on the whole model on every rank alike (WholeReplica): its
  // work then counts the terms at this rank's own nodes, with the part's velocities, so that
  // the ranks' works add up to the serial one.
  void countWorkOn(const WholeReplica* replica) { replica_ = replica; }
  // Smallest stable step of the penalty springs of the faces present (pre-existing, broken,
  // boundary); `node` is the node that sets it. Each call counts only the faces that joined
  // since the last: it only shrinks, and the kernel asks again after each step with breakages.
  double stableTimeStep(const Model& m, Index& node) const;
  // The same over every face that can exist (every crack element broken): the bound a fixed
  // time.dt is checked against, computed anew on each call.
  double worstStableTimeStep(const Model& m, Index& node) const;

  // The candidate search, run by addForces when needed; public for tests.
  bool needsSearch(const Model& m) const;
  void search(const Model& m);
  double startOverlap(const Model& m, Index slave, Index face, bool reference) const;

  const Settings& settings() const { return s_; }
  const Surface& surface() const { return surface_; }
  const Pairs& pairs() const { return pairs_; }
  double bufferDistance() const { return buffer_dist_; }
  double endRamp() const { return end_ramp_; }
  long searches() const { return searches_; }
  // Pairs in contact; split, those whose slave this rank owns (the ranks' counts add up).
  Index activeCount() const;
  // Split: whether pair k touches a node this rank holds (the only pairs it computes).
  bool pairHere(Index k) const { return !replica_ || here_[static_cast<std::size_t>(k)]; }
  // A checkpoint: the surface, the candidate pairs with their friction history, the search
  // bookkeeping and the work (the grid and scratch lists are rebuilt at each search).
  void save(StateWriter& w) const;
  void load(const StateReader& r);

 private:
  template <class Self, class Visit>
  static void stateFields(Self& self, Visit&& visit);  // the checkpointed members (state.hpp)
  template <class Visit>
  void forEachPotentialFace(const Model& m, Visit&& visit) const;
  void computePairForces(const Model& m);
  void assemble(Model& m) const;
  double power(const Model& m) const;  // sum of the pair forces times relative velocities
  double ownedPower() const;           // its terms at this rank's nodes (countWorkOn)

  Settings s_;
  std::vector<Index> surface_edges_;  // boundary edges that take part, each once
  Surface surface_;
  FaceGrid grid_;
  Pairs pairs_, next_;
  std::vector<Index> slave_begin_;  // pairs of slave s: [slave_begin_[s], slave_begin_[s + 1])
  std::vector<Index> near_;
  double buffer_dist_ = 0.0;
  double end_ramp_ = 0.0;  // half-width of the weight ramps at face ends (m)
  bool dirty_ = true;
  Index faces_seen_ = 0, slaves_seen_ = 0;  // faces and slaves at the last search (or setup)
  long searches_ = 0;
  double work_ = 0.0;
  bool forces_done_ = false;  // a step has been integrated since setup
  const WholeReplica* replica_ = nullptr;
  // Split: per pair, whether it touches a node this rank holds. The others' forces reach no node
  // here, so they are not computed (their history here goes stale, unread): each rank computes
  // about its share of the pairs, while the search stays whole.
  std::vector<std::uint8_t> here_;
  void markPairsHere();
  // stableTimeStep's terms per mesh vertex over a surface's faces, from its slaves (their lengths
  // and sizes are checkpointed; these are counted anew from them after a load).
  struct StepLimit {
    std::vector<int> faces_at;         // face ends at the vertex
    std::vector<double> k_max, m_min;  // its stiffest slave spring (/ penalty), lightest slave
    Index faces_counted = kNone;       // faces of the surface taken in so far (kNone: none yet)
    double dt = 0.0;                   // the smallest vertex limit, at `node`
    Index node = kNone;
  };
  // Takes the faces of `surface` from `first_face` on into L (0: anew).
  void extendStepLimit(const Model& m, const Surface& surface, StepLimit& L, Index first_face) const;
  mutable StepLimit limit_;
};

}  // namespace crackle::contact
