// The contact plugin through the kernel: loaded from its library, built from a scene, run by
// the Simulation's time loop.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "crackle/scene.hpp"

namespace {
const std::string kScenes = std::string(CRACKLE_SOURCE_DIR) + "/tests/contact/scenes/";

std::unique_ptr<crackle::Scene> load(const std::string& name, const std::vector<std::string>& overrides = {}) {
  static crackle::PluginLoader loader = [] {
    crackle::PluginLoader l;
    l.loadDirectory(std::string(CRACKLE_BINARY_DIR) + "/lib/crackle");
    return l;
  }();
  const auto out = std::filesystem::temp_directory_path() / ("crackle_test_contact_" + name);
  std::filesystem::create_directories(out);  // the event detector writes there
  return crackle::loadScene(kScenes + name + ".yaml", overrides, out.string(), loader);
}

bool hasStage(const crackle::Simulation& sim, const std::string& stage) {
  const auto s = sim.activeStages();
  return std::find(s.begin(), s.end(), stage) != s.end();
}
}  // namespace

TEST_CASE("penalty_contact is registered with its parameters") {
  load("no_contact");  // loads the plugins
  const crackle::TypeEntry* e = crackle::Registry::instance().find("contact", "penalty_contact");
  REQUIRE(e != nullptr);
  for (const char* p : {"normal_penalty", "tangential_penalty", "friction", "buffer", "max_depth", "surfaces"})
    CHECK(e->params.find(p) != nullptr);
  CHECK(e->params.find("friction")->min.value() == 0.0);
}

TEST_CASE("a scene with nothing that can touch drops the contact stage") {
  auto scene = load("no_contact");
  CHECK_FALSE(hasStage(*scene->sim, "contact:penalty_contact"));
  CHECK_THROWS_WITH_AS(load("no_contact", {"contact.surfaces=[nowhere]"}),
                       doctest::Contains("contact surface 'nowhere' is not a boundary group"), crackle::InputError);
  auto with_surface = load("no_contact", {"contact.surfaces=[outer]"});
  CHECK(hasStage(*with_surface->sim, "contact:penalty_contact"));
}

TEST_CASE("scene: a block on a pre-existing fracture sticks, then slides at sigma_n tan(phi)") {
  const double sigma_n = 1e6, mu = std::tan(30.0 * std::numbers::pi / 180.0), tau_applied = 1.2 * mu * sigma_n;
  const double length = 0.1;
  auto scene = load("sliding_fault");
  crackle::Simulation& sim = *scene->sim;
  const crackle::Model& m = sim.model();
  REQUIRE(hasStage(sim, "contact:penalty_contact"));

  // The slider: nodes of triangles above the fault. Fault nodes: those at Y = 0, each side.
  std::vector<char> above(static_cast<std::size_t>(m.nodes.size()), 0);
  for (crackle::Index t = 0; t < m.triangles.size(); ++t) {
    const auto& v = m.triangles.nodes[t];
    if (m.nodes.Y[v[0]] + m.nodes.Y[v[1]] + m.nodes.Y[v[2]] > 0.0)
      for (auto i : v) above[i] = 1;
  }
  double mass = 0.0;
  for (crackle::Index i = 0; i < m.nodes.size(); ++i)
    if (above[i]) mass += m.nodes.mass[i];
  auto slip = [&] {  // mean x displacement of the fault's upper face less that of its lower face
    double up = 0, down = 0;
    int nu = 0, nd = 0;
    for (crackle::Index i = 0; i < m.nodes.size(); ++i) {
      if (std::abs(m.nodes.Y[i]) > 1e-9) continue;
      (above[i] ? up : down) += m.nodes.ux[i];
      ++(above[i] ? nu : nd);
    }
    return up / nu - down / nd;
  };
  const double h = *std::min_element(m.triangles.h.begin(), m.triangles.h.end());

  // The shear passes 0.9 mu sigma_n at 0.7 ms; the block slides steadily from about 1.5 ms.
  const double t_stick = 0.7e-3, t_measure = 1.5e-3;
  double stick_slip = 0.0, st = 0, sv = 0, stt = 0, stv = 0;
  long samples = 0;
  for (long k = 0; k < scene->max_steps; ++k) {
    sim.step(scene->ctx);
    if (m.time < t_stick) stick_slip = std::max(stick_slip, std::abs(slip()));
    if (m.time < t_measure) continue;
    double p = 0.0;
    for (crackle::Index i = 0; i < m.nodes.size(); ++i)
      if (above[i]) p += m.nodes.mass[i] * m.nodes.vx[i];
    const double t = m.time - 0.5 * m.dt, v = p / mass;  // velocities live at half steps
    st += t, sv += v, stt += t * t, stv += t * v;
    ++samples;
  }
  REQUIRE(samples > 1000);
  const double n = static_cast<double>(samples);
  const double accel = (n * stv - st * sv) / (n * stt - st * st);
  const double tau_slide = tau_applied - mass * accel / length;  // what friction took
  MESSAGE("steps " << scene->max_steps << ", dt " << m.dt << " s (" << scene->stable_who << "), stick slip/h "
                   << stick_slip / h << ", slip " << slip() << " m, tau/(sigma_n tan phi) "
                   << tau_slide / (mu * sigma_n));
  CHECK(stick_slip < 1e-3 * h);
  CHECK(slip() > 2.0 * h);
  CHECK(tau_slide == doctest::Approx(mu * sigma_n).epsilon(0.02));
}
