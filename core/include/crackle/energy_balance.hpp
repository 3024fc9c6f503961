#pragma once
// The run's energy balance, a guard that stays on: kinetic + strain (with the in-situ stress's
// potential) + crack work + damping against the initial energy and the work of every process
// (loads, constraints, fluid, contact). An explicit scheme that goes unstable creates energy
// from nothing; the balance finds it in a run that neither inverts a triangle nor overflows.
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "crackle/simulation.hpp"

namespace crackle {

struct EnergyGuardSettings {
  double tolerance = 0.05;  // relative to the energy scale
  long every = 100;         // steps between checks
};

class EnergyBalance {
 public:
  // Call after Simulation::initialise, before the first step (or after a restart's state).
  EnergyBalance(Simulation& sim, const EnergyGuardSettings& settings);
  // After each step (`steps_left` after this one): checks every `every` steps, and at the end.
  // Throws InstabilityError (exit 3) when the balance fails, naming the step, the time, the node
  // of largest kinetic energy and the terms.
  void afterStep(long steps_left);
  // summary.json's `energy_balance` block, as of the last check.
  nlohmann::json summary() const;
  // energy.csv: one row per check.
  std::string csv() const;
  // Warnings raised so far (e.g. broken faces overlapping in a scene without contact).
  const std::vector<std::string>& warnings() const { return state_.warnings; }

  // For a restart: what the balance carries from step to step.
  struct State {
    double initial = 0.0, scale = 0.0, max_relative = 0.0, max_rayleigh = 0.0;
    long checks = 0;
    bool overlap_warned = false;
    std::vector<std::string> warnings;  // raised so far (a restart's summary keeps them)
  };
  const State& state() const { return state_; }
  // Restores the state and begins the open check again (the simulation's state, viscous work
  // included, must be restored first): a checkpoint falls where a check begins.
  void setState(const State& s) {
    state_ = s;
    begin();
  }

 private:
  struct Terms {
    double kinetic = 0, strain = 0, cracks = 0, damping = 0, external = 0;
    std::vector<double> by_process;
  };
  // A check spans three steps (see energy_balance.cpp): begun, measured, finished.
  void begin();
  void measure();
  void finish();
  void warnOfOverlaps();
  Simulation& sim_;
  EnergyGuardSettings settings_;
  State state_;
  bool complete_ = true;  // every term is measured (crack laws keep their work)
  size_t series_ = 0;     // index of /series/energy in Model::series
  Terms last_, pending_;
  int phase_ = 0;                                    // 0: no check open; 1: begun; 2: measured
  long begun_at_ = 0;                                // the step n at which the open check began
  std::vector<double> v0x_, v0y_;                    // v(n-1/2)
  double potential_n_ = 0.0, potential_next_ = 0.0;  // strain and initial-stress energy at u(n), u(n+1)
  double half_kinetic_ = 0.0;                        // (1/2) M v(n+1/2)^2
  std::vector<double> work_before_;                  // each process's work through step n - 1
  std::vector<double> sums_;                         // measure()'s, summed over the ranks at once
  double damping_before_ = 0.0, step_work_ = 0.0;    // damping then; all work of step n
  double last_residual_ = 0.0, last_relative_ = 0.0, last_rayleigh_ = 0.0;
};

}  // namespace crackle
