// No heap allocation inside the time loop: a replaced global operator new counts every C++
// allocation of the process (plugins included) while the loop runs.
#include <doctest/doctest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "crackle/structured_mesh.hpp"
#include "crackle_test.hpp"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t n) {
  ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// The nothrow form too (std::stable_sort's buffer): left to the runtime, its memory would come
// back through the free() below, which AddressSanitizer reports as a new/free mismatch.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++allocations;
  return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace crackle;

namespace {

long allocationsOver(Simulation& sim, int steps) {
  RunContext ctx;
  for (int k = 0; k < 10; ++k) sim.step(ctx);  // warm-up
  const long before = allocations.load();
  for (int k = 0; k < steps; ++k) sim.step(ctx);
  return allocations.load() - before;
}

}  // namespace

TEST_CASE("the time loop allocates nothing: elastic plate with in-situ stress, absorbing boundary and a pulse") {
  auto sim = test::makeSimulation(
      structuredRectangle(30, 30, 0, 0, 1, 1), test::kRock,
      {test::make<Load>("in_situ_stress", "{xx: -10 MPa, yy: -5 MPa}"), test::make<Load>("absorbing_boundary", "{}"),
       test::make<Load>("boundary_traction",
                        "{boundary: [left], pressure: 1 MPa, history: {shape: ricker, frequency: 20 kHz}}")});
  CHECK(allocationsOver(*sim, 200) == 0);
}

TEST_CASE("the time loop allocates nothing: an FDEM plate whose crack elements break") {
  auto sim = test::makeSimulation(
      structuredRectangle(30, 30, 0, 0, 1, 1), test::kRock,
      {test::make<Load>("prescribed_velocity", "{boundary: [left], vx: -1 m/s}"),
       test::make<Load>("prescribed_velocity", "{boundary: [right], vx: 1 m/s}")},
      0.5, "mixed_mode", "{tensile_strength: 1 MPa, cohesion: 3 MPa, G_I: 1 J/m^2, G_II: 5 J/m^2, penalty_factor: 10}");
  CHECK(allocationsOver(*sim, 300) == 0);
  CHECK(sim->brokenCount() > 0);
}
