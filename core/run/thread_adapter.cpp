#include "crackle/thread_adapter.hpp"

#include <omp.h>

#include <algorithm>
#include <cstdlib>
#include <string>

namespace crackle {

ThreadAdapter::Settings ThreadAdapter::fromEnvironment() {
  Settings s;
  if (const char* v = std::getenv("CRACKLE_THREAD_ADAPT")) {
    const std::string mode = v;
    if (mode == "off") s.mode = Mode::Fixed;
    if (mode == "alternate") s.mode = Mode::Alternate, s.window_seconds = 0.0;  // every window_steps steps
  }
  return s;
}

ThreadAdapter::ThreadAdapter(int most, int start, Settings settings)
    : s_(settings), most_(std::max(1, most)), current_(std::clamp(start, 1, most_)), hold_(s_.hold_windows) {
  steps_at_.assign(static_cast<std::size_t>(most_) + 1, 0);
  use(current_);
  last_ = std::chrono::steady_clock::now();
}

void ThreadAdapter::use(int threads) {
  omp_set_num_threads(threads);
  first_ = true;
}

void ThreadAdapter::resume() {
  use(phase_ == Phase::Probe ? probed_ : current_);
  last_ = std::chrono::steady_clock::now();
}

// Halving first: a busy core shows as a slower step at the higher count.
int ThreadAdapter::neighbour() const {
  const int down = std::max(1, current_ / 2), up = std::min(most_, current_ * 2);
  if (down == current_) return up;
  if (up == current_) return down;
  return probe_down_ ? down : up;
}

void ThreadAdapter::afterStep() {
  const auto now = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(now - last_).count();
  last_ = now;
  ++steps_at_[static_cast<std::size_t>(phase_ == Phase::Probe ? probed_ : current_)];
  if (most_ == 1 || s_.mode == Mode::Fixed) return;
  if (first_) {
    first_ = false;
    return;
  }
  ++n_;
  sum_ += seconds;
  longest_ = std::max(longest_, seconds);
  if (n_ < s_.window_steps || sum_ < s_.window_seconds) return;
  const double per_step = (sum_ - longest_) / static_cast<double>(n_ - 1);
  n_ = 0;
  sum_ = longest_ = 0.0;
  endWindow(per_step);
}

void ThreadAdapter::endWindow(double per_step) {
  if (s_.mode == Mode::Alternate) {
    current_ = neighbour();
    probe_down_ = !probe_down_;
    ++switches_;
    use(current_);
    return;
  }
  switch (phase_) {
    case Phase::Hold:
      if (++held_ < hold_) return;
      before_ = per_step;
      probed_ = neighbour();
      phase_ = Phase::Probe;
      use(probed_);
      return;
    case Phase::Probe:
      probe_ = per_step;
      phase_ = Phase::Confirm;
      use(current_);
      return;
    case Phase::Confirm: {
      // The probe against the present count's windows on both sides of it: a run whose steps
      // grow dearer (elements breaking, contact growing) does not read that as the probe's.
      const bool wins = probe_ < s_.gain * 0.5 * (before_ + per_step);
      if (wins) {
        current_ = probed_;
        ++switches_;
        hold_ = s_.hold_windows;
        use(current_);
      } else {
        hold_ = std::min(2 * hold_, s_.max_hold_windows);
      }
      probe_down_ = !probe_down_;
      phase_ = Phase::Hold;
      held_ = 0;
      return;
    }
  }
}

nlohmann::json ThreadAdapter::summary() const {
  nlohmann::json at = nlohmann::json::object();
  for (int k = 1; k <= most_; ++k)
    if (steps_at_[static_cast<std::size_t>(k)] > 0) at[std::to_string(k)] = steps_at_[static_cast<std::size_t>(k)];
  return {{"most", most_}, {"steps_at", at}, {"switches", switches_}};
}

}  // namespace crackle
