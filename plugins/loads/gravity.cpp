#include "gravity.hpp"

#include <string>

#include "boundary_set.hpp"
#include "crackle/bulk_law.hpp"
#include "crackle/state.hpp"

namespace crackle::loads {

std::string Gravity::doc() {
  return "Uniform body force f = m g on the lumped mass of every node (or of the listed materials' "
         "triangles): gravity, or any constant acceleration field.";
}

ParamSpec Gravity::validParams() {
  ParamSpec s(doc());
  // 1e5 m/s^2 (about 10^4 g) is beyond any geotechnical centrifuge: a larger value is a typo.
  s.realList("g", {0.0, -9.81}, "m/s^2", "acceleration [gx, gy]").size(2).atLeast(-1e5).atMost(1e5);
  s.stringList("materials", {}, "materials whose mass is pulled (default: all)");
  return s;
}

Gravity::Gravity(const Params& p) : p_(p), gx_(p.realList("g")[0]), gy_(p.realList("g")[1]) {}

bool Gravity::setup(Model& m, RunContext&) {
  const std::vector<char> use = materialSet(m, p_);
  // The same lumping as the kernel's masses (a third of each triangle's mass to each of its
  // nodes), over the listed materials only: where materials meet at a shared node, each pulls
  // on its own share.
  std::vector<double> pulled(static_cast<size_t>(m.nodes.size()), 0.0);
  const Triangles& T = m.triangles;
  for (Index t = 0; t < T.size(); ++t) {
    if (!use[T.material[t]]) continue;
    const double share = m.materials[T.material[t]].law->density() * T.area0[t] / 3.0;
    for (Index n : T.nodes[t]) pulled[n] += share;
  }
  for (Index n = 0; n < m.nodes.size(); ++n)
    if (pulled[n] > 0) {
      nodes_.push_back(n);
      mass_.push_back(pulled[n]);
    }
  return (gx_ != 0 || gy_ != 0) && !nodes_.empty();
}

double Gravity::power(const Model& m) const {
  double s = 0.0;
  for (size_t k = 0; k < nodes_.size(); ++k)
    if (m.owns(nodes_[k]))  // a ghost's power counts on its owner
      s += mass_[k] * (gx_ * m.nodes.vx[nodes_[k]] + gy_ * m.nodes.vy[nodes_[k]]);
  return s;
}

void Gravity::addForces(Model& m) {
  double* fx = m.nodes.fx.data();
  double* fy = m.nodes.fy.data();
  for (size_t k = 0; k < nodes_.size(); ++k) {
    fx[nodes_[k]] += mass_[k] * gx_;
    fy[nodes_[k]] += mass_[k] * gy_;
  }
  // The step's work f . (u(n+1) - u(n-1)) / 2 = f . (v(n-1/2) + v(n+1/2)) dt / 2, the rule the
  // loop integrates with: the half with v(n-1/2) now, the other in afterStep. The force is
  // constant, so no per-step list of forces is kept.
  open_ = power(m);
}

void Gravity::afterStep(Model& m, RunContext&) {
  work_ += 0.5 * m.dt * (open_ + power(m));
  open_ = 0.0;
}

template <class Self, class Visit>
void Gravity::stateFields(Self& self, Visit&& visit) {
  visit("work", self.work_);
  visit("open_work", self.open_);
}

void Gravity::saveState(StateWriter& w) const { stateFields(*this, SaveFields{w}); }
void Gravity::loadState(StateReader& r) { stateFields(*this, LoadFields{r}); }

}  // namespace crackle::loads
