#include "crackle/sdk/cohesive_law.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "crackle/bulk_law.hpp"
#include "crackle/error.hpp"
#include "crackle/state.hpp"

namespace crackle::fracture {

double softeningIntegral() {
  static const double value = [] {
    // Romberg on the trapezoid rule: z is smooth on [0, 1], so this converges to round-off.
    constexpr int kLevels = 24;
    double previous_row[kLevels] = {}, row[kLevels] = {};
    double trapezoid = 0.5 * (softening(0.0) + softening(1.0));
    previous_row[0] = trapezoid;
    long intervals = 1;
    for (int level = 1; level < kLevels; ++level) {
      double midpoints = 0.0;
      const double step = 1.0 / static_cast<double>(intervals);
      for (long i = 0; i < intervals; ++i) midpoints += softening((static_cast<double>(i) + 0.5) * step);
      intervals *= 2;
      trapezoid = 0.5 * trapezoid + 0.5 * step * midpoints;
      row[0] = trapezoid;
      double factor = 1.0;
      for (int k = 1; k <= level; ++k) {
        factor *= 4.0;
        row[k] = row[k - 1] + (row[k - 1] - previous_row[k - 1]) / (factor - 1.0);
      }
      if (level > 4 && std::abs(row[level] - previous_row[level - 1]) < 1e-15) return row[level];
      for (int k = 0; k <= level; ++k) previous_row[k] = row[k];
    }
    return previous_row[kLevels - 1];
  }();
  return value;
}

void CohesiveLaw::declarePenalties(ParamSpec& spec) {
  spec.realOptional("normal_penalty", "Pa",
                    "p_n, normal penalty (stiffness p_n/h per unit area); left out: penalty_factor "
                    "times the larger E of the two adjacent triangles")
      .above(0);
  spec.realOptional("shear_penalty", "Pa",
                    "p_t, shear penalty (stiffness p_t/h per unit area); left out: penalty_factor "
                    "times the larger E of the two adjacent triangles")
      .above(0);
  spec.real("penalty_factor", 10.0, "",
            "penalty as a multiple of the adjacent E, for the penalties not given (physics.md: "
            "typically 10 to 100)")
      .above(0);
}

void CohesiveLaw::declareShearStrength(ParamSpec& spec) {
  spec.realRequired("cohesion", "Pa", "c, shear strength at zero normal stress").above(0);
  spec.real("friction_angle", 30.0, "deg", "phi, of the peak and of the residual friction").atLeast(0).below(90);
}

void CohesiveLaw::declareWorkTracking(ParamSpec& spec) {
  spec.boolean("track_work", false,
               "keep the work the tractions do on each element (trapezoid rule on traction against "
               "separation), so that the energy dissipated by broken elements can be reported; costs "
               "memory traffic every step");
}

CohesiveLaw::CohesiveLaw(const Params& p)
    : penalty_factor_(p.real("penalty_factor")), track_work_(p.boolean("track_work")) {
  if (p.has("normal_penalty")) normal_penalty_ = p.real("normal_penalty");
  if (p.has("shear_penalty")) shear_penalty_ = p.real("shear_penalty");
}

namespace {
// Larger Young's modulus of the two triangles beside element e.
double adjacentModulus(const Model& m, Index e, const std::string& law_name) {
  double E = 0.0;
  for (Index t : {m.cracks.tri_a[e], m.cracks.tri_b[e]}) {
    const Index mat = m.triangles.material[t];
    const BulkLaw* bulk = mat >= 0 && mat < static_cast<Index>(m.materials.size()) ? m.materials[mat].law : nullptr;
    if (!bulk)
      throw InputError("crack law '" + law_name +
                       "': penalty_factor needs the Young's modulus of the material of triangle " + std::to_string(t) +
                       ", which has no bulk law; give normal_penalty and shear_penalty");
    E = std::max(E, bulk->youngsModulus());
  }
  return E;
}

// Which side of its face a1->a2 triangle A lies on, from A's third node.
std::int8_t normalSide(const Model& m, Index e) {
  const auto& c = m.cracks.nodes[e];
  const auto& tri = m.triangles.nodes[m.cracks.tri_a[e]];
  Index third = kNone;
  for (Index v : tri)
    if (v != c[0] && v != c[1]) third = v;
  if (third == kNone)
    throw InputError("crack element " + std::to_string(e) + ": nodes a1, a2 are not two nodes of triangle A");
  const Nodes& n = m.nodes;
  const double ex = n.X[c[1]] - n.X[c[0]], ey = n.Y[c[1]] - n.Y[c[0]];
  const double cx = n.X[third] - n.X[c[0]], cy = n.Y[third] - n.Y[c[0]];
  // A to the left of a1->a2: the outward normal is the tangent turned clockwise, (t_y, -t_x).
  return ex * cy - ey * cx > 0.0 ? 1 : -1;
}
}  // namespace

void CohesiveLaw::setup(Model& m, Range r) {
  const auto n = static_cast<std::size_t>(m.cracks.size());
  if (data_.stiffness.size() < n) {
    data_.stiffness.resize(n, Stiffness{});
    data_.side.resize(n, 1);
    data_.edge0.resize(n, {0.0, 0.0});
    data_.reached.resize(2 * n, 0.0);
  }
  data_.track_work = track_work_;
  if (track_work_ && data_.work.size() < n) {
    data_.work.resize(n, 0.0);
    data_.last.resize(8 * n, 0.0);
  }
  for (Index e = r.begin; e < r.end; ++e) {
    if (!(m.cracks.h[e] > 0.0) || !(m.cracks.length0[e] > 0.0))
      throw InputError("crack element " + std::to_string(e) + " of law '" + name() +
                       "' has a non-positive size or length");
    const double E = normal_penalty_ > 0.0 && shear_penalty_ > 0.0 ? 0.0 : adjacentModulus(m, e, name());
    const double p_n = normal_penalty_ > 0.0 ? normal_penalty_ : penalty_factor_ * E;
    const double p_t = shear_penalty_ > 0.0 ? shear_penalty_ : penalty_factor_ * E;
    const double h = m.cracks.h[e];
    data_.stiffness[e] = {p_n / h, p_t / h, h / p_n, h / p_t};
    data_.side[e] = normalSide(m, e);
    const auto& c = m.cracks.nodes[e];
    const Nodes& nd = m.nodes;
    if (nd.X[c[2]] != nd.X[c[0]] || nd.Y[c[2]] != nd.Y[c[0]] || nd.X[c[3]] != nd.X[c[1]] || nd.Y[c[3]] != nd.Y[c[1]])
      throw InputError("crack element " + std::to_string(e) + " of law '" + name() +
                       "': b1 must start on a1 and b2 on a2 (coincident reference positions)");
    data_.edge0[e] = {nd.X[c[1]] - nd.X[c[0]], nd.Y[c[1]] - nd.Y[c[0]]};
    // The broken flag survives (a restart); the history of an unbroken element restarts at
    // the damage the model holds.
    data_.reached[2 * e] = data_.reached[2 * e + 1] = m.cracks.damage[e];
  }
}

double CohesiveLaw::stableTimeStep(const Model& m, Range r, Index& critical) const {
  double best = std::numeric_limits<double>::infinity();
  const auto& mass = m.nodes.mass;
  for (Index e = r.begin; e < r.end; ++e) {
    const auto& c = m.cracks.nodes[e];
    const double m_min = std::min(std::min(mass[c[0]], mass[c[1]]), std::min(mass[c[2]], mass[c[3]]));
    const double k = std::max(data_.stiffness[e].k_n, data_.stiffness[e].k_t) * m.cracks.length0[e];
    const double dt = std::sqrt(2.0 * m_min / k);
    if (dt < best) {
      best = dt;
      critical = e;
    }
  }
  return best;
}

bool CohesiveLaw::fractureWork(const Model& m, Range r, double& joules) const {
  if (!track_work_) return false;
  joules = 0.0;
  for (Index e = r.begin; e < r.end; ++e)
    if (m.cracks.broken[e]) joules += data_.work[e];
  return true;
}

bool CohesiveLaw::absorbedWork(const Model&, Range r, double& joules) const {
  if (!track_work_) return false;
  joules = 0.0;
  for (Index e = r.begin; e < r.end; ++e) joules += data_.work[e];
  return true;
}

// setup() sized the arrays for this scene: the checkpoint's must match them.
template <class Self, class Visit>
void CohesiveLaw::stateFields(Self& self, Visit&& visit) {
  auto& d = self.data_;
  visit("reached", d.reached, static_cast<long>(d.reached.size()));
  visit("work", d.work, static_cast<long>(d.work.size()));
  visit("last", d.last, static_cast<long>(d.last.size()));
}

void CohesiveLaw::saveState(StateWriter& w) const { stateFields(*this, SaveFields{w}); }
void CohesiveLaw::loadState(StateReader& r) { stateFields(*this, LoadFields{r}); }

}  // namespace crackle::fracture
