#include <algorithm>
#include <cmath>
#include <numbers>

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
  s.stringList("excavated", {},
               "boundary groups (holes, e.g. a borehole) excavated at the start: their traction sigma_0 n falls "
               "smoothly to zero over `excavation_time`, so that the rock around them comes to the equilibrium of "
               "a drilled hole (the Kirsch concentration) without a shock");
  s.real("excavation_time", 0.0, "s",
         "time over which the excavated groups' traction falls to zero (a half-cosine); 0: at once")
      .atLeast(0.0);
  return s;
}

InSituStress::InSituStress(const Params& p)
    : p_(p), sxx_(p.real("xx")), syy_(p.real("yy")), sxy_(p.real("xy")), excavation_time_(p.real("excavation_time")) {}

namespace {
// sigma_0 n on each edge, half to each end node (reference configuration), into per-node sums.
void edgeTractions(const Model& m, const std::vector<Index>& edges, const std::vector<char>& use, double sxx,
                   double syy, double sxy, std::vector<Index>& nodes, std::vector<double>& fx,
                   std::vector<double>& fy) {
  for (Index e : edges)
    for (Index n : m.boundary.nodes[e]) nodes.push_back(n);
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  fx.assign(nodes.size(), 0.0);
  fy.assign(nodes.size(), 0.0);
  for (Index e : edges) {
    if (!use[m.triangles.material[m.boundary.tri[e]]]) continue;
    const auto [a, b] = m.boundary.nodes[e];
    const double dx = m.nodes.X[b] - m.nodes.X[a], dy = m.nodes.Y[b] - m.nodes.Y[a];
    // Outward normal times length: (dy, -dx) for a counter-clockwise boundary.
    const double nLx = dy, nLy = -dx;
    const double tx = 0.5 * (sxx * nLx + sxy * nLy), ty = 0.5 * (sxy * nLx + syy * nLy);
    for (Index n : {a, b}) {
      const size_t k = static_cast<size_t>(std::lower_bound(nodes.begin(), nodes.end(), n) - nodes.begin());
      fx[k] += tx;
      fy[k] += ty;
    }
  }
}
}  // namespace

bool InSituStress::setup(Model& m, RunContext&) {
  const std::vector<char> use = materialSet(m, p_);
  Triangles& T = m.triangles;
  for (Index t = 0; t < T.size(); ++t)
    if (use[T.material[t]]) {
      T.s0xx[t] = sxx_;
      T.s0yy[t] = syy_;
      T.s0xy[t] = sxy_;
    }
  // The excavated groups' edges leave the permanent set and get a traction of their own.
  const BoundarySet all = boundarySet(m, p_);
  const BoundarySet dug = boundarySet(m, p_, "excavated");
  std::vector<std::array<Index, 2>> dug_pairs;
  for (Index e : dug.edges) dug_pairs.push_back(m.boundary.nodes[e]);
  std::sort(dug_pairs.begin(), dug_pairs.end());
  std::vector<Index> kept;
  for (Index e : all.edges)
    if (!std::binary_search(dug_pairs.begin(), dug_pairs.end(), m.boundary.nodes[e])) kept.push_back(e);
  edgeTractions(m, kept, use, sxx_, syy_, sxy_, nodes_, fx_, fy_);
  edgeTractions(m, dug.edges, use, sxx_, syy_, sxy_, dug_nodes_, dug_fx_, dug_fy_);
  return true;
}

void InSituStress::addForces(Model& m) {
  double* fx = m.nodes.fx.data();
  double* fy = m.nodes.fy.data();
  for (size_t k = 0; k < nodes_.size(); ++k) {
    fx[nodes_[k]] += fx_[k];
    fy[nodes_[k]] += fy_[k];
    work_.force(m, nodes_[k], fx_[k], fy_[k]);
  }
  if (dug_nodes_.empty() || m.time >= excavation_time_) return;
  const double left = 0.5 * (1.0 + std::cos(std::numbers::pi * m.time / excavation_time_));
  for (size_t k = 0; k < dug_nodes_.size(); ++k) {
    fx[dug_nodes_[k]] += left * dug_fx_[k];
    fy[dug_nodes_[k]] += left * dug_fy_[k];
    work_.force(m, dug_nodes_[k], left * dug_fx_[k], left * dug_fy_[k]);
  }
}

}  // namespace crackle::loads
