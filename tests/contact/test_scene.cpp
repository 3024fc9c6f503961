// The contact plugin through the kernel: loaded from its library, built from a scene, run by
// the Simulation's time loop.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "contact_engine.hpp"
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

namespace {
// Momentum of the nodes for which `left` says so (or all), x and y.
std::array<double, 2> momentum(const crackle::Model& m, const std::vector<char>& left, int side) {
  std::array<double, 2> p{0.0, 0.0};
  for (crackle::Index i = 0; i < m.nodes.size(); ++i)
    if (side < 0 || left[i] == side) {
      p[0] += m.nodes.mass[i] * m.nodes.vx[i];
      p[1] += m.nodes.mass[i] * m.nodes.vy[i];
    }
  return p;
}

// Deepest overlap of the joint's faces past its aperture: at each end pair of each joint crack
// element, -(b - a) . n - aperture, n out of A (which is A's side: the one it came from).
double overlapPastAperture(const crackle::Model& m) {
  double worst = -1e300;
  const auto& nd = m.nodes;
  for (crackle::Index c = 0; c < m.cracks.size(); ++c) {
    if (m.cracks.interface[c] != crackle::Interface::PreExisting) continue;
    const auto [a1, a2, b1, b2] = m.cracks.nodes[c];
    const double ex = 0.5 * (nd.x(a2) - nd.x(a1) + nd.x(b2) - nd.x(b1));
    const double ey = 0.5 * (nd.y(a2) - nd.y(a1) + nd.y(b2) - nd.y(b1));
    const double len = std::hypot(ex, ey);
    const double nx = ey / len, ny = -ex / len;  // A lies to the left of a1 -> a2
    for (auto [a, b] : {std::pair{a1, b1}, std::pair{a2, b2}}) {
      const double opening = (nd.x(b) - nd.x(a)) * nx + (nd.y(b) - nd.y(a)) * ny;
      worst = std::max(worst, -opening - m.cracks.aperture0[c]);
    }
  }
  return worst;
}
}  // namespace

TEST_CASE("scene: two blocks collide across an open fracture; momentum kept, no overlap past the aperture") {
  const std::string scene_file = std::string(CRACKLE_SOURCE_DIR) + "/configs/verification/two_blocks_collision.yaml";
  static crackle::PluginLoader loader = [] {
    crackle::PluginLoader l;
    l.loadDirectory(std::string(CRACKLE_BINARY_DIR) + "/lib/crackle");
    return l;
  }();
  const auto out = std::filesystem::temp_directory_path() / "crackle_test_two_blocks";
  std::filesystem::create_directories(out);
  for (double aperture : {0.5e-3, 0.0}) {
    CAPTURE(aperture);
    auto scene = crackle::loadScene(scene_file, {"cracks.interfaces.0.aperture=" + std::to_string(aperture)},
                                    out.string(), loader);
    crackle::Simulation& sim = *scene->sim;
    const crackle::Model& m = sim.model();
    REQUIRE(hasStage(sim, "contact:penalty_contact"));
    const double v = 2.0, h = *std::min_element(m.triangles.h.begin(), m.triangles.h.end());
    std::vector<char> left(static_cast<std::size_t>(m.nodes.size()), 0);
    for (crackle::Index i = 0; i < m.nodes.size(); ++i) left[i] = m.nodes.vx[i] > 0.0;
    const auto p0 = momentum(m, left, -1);
    double mass_left = 0.0;
    for (crackle::Index i = 0; i < m.nodes.size(); ++i) mass_left += left[i] * m.nodes.mass[i];
    REQUIRE(p0[0] == doctest::Approx(mass_left * v).epsilon(1e-12));

    const double t_close = aperture / v;
    double drift = 0.0, overlap = -1e300, right_before = 0.0, right_peak = 0.0;
    for (long k = 0; k < scene->max_steps; ++k) {
      sim.step(scene->ctx);
      const auto p = momentum(m, left, -1);
      drift = std::max({drift, std::abs(p[0] - p0[0]) / p0[0], std::abs(p[1]) / p0[0]});
      overlap = std::max(overlap, overlapPastAperture(m));
      const double right = momentum(m, left, 0)[0];
      if (m.time < 0.95 * t_close) right_before = std::max(right_before, std::abs(right));
      right_peak = std::max(right_peak, right);
    }
    MESSAGE("aperture " << aperture << " m: momentum drift " << drift << ", overlap past the aperture / h "
                        << overlap / h << ", right block's momentum before closing " << right_before / p0[0]
                        << ", peak " << right_peak / p0[0]);
    CHECK(drift < 1e-9);
    CHECK(overlap < 0.01 * h);
    if (aperture > 0) CHECK(right_before < 1e-9 * p0[0]);  // nothing pushes before the gap closes
    CHECK(right_peak > 0.5 * p0[0]);                       // then the collision hands momentum over
  }
}

TEST_CASE("the automatic step follows contact's faces as elements break, and stays what a fresh count gives") {
  auto scene = load("breaking_plate");
  crackle::Simulation& sim = *scene->sim;
  crackle::Model& m = sim.model();
  const crackle::Process* contact = nullptr;
  for (const auto& p : sim.processes())
    if (p->typeName() == "penalty_contact") contact = p.get();
  REQUIRE(contact != nullptr);
  std::string who;
  // No face exists before a breakage: contact imposes nothing yet, but a fixed step is checked
  // against every crack element broken.
  CHECK(std::isinf(contact->stableTimeStep(m, who)));
  const double worst = contact->worstStableTimeStep(m, who);
  REQUIRE(std::isfinite(worst));
  const double start = m.dt;
  CHECK(start == doctest::Approx(0.5 * sim.stableTimeStep(who)).epsilon(1e-15));

  long steps_with_breaks = 0;
  for (int k = 0; k < 300; ++k) {
    const long before = sim.brokenCount();
    sim.step(scene->ctx);
    steps_with_breaks += sim.brokenCount() > before;
  }
  REQUIRE(sim.brokenCount() > 20);
  REQUIRE(steps_with_breaks > 3);
  // The step kept up: safety x the limit of the faces of now (the engine's running count, equal
  // to one made anew over the broken elements within the order of its sums), and it shrank.
  const double now = contact->stableTimeStep(m, who);
  crackle::contact::Settings s;
  s.normal_penalty = s.tangential_penalty = 30e9;  // the default: the largest Young's modulus
  crackle::contact::Engine fresh(s);
  fresh.setup(m, {});
  crackle::Index node = crackle::kNone;
  CHECK(now == doctest::Approx(fresh.stableTimeStep(m, node)).epsilon(1e-14));
  CHECK(m.dt == doctest::Approx(0.5 * sim.stableTimeStep(who)).epsilon(1e-14));
  CHECK(m.dt < 0.95 * start);
  CHECK(now >= worst);
  // Every element broken: the running count reaches the worst case.
  std::vector<crackle::Index> all;
  for (crackle::Index c = 0; c < m.cracks.size(); ++c) all.push_back(c);
  fresh.addBroken(m, all);
  CHECK(fresh.stableTimeStep(m, node) == doctest::Approx(worst).epsilon(1e-14));
}
