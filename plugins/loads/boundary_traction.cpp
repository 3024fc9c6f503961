#include <cmath>

#include "loads.hpp"

namespace crackle::loads {

std::string BoundaryTraction::doc() {
  return "Pressure normal to the current boundary (positive pushes into the solid) and/or a traction "
         "vector, times a history, on boundary groups.";
}

ParamSpec BoundaryTraction::validParams() {
  ParamSpec s(doc());
  s.stringList("boundary", {}, "boundary groups loaded");
  s.real("pressure", 0, "Pa", "normal pressure on the current edge (positive: compressive, into the solid)");
  s.real("tx", 0, "Pa", "x traction");
  s.real("ty", 0, "Pa", "y traction");
  s.block("history", TimeHistory::spec(), "amplitude against time (default: constant)", true);
  return s;
}

BoundaryTraction::BoundaryTraction(const Params& p)
    : p_(p), pressure_(p.real("pressure")), tx_(p.real("tx")), ty_(p.real("ty")), history_(p.block("history")) {
  if (p.stringList("boundary").empty()) throw InputError(p.where(), "'boundary_traction' needs a 'boundary' group");
}

bool BoundaryTraction::setup(Model& m, RunContext&) {
  for (Index e : boundarySet(m, p_).edges) edges_.push_back(m.boundary.nodes[e]);
  return pressure_ != 0 || tx_ != 0 || ty_ != 0;
}

void BoundaryTraction::addForces(Model& m) {
  const double a = history_(m.time);
  if (a == 0) return;
  const Nodes& N = m.nodes;
  double* fx = m.nodes.fx.data();
  double* fy = m.nodes.fy.data();
  const double p = a * pressure_, tx = a * tx_, ty = a * ty_;
  for (const auto& [i, j] : edges_) {
    const double dx = N.x(j) - N.x(i), dy = N.y(j) - N.y(i);
    const double L = std::hypot(dx, dy);
    // Outward normal times length is (dy, -dx); pressure pushes along -n.
    const double gx = 0.5 * (-p * dy + tx * L), gy = 0.5 * (p * dx + ty * L);
    fx[i] += gx;
    fy[i] += gy;
    fx[j] += gx;
    fy[j] += gy;
    work_.force(m, i, gx, gy);
    work_.force(m, j, gx, gy);
  }
}

}  // namespace crackle::loads
