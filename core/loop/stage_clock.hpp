#pragma once
// The step's clock: each lap charges the wall time since the previous lap to a stage, so that
// the stages themselves hold no timing code.
#include <chrono>

#include "crackle/simulation.hpp"

namespace crackle {

class StageClock {
 public:
  explicit StageClock(StageSeconds& seconds) : seconds_(seconds), last_(Clock::now()) {}

  void lap(Stage s) { seconds_[static_cast<size_t>(s)] += elapsed(); }
  // One interval shared by two stages, `share_a` of it to `a`.
  void lapShared(Stage a, Stage b, double share_a) {
    const double wall = elapsed();
    seconds_[static_cast<size_t>(a)] += wall * share_a;
    seconds_[static_cast<size_t>(b)] += wall * (1.0 - share_a);
  }

 private:
  using Clock = std::chrono::steady_clock;
  double elapsed() {
    const auto now = Clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }
  StageSeconds& seconds_;
  Clock::time_point last_;
};

}  // namespace crackle
