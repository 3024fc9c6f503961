// KGD, toughness dominated (physics.md section 16) through the kernel:
// configs/verification/kgd_toughness.yaml injects Q = 2.2e-3 m^2/s into a notch on a weak,
// straight bedding interface (Mode I cohesive, G_I = 50 J/m^2) in a plate with no in-situ stress;
// the `injection` driver has one pressure in the whole wet fracture and no viscosity, which is
// the toughness-dominated limit. Over the last third of the run the half-length follows
// l = 0.932388 (E' Q t / K')^(2/3) within 10 %, the net pressure
// p = 0.183074 (K'^4 / (E' Q t))^(1/3) within 15 %, and the pressure decays as t^(-1/3) (the
// exponent of a log-log fit within 15 %), with K' = 4 sqrt(2/pi) sqrt(E' G_I), E' = E/(1 - nu^2).
//
// The half-length is the mean over the two wings of the largest |x| reached by the fluid (the
// driver's `wet` crack field: with `wet: opened` the fluid fills each element as soon as it is
// damaged past its peak, so the fluid front is the tip of the cohesive zone). The traction-free
// tip (the broken elements) trails it by the cohesive zone, about 5 elements here; the LEFM tip of
// the closed form lies between the two (checked on the means), and the zone's length over l sets
// how far apart they are (docs in the scene).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "crackle/bulk_law.hpp"
#include "hydrofrac_fixture.hpp"

namespace {
// The scene's numbers (configs/verification/kgd_toughness.yaml).
constexpr double kE = 30e9, kNu = 0.25, kG = 50.0, kQ = 2.2e-3;

struct Sample {
  double t, p, l_wet, l_broken;
};

// Half-length of the crack elements of `group` with on[c] != 0: the mean over the two wings
// (x > 0, x < 0) of the largest |X| of their vertices.
double halfLength(const crackle::Model& m, crackle::Index group, const std::vector<double>& on) {
  double right = 0.0, left = 0.0;
  for (crackle::Index c = 0; c < m.cracks.size(); ++c) {
    if (m.cracks.group[c] != group || on[static_cast<std::size_t>(c)] == 0.0) continue;
    for (int k = 0; k < 2; ++k) {
      const double x = m.nodes.X[m.cracks.nodes[c][k]];
      if (x > 0) right = std::max(right, x);
      else left = std::max(left, -x);
    }
  }
  return 0.5 * (right + left);
}

// Least-squares slope of ln y against ln x.
double logSlope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double a = std::log(x[i]), b = std::log(y[i]);
    sx += a;
    sy += b;
    sxx += a * a;
    sxy += a * b;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}
}  // namespace

TEST_CASE(
    "KGD toughness dominated: over the last third of the injection the half-length is within 10 % "
    "of 0.932388 (E'Qt/K')^(2/3), the net pressure within 15 % of 0.183074 (K'^4/(E'Qt))^(1/3), "
    "and the pressure decays as t^(-1/3) within 15 %") {
  auto scene = hydrofrac::load("configs/verification/kgd_toughness.yaml", "out_kgd");
  crackle::Simulation& sim = *scene->sim;
  const crackle::Model& m = sim.model();
  REQUIRE(m.materials.size() == 1);
  REQUIRE(m.materials[0].law->youngsModulus() == doctest::Approx(kE));
  crackle::Index path = crackle::kNone;
  for (std::size_t g = 0; g < m.interface_names.size(); ++g)
    if (m.interface_names[g] == "path") path = static_cast<crackle::Index>(g);
  REQUIRE(path != crackle::kNone);
  const crackle::TimeSeries* fluid = nullptr;
  const crackle::FieldSource* wet = nullptr;
  for (const auto& s : m.series)
    if (s.name == "fluid") fluid = &s;
  for (const auto& f : m.fields)
    if (f.name == "wet") wet = &f;
  REQUIRE(fluid != nullptr);
  REQUIRE(wet != nullptr);
  REQUIRE(fluid->columns.size() == 6);
  REQUIRE(fluid->columns[1] == "pressure_Pa");

  // A sample at the first row of /series/fluid after every hundredth of the run: the row's time
  // and pressure (the state after that step), and the wet and broken extents of that state.
  std::vector<Sample> samples;
  std::vector<double> wet_now(static_cast<std::size_t>(m.cracks.size())), broken(wet_now.size());
  std::size_t rows = fluid->rows.size();
  double next = 0.0;
  for (long k = 0; k < scene->max_steps; ++k) {
    sim.step(scene->ctx);
    if (fluid->rows.size() == rows) continue;
    rows = fluid->rows.size();
    const double t = fluid->rows[rows - 6], p = fluid->rows[rows - 5];
    if (t < next) continue;
    next = t + scene->end_time / 100;
    wet->fill(wet_now);
    for (crackle::Index c = 0; c < m.cracks.size(); ++c) broken[static_cast<std::size_t>(c)] = m.cracks.broken[c];
    samples.push_back({t, p, halfLength(m, path, wet_now), halfLength(m, path, broken)});
  }

  const double Ep = kE / (1 - kNu * kNu), Kp = 4 * std::sqrt(2 / std::numbers::pi) * std::sqrt(Ep * kG);
  auto kgdLength = [&](double t) { return 0.932388 * std::pow(Ep * kQ * t / Kp, 2.0 / 3.0); };
  auto kgdPressure = [&](double t) { return 0.183074 * std::cbrt(std::pow(Kp, 4) / (Ep * kQ * t)); };
  std::vector<double> t_last, p_last;
  double worst_l = 1, worst_p = 1, mean_wet = 0, mean_broken = 0;
  for (const Sample& s : samples) {
    if (s.t < 2.0 * scene->end_time / 3.0) continue;
    const double l = s.l_wet / kgdLength(s.t), p = s.p / kgdPressure(s.t);
    if (std::abs(l - 1) > std::abs(worst_l - 1)) worst_l = l;
    if (std::abs(p - 1) > std::abs(worst_p - 1)) worst_p = p;
    mean_wet += l;
    mean_broken += s.l_broken / kgdLength(s.t);
    t_last.push_back(s.t);
    p_last.push_back(s.p);
  }
  REQUIRE(t_last.size() >= 20);
  mean_wet /= static_cast<double>(t_last.size());
  mean_broken /= static_cast<double>(t_last.size());
  const double slope = logSlope(t_last, p_last);
  const Sample& last = samples.back();
  MESSAGE("KGD: " << m.step << " steps to t = " << m.time << " s; at the end l_wet = " << last.l_wet * 1e3
                  << " mm, l_broken = " << last.l_broken * 1e3 << " mm, KGD l = " << kgdLength(last.t) * 1e3
                  << " mm; p = " << last.p / 1e6 << " MPa, KGD " << kgdPressure(last.t) / 1e6 << " MPa. Last third ("
                  << t_last.size() << " samples): worst l_wet/l_KGD " << worst_l << ", worst p/p_KGD " << worst_p
                  << ", mean l_wet/l_KGD " << mean_wet << ", mean l_broken/l_KGD " << mean_broken
                  << ", log-log slope of p " << slope << " (-1/3); kinetic/strain energy "
                  << sim.kineticEnergy() / sim.strainEnergy());
  CHECK(std::abs(worst_l - 1) < 0.10);
  CHECK(std::abs(worst_p - 1) < 0.15);
  CHECK(slope == doctest::Approx(-1.0 / 3.0).epsilon(0.15));
  // The closed form's tip lies within the cohesive zone: behind the fluid front, ahead of the
  // traction-free tip.
  CHECK(mean_broken < 1.0);
  CHECK(mean_wet > 1.0);
  // Quasi-static: the tip runs at under 2 % of the Rayleigh speed; little kinetic energy is left.
  CHECK(sim.kineticEnergy() < 0.01 * sim.strainEnergy());
}
