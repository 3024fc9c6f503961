#include "contact_engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "crackle/error.hpp"
#include "pair_force.hpp"

namespace crackle::contact {
namespace {
// Below this many pairs a parallel region costs more than it saves.
constexpr Index kParallelPairs = 8192;

// Half-width of the ramps at the ends of a face, as a fraction of the mean face length.
constexpr double kEndRamp = 0.05;

bool inTriangle(const Model& m, Index node, Index tri) {
  const auto& v = m.triangles.nodes[tri];
  return v[0] == node || v[1] == node || v[2] == node;
}

// Squared distance from (px, py) to the segment a-b.
double segmentDistance2(double px, double py, double ax, double ay, double bx, double by) {
  const double tx = bx - ax, ty = by - ay, dx = px - ax, dy = py - ay;
  const double l2 = tx * tx + ty * ty;
  const double t = l2 > 0.0 ? std::clamp((dx * tx + dy * ty) / l2, 0.0, 1.0) : 0.0;
  const double ex = dx - t * tx, ey = dy - t * ty;
  return ex * ex + ey * ey;
}
}  // namespace

void Pairs::clear() {
  slave.clear();
  face.clear();
  active.clear();
  anchor.clear();
  fx.clear();
  fy.clear();
  f0x.clear();
  f0y.clear();
  f1x.clear();
  f1y.clear();
  xi.clear();
  pen.clear();
  weight.clear();
  offset.clear();
}

void Pairs::reserve(std::size_t n) {
  slave.reserve(n);
  face.reserve(n);
  active.reserve(n);
  anchor.reserve(n);
  fx.reserve(n);
  fy.reserve(n);
  f0x.reserve(n);
  f0y.reserve(n);
  f1x.reserve(n);
  f1y.reserve(n);
  xi.reserve(n);
  pen.reserve(n);
  weight.reserve(n);
  offset.reserve(n);
}

void Pairs::push(Index s, Index f) {
  slave.push_back(s);
  face.push_back(f);
  active.push_back(0);
  anchor.push_back(0.0);
  fx.push_back(0.0);
  fy.push_back(0.0);
  f0x.push_back(0.0);
  f0y.push_back(0.0);
  f1x.push_back(0.0);
  f1y.push_back(0.0);
  xi.push_back(0.0);
  pen.push_back(0.0);
  weight.push_back(0.0);
  offset.push_back(0.0);
}

template <class Visit>
void Engine::forEachPotentialFace(const Model& m, Visit&& visit) const {
  for (Index c = 0; c < m.cracks.size(); ++c) {
    const auto& n = m.cracks.nodes[c];
    visit(n[0], n[1], m.cracks.tri_a[c]);
    visit(n[2], n[3], m.cracks.tri_b[c]);
  }
  for (Index e : surface_edges_) visit(m.boundary.nodes[e][0], m.boundary.nodes[e][1], m.boundary.tri[e]);
}

void Engine::setup(const Model& m, const std::vector<Index>& surface_groups) {
  // Boundary edges of the listed groups, each once: an edge may sit in several groups
  // ("outer", "left", "boundary"), and a second copy would double its contact force.
  std::vector<std::array<Index, 3>> edges;  // lower node, higher node, edge
  for (Index e = 0; e < m.boundary.size(); ++e)
    if (std::find(surface_groups.begin(), surface_groups.end(), m.boundary.group[e]) != surface_groups.end()) {
      const auto& n = m.boundary.nodes[e];
      edges.push_back({std::min(n[0], n[1]), std::max(n[0], n[1]), e});
    }
  std::sort(edges.begin(), edges.end());
  surface_edges_.clear();
  for (std::size_t k = 0; k < edges.size(); ++k)
    if (k == 0 || edges[k][0] != edges[k - 1][0] || edges[k][1] != edges[k - 1][1])
      surface_edges_.push_back(edges[k][2]);
  std::sort(surface_edges_.begin(), surface_edges_.end());

  Index potential = 0;
  double total_length = 0.0;
  forEachPotentialFace(m, [&](Index p, Index q, Index) {
    ++potential;
    total_length += std::hypot(m.nodes.X[q] - m.nodes.X[p], m.nodes.Y[q] - m.nodes.Y[p]);
  });
  const double mean_length = potential > 0 ? total_length / potential : 0.0;
  buffer_dist_ = s_.buffer * mean_length;
  end_ramp_ = kEndRamp * mean_length;

  surface_.reset(m, s_.max_depth, potential, std::min(m.nodes.size(), 2 * potential));
  grid_.reserve(potential);
  for (Index c = 0; c < m.cracks.size(); ++c)
    if (m.cracks.interface[c] == Interface::PreExisting || m.cracks.broken[c]) surface_.addCrackFaces(m, c);
  for (Index e : surface_edges_) surface_.addFace(m, m.boundary.nodes[e][0], m.boundary.nodes[e][1], m.boundary.tri[e]);

  const std::size_t guess = 8 * static_cast<std::size_t>(surface_.slaves().count()) + 64;
  pairs_.clear();
  next_.clear();
  pairs_.reserve(guess);
  next_.reserve(guess);
  near_.reserve(64);
  slave_begin_.reserve(static_cast<std::size_t>(std::min(m.nodes.size(), 2 * potential)) + 1);
  dirty_ = true;
  faces_seen_ = surface_.faces().size();
  slaves_seen_ = surface_.slaves().count();
  searches_ = 0;
  work_ = 0.0;
  forces_done_ = false;
  limit_ = StepLimit{};  // counted at the first stableTimeStep
}

bool Engine::canTouch(const Model& m) const { return surface_.faces().size() > 0 || m.cracks.size() > 0; }

void Engine::addBroken(const Model& m, const std::vector<Index>& cracks) {
  for (Index c : cracks) dirty_ = surface_.addCrackFaces(m, c) || dirty_;
}

bool Engine::needsSearch(const Model& m) const {
  if (dirty_) return true;
  const Slaves& sl = surface_.slaves();
  const double limit = 0.5 * buffer_dist_;
  double worst = 0.0;
  for (Index k = 0; k < sl.count(); ++k) {
    const Index i = sl.node[k];
    const double dx = m.nodes.ux[i] - sl.ux0[k], dy = m.nodes.uy[i] - sl.uy0[k];
    worst = std::max(worst, dx * dx + dy * dy);
  }
  return worst > limit * limit;
}

// The penetration of slave k into face e where it lies in the contact band (0 elsewhere: a
// slave deeper than the depth is not touching), at the current or the reference positions.
double Engine::startOverlap(const Model& m, Index k, Index e, bool reference) const {
  const Faces& f = surface_.faces();
  const auto& nd = m.nodes;
  const Index node = surface_.slaves().node[k], a = f.n0[e], b = f.n1[e];
  const auto x = [&](Index i) { return reference ? nd.X[i] : nd.x(i); };
  const auto y = [&](Index i) { return reference ? nd.Y[i] : nd.y(i); };
  const double tx = x(b) - x(a), ty = y(b) - y(a), len = std::sqrt(tx * tx + ty * ty);
  const double dx = x(node) - x(a), dy = y(node) - y(a);
  const double pen = (dy * tx - dx * ty) / len - f.gap[e], along = (dx * tx + dy * ty) / len;
  const bool in_band = pen > 0.0 && pen < f.depth[e] && contactWeight(along, len, end_ramp_) > 0.0;
  return in_band ? pen : 0.0;
}

void Engine::search(const Model& m) {
  const Faces& f = surface_.faces();
  Slaves& sl = surface_.slaves();
  const auto& nd = m.nodes;
  next_.clear();
  if (f.size() > 0) {
    // A slave within reach = buffer + depth + end ramp of a face lies within L/2 + reach of its
    // midpoint, so a cell of max(L)/2 + max(reach) keeps every candidate in the 3 x 3 cells.
    double longest = 0.0, deepest = 0.0;
    for (Index e = 0; e < f.size(); ++e) {
      const double tx = nd.x(f.n1[e]) - nd.x(f.n0[e]), ty = nd.y(f.n1[e]) - nd.y(f.n0[e]);
      longest = std::max(longest, tx * tx + ty * ty);
      deepest = std::max(deepest, f.depth[e] + f.gap[e]);
    }
    const double cell = 0.5 * std::sqrt(longest) + buffer_dist_ + deepest + end_ramp_;
    grid_.build(m, f, cell);
    for (Index k = 0; k < sl.count(); ++k) {
      const Index node = sl.node[k];
      const double px = nd.x(node), py = nd.y(node);
      near_.clear();
      grid_.forNear(px, py, [&](Index e) {
        if (inTriangle(m, node, f.tri[e])) return;  // no contact with its own triangle
        const Index a = f.n0[e], b = f.n1[e];
        const double reach = buffer_dist_ + f.depth[e] + f.gap[e] + end_ramp_;
        if (segmentDistance2(px, py, nd.x(a), nd.y(a), nd.x(b), nd.y(b)) <= reach * reach) near_.push_back(e);
      });
      std::sort(near_.begin(), near_.end());
      for (Index e : near_) next_.push(k, e);
    }
  }
  // Carry the friction history of pairs found again (both lists are sorted by slave, face).
  Index j = 0;
  for (Index i = 0; i < next_.size(); ++i) {
    while (j < pairs_.size() &&
           (pairs_.slave[j] < next_.slave[i] || (pairs_.slave[j] == next_.slave[i] && pairs_.face[j] < next_.face[i])))
      ++j;
    if (j < pairs_.size() && pairs_.slave[j] == next_.slave[i] && pairs_.face[j] == next_.face[i]) {
      next_.active[i] = pairs_.active[j];
      next_.anchor[i] = pairs_.anchor[j];
      next_.offset[i] = pairs_.offset[j];
    } else if (next_.face[i] >= faces_seen_ || next_.slave[i] >= slaves_seen_) {
      // Created by a breakage (a new face or a new slave): the overlap it finds is what the
      // crack element's penalty allowed, and its energy went with the crack element. Counted
      // as contact it would appear from nothing, k w G(overlap) per pair: with a contact
      // penalty stiffer than the crack elements' that pumped energy into fragmenting scenes.
      next_.offset[i] = startOverlap(m, next_.slave[i], next_.face[i], /*reference=*/false);
    } else if (searches_ == 0 && s_.reference_overlap_is_mesh) {
      // A pair of the reference mesh (a slave of one fracture set within the end ramp of a
      // crossing set's face at a junction): its overlap there is the mesh's, not a compression;
      // counted as one it set a block at rest moving (0.03 J/m in one step).
      next_.offset[i] = startOverlap(m, next_.slave[i], next_.face[i], /*reference=*/true);
    }
  }
  faces_seen_ = f.size();
  slaves_seen_ = sl.count();
  std::swap(pairs_, next_);
  slave_begin_.assign(static_cast<std::size_t>(sl.count()) + 1, 0);
  for (Index k = 0; k < pairs_.size(); ++k) ++slave_begin_[pairs_.slave[k] + 1];
  for (Index s = 0; s < sl.count(); ++s) slave_begin_[s + 1] += slave_begin_[s];
  for (Index k = 0; k < sl.count(); ++k) {
    sl.ux0[k] = nd.ux[sl.node[k]];
    sl.uy0[k] = nd.uy[sl.node[k]];
  }
  dirty_ = false;
  ++searches_;
  markPairsHere();
}

void Engine::markPairsHere() {
  if (!replica_) return;
  const Faces& f = surface_.faces();
  const Slaves& sl = surface_.slaves();
  const auto held = [&](Index n) { return replica_->localOf(n) != kNone; };
  here_.resize(static_cast<std::size_t>(pairs_.size()));
  for (Index k = 0; k < pairs_.size(); ++k) {
    const Index e = pairs_.face[k];
    here_[static_cast<std::size_t>(k)] = held(sl.node[pairs_.slave[k]]) || held(f.n0[e]) || held(f.n1[e]);
  }
}

void Engine::computePairForces(const Model& m) {
  const Faces& f = surface_.faces();
  const Slaves& sl = surface_.slaves();
  const auto& nd = m.nodes;
  Pairs& P = pairs_;
  const Index n_slaves = sl.count();
  // A pair that went through its face (pair::measure): the penalty could not stop the node
  // within max_depth in one step. Its force fades to zero there by design, so the faces would
  // pass through each other without a word; the run stops instead.
  const pair::PairLaw law{s_.normal_penalty, s_.tangential_penalty, s_.friction, end_ramp_};
  const double ramp = end_ramp_;
  Index overruns = 0, overrun_node = kNone;
#pragma omp parallel for schedule(static) reduction(+ : overruns) if (P.size() > kParallelPairs)
  for (Index s = 0; s < n_slaves; ++s) {
    const Index node = sl.node[s];
    const double px = nd.x(node), py = nd.y(node);
    for (Index k = slave_begin_[s]; k < slave_begin_[s + 1]; ++k)
      if (pairHere(k) && pair::measure(f, nd, P, k, px, py, ramp)) {
        ++overruns;
#pragma omp critical(contact_overrun)
        overrun_node = overrun_node == kNone ? node : std::min(overrun_node, node);
      }
    for (Index k = slave_begin_[s]; k < slave_begin_[s + 1]; ++k)
      if (pairHere(k)) pair::force(f, nd, P, k, sl.stiffness[s], law);
  }
  if (overruns > 0 && s_.stop_on_overrun) {
    char text[400];
    std::snprintf(text, sizeof text,
                  "contact: %ld node(s) went through a face at step %ld, t = %.6g s (first: node %ld at (%.6g, %.6g) "
                  "m): deeper than max_depth (%.3g of the element size) in one step, where contact lets go. The "
                  "impact is too fast for the step or the penalty: lower time.safety, or raise normal_penalty or "
                  "max_depth",
                  static_cast<long>(overruns), m.step, m.time, static_cast<long>(overrun_node), nd.x(overrun_node),
                  nd.y(overrun_node), s_.max_depth);
    throw InstabilityError(text);
  }
}

void Engine::assemble(Model& m) const {
  // In pair order, so that the sums do not depend on the thread count.
  const Faces& f = surface_.faces();
  const Slaves& sl = surface_.slaves();
  auto& nd = m.nodes;
  for (Index k = 0; k < pairs_.size(); ++k) {
    if (!pairs_.active[k]) continue;
    const Index node = sl.node[pairs_.slave[k]], e = pairs_.face[k];
    nd.fx[node] += pairs_.fx[k];
    nd.fy[node] += pairs_.fy[k];
    nd.fx[f.n0[e]] += pairs_.f0x[k];
    nd.fy[f.n0[e]] += pairs_.f0y[k];
    nd.fx[f.n1[e]] += pairs_.f1x[k];
    nd.fy[f.n1[e]] += pairs_.f1y[k];
  }
}

void Engine::addForces(Model& m) {
  if (surface_.faces().size() == 0) return;
  if (needsSearch(m)) search(m);
  computePairForces(m);
  assemble(m);
  // Second half of the trapezoidal work over the last step (velocities are still those that
  // moved the nodes): the forward rule F(n) . dx alone gains k dx^2 / 2 per step.
  if (forces_done_) work_ += 0.5 * m.dt * power(m);
}

double Engine::power(const Model& m) const {
  if (replica_) return ownedPower();
  const Faces& f = surface_.faces();
  const Slaves& sl = surface_.slaves();
  const auto& nd = m.nodes;
  double w = 0.0;
  for (Index k = 0; k < pairs_.size(); ++k) {
    if (!pairs_.active[k]) continue;
    const Index node = sl.node[pairs_.slave[k]], a = f.n0[pairs_.face[k]], b = f.n1[pairs_.face[k]];
    w += pairs_.fx[k] * nd.vx[node] + pairs_.fy[k] * nd.vy[node] + pairs_.f0x[k] * nd.vx[a] + pairs_.f0y[k] * nd.vy[a] +
         pairs_.f1x[k] * nd.vx[b] + pairs_.f1y[k] * nd.vy[b];
  }
  return w;
}

double Engine::ownedPower() const {
  const Faces& f = surface_.faces();
  const Slaves& sl = surface_.slaves();
  const Nodes& part = replica_->part().nodes;
  const auto term = [&](Index i, double fx, double fy) {
    const Index l = replica_->owns(i) ? replica_->localOf(i) : kNone;
    return l == kNone ? 0.0 : fx * part.vx[static_cast<std::size_t>(l)] + fy * part.vy[static_cast<std::size_t>(l)];
  };
  double w = 0.0;
  for (Index k = 0; k < pairs_.size(); ++k) {
    if (!pairs_.active[k]) continue;
    const Index e = pairs_.face[k];
    w += term(sl.node[pairs_.slave[k]], pairs_.fx[k], pairs_.fy[k]) + term(f.n0[e], pairs_.f0x[k], pairs_.f0y[k]) +
         term(f.n1[e], pairs_.f1x[k], pairs_.f1y[k]);
  }
  return w;
}

void Engine::accumulateWork(const Model& m) {
  work_ += 0.5 * m.dt * power(m);
  forces_done_ = true;
}

namespace {

// A node at a mesh vertex where F faces end can be behind about half of those of other
// triangles at once, each at end weight 1/2, and is a face node of as many springs of others.
// Gershgorin on the stiffness matrix, with k = p length / h: omega^2 <= 2 k F / m, so the step
// 2/omega = sqrt(2 m / (k F)). A node of a single face on each side (F = 2) gets sqrt(m / k):
// two touching nodes, 2k on the reduced mass m/2. The nodes at one vertex touch one another:
// take the stiffest spring and the lightest node of the vertex for each of them. (On a fully
// fragmented, compressed pack the measured limit is 1.2 times this.)
double vertexStep(double m_min, double k_max, int faces) {
  return std::sqrt(2.0 * m_min / (k_max * std::max(2, faces)));
}

std::size_t vertexCount(const Model& m) {
  if (m.nodes.vertex.size() != static_cast<std::size_t>(m.nodes.size()))
    return static_cast<std::size_t>(m.nodes.size());
  Index most = -1;
  for (Index v : m.nodes.vertex) most = std::max(most, v);
  return static_cast<std::size_t>(most + 1);
}

Index vertexOf(const Model& m, Index i) {
  return m.nodes.vertex.size() == static_cast<std::size_t>(m.nodes.size()) ? m.nodes.vertex[i] : i;
}

}  // namespace

void Engine::extendStepLimit(const Model& m, const Surface& surface, StepLimit& L, Index first_face) const {
  if (first_face == 0) {
    const std::size_t n = vertexCount(m);
    L.faces_at.assign(n, 0);
    L.k_max.assign(n, 0.0);
    L.m_min.assign(n, std::numeric_limits<double>::infinity());
    L.dt = std::numeric_limits<double>::infinity();
    L.node = kNone;
  }
  const Faces& f = surface.faces();
  const Slaves& sl = surface.slaves();
  for (Index e = first_face; e < f.size(); ++e)
    for (Index i : {f.n0[e], f.n1[e]}) ++L.faces_at[static_cast<std::size_t>(vertexOf(m, i))];
  // The slaves' lengths and sizes are final for these faces: each end's vertex takes them, and
  // since a vertex's terms only grow (faces, springs), its step only shrinks.
  for (Index e = first_face; e < f.size(); ++e)
    for (Index i : {f.n0[e], f.n1[e]}) {
      const Index s = surface.slaveOf(i);
      if (m.nodes.mass[i] <= 0.0 || sl.length[s] <= 0.0) continue;
      const auto v = static_cast<std::size_t>(vertexOf(m, i));
      L.k_max[v] = std::max(L.k_max[v], sl.stiffness[s]);
      L.m_min[v] = std::min(L.m_min[v], m.nodes.mass[i]);
    }
  const double p = std::max(s_.normal_penalty, s_.tangential_penalty);
  for (Index e = first_face; e < f.size() && p > 0.0; ++e)
    for (Index i : {f.n0[e], f.n1[e]}) {
      const auto v = static_cast<std::size_t>(vertexOf(m, i));
      if (!(L.k_max[v] > 0.0)) continue;
      const double dt = vertexStep(L.m_min[v], p * L.k_max[v], L.faces_at[v]);
      if (dt < L.dt) {
        L.dt = dt;
        L.node = i;
      }
    }
  L.faces_counted = f.size();
}

double Engine::stableTimeStep(const Model& m, Index& node) const {
  // Counted when asked: anew after setup or a load, then the faces that joined since.
  if (limit_.faces_counted != surface_.faces().size())
    extendStepLimit(m, surface_, limit_, limit_.faces_counted == kNone ? 0 : limit_.faces_counted);
  node = limit_.node;
  return limit_.dt;
}

double Engine::worstStableTimeStep(const Model& m, Index& node) const {
  // The same count on a surface of every face that can exist, as if every crack element broke.
  Index potential = 0;
  forEachPotentialFace(m, [&](Index, Index, Index) { ++potential; });
  Surface all;
  all.reset(m, s_.max_depth, potential, std::min(m.nodes.size(), 2 * potential));
  forEachPotentialFace(m, [&](Index p, Index q, Index t) { all.addFace(m, p, q, t); });
  StepLimit worst;
  extendStepLimit(m, all, worst, 0);
  node = worst.node;
  return worst.dt;
}

Index Engine::activeCount() const {
  Index n = 0;
  if (!replica_) {
    for (std::uint8_t a : pairs_.active) n += a;
    return n;
  }
  const Slaves& sl = surface_.slaves();
  for (Index k = 0; k < pairs_.size(); ++k) n += pairs_.active[k] && replica_->owns(sl.node[pairs_.slave[k]]);
  return n;
}

template <class Self, class Visit>
void Engine::stateFields(Self& self, Visit&& visit) {
  auto& p = self.pairs_;
  visit("pair_slave", p.slave);
  const long pairs = static_cast<long>(p.slave.size());
  visit("pair_face", p.face, pairs);
  visit("pair_active", p.active, pairs);
  visit("pair_anchor", p.anchor, pairs);
  visit("pair_fx", p.fx, pairs);
  visit("pair_fy", p.fy, pairs);
  visit("pair_f0x", p.f0x, pairs);
  visit("pair_f0y", p.f0y, pairs);
  visit("pair_f1x", p.f1x, pairs);
  visit("pair_f1y", p.f1y, pairs);
  visit("pair_xi", p.xi, pairs);
  visit("pair_pen", p.pen, pairs);
  visit("pair_weight", p.weight, pairs);
  visit("pair_offset", p.offset, pairs);
  visit("slave_begin", self.slave_begin_);
  visit("dirty", self.dirty_);
  visit("faces_seen", self.faces_seen_);
  visit("slaves_seen", self.slaves_seen_);
  visit("searches", self.searches_);
  visit("work", self.work_);
  visit("forces_done", self.forces_done_);
}

void Engine::save(StateWriter& w) const {
  surface_.save(w);
  stateFields(*this, SaveFields{w});
}

void Engine::load(const StateReader& r) {
  surface_.load(r);
  stateFields(*this, LoadFields{r});
  limit_ = StepLimit{};  // counted anew from the loaded faces and slaves
  markPairsHere();
}

}  // namespace crackle::contact
