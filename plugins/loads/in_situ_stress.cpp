#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "loads.hpp"

namespace crackle::loads {

std::string InSituStress::doc() {
  return "In-situ stress sigma_0 in every triangle (compression negative) with matching boundary "
         "tractions sigma_0 n, so that the initial state is in equilibrium; uniform, or varying linearly "
         "(gradient_xx, gradient_yy, gradient_xy) in a way that needs no body force.";
}

ParamSpec InSituStress::validParams() {
  ParamSpec s(doc());
  s.real("xx", 0, "Pa", "sigma_xx (compression negative)");
  s.real("yy", 0, "Pa", "sigma_yy (compression negative)");
  s.real("xy", 0, "Pa", "sigma_xy");
  s.realList("gradient_xx", {0.0, 0.0}, "Pa/m",
             "d sigma_xx / dx and d sigma_xx / dy: sigma_0 varies linearly from `origin`; in equilibrium without a "
             "body force only if d sigma_xx/dx + d sigma_xy/dy = 0 and d sigma_xy/dx + d sigma_yy/dy = 0 (checked)")
      .size(2);
  s.realList("gradient_yy", {0.0, 0.0}, "Pa/m", "d sigma_yy / dx and d sigma_yy / dy").size(2);
  s.realList("gradient_xy", {0.0, 0.0}, "Pa/m", "d sigma_xy / dx and d sigma_xy / dy").size(2);
  s.realList("origin", {0.0, 0.0}, "m", "where sigma_0 is `xx`, `yy`, `xy` when it varies").size(2);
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
    : p_(p), sxx_(p.real("xx")), syy_(p.real("yy")), sxy_(p.real("xy")), excavation_time_(p.real("excavation_time")) {
  const auto &gxx = p.realList("gradient_xx"), &gyy = p.realList("gradient_yy"), &gxy = p.realList("gradient_xy");
  grad_ = {gxx[0], gxx[1], gyy[0], gyy[1], gxy[0], gxy[1]};
  origin_ = {p.realList("origin")[0], p.realList("origin")[1]};
  varies_ = std::any_of(grad_.begin(), grad_.end(), [](double g) { return g != 0.0; });
  // A linear stress is in equilibrium without a body force only when its divergence vanishes.
  double scale = 0.0;
  for (double g : grad_) scale = std::max(scale, std::abs(g));
  const double div_x = gxx[0] + gxy[1], div_y = gxy[0] + gyy[1];
  if (varies_ && (std::abs(div_x) > 1e-12 * scale || std::abs(div_y) > 1e-12 * scale)) {
    char text[400];
    std::snprintf(text, sizeof text,
                  "in_situ_stress: this stress is not in equilibrium without a body force: d sigma_xx/dx + d "
                  "sigma_xy/dy = %g Pa/m and d sigma_xy/dx + d sigma_yy/dy = %g Pa/m, both must be 0 (a sigma_xx "
                  "growing along x needs a sigma_xy falling along y: gradient_xx: [g, 0], gradient_xy: [0, -g])",
                  div_x, div_y);
    throw InputError(p.place("gradient_xx"), text);
  }
}

std::array<double, 3> InSituStress::stressAt(double x, double y) const {
  const double dx = x - origin_[0], dy = y - origin_[1];
  return {sxx_ + grad_[0] * dx + grad_[1] * dy, syy_ + grad_[2] * dx + grad_[3] * dy,
          sxy_ + grad_[4] * dx + grad_[5] * dy};
}

namespace {
// sigma_0 n on each edge, half to each end node (reference configuration), into per-node sums.
// A stress varying linearly (`varying`) gives each end its consistent share of the linear
// traction, L (2 t_a + t_b) / 6 at a, so that the discrete initial state is in equilibrium.
void edgeTractions(const Model& m, const std::vector<Index>& edges, const std::vector<char>& use, double sxx,
                   double syy, double sxy, std::vector<Index>& nodes, std::vector<double>& fx, std::vector<double>& fy,
                   const InSituStress* varying) {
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
    auto slot = [&](Index n) {
      return static_cast<size_t>(std::lower_bound(nodes.begin(), nodes.end(), n) - nodes.begin());
    };
    if (varying) {
      const auto sa = varying->stressAt(m.nodes.X[a], m.nodes.Y[a]);
      const auto sb = varying->stressAt(m.nodes.X[b], m.nodes.Y[b]);
      const double tax = sa[0] * nLx + sa[2] * nLy, tay = sa[2] * nLx + sa[1] * nLy;
      const double tbx = sb[0] * nLx + sb[2] * nLy, tby = sb[2] * nLx + sb[1] * nLy;
      fx[slot(a)] += (2.0 * tax + tbx) / 6.0;
      fy[slot(a)] += (2.0 * tay + tby) / 6.0;
      fx[slot(b)] += (tax + 2.0 * tbx) / 6.0;
      fy[slot(b)] += (tay + 2.0 * tby) / 6.0;
      continue;
    }
    const double tx = 0.5 * (sxx * nLx + sxy * nLy), ty = 0.5 * (sxy * nLx + syy * nLy);
    for (Index n : {a, b}) {
      const size_t k = slot(n);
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
      if (varies_) {  // at the centroid: a constant-strain triangle's exact mean of a linear field
        const auto& v = T.nodes[t];
        const auto s0 = stressAt((m.nodes.X[v[0]] + m.nodes.X[v[1]] + m.nodes.X[v[2]]) / 3.0,
                                 (m.nodes.Y[v[0]] + m.nodes.Y[v[1]] + m.nodes.Y[v[2]]) / 3.0);
        T.s0xx[t] = s0[0];
        T.s0yy[t] = s0[1];
        T.s0xy[t] = s0[2];
      }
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
  const InSituStress* varying = varies_ ? this : nullptr;
  edgeTractions(m, kept, use, sxx_, syy_, sxy_, nodes_, fx_, fy_, varying);
  edgeTractions(m, dug.edges, use, sxx_, syy_, sxy_, dug_nodes_, dug_fx_, dug_fy_, varying);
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
