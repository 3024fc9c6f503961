#include "loads.hpp"

namespace crackle::loads {

std::string PrescribedVelocity::doc() {
  return "Prescribes the velocity (vx and/or vy, times a history) of the nodes of boundary groups.";
}

ParamSpec PrescribedVelocity::validParams() {
  ParamSpec s(doc());
  s.stringList("boundary", {}, "boundary groups to drive");
  s.realOptional("vx", "m/s", "x velocity (left out: x is free)");
  s.realOptional("vy", "m/s", "y velocity (left out: y is free)");
  s.block("history", TimeHistory::spec(), "amplitude against time (default: constant)", true);
  return s;
}

PrescribedVelocity::PrescribedVelocity(const Params& p)
    : p_(p),
      has_x_(p.has("vx")),
      has_y_(p.has("vy")),
      vx_(has_x_ ? p.real("vx") : 0.0),
      vy_(has_y_ ? p.real("vy") : 0.0),
      history_(p.block("history")) {
  if (p.stringList("boundary").empty())
    throw InputError(p.where(), "'prescribed_velocity' needs at least one 'boundary' group");
  if (!has_x_ && !has_y_) throw InputError(p.where(), "'prescribed_velocity' needs 'vx', 'vy' or both");
}

bool PrescribedVelocity::setup(Model& m, RunContext&) {
  nodes_ = boundarySet(m, p_).nodes;
  return true;
}

void PrescribedVelocity::constrain(Model& m) {
  // Velocities live at half steps: this is v(t + dt/2), and time has not advanced yet.
  const double a = history_(m.time + 0.5 * m.dt);
  double* vx = m.nodes.vx.data();
  double* vy = m.nodes.vy.data();
  for (size_t k = 0; k < nodes_.size(); ++k) {
    const Index n = nodes_[k];
    const double vx0 = vx[n], vy0 = vy[n];
    if (has_x_) vx[n] = a * vx_;
    if (has_y_) vy[n] = a * vy_;
    work_.constraint(m, k, n, vx0, vy0);
  }
}

}  // namespace crackle::loads
