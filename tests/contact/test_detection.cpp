// The cell-grid search against an all-pairs search: same candidates, same contacts.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "brute_force.hpp"
#include "mini_fem.hpp"

using namespace contact_test;
using crackle::Index;
using crackle::contact::Engine;
using crackle::contact::Settings;

namespace {
Settings penalties() {
  Settings s;
  s.stop_on_overrun = false;            // the search's tests move nodes by jumps
  s.reference_overlap_is_mesh = false;  // and start from overlapping random fragments
  s.normal_penalty = 1e11;
  s.tangential_penalty = 1e11;
  s.friction = 0.5;
  return s;
}

// `count` separate triangles (each with its own nodes) scattered over a square so that many
// overlap; every edge is in boundary group "fragments", some listed clockwise.
Model fragments(int count, std::mt19937& rng) {
  Model m;
  std::uniform_real_distribution<double> pos(0.0, 12.0), size(0.4, 1.0), angle(0.0, 2 * std::numbers::pi),
      jitter(-0.4, 0.4);
  const Index g = boundaryGroup(m, "fragments");
  for (int t = 0; t < count; ++t) {
    const double cx = pos(rng), cy = pos(rng), r = size(rng), a0 = angle(rng);
    Index v[3];
    for (int k = 0; k < 3; ++k) {
      const double a = a0 + k * 2 * std::numbers::pi / 3 + jitter(rng);
      v[k] = addNode(m, cx + r * std::cos(a), cy + r * std::sin(a));
    }
    const Index tri = addTriangle(m, v[0], v[1], v[2]);
    const auto& n = m.triangles.nodes[tri];
    for (int k = 0; k < 3; ++k) {
      if ((t + k) % 2) addBoundaryEdge(m, n[k], n[(k + 1) % 3], tri, g);
      else addBoundaryEdge(m, n[(k + 1) % 3], n[k], tri, g);
    }
  }
  lumpMass(m, Elastic{});
  return m;
}

// Rotates and translates every triangle of a fragment model rigidly, by random amounts.
void moveRigidly(Model& m, std::mt19937& rng, double shift) {
  std::uniform_real_distribution<double> d(-shift, shift), angle(-1.0, 1.0);
  for (Index t = 0; t < m.triangles.size(); ++t) {
    const auto& v = m.triangles.nodes[t];
    double cx = 0, cy = 0;
    for (Index i : v) cx += m.nodes.x(i) / 3, cy += m.nodes.y(i) / 3;
    const double a = angle(rng), tx = d(rng), ty = d(rng);
    for (Index i : v) {
      const double rx = m.nodes.x(i) - cx, ry = m.nodes.y(i) - cy;
      m.nodes.ux[i] = cx + tx + std::cos(a) * rx - std::sin(a) * ry - m.nodes.X[i];
      m.nodes.uy[i] = cy + ty + std::sin(a) * rx + std::cos(a) * ry - m.nodes.Y[i];
    }
  }
}
}  // namespace

TEST_CASE("grid search finds the all-pairs candidates on random fragments, also after moving") {
  std::mt19937 rng(7);
  Model m = fragments(300, rng);
  Engine e(penalties());
  e.setup(m, {boundaryGroup(m, "fragments")});
  REQUIRE(e.surface().faces().size() == 900);
  REQUIRE(e.surface().slaves().count() == 900);
  CHECK(e.canTouch(m));
  CHECK(e.needsSearch(m));
  e.search(m);
  const PairList first = bruteCandidates(m, e);
  CHECK(first.size() > 1000);  // the scatter is dense enough to test something
  CHECK(engineCandidates(e) == first);

  for (int round = 0; round < 3; ++round) {
    moveRigidly(m, rng, 2.0);
    CHECK(e.needsSearch(m));
    clearForces(m);
    e.addForces(m);
    CHECK(engineCandidates(e) == bruteCandidates(m, e));
    const PairList contacts = bruteContacts(m, e);
    CHECK(contacts.size() > 100);
    CHECK(engineContacts(e) == contacts);
  }
}

TEST_CASE("between searches the buffer keeps every contact: same contacts as all-pairs") {
  std::mt19937 rng(11);
  Model m = fragments(250, rng);
  Engine e(penalties());
  e.setup(m, {0});
  const double step = 0.2 * e.bufferDistance();  // per node and iteration, each direction
  std::uniform_real_distribution<double> d(-step, step);
  const int iterations = 40;
  for (int it = 0; it < iterations; ++it) {
    for (Index i = 0; i < m.nodes.size(); ++i) {  // triangles deform too: any motion will do
      m.nodes.ux[i] += d(rng);
      m.nodes.uy[i] += d(rng);
    }
    clearForces(m);
    e.addForces(m);
    const PairList contacts = bruteContacts(m, e);
    REQUIRE(contacts.size() > 50);
    CHECK(engineContacts(e) == contacts);
  }
  // Searched again only when needed: neither every step nor never.
  CHECK(e.searches() > 2);
  CHECK(e.searches() < iterations / 2);
}

TEST_CASE("contact forces are equal and opposite: they add up to zero") {
  std::mt19937 rng(3);
  Model m = fragments(300, rng);
  Engine e(penalties());
  e.setup(m, {0});
  clearForces(m);
  e.addForces(m);
  REQUIRE(e.activeCount() > 100);
  double sx = 0, sy = 0, scale = 0;
  for (Index i = 0; i < m.nodes.size(); ++i) {
    sx += m.nodes.fx[i];
    sy += m.nodes.fy[i];
    scale += std::abs(m.nodes.fx[i]) + std::abs(m.nodes.fy[i]);
  }
  REQUIRE(scale > 0.0);
  CHECK(std::abs(sx) < 1e-13 * scale);
  CHECK(std::abs(sy) < 1e-13 * scale);
}

// The frictionless contact potential, written out again from its definition (docs/contact.md):
// sum over the candidate pairs of k w(a, L) G(pen), at the model's current positions, with pen
// counted past each pair's gap and start overlap.
double contactPotential(const Model& m, const Engine& e) {
  const auto& f = e.surface().faces();
  const auto& sl = e.surface().slaves();
  const auto& P = e.pairs();
  const double ramp = e.endRamp();
  double total = 0.0;
  for (Index k = 0; k < P.size(); ++k) {
    const Index s = sl.node[P.slave[k]], a = f.n0[P.face[k]], b = f.n1[P.face[k]];
    const double tx = m.nodes.x(b) - m.nodes.x(a), ty = m.nodes.y(b) - m.nodes.y(a), len = std::hypot(tx, ty);
    const double dx = m.nodes.x(s) - m.nodes.x(a), dy = m.nodes.y(s) - m.nodes.y(a);
    const double along = (dx * tx + dy * ty) / len;
    const double pen = -(dx * ty - dy * tx) / len - f.gap[P.face[k]] - P.offset[k];
    const double depth = f.depth[P.face[k]];
    const double w =
        std::clamp((along + ramp) / (2 * ramp), 0.0, 1.0) * std::clamp((len - along + ramp) / (2 * ramp), 0.0, 1.0);
    if (!(w > 0.0 && pen > 0.0 && pen < depth)) continue;
    const double G = pen < 0.5 * depth ? 0.5 * pen * pen : pen * pen * (1 - 2 * pen / (3 * depth)) - depth * depth / 24;
    total += e.settings().normal_penalty * sl.stiffness[P.slave[k]] * w * G;
  }
  return total;
}

// Largest difference between the forces on the nodes and -dPhi/du by central differences of
// contactPotential (pairs as found, step eps).
double gradientError(Model& m, const Engine& e, double eps) {
  double worst = 0.0;
  for (Index i = 0; i < m.nodes.size(); ++i) {
    for (int c = 0; c < 2; ++c) {
      double& u = c == 0 ? m.nodes.ux[i] : m.nodes.uy[i];
      const double u0 = u;
      u = u0 + eps;
      const double up = contactPotential(m, e);
      u = u0 - eps;
      const double down = contactPotential(m, e);
      u = u0;
      const double fd = -(up - down) / (2 * eps);
      worst = std::max(worst, std::abs(fd - (c == 0 ? m.nodes.fx[i] : m.nodes.fy[i])));
    }
  }
  return worst;
}

TEST_CASE("frictionless contact forces are the gradient of the contact potential, end ramps included") {
  // Without this the end weights' slope and the face nodes' share of it pump energy into a
  // fragmenting disc (docs/contact.md, "Choosing the penalty").
  std::mt19937 rng(7);
  Model m = fragments(300, rng);
  Settings s;
  s.stop_on_overrun = false;
  s.reference_overlap_is_mesh = false;
  s.normal_penalty = 1e11;
  Engine e(s);
  e.setup(m, {0});
  clearForces(m);
  e.addForces(m);
  REQUIRE(e.activeCount() > 100);
  double scale = 0.0;
  for (Index i = 0; i < m.nodes.size(); ++i)
    scale = std::max({scale, std::abs(m.nodes.fx[i]), std::abs(m.nodes.fy[i])});
  const double worst = gradientError(m, e, 1e-8);
  Index ramp_pairs = 0;
  for (Index k = 0; k < e.pairs().size(); ++k) {
    const auto& P = e.pairs();
    ramp_pairs += P.active[k] && P.weight[k] < 1.0;
  }
  MESSAGE("largest force error " << worst / scale << " of the largest force; " << ramp_pairs << " of "
                                 << e.activeCount() << " touching pairs on an end ramp");
  CHECK(ramp_pairs > 5);
  CHECK(worst < 1e-5 * scale);
}

TEST_CASE("broken crack elements bring their two faces; nothing else takes part") {
  Model m;
  addFdemBlock(m, 0.0, 0.0, 3.0, 3.0, 6, 6);
  lumpMass(m, Elastic{});
  const Index n_cracks = m.cracks.size();
  REQUIRE(n_cracks == 3 * 6 * 6 * 2 / 2 - 2 * 6 * 2 / 2);  // interior edges of the grid
  Engine e(penalties());
  e.setup(m, {});
  CHECK(e.surface().faces().size() == 0);
  CHECK(e.canTouch(m));  // crack elements can break

  std::mt19937 rng(5);
  std::vector<Index> broke;
  for (Index c = 0; c < n_cracks; ++c)
    if (rng() % 5 < 2) broke.push_back(c);
  e.addBroken(m, broke);
  e.addBroken(m, {broke.front()});  // again: no second copy
  CHECK(e.surface().faces().size() == 2 * static_cast<Index>(broke.size()));
  clearForces(m);
  e.addForces(m);
  CHECK(engineCandidates(e) == bruteCandidates(m, e));
  CHECK(e.pairs().size() > 4 * static_cast<Index>(broke.size()));
  // At rest the faces of a broken element coincide: touching but not pressed, so no force.
  CHECK(e.activeCount() == 0);
  for (Index i = 0; i < m.nodes.size(); ++i) CHECK(m.nodes.fx[i] == 0.0);

  // Each triangle swells by 0.1 % about its centroid: broken faces now overlap and push.
  for (Index t = 0; t < m.triangles.size(); ++t) {
    const auto& v = m.triangles.nodes[t];
    const double cx = (m.nodes.X[v[0]] + m.nodes.X[v[1]] + m.nodes.X[v[2]]) / 3;
    const double cy = (m.nodes.Y[v[0]] + m.nodes.Y[v[1]] + m.nodes.Y[v[2]]) / 3;
    for (Index i : v) {
      m.nodes.ux[i] = 1e-3 * (m.nodes.X[i] - cx);
      m.nodes.uy[i] = 1e-3 * (m.nodes.Y[i] - cy);
    }
  }
  clearForces(m);
  e.addForces(m);
  CHECK(engineContacts(e) == bruteContacts(m, e));
  CHECK(e.activeCount() >= 2 * static_cast<Index>(broke.size()));
}

TEST_CASE("a crack element that breaks pressed hands contact its overlap, not the overlap's energy") {
  // Two triangles and the crack element between them, pressed together by delta (as far as
  // the crack element's penalty lets them) when it breaks. Contact starts from that overlap:
  // counted as penetration its energy would appear from nothing, and with a contact penalty
  // stiffer than the crack elements' a fragmenting disc gained energy without bound.
  Model m;
  addFdemBlock(m, 0.0, 0.0, 1.0, 1.0, 1, 1);
  lumpMass(m, Elastic{});
  REQUIRE(m.cracks.size() == 1);
  const auto& c = m.cracks.nodes[0];
  const Index tri_b = m.cracks.tri_b[0];
  double nx = m.nodes.Y[c[1]] - m.nodes.Y[c[0]], ny = -(m.nodes.X[c[1]] - m.nodes.X[c[0]]);
  const double len = std::hypot(nx, ny);
  nx /= len;
  ny /= len;
  double cx = 0, cy = 0;  // make n point out of A, towards B
  for (Index i : m.triangles.nodes[m.cracks.tri_a[0]]) cx += m.nodes.X[i] / 3, cy += m.nodes.Y[i] / 3;
  if ((m.nodes.X[c[0]] - cx) * nx + (m.nodes.Y[c[0]] - cy) * ny < 0) nx = -nx, ny = -ny;
  const double delta = 1e-4;
  auto pressB = [&](double by) {
    for (Index i : m.triangles.nodes[tri_b]) {
      m.nodes.ux[i] -= by * nx;
      m.nodes.uy[i] -= by * ny;
    }
  };
  pressB(delta);
  Engine e(penalties());
  e.setup(m, {});
  e.addBroken(m, {0});
  clearForces(m);
  e.addForces(m);
  for (Index i = 0; i < m.nodes.size(); ++i) {
    CHECK(m.nodes.fx[i] == 0.0);
    CHECK(m.nodes.fy[i] == 0.0);
  }
  Index started = 0;
  for (Index k = 0; k < e.pairs().size(); ++k)
    if (e.pairs().offset[k] > 0) {
      ++started;
      CHECK(e.pairs().offset[k] == doctest::Approx(delta).epsilon(1e-9));
    }
  CHECK(started >= 4);  // a1, a2 on B's face, b1, b2 on A's
  // Pressed by another delta: contact sees delta, not 2 delta.
  pressB(delta);
  clearForces(m);
  e.addForces(m);
  CHECK(e.activeCount() >= 4);
  for (Index k = 0; k < e.pairs().size(); ++k)
    if (e.pairs().active[k]) CHECK(e.pairs().pen[k] == doctest::Approx(delta).epsilon(1e-9));
  // And the forces are still the gradient of the potential counted from the start overlap
  // (friction is not stretched: the press is normal to the face).
  double scale = 0.0;
  for (Index i = 0; i < m.nodes.size(); ++i)
    scale = std::max({scale, std::abs(m.nodes.fx[i]), std::abs(m.nodes.fy[i])});
  REQUIRE(scale > 0.0);
  CHECK(gradientError(m, e, 1e-10) < 1e-5 * scale);
  // Let go past the start: the overlap is forgotten, and a new press counts from contact.
  pressB(-3 * delta);
  clearForces(m);
  e.addForces(m);
  CHECK(e.activeCount() == 0);
  for (Index k = 0; k < e.pairs().size(); ++k) CHECK(e.pairs().offset[k] == 0.0);
}

TEST_CASE("a scene with no crack elements and no contact surfaces cannot touch") {
  Model m;
  addBlock(m, 0.0, 0.0, 1.0, 1.0, 2, 2, "outer");
  lumpMass(m, Elastic{});
  Engine none(penalties());
  none.setup(m, {});
  CHECK_FALSE(none.canTouch(m));
  Engine outer(penalties());
  outer.setup(m, {0});
  CHECK(outer.canTouch(m));
  CHECK(outer.surface().faces().size() == 8);
  // The kernel lists an edge once per group it is in: listed twice, it is still one face.
  const Index all = boundaryGroup(m, "boundary");
  for (Index e = 0; e < 8; ++e)
    addBoundaryEdge(m, m.boundary.nodes[e][1], m.boundary.nodes[e][0], m.boundary.tri[e], all);
  Engine both(penalties());
  both.setup(m, {0, all});
  CHECK(both.surface().faces().size() == 8);
}
