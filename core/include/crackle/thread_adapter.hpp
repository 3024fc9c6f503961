#pragma once
// The thread count of a run while it goes on. OpenMP threads whose core another process takes
// wait for it at every barrier of the step, so that two threads can be slower than one
// (docs/performance.md, "A loaded machine"). The adapter times the steps in windows and, now and
// then, one window at a neighbouring count (half or twice the present one, within 1..most); it
// keeps whichever ran faster. Results do not depend on the thread count (the order of every sum
// is the tiles'), so a switch changes the run's time and nothing else.
#include <chrono>
#include <nlohmann/json.hpp>
#include <vector>

namespace crackle {

class ThreadAdapter {
 public:
  // Adapt: probe and keep the faster count. Fixed: keep `start`. Alternate (tests): change the
  // count at every window, whatever the times.
  enum class Mode { Adapt, Fixed, Alternate };
  struct Settings {
    Mode mode = Mode::Adapt;
    double window_seconds = 0.05;  // a window lasts at least this long...
    long window_steps = 8;         // ...and this many steps
    int hold_windows = 16;         // windows at the chosen count before the next probe
    int max_hold_windows = 256;    // the hold doubles after each probe that loses, up to this
    double gain = 0.9;             // the probed count wins below this fraction of the time per step
  };
  // Reads CRACKLE_THREAD_ADAPT from the environment: "off" (Fixed) or "alternate".
  static Settings fromEnvironment();

  // `most` >= 1 threads at most, starting at `start` (clamped to 1..most); sets OpenMP's count.
  ThreadAdapter(int most, int start, Settings settings = fromEnvironment());
  // After each step: its wall time since the last call counts in the present window.
  void afterStep();
  // Before stepping again after other work (the bench's other runs): sets this run's count
  // again, and the time in between does not count.
  void resume();
  int threads() const { return current_; }
  // {"most", "steps_at": {"1": n, ...}, "switches"}: for summary.json and the bench.
  nlohmann::json summary() const;

 private:
  enum class Phase { Hold, Probe, Confirm };
  void endWindow(double seconds_per_step);
  void use(int threads);
  int neighbour() const;

  Settings s_;
  int most_, current_, probed_ = 0;
  bool probe_down_ = true;
  Phase phase_ = Phase::Hold;
  int held_ = 0, hold_;
  double before_ = 0.0, probe_ = 0.0;  // seconds per step: the window before the probe, the probe's
  // The present window: its steps, their time, its longest step (left out: an output's write).
  long n_ = 0;
  double sum_ = 0.0, longest_ = 0.0;
  bool first_ = true;  // the step after a switch wakes the threads: not timed
  std::chrono::steady_clock::time_point last_;
  std::vector<long> steps_at_;  // steps run at each count, 1..most
  long switches_ = 0;
};

}  // namespace crackle
