// KGD through the kernel with the fracture_flow driver (physics.md section 16):
// configs/verification/kgd_viscosity.yaml (K_m = 0.24, viscosity dominated) against the
// zero-toughness solution l = 0.6162 (E' Q^3 t^4 / mu')^(1/6), and
// configs/verification/kgd_toughness.yaml with a fluid of small viscosity (K_m = 14) against the
// lumped `injection` driver on the same scene.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fluid_fixture.hpp"

using namespace crackle;

namespace {
constexpr double kE = 30e9, kNu = 0.25, kQ = 2.2e-3, kSigma0 = 10e6;  // kgd_viscosity.yaml's

struct Sample {
  double t, p, l_wet;
};

// The fluid front: mean over the two wings of the largest |X| of the crack elements of `group`
// whose fluid is under pressure (`fluid_pressure` > 0). For fracture_flow the network's `wet`
// elements reach further: elements join it when damaged, and fill as the fluid arrives.
double halfLength(const Model& m, Index group, const std::vector<double>& pressure) {
  double right = 0.0, left = 0.0;
  for (Index c = 0; c < m.cracks.size(); ++c) {
    if (m.cracks.group[c] != group || !(pressure[static_cast<std::size_t>(c)] > 0.0)) continue;
    for (int k = 0; k < 2; ++k) {
      const double x = m.nodes.X[m.cracks.nodes[c][k]];
      if (x > 0) right = std::max(right, x);
      else left = std::max(left, -x);
    }
  }
  return 0.5 * (right + left);
}

// Runs a KGD scene, sampling the well pressure and the wet half-length at every hundredth of it.
std::vector<Sample> runKgd(const std::string& scene_file, std::vector<std::string> sets,
                           nlohmann::json* summary = nullptr) {
  auto s = fluid_fixture::load(scene_file, std::move(sets));
  const Model& m = s->sim->model();
  Index path = kNone;
  for (std::size_t g = 0; g < m.interface_names.size(); ++g)
    if (m.interface_names[g] == "path") path = static_cast<Index>(g);
  REQUIRE(path != kNone);
  const auto& rows = fluid_fixture::fluidSeries(m).rows;
  std::vector<Sample> samples;
  std::size_t seen = rows.size();
  double next = 0.0;
  for (long k = 0; k < s->max_steps; ++k) {
    s->sim->step(s->ctx);
    if (rows.size() == seen) continue;
    seen = rows.size();
    const double t = rows[seen - 6];
    if (t < next) continue;
    next = t + s->end_time / 100;
    samples.push_back({t, rows[seen - 5], halfLength(m, path, fluid_fixture::field(m, "fluid_pressure"))});
  }
  if (summary)
    for (const auto& p : s->sim->processes()) p->finish(s->sim->model(), s->ctx, *summary);
  return samples;
}
}  // namespace

// Skipped under ASan: gold_kgd_viscosity runs the same scene sanitized.
TEST_CASE(
    "KGD viscosity dominated (K_m = 0.24): over the last third of the injection the fluid front's half-length "
    "is within 15 % of 0.6162 (E' Q^3 t^4 / mu')^(1/6), the well's net pressure within 25 % of 0.54 (mu' E'^2 / "
    "t)^(1/3)" *
    doctest::skip(crackle::test::kSanitized)) {
  nlohmann::json summary;
  const std::vector<Sample> samples = runKgd("configs/verification/kgd_viscosity.yaml", {}, &summary);
  const double Ep = kE / (1 - kNu * kNu), mup = 12 * 1e-3, end = samples.back().t;
  auto length = [&](double t) { return 0.6162 * std::pow(Ep * kQ * kQ * kQ * std::pow(t, 4) / mup, 1.0 / 6.0); };
  // Pi_m0(0) = 0.54: the similarity solution's well pressure (tests/fracture_flow/mvertex_similarity.py,
  // which gives gamma and Omega(0) within 1 % of the published 0.6162 and 1.1265).
  auto pressure = [&](double t) { return 0.54 * std::cbrt(mup * Ep * Ep / t); };
  double worst = 1.0, mean = 0.0, worst_p = 1.0, mean_p = 0.0;
  int n = 0;
  for (const Sample& s : samples) {
    if (s.t < 2 * end / 3) continue;
    const double r = s.l_wet / length(s.t), rp = (s.p - kSigma0) / pressure(s.t);
    if (std::abs(r - 1) > std::abs(worst - 1)) worst = r;
    if (std::abs(rp - 1) > std::abs(worst_p - 1)) worst_p = rp;
    mean += r;
    mean_p += rp;
    ++n;
  }
  mean_p /= n;
  mean /= n;
  MESSAGE("KGD viscosity: at t = " << end << " s l = " << samples.back().l_wet * 1e3 << " mm (M-vertex "
                                   << length(end) * 1e3 << " mm), well net pressure "
                                   << (samples.back().p - kSigma0) / 1e6 << " MPa (M-vertex " << pressure(end) / 1e6
                                   << " MPa); last third (" << n << " samples): worst l / l_M " << worst << ", mean "
                                   << mean << "; worst p / p_M " << worst_p << ", mean " << mean_p << "; K_m "
                                   << summary["fluid"]["K_m"] << ", sub-steps per step "
                                   << summary["fluid"]["flow_substeps_per_step"]);
  REQUIRE(n >= 20);
  CHECK(std::abs(worst - 1) < 0.15);
  CHECK(std::abs(worst_p - 1) < 0.25);
  CHECK(summary["fluid"]["K_m"].get<double>() < 1.0);
}

// Skipped under ASan: gold_kgd_toughness and gold_kgd_viscosity run both drivers' scenes sanitized.
TEST_CASE(
    "small viscosity: fracture_flow with mu = 1 uPa s (K_m = 4.2, toughness dominated) reproduces the lumped "
    "injection driver's KGD-toughness half-length within 10 % over the last third" *
    doctest::skip(crackle::test::kSanitized)) {
  // Both drivers on configs/verification/kgd_toughness.yaml, with the same fluid compressibility
  // (a tenth of water's, so that the flow's sub-steps, 6 mu ds^2 / (K_f a^2) each, stay about a
  // thousand per step at this viscosity); to 1.2 ms.
  const std::vector<std::string> common = {"time.end=1.2 ms"};
  std::vector<std::string> lumped = common, flow = common;
  lumped.push_back(
      "fluid={type: injection, source: notch, rate: 2.2e-3 m^2/s, fluid_bulk_modulus: 0.22 GPa, wet: opened}");
  flow.push_back(
      "fluid={type: fracture_flow, source: notch, rate: 2.2e-3 m^2/s, fluid_bulk_modulus: 0.22 GPa, wet: opened, "
      "viscosity: 1e-6 Pa s, G_I: 50 J/m^2}");
  lumped.push_back("monitors=[]");
  flow.push_back("monitors=[]");
  const std::vector<Sample> a = runKgd("configs/verification/kgd_toughness.yaml", lumped);
  nlohmann::json summary;
  const std::vector<Sample> b = runKgd("configs/verification/kgd_toughness.yaml", flow, &summary);
  // The lumped run's half-length at each sample time of the other, linear between its samples
  // (rows come at every hundredth of the run and at each change of the wet set).
  auto lumpedLength = [&](double t) {
    const auto hi = std::lower_bound(a.begin(), a.end(), t, [](const Sample& s, double x) { return s.t < x; });
    if (hi == a.begin()) return hi->l_wet;
    if (hi == a.end()) return a.back().l_wet;
    const auto lo = hi - 1;
    return lo->l_wet + (hi->l_wet - lo->l_wet) * (t - lo->t) / (hi->t - lo->t);
  };
  double worst = 1.0;
  int n = 0;
  for (const Sample& s : b) {
    if (s.t < 2 * b.back().t / 3) continue;
    const double r = s.l_wet / lumpedLength(s.t);
    if (std::abs(r - 1) > std::abs(worst - 1)) worst = r;
    ++n;
  }
  MESSAGE("small viscosity: at the end l = " << b.back().l_wet * 1e3 << " mm (injection " << a.back().l_wet * 1e3
                                             << " mm), p = " << b.back().p / 1e6 << " MPa (injection "
                                             << a.back().p / 1e6 << " MPa); worst l ratio over the last third " << worst
                                             << " (" << n << " samples); K_m " << summary["fluid"]["K_m"]
                                             << ", sub-steps per step " << summary["fluid"]["flow_substeps_per_step"]);
  REQUIRE(n >= 20);
  CHECK(std::abs(worst - 1) < 0.10);
  CHECK(summary["fluid"]["K_m"].get<double>() > 4.0);
}

namespace {
// The crack of `group`: its half-length (mean of the two wings' largest |X| of the broken
// elements' vertices), the fluid front's (the same of the elements under pressure) and the crack
// tip's stress intensity from the fluid's pressure, LEFM for a crack (-l, l) loaded on its faces:
// K = 1 / sqrt(pi l) sum p L sqrt((l + x) / (l - x)) over the elements under pressure (x their
// midpoints), the mean of the two tips.
struct LagSample {
  double t, l, l_f, K;
};
LagSample lagSample(const Model& m, Index group, const std::vector<double>& pressure) {
  double wing[2] = {0, 0}, wet[2] = {0, 0};
  const auto& broken = m.cracks.broken;
  for (Index c = 0; c < m.cracks.size(); ++c) {
    if (m.cracks.group[c] != group) continue;
    for (int k = 0; k < 2; ++k) {
      const double x = m.nodes.X[m.cracks.nodes[c][k]];
      double &b = wing[x > 0], &w = wet[x > 0];
      if (broken[c]) b = std::max(b, std::abs(x));
      if (pressure[static_cast<std::size_t>(c)] > 0.0) w = std::max(w, std::abs(x));
    }
  }
  LagSample s{m.time, 0.5 * (wing[0] + wing[1]), 0.5 * (wet[0] + wet[1]), 0.0};
  for (Index c = 0; c < m.cracks.size(); ++c) {
    const double p = pressure[static_cast<std::size_t>(c)];
    if (!(p > 0.0)) continue;
    const double xa = m.nodes.X[m.cracks.nodes[c][0]], xb = m.nodes.X[m.cracks.nodes[c][1]], x = 0.5 * (xa + xb);
    if (std::abs(x) >= s.l) continue;
    // Both tips: sqrt((l + x) / (l - x)) at the right one, sqrt((l - x) / (l + x)) at the left.
    const double weight = 0.5 * (std::sqrt((s.l + x) / (s.l - x)) + std::sqrt((s.l - x) / (s.l + x)));
    s.K += p * std::abs(xb - xa) * weight;
  }
  s.K /= std::sqrt(std::numbers::pi * s.l);
  return s;
}
}  // namespace

// Skipped under ASan: the scene runs 27 000 steps (7 s in Release).
TEST_CASE(
    "KGD without confinement (K_m = 0.056): over the second half the crack runs ahead of its fluid as the "
    "small-toughness asymptote says: on average within 15 % (each sample within 30 %), the fluid fraction of "
    "0.711 Lambda^(3/2) K_m^2 (0.026), the fluid front of 0.539 (E' Q^3 t^4 / mu')^(1/6), and the crack tip where "
    "LEFM puts it for the fluid's pressure (K of K_Ic)" *
    doctest::skip(crackle::test::kSanitized)) {
  constexpr double E = 20e9, nu = 0.25, G_I = 5.0, Q = 0.01, mu = 0.1;  // kgd_unconfined_lag.yaml's
  const double Ep = E / (1 - nu * nu), mup = 12 * mu, K_Ic = std::sqrt(Ep * G_I);
  const double Kp = 4 * std::sqrt(2 / std::numbers::pi) * K_Ic, K_m = Kp / std::pow(Ep * Ep * Ep * mup * Q, 0.25);
  // The asymptote (docs/fluid.md): xi_f = 0.711 Lambda^(3/2) K_m^2 with Lambda = ln(1 / xi_f) + 3/2,
  // and l_f = (9 pi / (224 Lambda))^(1/6) (E' Q^3 t^4 / mu')^(1/6).
  double Lambda = 5.0, xi = 0.0;
  for (int k = 0; k < 60; ++k) {
    xi = 2 * std::sqrt(9 * std::numbers::pi / 224) * std::pow(Lambda, 1.5) * K_m * K_m;
    Lambda = std::log(1 / xi) + 1.5;
  }
  const double front = std::pow(9 * std::numbers::pi / (224 * Lambda), 1.0 / 6.0);
  auto s = fluid_fixture::load("configs/verification/kgd_unconfined_lag.yaml", {"output.enabled=false"});
  const Model& m = s->sim->model();
  Index path = kNone;
  for (std::size_t g = 0; g < m.interface_names.size(); ++g)
    if (m.interface_names[g] == "path") path = static_cast<Index>(g);
  REQUIRE(path != kNone);
  std::vector<LagSample> samples;
  const long every = s->max_steps / 20;
  for (long k = 1; k <= s->max_steps; ++k) {
    s->sim->step(s->ctx);
    if (k % every == 0 && m.time >= 0.5 * s->end_time)
      samples.push_back(lagSample(m, path, fluid_fixture::field(m, "fluid_pressure")));
  }
  REQUIRE(samples.size() >= 10);
  // Ratios to the asymptote, their mean and worst: the fluid front moves in steps of an element
  // (10 mm on 60 to 80 mm), so one sample's fraction is 15 % off by itself.
  struct Ratio {
    double mean = 0, worst = 1;
    void add(double r, std::size_t n) {
      mean += r / static_cast<double>(n);
      if (std::abs(r - 1) > std::abs(worst - 1)) worst = r;
    }
  } r_xi, r_front, r_K;
  for (const LagSample& q : samples) {
    r_xi.add(q.l_f / q.l / xi, samples.size());
    r_front.add(q.l_f / (front * std::pow(Ep * Q * Q * Q * std::pow(q.t, 4) / mup, 1.0 / 6.0)), samples.size());
    r_K.add(q.K / K_Ic, samples.size());
  }
  const LagSample& last = samples.back();
  MESSAGE("KGD unconfined: K_m " << K_m << ", at t = " << last.t << " s crack " << last.l << " m, fluid front "
                                 << last.l_f << " m (fraction " << last.l_f / last.l << ", asymptote " << xi
                                 << "), K / K_Ic " << last.K / K_Ic << "; second half (" << samples.size()
                                 << " samples), mean and worst: xi_f ratio " << r_xi.mean << ", " << r_xi.worst
                                 << "; front ratio " << r_front.mean << ", " << r_front.worst << "; K / K_Ic "
                                 << r_K.mean << ", " << r_K.worst);
  CHECK(K_m == doctest::Approx(0.0564).epsilon(0.01));
  for (const Ratio& r : {r_xi, r_front, r_K}) {
    CHECK(std::abs(r.mean - 1) < 0.15);
    CHECK(std::abs(r.worst - 1) < 0.30);
  }
}
