// The thread adapter (crackle/thread_adapter.hpp) keeps the count whose steps run faster. Its
// "steps" here sleep for a time set by the count in use, so that which count is faster is
// known; the sleeps are 1 and 4 ms apart by a factor of four, far beyond the adapter's 10 % margin
// and a loaded machine's oversleeping.
#include <omp.h>

#include <chrono>
#include <thread>

#include <doctest/doctest.h>
#include "crackle/thread_adapter.hpp"

using crackle::ThreadAdapter;

namespace {

ThreadAdapter::Settings quick() {
  ThreadAdapter::Settings s;
  s.window_seconds = 0.004;
  s.window_steps = 3;
  s.hold_windows = 2;
  s.max_hold_windows = 8;
  return s;
}

// Steps `n` times, each sleeping slow_ms at `slow_threads` threads and fast_ms otherwise;
// returns the steps run at `slow_threads` (OpenMP's count, which a probe changes).
long stepsAtSlow(ThreadAdapter& a, int slow_threads, long n) {
  long slow = 0;
  for (long k = 0; k < n; ++k) {
    const bool is_slow = omp_get_max_threads() == slow_threads;
    slow += is_slow;
    std::this_thread::sleep_for(std::chrono::microseconds(is_slow ? 4000 : 1000));
    a.afterStep();
  }
  return slow;
}

}  // namespace

TEST_CASE("the thread adapter leaves a count whose steps are slower, and keeps the faster one") {
  SUBCASE("two threads slower (a busy core): it goes to one") {
    ThreadAdapter a(2, 2, quick());
    const long slow = stepsAtSlow(a, 2, 300);
    MESSAGE("steps at 2 threads: " << slow << " of 300; " << a.summary().dump());
    CHECK(a.threads() == 1);
    CHECK(slow < 90);  // the first windows and the probes, which double their spacing as they lose (300 without)
  }
  SUBCASE("one thread slower (a quiet machine): it starts at one and goes to two") {
    ThreadAdapter a(2, 1, quick());
    const long slow = stepsAtSlow(a, 1, 300);
    MESSAGE("steps at 1 thread: " << slow << " of 300; " << a.summary().dump());
    CHECK(a.threads() == 2);
    CHECK(slow < 90);
  }
}

TEST_CASE("the thread adapter keeps its count when the other is no faster, and never exceeds the most") {
  ThreadAdapter::Settings s = quick();
  s.gain = 0.5;  // equal sleeps: a probe must not win by the noise of a loaded machine
  ThreadAdapter a(4, 4, s);
  for (int k = 0; k < 200; ++k) {
    std::this_thread::sleep_for(std::chrono::microseconds(1000));
    a.afterStep();
    REQUIRE(a.threads() >= 1);
    REQUIRE(a.threads() <= 4);
  }
  CHECK(a.threads() == 4);
  CHECK(a.summary()["switches"] == 0);
  CHECK(a.summary()["most"] == 4);
}

TEST_CASE("with one thread at most, or adaptation off, the count stays where it started") {
  ThreadAdapter one(1, 1, quick());
  ThreadAdapter::Settings off = quick();
  off.mode = ThreadAdapter::Mode::Fixed;
  ThreadAdapter fixed(2, 2, off);
  for (int k = 0; k < 50; ++k) {
    one.afterStep();
    fixed.afterStep();
  }
  CHECK(one.threads() == 1);
  CHECK(fixed.threads() == 2);
  CHECK(fixed.summary()["steps_at"]["2"] == 50);
  CHECK(fixed.summary()["switches"] == 0);
}
