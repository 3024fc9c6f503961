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

TEST_CASE("damping shortens the stable step by sqrt(1 + xi^2) - xi") {
  auto plain = test::makeSimulation(structuredRectangle(4, 4, 0, 0, 1, 1), test::kRock);
  auto damped = test::makeSimulation(structuredRectangle(4, 4, 0, 0, 1, 1),
                                     "{E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.75}");
  std::string who;
  CHECK(damped->stableTimeStep(who) / plain->stableTimeStep(who) ==
        doctest::Approx(std::sqrt(1 + 0.75 * 0.75) - 0.75).epsilon(1e-12));
}

TEST_CASE("an inverted element stops the run as unstable") {
  auto sim = test::makeSimulation(structuredRectangle(2, 2, 0, 0, 1, 1), test::kRock);
  Model& m = sim->model();
  m.nodes.ux[m.triangles.nodes[0][0]] = 10.0;  // pushes a node through its opposite edge
  RunContext ctx;
  CHECK_THROWS_AS(sim->step(ctx), InstabilityError);
}
