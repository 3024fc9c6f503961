// Results are bit-identical for any thread count: coloured assembly in a fixed order of tiles,
// fixed chunks, no atomics.
#include <doctest/doctest.h>

#include <omp.h>

#include "crackle/structured_mesh.hpp"
#include "crackle/vector_loops.hpp"
#include "crackle_test.hpp"

using namespace crackle;

namespace {

struct Outcome {
  std::vector<double> ux, uy, vx;
  std::vector<std::uint8_t> broken;
  long breaks = 0;
};

Outcome run(int threads) {
  omp_set_num_threads(threads);
  // A weak FDEM plate pulled apart: bulk, crack and load stages all run, and elements break.
  auto left = test::make<Load>("prescribed_velocity", "{boundary: [left], vx: -1 m/s}");
  auto right = test::make<Load>("prescribed_velocity", "{boundary: [right], vx: 1 m/s}");
  auto sim =
      test::makeSimulation(structuredRectangle(96, 96, 0, 0, 1, 1), test::kRock, {left, right}, 0.5, "mixed_mode",
                           "{tensile_strength: 1 MPa, cohesion: 3 MPa, friction_angle: 30 deg, G_I: 1 J/m^2, "
                           "G_II: 5 J/m^2, penalty_factor: 10}");
  RunContext ctx;
  for (int k = 0; k < 200; ++k) sim->step(ctx);
  const Model& m = sim->model();
  return {m.nodes.ux, m.nodes.uy, m.nodes.vx, m.cracks.broken, sim->brokenCount()};
}

}  // namespace

// Three and four threads as well: each thread then runs a stretch of the tiles, odd ones backwards,
// and waits for tiles of other threads on both sides (more threads than cores: the waits sleep).
TEST_CASE("a breaking FDEM plate gives bit-identical results on 1, 2, 3 and 4 threads") {
  const Outcome one = run(1);
  MESSAGE("crack elements broken: " << one.breaks);
  CHECK(one.breaks > 0);
  for (int threads : {2, 3, 4}) {
    const Outcome many = run(threads);
    CAPTURE(threads);
    CHECK(one.breaks == many.breaks);
    CHECK(one.broken == many.broken);
    CHECK(one.ux == many.ux);  // exact equality, every bit
    CHECK(one.uy == many.uy);
    CHECK(one.vx == many.vx);
  }
  omp_set_num_threads(1);
}

namespace {

// The same plate with damping and in-situ stress (the bulk loop's four variants run in the two
// cases), on the vectorised loops or on the plugins' scalar loops.
Outcome runLoops(bool vector, const char* rock, bool prestressed) {
  setVectorLoops(vector);
  omp_set_num_threads(1);
  std::vector<std::shared_ptr<Process>> loads{
      test::make<Load>("prescribed_velocity", "{boundary: [left], vx: -1 m/s}"),
      test::make<Load>("prescribed_velocity", "{boundary: [right], vx: 1 m/s}")};
  if (prestressed) loads.push_back(test::make<Load>("in_situ_stress", "{xx: -0.5 MPa, yy: -1 MPa, boundary: [top]}"));
  auto sim = test::makeSimulation(structuredRectangle(61, 47, 0, 0, 1, 0.8), rock, loads, 0.5, "mixed_mode",
                                  "{tensile_strength: 1 MPa, cohesion: 3 MPa, friction_angle: 30 deg, G_I: 1 J/m^2, "
                                  "G_II: 5 J/m^2, penalty_factor: 10}");
  RunContext ctx;
  for (int k = 0; k < 200; ++k) sim->step(ctx);
  setVectorLoops(true);
  const Model& m = sim->model();
  return {m.nodes.ux, m.nodes.uy, m.nodes.vx, m.cracks.broken, sim->brokenCount()};
}

}  // namespace

TEST_CASE("the vectorised bulk and crack loops give the scalar loops' results bit for bit") {
  for (const bool prestressed : {false, true})
    for (const char* rock : {test::kRock, "{E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.3}"}) {
      INFO("rock " << rock << (prestressed ? ", in-situ stress" : ""));
      const Outcome scalar = runLoops(false, rock, prestressed);
      const Outcome vector = runLoops(true, rock, prestressed);
      CHECK(scalar.breaks > 0);
      CHECK(scalar.breaks == vector.breaks);
      CHECK(scalar.broken == vector.broken);
      CHECK(scalar.ux == vector.ux);  // every bit
      CHECK(scalar.uy == vector.uy);
      CHECK(scalar.vx == vector.vx);
    }
}
