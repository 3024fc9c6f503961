#include <algorithm>
#include <limits>
#include <string>

#include "crackle/communicator.hpp"
#include "loads.hpp"

namespace crackle::loads {

std::string InitialVelocity::doc() {
  return "Sets the velocity of a part of the model at the start: the nodes of the triangles "
         "(of the listed materials) whose centroid lies in the box. Nothing runs in the loop.";
}

ParamSpec InitialVelocity::validParams() {
  ParamSpec s(doc());
  s.real("vx", 0.0, "m/s", "x velocity");
  s.real("vy", 0.0, "m/s", "y velocity");
  s.stringList("materials", {}, "materials whose triangles move (default: all)");
  s.realList("min", {}, "m", "lower-left corner [x, y] of the box (default: no bound)");
  s.realList("max", {}, "m", "upper-right corner [x, y] of the box (default: no bound)");
  return s;
}

InitialVelocity::InitialVelocity(const Params& p) : p_(p), vx_(p.real("vx")), vy_(p.real("vy")) {
  for (const char* key : {"min", "max"})
    if (!p.realList(key).empty() && p.realList(key).size() != 2)
      throw InputError(p.place(key), std::string("initial_velocity: '") + key + "' is a point [x, y]");
}

bool InitialVelocity::setup(Model& m, RunContext& ctx) {
  const std::vector<char> use = materialSet(m, p_);
  constexpr double kFar = std::numeric_limits<double>::max();
  const auto bound = [&](const char* key, int k, double none) {
    return p_.realList(key).empty() ? none : p_.realList(key)[static_cast<size_t>(k)];
  };
  const double lo[2] = {bound("min", 0, -kFar), bound("min", 1, -kFar)};
  const double hi[2] = {bound("max", 0, kFar), bound("max", 1, kFar)};
  const Triangles& T = m.triangles;
  long moved = 0;
  for (Index t = 0; t < T.size(); ++t) {
    if (!use[T.material[t]]) continue;
    double cx = 0, cy = 0;
    for (Index n : T.nodes[t]) {
      cx += m.nodes.X[n] / 3.0;
      cy += m.nodes.Y[n] / 3.0;
    }
    if (cx < lo[0] || cx > hi[0] || cy < lo[1] || cy > hi[1]) continue;
    for (Index n : T.nodes[t]) {
      m.nodes.vx[n] = vx_;
      m.nodes.vy[n] = vy_;
    }
    ++moved;
  }
  if (ctx.comm) ctx.comm->sum(&moved, 1);  // the box may hold none of this rank's part
  if (moved == 0) throw InputError(p_.where(), "initial_velocity: no triangle has its centroid in the box");
  return false;  // done: nothing to do in the time loop
}

}  // namespace crackle::loads
