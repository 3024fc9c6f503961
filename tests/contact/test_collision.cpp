// Two elastic blocks meet head-on through contact: momentum, penetration, energy, and the
// buffer changing nothing but the number of searches.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "contact_engine.hpp"
#include "mini_fem.hpp"

using namespace contact_test;
using crackle::Index;
using crackle::contact::Engine;
using crackle::contact::Settings;

namespace {
const Elastic kRock{10e9, 0.25, 2500.0, 0.0};

struct Collision {
  std::vector<double> ux, uy;          // final displacements
  double momentum_error = 0.0;         // largest |P - P0| / sum m|v0|, either component
  double penetration = 0.0;            // deepest, over the run (m)
  double energy_error = 0.0;           // largest |K + U - E0 - W| / E0
  double h = 0.0;                      // smallest element size
  double v_left = 0.0, v_right = 0.0;  // final mean x velocities
  long steps = 0, searches = 0;
  Index still_touching = 0;
};

// Depth of `node` inside the convex block whose boundary faces are [f0, f1) of the engine, or 0.
double depthInside(const Model& m, const Engine& e, Index node, Index f0, Index f1) {
  const auto& f = e.surface().faces();
  double depth = 1e300;
  for (Index k = f0; k < f1; ++k) {
    const double ax = m.nodes.x(f.n0[k]), ay = m.nodes.y(f.n0[k]);
    const double tx = m.nodes.x(f.n1[k]) - ax, ty = m.nodes.y(f.n1[k]) - ay;
    const double g = ((m.nodes.x(node) - ax) * ty - (m.nodes.y(node) - ay) * tx) / std::hypot(tx, ty);
    if (g >= 0.0) return 0.0;  // outside this face's half-plane: outside the block
    depth = std::min(depth, -g);
  }
  return depth;
}

Collision collide(double buffer) {
  Model m;
  const Block left = addBlock(m, 0.0, 0.0, 1.0, 1.0, 4, 4, "left");
  // Offset rows and a different height, so that nodes meet faces between their ends.
  const Block right = addBlock(m, 1.01, 0.1, 1.0, 0.8, 4, 3, "right");
  lumpMass(m, kRock);
  for (Index i = left.first_node; i < left.last_node; ++i) m.nodes.vx[i] = 6.0;
  for (Index i = right.first_node; i < right.last_node; ++i) m.nodes.vx[i] = -3.0;

  Settings s;
  s.normal_penalty = 10.0 * kRock.E;
  s.tangential_penalty = 10.0 * kRock.E;
  s.friction = 0.3;
  s.buffer = buffer;
  Engine e(s);
  e.setup(m, {0, 1});  // boundary groups "left", "right", in that order
  // Faces come group by group in boundary-edge order; find where "right" starts.
  Index split = 0;
  while (split < e.surface().faces().size() && e.surface().faces().tri[split] < right.first_tri) ++split;

  Index critical = crackle::kNone;
  const double dt = 0.5 * std::min(elasticTimeStep(m, kRock), e.stableTimeStep(m, critical));
  m.dt = dt;
  Collision out;
  out.h = *std::min_element(m.triangles.h.begin(), m.triangles.h.end());
  double p0x = 0, p0y = 0, scale = 0;
  for (Index i = 0; i < m.nodes.size(); ++i) {
    p0x += m.nodes.mass[i] * m.nodes.vx[i];
    p0y += m.nodes.mass[i] * m.nodes.vy[i];
    scale += m.nodes.mass[i] * std::hypot(m.nodes.vx[i], m.nodes.vy[i]);
  }
  const double e0 = kineticEnergy(m);
  const double t_end = 3e-3;  // meet at 1.1 ms, apart again by about 2 ms
  while (m.time < t_end) {
    clearForces(m);
    addElasticForces(m, kRock);
    e.addForces(m);
    // Energy at time n: kinetic from the mean of the half-step velocities around it.
    const std::vector<double> vx0 = m.nodes.vx, vy0 = m.nodes.vy;
    const double u = strainEnergy(m, kRock), w = e.work();
    integrate(m, dt, {});
    double k = 0.0;
    for (Index i = 0; i < m.nodes.size(); ++i) {
      const double vx = 0.5 * (vx0[i] + m.nodes.vx[i]), vy = 0.5 * (vy0[i] + m.nodes.vy[i]);
      k += 0.5 * m.nodes.mass[i] * (vx * vx + vy * vy);
    }
    out.energy_error = std::max(out.energy_error, std::abs(k + u - e0 - w) / e0);
    e.accumulateWork(m);
    ++out.steps;

    double px = 0, py = 0;
    for (Index i = 0; i < m.nodes.size(); ++i) {
      px += m.nodes.mass[i] * m.nodes.vx[i];
      py += m.nodes.mass[i] * m.nodes.vy[i];
    }
    out.momentum_error = std::max({out.momentum_error, std::abs(px - p0x) / scale, std::abs(py - p0y) / scale});
    const auto& sl = e.surface().slaves();
    for (Index k2 = 0; k2 < sl.count(); ++k2) {
      const Index node = sl.node[k2];
      const bool on_left = node < left.last_node;
      const double d =
          on_left ? depthInside(m, e, node, split, e.surface().faces().size()) : depthInside(m, e, node, 0, split);
      out.penetration = std::max(out.penetration, d);
    }
  }
  double ml = 0, mr = 0;
  for (Index i = 0; i < m.nodes.size(); ++i) {
    (i < left.last_node ? out.v_left : out.v_right) += m.nodes.mass[i] * m.nodes.vx[i];
    (i < left.last_node ? ml : mr) += m.nodes.mass[i];
  }
  out.v_left /= ml;
  out.v_right /= mr;
  out.ux = m.nodes.ux;
  out.uy = m.nodes.uy;
  out.searches = e.searches();
  out.still_touching = e.activeCount();
  return out;
}
}  // namespace

TEST_CASE("blocks colliding head-on keep momentum and never interpenetrate by 1 % of h") {
  // Penalty 10 E: contact pressure rho c_p v ~ 50 MPa presses faces by about 1e-4 h.
  const Collision c = collide(0.5);
  MESSAGE("steps " << c.steps << ", searches " << c.searches << ", momentum error " << c.momentum_error
                   << ", penetration/h " << c.penetration / c.h << ", energy error " << c.energy_error << ", v "
                   << c.v_left << " " << c.v_right);
  CHECK(c.momentum_error < 1e-9);
  CHECK(c.penetration > 0.0);  // they did meet
  CHECK(c.penetration < 0.01 * c.h);
  CHECK(c.still_touching == 0);
  CHECK(c.v_left < c.v_right);  // bounced: now moving apart
  // Kinetic energy from the mean of half-step velocities: a few 1e-3 near impact.
  CHECK(c.energy_error < 1.5e-2);
}

TEST_CASE("the buffer changes how often candidates are searched, not the result") {
  const Collision every_step = collide(0.0);
  const Collision buffered = collide(0.5);
  CHECK(every_step.searches == every_step.steps);  // with no buffer, any motion forces a search
  CHECK(buffered.searches * 10 < buffered.steps);
  CHECK(every_step.ux == buffered.ux);  // bit for bit
  CHECK(every_step.uy == buffered.uy);
}

TEST_CASE("a fully fragmented pack shaken at random keeps its energy at half the stable step") {
  // 200 triangles, every crack element broken, each triangle given its own random velocity:
  // every vertex is the end of up to 14 faces of other triangles, the worst case of the step.
  Model m;
  addFdemBlock(m, 0.0, 0.0, 0.05, 0.05, 10, 10);
  const Elastic rock{30e9, 0.25, 2700.0, 0.0};
  lumpMass(m, rock);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> v(-1.0, 1.0);
  for (Index t = 0; t < m.triangles.size(); ++t) {
    const double vx = v(rng), vy = v(rng);
    for (Index i : m.triangles.nodes[t]) m.nodes.vx[i] = vx, m.nodes.vy[i] = vy;
  }
  Settings s;
  s.normal_penalty = 10.0 * rock.E;
  Engine e(s);  // frictionless: nothing dissipates
  e.setup(m, {});
  std::vector<Index> all(static_cast<std::size_t>(m.cracks.size()));
  for (Index c = 0; c < m.cracks.size(); ++c) all[c] = c;
  e.addBroken(m, all);
  Index critical = crackle::kNone;
  m.dt = 0.5 * std::min(elasticTimeStep(m, rock), e.stableTimeStep(m, critical));
  const double e0 = kineticEnergy(m);
  double worst = 0.0;
  Index most_active = 0;
  for (int step = 0; step < 10000; ++step) {
    clearForces(m);
    addElasticForces(m, rock);
    e.addForces(m);
    const std::vector<double> vx0 = m.nodes.vx, vy0 = m.nodes.vy;
    const double u = strainEnergy(m, rock), w = e.work();
    integrate(m, m.dt, {});
    double k = 0.0;
    for (Index i = 0; i < m.nodes.size(); ++i) {
      const double vx = 0.5 * (vx0[i] + m.nodes.vx[i]), vy = 0.5 * (vy0[i] + m.nodes.vy[i]);
      k += 0.5 * m.nodes.mass[i] * (vx * vx + vy * vy);
    }
    e.accumulateWork(m);
    worst = std::max(worst, std::abs(k + u - w - e0) / e0);  // -w: the penalty energy stored
    most_active = std::max(most_active, e.activeCount());
  }
  MESSAGE("energy error " << worst << ", most pairs in contact " << most_active);
  CHECK(most_active > 1000);
  CHECK(worst < 0.03);  // the half-step kinetic estimate; an unstable step gives 1e6
}
