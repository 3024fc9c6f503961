#include "loads.hpp"

namespace crackle::loads {

std::string FixedBoundary::doc() { return "Fixes the x and/or y displacement of the nodes of boundary groups."; }

ParamSpec FixedBoundary::validParams() {
  ParamSpec s(doc());
  s.stringList("boundary", {}, "boundary groups to fix");
  s.boolean("x", true, "fix the x displacement");
  s.boolean("y", true, "fix the y displacement");
  return s;
}

FixedBoundary::FixedBoundary(const Params& p) : p_(p), x_(p.boolean("x")), y_(p.boolean("y")) {
  if (p.stringList("boundary").empty()) throw InputError(p.where(), "'fixed' needs at least one 'boundary' group");
}

bool FixedBoundary::setup(Model& m, RunContext&) {
  nodes_ = boundarySet(m, p_).nodes;
  return x_ || y_;
}

void FixedBoundary::constrain(Model& m) {
  double* vx = m.nodes.vx.data();
  double* vy = m.nodes.vy.data();
  for (size_t k = 0; k < nodes_.size(); ++k) {
    const Index n = nodes_[k];
    const double vx0 = vx[n], vy0 = vy[n];
    if (x_) vx[n] = 0.0;
    if (y_) vy[n] = 0.0;
    work_.constraint(m, k, n, vx0, vy0);
  }
}

}  // namespace crackle::loads
