// Results are bit-identical for any thread count: coloured assembly, fixed chunks, no atomics.
#include <doctest/doctest.h>

#include <omp.h>

#include "crackle/structured_mesh.hpp"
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

TEST_CASE("a breaking FDEM plate gives bit-identical results on 1 and 2 threads") {
  const Outcome one = run(1);
  const Outcome two = run(2);
  omp_set_num_threads(1);
  MESSAGE("crack elements broken: " << one.breaks);
  CHECK(one.breaks > 0);
  CHECK(one.breaks == two.breaks);
  CHECK(one.broken == two.broken);
  CHECK(one.ux == two.ux);  // exact equality, every bit
  CHECK(one.uy == two.uy);
  CHECK(one.vx == two.vx);
}
