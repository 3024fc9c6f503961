// A block on a pre-existing fracture under constant normal stress sigma_n: it sticks below the
// Coulomb limit, and above it slides at the shear stress sigma_n tan(phi).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "contact_engine.hpp"
#include "mini_fem.hpp"

using namespace contact_test;
using crackle::Index;
using crackle::contact::Engine;
using crackle::contact::Settings;

TEST_CASE("a block on a pre-existing fracture slides at sigma_n tan(phi)") {
  const double sigma_n = 1e6, phi = 30.0 * std::numbers::pi / 180.0, mu = std::tan(phi);
  const double length = 0.1, height = 0.025;
  const int nx = 16;
  Elastic rock{10e9, 0.25, 2500.0, 0.0};
  Model m;
  const Block base = addBlock(m, 0.0, -height, length, height, nx, 4, "base");
  const Block slider = addBlock(m, 0.0, 0.0, length, height, nx, 4, "slider");
  // The fracture: crack elements with no cohesion between the faces that meet at y = 0.
  for (int i = 0; i < nx; ++i)
    addCrack(m, {base.top[i], base.top[i + 1], slider.bottom[i], slider.bottom[i + 1]}, base.top_tri[i],
             slider.bottom_tri[i], crackle::Interface::PreExisting);
  lumpMass(m, rock);
  const double h = *std::min_element(m.triangles.h.begin(), m.triangles.h.end());
  rock.eta = 0.2 * h * std::sqrt(rock.E * rock.rho);  // damps the waves of loading

  Settings s;
  s.normal_penalty = 10.0 * rock.E;
  s.tangential_penalty = 10.0 * rock.E;
  s.friction = mu;
  Engine e(s);
  e.setup(m, {});
  REQUIRE(e.surface().faces().size() == 2 * nx);

  std::vector<std::uint8_t> held(static_cast<std::size_t>(m.nodes.size()), 0);
  for (Index i = base.first_node; i < base.last_node; ++i) held[i] = 1;
  std::vector<double> tributary(slider.top.size(), length / nx);
  tributary.front() = tributary.back() = 0.5 * length / nx;
  double mass = 0.0;
  for (Index i = slider.first_node; i < slider.last_node; ++i) mass += m.nodes.mass[i];

  Index critical = crackle::kNone;
  const double dt = 0.3 * std::min(elasticTimeStep(m, rock), e.stableTimeStep(m, critical));
  m.dt = dt;
  auto ramp = [](double t, double t0, double t1) { return std::clamp((t - t0) / (t1 - t0), 0.0, 1.0); };
  auto meanSlip = [&] {
    double u = 0.0;
    for (Index i : slider.bottom) u += m.nodes.ux[i];
    return u / static_cast<double>(slider.bottom.size());
  };
  // The shear load is a body force (uniform per unit mass), so that its moment about the base
  // is small and the block does not tip. Phases (ms): sigma_n over 0-0.2, then held; shear to
  // 0.8 mu sigma_n over 0.3-0.5, held to 0.8 (sticks); to 1.2 mu sigma_n over 0.8-1.0, held
  // (slides); measured from 1.5 to 6.
  const double t_stick = 0.8e-3, t_measure = 1.5e-3, t_end = 6e-3, overload = 1.2;
  double stick_slip = 0.0, sum_ft = 0.0, sum_fn = 0.0, w0 = 0.0, slip0 = 0.0;
  double st = 0, sv = 0, stt = 0, stv = 0;  // least squares of the slider's velocity against time
  long samples = 0;
  while (m.time < t_end) {
    const double t = m.time;
    clearForces(m);
    e.addForces(m);
    double ft = 0.0, fn = 0.0;  // contact force on the slider
    for (Index i = slider.first_node; i < slider.last_node; ++i) {
      ft -= m.nodes.fx[i];
      fn += m.nodes.fy[i];
    }
    addElasticForces(m, rock);
    const double tau = mu * sigma_n * (0.8 * ramp(t, 0.3e-3, 0.5e-3) + (overload - 0.8) * ramp(t, t_stick, 1e-3));
    for (std::size_t k = 0; k < slider.top.size(); ++k)
      m.nodes.fy[slider.top[k]] -= sigma_n * ramp(t, 0.0, 0.2e-3) * tributary[k];
    for (Index i = slider.first_node; i < slider.last_node; ++i) m.nodes.fx[i] += tau * length * m.nodes.mass[i] / mass;
    if (t < t_stick) stick_slip = std::max(stick_slip, std::abs(meanSlip()));
    if (t >= t_measure) {
      if (samples == 0) {
        w0 = e.work();
        slip0 = meanSlip();
      }
      sum_ft += ft;
      sum_fn += fn;
      ++samples;
    }
    integrate(m, dt, held);
    e.accumulateWork(m);
    if (t >= t_measure) {
      double p = 0.0;
      for (Index i = slider.first_node; i < slider.last_node; ++i) p += m.nodes.mass[i] * m.nodes.vx[i];
      const double tv = t + 0.5 * dt, v = p / mass;  // velocities live at half steps
      st += tv, sv += v, stt += tv * tv, stv += tv * v;
    }
  }
  REQUIRE(samples > 1000);
  const double n = static_cast<double>(samples);
  const double accel = (n * stv - st * sv) / (n * stt - st * st);
  // Newton on the whole slider: what the applied shear does not accelerate, friction took.
  const double tau_slide = overload * mu * sigma_n - mass * accel / length;
  const double tau_contact = sum_ft / n / length, sigma_seen = sum_fn / n / length;
  const double dissipated = w0 - e.work(), slid = meanSlip() - slip0;
  MESSAGE("steps " << m.step << ", searches " << e.searches() << ", stick slip/h " << stick_slip / h
                   << ", tau from acceleration/(sigma_n tan phi) " << tau_slide / (sigma_n * mu)
                   << ", from contact forces " << tau_contact / (sigma_n * mu) << ", sigma seen/sigma_n "
                   << sigma_seen / sigma_n << ", slid " << meanSlip() << " m");
  CHECK(stick_slip < 1e-3 * h);           // below the limit it sticks
  CHECK(meanSlip() > 3.0 * length / nx);  // above it, it slides past several faces
  CHECK(e.searches() > 3);                // ... through fresh candidates
  CHECK(tau_slide == doctest::Approx(sigma_n * mu).epsilon(0.02));
  CHECK(tau_contact == doctest::Approx(sigma_n * mu).epsilon(0.02));
  CHECK(sigma_seen == doctest::Approx(sigma_n).epsilon(0.02));
  // Friction dissipates tau * length per metre slid; 3 %, as the nodes of the sliding face
  // vibrate about the mean slip used here (the work itself is exact: it matches sum f.v dt).
  CHECK(dissipated == doctest::Approx(sigma_n * mu * length * slid).epsilon(0.03));
}
