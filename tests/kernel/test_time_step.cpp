// The stable step: the estimate, and the refusal of a user step above it.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "crackle/structured_mesh.hpp"
#include "crackle_test.hpp"

using namespace crackle;

TEST_CASE("the stable step is h_min / c_p and a step above it is refused, naming the limit and the element") {
  auto sim = test::makeSimulation(structuredRectangle(10, 10, 0, 0, 1, 1), test::kRock);
  std::string who;
  const double limit = sim->stableTimeStep(who);
  const double E = 30e9, nu = 0.25, rho = 2700;
  const double cp = std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / rho);
  const double hmin = 0.1 / std::sqrt(2.0);  // altitude of a right isosceles triangle with legs 0.1
  CHECK(limit == doctest::Approx(hmin / cp).epsilon(1e-12));
  CHECK(who.find("triangle") != std::string::npos);
  try {
    sim->setTimeStep(1.01 * limit, Place{"scene.yaml", 7, 3});
    FAIL("a step above the limit was accepted");
  } catch (const InputError& e) {
    const std::string msg = e.what();
    CHECK(msg.find("exceeds the stable limit") != std::string::npos);
    CHECK(msg.find("scene.yaml:7:3") != std::string::npos);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", limit);
    CHECK(msg.find(buf) != std::string::npos);
  }
  CHECK_NOTHROW(sim->setTimeStep(limit));
}

TEST_CASE(
    "damping: the element limit is (h / c_p)(sqrt(1 + zeta^2) - zeta) with the highest mode's ratio "
    "zeta = (3/2) kappa xi sqrt(E / (lambda + 2 mu)), kappa = h^2 lambda_max(sum grad N grad N^T) = 1.5 for "
    "right isosceles triangles") {
  // The derivation is in plugins/elastic/neo_hookean.cpp (stableTimeStep); tests/kernel/
  // test_damped_step.cpp checks it against the time loop over the whole range of xi.
  auto plain = test::makeSimulation(structuredRectangle(4, 4, 0, 0, 1, 1), test::kRock);
  std::string who;
  for (double xi : {0.1, 0.75, 10.0, 1e4}) {
    auto damped =
        test::makeSimulation(structuredRectangle(4, 4, 0, 0, 1, 1),
                             "{E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: " + std::to_string(xi) + "}");
    const double nu = 0.25;
    const double zeta = 1.5 * 1.5 * xi * std::sqrt((1 + nu) * (1 - 2 * nu) / (1 - nu));
    CHECK(damped->stableTimeStep(who) / plain->stableTimeStep(who) ==
          doctest::Approx(1.0 / (std::sqrt(1 + zeta * zeta) + zeta)).epsilon(1e-12));
  }
}

TEST_CASE("an inverted element stops the run as unstable") {
  auto sim = test::makeSimulation(structuredRectangle(2, 2, 0, 0, 1, 1), test::kRock);
  Model& m = sim->model();
  m.nodes.ux[m.triangles.nodes[0][0]] = 10.0;  // pushes a node through its opposite edge
  RunContext ctx;
  CHECK_THROWS_AS(sim->step(ctx), InstabilityError);
}

namespace {
// Largest |velocity| after `steps` steps of an undamped FDEM mesh (crack elements everywhere,
// stiff penalty, nothing breaks) started from a rough velocity field, at `factor` times the
// kernel's stable step; relative to the initial largest |velocity|.
double fdemGrowth(const MeshData& mesh, double factor, long steps) {
  auto sim = test::makeSimulation(mesh, test::kRock, {}, 1.0, "mixed_mode",
                                  "{tensile_strength: 1 GPa, cohesion: 2 GPa, G_I: 1e5 J/m^2, G_II: 1e5 J/m^2, "
                                  "penalty_factor: 10}");
  std::string who;
  sim->setTimeStep(sim->stableTimeStep(who));
  sim->model().dt *= factor;  // past the refusal in setTimeStep, on purpose
  Nodes& n = sim->model().nodes;
  for (Index i = 0; i < n.size(); ++i) {  // every mode excited, the highest included
    n.vx[i] = 1e-3 * ((i * 7919) % 13 - 6.0);
    n.vy[i] = 1e-3 * ((i * 104729) % 11 - 5.0);
  }
  RunContext ctx;
  double largest = 0.0;
  try {
    for (long k = 0; k < steps; ++k) sim->step(ctx);
    for (Index i = 0; i < n.size(); ++i) largest = std::max(largest, std::hypot(n.vx[i], n.vy[i]));
  } catch (const InstabilityError&) {
    return 1e300;
  }
  return largest / 8.5e-3;
}
}  // namespace

TEST_CASE("FDEM mesh: bulk and penalty springs combined, stable at the limit, unstable at 1.5 times it") {
  // Structured (vertices of 6 triangles: rings of springs) and unstructured, graded meshes.
  const MeshData structured = structuredRectangle(12, 12, 0, 0, 0.12, 0.12);
  const MeshData graded = test::meshOf(
      "{domain: {rectangle: {min: [0, 0], max: [0.12, 0.12]}}, holes: [{center: [0.06, 0.06], radius: 0.01, "
      "size: 0.002}], mesh: {size: 0.012}}");
  for (const MeshData* mesh : {&structured, &graded}) {
    const double at_limit = fdemGrowth(*mesh, 1.0, 3000), above = fdemGrowth(*mesh, 1.5, 3000);
    MESSAGE("growth of the largest velocity over 3000 steps: " << at_limit << " at the limit, " << above
                                                               << " at 1.5 times it");
    CHECK(at_limit < 10.0);
    CHECK(above > 1e3);
  }
}
