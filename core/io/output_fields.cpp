// The kernel's standard output fields, computed from the Model's arrays at output time.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "crackle/bulk_law.hpp"
#include "crackle/crack_geometry.hpp"
#include "crackle/output.hpp"

namespace crackle {
namespace {

void addIfAbsent(Model& model, FieldSource field) {
  for (const FieldSource& f : model.fields)
    if (f.name == field.name) return;
  model.fields.push_back(std::move(field));
}

// Interleaves two node arrays as (a, b) pairs.
FieldSource nodeVector(const Model& model, const char* name, const std::vector<double> Nodes::*a,
                       const std::vector<double> Nodes::*b) {
  const Model* m = &model;
  return {FieldSource::On::Node, name, 2, [m, a, b](std::vector<double>& out) {
            const auto &va = m->nodes.*a, &vb = m->nodes.*b;
            for (std::size_t i = 0; i < va.size(); ++i) {
              out[2 * i] = va[i];
              out[2 * i + 1] = vb[i];
            }
          }};
}

// In-plane principal stress: centre +/- radius of Mohr's circle (tension positive).
FieldSource principal(const Model& model, const char* name, double sign) {
  const Model* m = &model;
  return {FieldSource::On::Triangle, name, 1, [m, sign](std::vector<double>& out) {
            std::vector<double> s;
            triangleStress(*m, s);
            for (std::size_t i = 0; i < out.size(); ++i) {
              const double* v = s.data() + 4 * i;
              const double centre = 0.5 * (v[0] + v[1]);
              const double radius = std::hypot(0.5 * (v[0] - v[1]), v[2]);
              out[i] = centre + sign * radius;
            }
          }};
}

template <class T>
double asDouble(T v) {
  if constexpr (std::is_enum_v<T>) return static_cast<double>(static_cast<std::underlying_type_t<T>>(v));
  else return static_cast<double>(v);
}

template <class T>
FieldSource crackScalar(const Model& model, const char* name, const std::vector<T> CrackElements::*array,
                        bool constant = false) {
  const Model* m = &model;
  FieldSource f{FieldSource::On::Crack, name, 1, [m, array](std::vector<double>& out) {
                  const auto& values = m->cracks.*array;
                  for (std::size_t i = 0; i < values.size(); ++i) out[i] = asDouble(values[i]);
                }};
  f.constant = constant;
  f.integer = !std::is_floating_point_v<T>;
  return f;
}

// Material and region never change during a run: written once, as integers.
template <class T>
FieldSource triangleIndex(const Model& model, const char* name, const std::vector<T> Triangles::*array) {
  const Model* m = &model;
  FieldSource f{FieldSource::On::Triangle, name, 1, [m, array](std::vector<double>& out) {
                  const auto& values = m->triangles.*array;
                  for (std::size_t i = 0; i < values.size(); ++i) out[i] = asDouble(values[i]);
                }};
  f.constant = f.integer = true;
  return f;
}

}  // namespace

// The sources keep a pointer to `model`: it must stay where it is while they are used.
void addStandardFields(Model& model) {
  addIfAbsent(model, nodeVector(model, "displacement", &Nodes::ux, &Nodes::uy));
  addIfAbsent(model, nodeVector(model, "velocity", &Nodes::vx, &Nodes::vy));
  const Model* m = &model;
  // Measured now from the node state (the force loop keeps no stress).
  FieldSource stress{FieldSource::On::Triangle, "stress", 4, [m](std::vector<double>& out) {
                       std::vector<double> s;
                       triangleStress(*m, s);
                       std::copy(s.begin(), s.end(), out.begin());
                     }};
  stress.component_names = {"xx", "yy", "xy", "zz"};
  addIfAbsent(model, std::move(stress));
  addIfAbsent(model, principal(model, "sigma_1", +1.0));
  addIfAbsent(model, principal(model, "sigma_3", -1.0));
  addIfAbsent(model, triangleIndex(model, "material", &Triangles::material));
  addIfAbsent(model, triangleIndex(model, "region", &Triangles::region));
  if (model.cracks.size() == 0) return;
  addIfAbsent(model, crackScalar(model, "damage", &CrackElements::damage));
  addIfAbsent(model, crackScalar(model, "damage_I", &CrackElements::damage_I));
  addIfAbsent(model, crackScalar(model, "damage_II", &CrackElements::damage_II));
  addIfAbsent(model, crackScalar(model, "broken", &CrackElements::broken));
  // Measured now from the node positions (the crack loop does not keep them).
  addIfAbsent(model, {FieldSource::On::Crack, "opening", 1, [m](std::vector<double>& out) {
                        for (Index e = 0; e < m->cracks.size(); ++e) out[e] = measureCrack(*m, e).opening;
                      }});
  addIfAbsent(model, {FieldSource::On::Crack, "slip", 1, [m](std::vector<double>& out) {
                        for (Index e = 0; e < m->cracks.size(); ++e) out[e] = measureCrack(*m, e).slip;
                      }});
  addIfAbsent(model, crackScalar(model, "mode", &CrackElements::mode));
  addIfAbsent(model, crackScalar(model, "initial_aperture", &CrackElements::aperture0, true));
  // The kind of interface each crack element lies on (0 intact rock, 1 bedding, 2 pre-existing),
  // so that a map draws the bedding planes and the DFN's traces.
  addIfAbsent(model, crackScalar(model, "interface", &CrackElements::interface, true));
}

}  // namespace crackle
