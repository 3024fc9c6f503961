#include "crackle/model.hpp"

namespace crackle {

void Nodes::resize(Index n) {
  for (auto* v : {&X, &Y, &ux, &uy, &vx, &vy, &fx, &fy, &mass}) v->assign(n, 0.0);
  vertex.assign(n, kNone);
}

void Triangles::resize(Index n) {
  nodes.resize(n);
  inv_ref.resize(n);
  for (auto* v : {&area0, &h, &s0xx, &s0yy, &s0xy}) v->assign(n, 0.0);
  material.assign(n, 0);
  region.assign(n, 0);
}

void CrackElements::resize(Index n) {
  nodes.resize(n);
  tri_a.assign(n, kNone);
  tri_b.assign(n, kNone);
  vertex.resize(n);
  for (auto* v : {&length0, &h, &aperture0, &damage_I, &damage_II, &damage}) v->assign(n, 0.0);
  law.assign(n, 0);
  interface.assign(n, Interface::IntactRock);
  group.assign(n, kNone);
  broken.assign(n, 0);
  mode.assign(n, FailureMode::None);
  t_break.assign(n, -1.0);
}

const char* toString(Interface i) {
  switch (i) {
    case Interface::IntactRock: return "intact_rock";
    case Interface::Bedding: return "bedding";
    case Interface::PreExisting: return "pre_existing";
  }
  return "?";
}

const char* toString(FailureMode m) {
  switch (m) {
    case FailureMode::None: return "none";
    case FailureMode::ModeI: return "I";
    case FailureMode::ModeII: return "II";
    case FailureMode::Mixed: return "I-II";
  }
  return "?";
}

static Index indexOf(const std::vector<std::string>& names, const std::string& name) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<Index>(i);
  return kNone;
}
Index Model::boundaryGroup(const std::string& name) const { return indexOf(boundary_names, name); }
Index Model::region(const std::string& name) const { return indexOf(region_names, name); }

}  // namespace crackle
