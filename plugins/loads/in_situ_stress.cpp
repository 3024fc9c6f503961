#include <algorithm>
#include <cmath>

#include "loads.hpp"

namespace crackle::loads {

std::string InSituStress::doc() {
  return "In-situ stress sigma_0 in every triangle (compression negative) with matching boundary "
         "tractions sigma_0 n, so that the initial state is in equilibrium.";
}

ParamSpec InSituStress::validParams() {
  ParamSpec s(doc());
  s.real("xx", 0, "Pa", "sigma_xx (compression negative)");
  s.real("yy", 0, "Pa", "sigma_yy (compression negative)");
  s.real("xy", 0, "Pa", "sigma_xy");
  s.stringList("materials", {}, "materials that carry the stress (empty: all)");
  s.stringList("boundary", {"boundary"}, "boundary groups that carry the matching traction (default: every free edge)");
  return s;
}

InSituStress::InSituStress(const Params& p) : p_(p), sxx_(p.real("xx")), syy_(p.real("yy")), sxy_(p.real("xy")) {}

bool InSituStress::setup(Model& m, RunContext&) {
  const std::vector<char> use = materialSet(m, p_);
  Triangles& T = m.triangles;
  for (Index t = 0; t < T.size(); ++t)
    if (use[T.material[t]]) {
      T.s0xx[t] = sxx_;
      T.s0yy[t] = syy_;
      T.s0xy[t] = sxy_;
    }
  // Traction sigma_0 n on each edge, half to each end node (reference configuration).
  const BoundarySet set = boundarySet(m, p_);
  nodes_ = set.nodes;
  fx_.assign(nodes_.size(), 0.0);
  fy_.assign(nodes_.size(), 0.0);
  for (Index e : set.edges) {
    if (!use[T.material[m.boundary.tri[e]]]) continue;
    const auto [a, b] = m.boundary.nodes[e];
    const double dx = m.nodes.X[b] - m.nodes.X[a], dy = m.nodes.Y[b] - m.nodes.Y[a];
    // Outward normal times length: (dy, -dx) for a counter-clockwise boundary.
    const double nLx = dy, nLy = -dx;
    const double tx = 0.5 * (sxx_ * nLx + sxy_ * nLy), ty = 0.5 * (sxy_ * nLx + syy_ * nLy);
    for (Index n : {a, b}) {
      const size_t k = static_cast<size_t>(std::lower_bound(nodes_.begin(), nodes_.end(), n) - nodes_.begin());
      fx_[k] += tx;
      fy_[k] += ty;
    }
  }
  return true;
}

void InSituStress::addForces(Model& m) {
  double* fx = m.nodes.fx.data();
  double* fy = m.nodes.fy.data();
  for (size_t k = 0; k < nodes_.size(); ++k) {
    fx[nodes_[k]] += fx_[k];
    fy[nodes_[k]] += fy_[k];
  }
}

}  // namespace crackle::loads
