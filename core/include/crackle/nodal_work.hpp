#pragma once
// The work a process's nodal forces and velocity constraints do on the model, measured by the
// rule the time loop integrates with, for the energy balance (Process::externalWork()). Between
// steps its only state is the work so far.
#include <array>
#include <vector>

#include "crackle/model.hpp"

namespace crackle {

class NodalWork {
 public:
  // In addForces: the force (fx, fy) this process puts on node n in this step. The step's work
  // is f(n) . (u(n+1) - u(n-1)) / 2 = f(n) . (v(n-1/2) + v(n+1/2)) dt / 2: the half with the
  // velocity the node has now is added here, the other half in close().
  void force(const Model& m, Index n, double fx, double fy) {
    if (!m.owns(n)) return;  // a ghost's force counts on its owner
    open_ += fx * m.nodes.vx[n] + fy * m.nodes.vy[n];
    forces_.push_back({n, fx, fy});
  }
  // In afterStep, once per step: the half with the updated velocities (the list keeps its
  // capacity: no allocation after the first step).
  void close(const Model& m) {
    double s = open_;
    for (const Force& f : forces_) s += f.fx * m.nodes.vx[f.node] + f.fy * m.nodes.vy[f.node];
    work_ += 0.5 * m.dt * s;
    open_ = 0.0;
    forces_.clear();
  }
  // For a process that sets velocities: in addForces, which runs before the velocity update,
  // the velocities v(n-1/2) of its nodes (kept in a list of their size: no allocation after the
  // first step).
  void before(const Model& m, const std::vector<Index>& nodes) {
    old_.resize(nodes.size());
    for (size_t k = 0; k < nodes.size(); ++k) old_[k] = {m.nodes.vx[nodes[k]], m.nodes.vy[nodes[k]]};
  }
  // In constrain: the process has set the velocity of node n (its k-th) from (vx0, vy0), what
  // the update gave. That is an impulse J = m (v - v0), a force J / dt, whose work by the loop's
  // rule is J . (v(n-1/2) + v) / 2: a fixed node does none, a driven one its reaction's, a
  // dashpot the loss.
  void constraint(const Model& m, size_t k, Index n, double vx0, double vy0) {
    if (!m.owns(n)) return;
    const double vx = m.nodes.vx[n], vy = m.nodes.vy[n], mass = m.nodes.mass[n];
    work_ += 0.5 * mass * ((vx - vx0) * (old_[k][0] + vx) + (vy - vy0) * (old_[k][1] + vy));
  }
  double work() const { return work_; }
  // For a restart: the work so far is the process's state.
  void setWork(double w) { work_ = w; }

 private:
  struct Force {
    Index node;
    double fx, fy;
  };
  double work_ = 0.0, open_ = 0.0;
  std::vector<Force> forces_;
  std::vector<std::array<double, 2>> old_;
};

}  // namespace crackle
