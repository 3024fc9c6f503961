// The stable step under viscous damping, over the whole admitted range of `damping` (xi >= 0):
// the element limit derived in plugins/elastic/neo_hookean.cpp (stableTimeStep), on a lone
// triangle, on FDEM meshes with penalty springs, and on a small pulled FDEM bar whose crack
// elements break.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "crackle/structured_mesh.hpp"
#include "crackle_test.hpp"

using namespace crackle;

namespace {

std::string rock(double nu, double xi) {
  return "{E: 30 GPa, nu: " + std::to_string(nu) + ", density: 2700 kg/m^3, damping: " + std::to_string(xi) + "}";
}

// Largest |velocity| over `steps` steps at `factor` times the kernel's stable step, relative to
// the initial largest |velocity| of a rough field (every mode excited); 1e300 when the kernel
// stops the run as unstable. The peak, not the end: past the limit a lone triangle can inflate
// until its viscous rate (which falls with its size) is stable again, and come to rest.
double growth(Simulation& sim, double factor, long steps) {
  std::string who;
  sim.model().dt = factor * sim.stableTimeStep(who);  // past the refusal in setTimeStep, on purpose
  Nodes& n = sim.model().nodes;
  double start = 0.0;
  for (Index i = 0; i < n.size(); ++i) {
    n.ux[i] = n.uy[i] = 0.0;
    n.vx[i] = 1e-6 * static_cast<double>((i * 7919) % 13 - 6);
    n.vy[i] = 1e-6 * static_cast<double>((i * 104729) % 11 - 5);
    start = std::max(start, std::hypot(n.vx[i], n.vy[i]));
  }
  RunContext ctx;
  double largest = 0.0;
  try {
    for (long k = 0; k < steps; ++k) {
      sim.step(ctx);
      for (Index i = 0; i < n.size(); ++i) largest = std::max(largest, std::hypot(n.vx[i], n.vy[i]));
    }
  } catch (const InstabilityError&) {
    return 1e300;
  }
  return largest / start;
}

// One triangle on its own (three nodes of its own, as in an FDEM mesh, no springs).
MeshData lone(double x1, double y1, double x2, double y2) {
  MeshData m;
  m.x = {0.0, x1, x2};
  m.y = {0.0, y1, y2};
  m.triangles = {{0, 1, 2}};
  m.triangle_region = {0};
  m.region_names = {"rock"};
  return m;
}

struct Shape {
  const char* name;
  MeshData mesh;
};
std::vector<Shape> shapes() {
  return {{"right isosceles", lone(0.01, 0, 0, 0.01)},
          {"equilateral", lone(0.01, 0, 0.005, 0.005 * std::sqrt(3.0))},
          {"obtuse sliver", lone(0.01, 0, 0.0098, 0.001)}};
}

}  // namespace

TEST_CASE("a lone triangle is stable at the automatic step for every damping from 0 to 1e4 and every nu") {
  for (const Shape& s : shapes())
    for (double nu : {0.0, 0.25, 0.45})
      for (double xi : {0.0, 0.1, 1.0, 10.0, 100.0, 1e3, 1e4}) {
        auto sim = test::makeSimulation(s.mesh, rock(nu, xi));
        const double g = growth(*sim, 0.5, 2000);
        INFO(std::string(s.name) << ", nu " << nu << ", damping " << xi << ": growth " << g);
        CHECK(g < 10.0);
      }
}

TEST_CASE(
    "heavily damped (xi >= 10), the bulk limit is the lone triangle's own: stable at 0.98 times it, "
    "unstable at 1.05 times it") {
  for (const Shape& s : shapes())
    for (double nu : {0.0, 0.25, 0.45})
      for (double xi : {10.0, 100.0, 1e4}) {
        auto sim = test::makeSimulation(s.mesh, rock(nu, xi));
        const double below = growth(*sim, 0.98, 2000), above = growth(*sim, 1.05, 2000);
        INFO(std::string(s.name) << ", nu " << nu << ", damping " << xi << ": growth " << below << " at 0.98, " << above
                                 << " at 1.05");
        CHECK(below < 10.0);
        CHECK(above > 1e3);
      }
}

TEST_CASE(
    "FDEM meshes, heavily damped bulk and penalty springs of equal limits: the combined limit "
    "(1/dt^2 = sum 1/dt_i^2) is stable at 0.95 times it, unstable at 1.05 times it") {
  // Heavily damped, the bulk limit is about 2 m / c, linear in the mass, not 2 / omega: the
  // quadratic combination is then not provably safe (for one mode on which both act, it exceeds
  // the limit by up to 15.5 %). Measured where it matters most: springs as stiff as the damped
  // bulk (xi = 10 and 100 with the penalty factor that makes the two limits equal; xi = 1 with the
  // usual factor 10), on a structured mesh and on a graded one around a hole.
  const MeshData structured = structuredRectangle(12, 12, 0, 0, 0.12, 0.12);
  const MeshData graded = test::meshOf(
      "{domain: {rectangle: {min: [0, 0], max: [0.12, 0.12]}}, holes: [{center: [0.06, 0.06], radius: 0.01, "
      "size: 0.002}], mesh: {size: 0.012}}");
  struct Case {
    double xi, penalty;
  };
  for (const MeshData* mesh : {&structured, &graded})
    for (const Case c : {Case{1.0, 10.0}, Case{10.0, 675.0}, Case{100.0, 67500.0}}) {
      const std::string law =
          "{tensile_strength: 1 GPa, cohesion: 2 GPa, G_I: 1e5 J/m^2, G_II: 1e5 J/m^2, penalty_factor: " +
          std::to_string(c.penalty) + "}";
      auto sim = test::makeSimulation(*mesh, rock(0.25, c.xi), {}, 1.0, "mixed_mode", law);
      auto bulk = test::makeSimulation(*mesh, rock(0.25, c.xi));
      std::string who;
      const double combined = sim->stableTimeStep(who), bulk_dt = bulk->stableTimeStep(who);
      const double springs_dt = 1.0 / std::sqrt(1.0 / (combined * combined) - 1.0 / (bulk_dt * bulk_dt));
      const double below = growth(*sim, 0.95, 4000), above = growth(*sim, 1.05, 4000);
      const std::string name = mesh == &structured ? "structured" : "graded";
      MESSAGE(name << " mesh, damping " << c.xi << ", penalty factor " << c.penalty << ": bulk limit " << bulk_dt
                   << " s, springs " << springs_dt << " s, combined " << combined << " s; growth " << below
                   << " at 0.95, " << above << " at 1.05");
      CHECK(springs_dt / bulk_dt == doctest::Approx(1.0).epsilon(0.25));
      CHECK(below < 10.0);
      CHECK(above > 1e3);
    }
}

namespace {

struct BarRun {
  double kinetic;  // mean kinetic energy over the last quarter of the run (J/m)
  long broken;
};

// A small FDEM bar (0.1 m x 0.025 m, 8 x 2 cells, crack elements everywhere) pulled at 1 m/s
// at both ends for 30 us, at `divisor` times smaller than the automatic step (safety 0.5).
BarRun pulledBar(double xi, const std::string& law, double divisor) {
  auto left = test::make<Load>("prescribed_velocity", "{boundary: [left], vx: -1 m/s}");
  auto right = test::make<Load>("prescribed_velocity", "{boundary: [right], vx: 1 m/s}");
  auto sim = test::makeSimulation(structuredRectangle(8, 2, 0, 0, 0.1, 0.025), rock(0.25, xi), {left, right}, 0.5,
                                  "mixed_mode", law);
  const double duration = 30e-6;
  const long steps = static_cast<long>(std::ceil(duration / (sim->model().dt / divisor)));
  sim->model().dt = duration / static_cast<double>(steps);  // at most the automatic step / divisor
  RunContext ctx;
  double sum = 0.0;
  long counted = 0;
  for (long k = 0; k < steps; ++k) {
    sim->step(ctx);
    if (4 * (k + 1) > 3 * steps) {
      sum += sim->kineticEnergy();
      ++counted;
    }
  }
  return {sum / static_cast<double>(counted), sim->brokenCount()};
}

void compareWithSmallStep(const std::string& law, double tolerance, const std::string& what) {
  for (double xi : {0.0, 0.1, 1.0, 10.0, 100.0}) {
    const BarRun at = pulledBar(xi, law, 1.0), fine = pulledBar(xi, law, 25.0);
    MESSAGE(what << ", damping " << xi << ": kinetic energy " << at.kinetic << " J/m at the automatic step, "
                 << fine.kinetic << " J/m at a 25 times smaller one (" << 100 * (at.kinetic / fine.kinetic - 1)
                 << " %); broken " << at.broken << " and " << fine.broken);
    CHECK(at.kinetic == doctest::Approx(fine.kinetic).epsilon(tolerance));
    CHECK(std::abs(at.broken - fine.broken) <= 2);
  }
}

}  // namespace

TEST_CASE(
    "pulled FDEM bar, intact, damping 0 to 100: the automatic step gives the kinetic energy of a 25 "
    "times smaller step within 1 %") {
  compareWithSmallStep(
      "{tensile_strength: 1 GPa, cohesion: 2 GPa, G_I: 1e5 J/m^2, G_II: 1e5 J/m^2, penalty_factor: 10}", 0.01,
      "intact bar");
}

TEST_CASE(
    "pulled FDEM bar, breaking, damping 0 to 100: the automatic step gives the kinetic energy of a 25 "
    "times smaller step within 5 % and its broken count within 2") {
  compareWithSmallStep(
      "{tensile_strength: 1 MPa, cohesion: 3 MPa, friction_angle: 30 deg, G_I: 1 J/m^2, "
      "G_II: 5 J/m^2, penalty_factor: 10}",
      0.05, "breaking bar");
}
