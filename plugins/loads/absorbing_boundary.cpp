#include <algorithm>
#include <cmath>

#include "crackle/bulk_law.hpp"
#include "loads.hpp"

namespace crackle::loads {

std::string AbsorbingBoundary::doc() {
  return "Lysmer-Kuhlemeyer absorbing boundary: dashpot tractions -rho c_p v_n n - rho c_s v_t t, so that "
         "waves leave the model.";
}

ParamSpec AbsorbingBoundary::validParams() {
  ParamSpec s(doc());
  s.stringList("boundary", {"outer"}, "boundary groups that absorb");
  return s;
}

AbsorbingBoundary::AbsorbingBoundary(const Params& p) : p_(p) {}

bool AbsorbingBoundary::setup(Model& m, RunContext&) {
  const BoundarySet set = boundarySet(m, p_);
  nodes_ = set.nodes;
  cxx_.assign(nodes_.size(), 0.0);
  cxy_.assign(nodes_.size(), 0.0);
  cyy_.assign(nodes_.size(), 0.0);
  for (Index e : set.edges) {
    const auto [a, b] = m.boundary.nodes[e];
    const BulkLaw& law = *m.materials[m.triangles.material[m.boundary.tri[e]]].law;
    const double dx = m.nodes.X[b] - m.nodes.X[a], dy = m.nodes.Y[b] - m.nodes.Y[a];
    const double L = std::hypot(dx, dy);
    const double nx = dy / L, ny = -dx / L, tx = dx / L, ty = dy / L;
    const double kp = law.density() * law.pWaveSpeed() * 0.5 * L;
    const double ks = law.density() * law.sWaveSpeed() * 0.5 * L;
    for (Index n : {a, b}) {
      const size_t k = static_cast<size_t>(std::lower_bound(nodes_.begin(), nodes_.end(), n) - nodes_.begin());
      cxx_[k] += kp * nx * nx + ks * tx * tx;
      cxy_[k] += kp * nx * ny + ks * tx * ty;
      cyy_[k] += kp * ny * ny + ks * ty * ty;
    }
  }
  return !nodes_.empty();
}

// The dashpot is applied implicitly on the new velocity, (m + dt C) v = m v*, so that it stays
// stable whatever the ratio of dashpot to nodal mass (an explicit dashpot limits the step).
void AbsorbingBoundary::constrain(Model& m) {
  double* vx = m.nodes.vx.data();
  double* vy = m.nodes.vy.data();
  const double* mass = m.nodes.mass.data();
  for (size_t k = 0; k < nodes_.size(); ++k) {
    const Index n = nodes_[k];
    const double s = m.dt / mass[n];
    const double a = 1 + s * cxx_[k], b = s * cxy_[k], d = 1 + s * cyy_[k];
    const double det = a * d - b * b;
    const double x = vx[n], y = vy[n];
    vx[n] = (d * x - b * y) / det;
    vy[n] = (a * y - b * x) / det;
    work_.constraint(m, k, n, x, y);
  }
}

}  // namespace crackle::loads
