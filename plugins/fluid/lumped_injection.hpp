#pragma once
// `injection`: the seed's lumped hydraulic-fracturing driver (physics.md section 10). One
// pressure in the whole wet cavity; rate control (the stored fluid grows by Q dt, the pressure
// follows from it and the cavity's volume through the fluid's bulk modulus) or pressure control
// (p = p(t)); the pressure pushes every wet face. Fluid viscosity is not modelled: a scene
// whose regime is viscosity dominated needs a fracture-flow driver instead.
#include <string>

#include "crackle/process.hpp"
#include "fluid_record.hpp"
#include "split_cavity.hpp"
#include "time_history.hpp"
#include "wet_cavity.hpp"

namespace crackle::fluid {

class LumpedInjection final : public FluidDriver {
 public:
  static constexpr const char* kType = "injection";
  static std::string doc();
  static ParamSpec validParams();
  explicit LumpedInjection(const Params& p);
  ~LumpedInjection() override;

  bool setup(Model& m, RunContext& ctx) override;
  double stableTimeStep(const Model& m, std::string& who) const override;
  void addForces(Model& m) override;
  void afterStep(Model& m, RunContext& ctx) override;
  void finish(Model& m, RunContext& ctx, nlohmann::json& summary) override;
  double externalWork() const override { return work_; }
  void saveState(StateWriter& w) const override;
  void loadState(StateReader& r) override;
  // Split, every rank runs the whole model's cavity alike (docs/mpi.md, "Contact and the
  // fluid across ranks").
  bool runsAcrossRanks() const override { return true; }
  bool runsOnWholeModel() const override { return true; }
  bool refusesAcrossRanks(Place& where, std::string& why) const override;

  double pressure() const { return p_; }
  double injected() const { return injected_; }
  const WetCavity& cavity() const { return cavity_; }

 private:
  template <class Self, class Visit>
  static void stateFields(Self& self, Visit&& visit);  // the checkpointed members (state.hpp)
  void record(Model& m, bool force);

  double pressureFor(double volume) const;

  Params params_;
  bool rate_control_;
  double value_;  // rate (m^2/s) or pressure (Pa), times history_
  double bulk_modulus_, system_volume_;
  bool open_until_pumping_;  // fill: at_pumping, until the history first turns the pump on
  loads::TimeHistory history_;
  WetCavity cavity_;

  // Fluid state: stored = fluid volume at zero pressure (mass over the reference density),
  // so that p = K (stored / V - 1) conserves mass exactly whatever the cavity does.
  double p_ = 0.0, stored_ = 0.0, stored0_ = 0.0, volume0_ = 0.0;
  double start_stiffness_ = 0.0;  // sum |dV/dx_i|^2 / m_i of the cavity at setup, for the step's limit
  double injected_ = 0.0, rate_ = 0.0, work_ = 0.0, last_volume_ = 0.0, last_p_ = 0.0, joined_volume_ = 0.0;
  double breakdown_p_ = 0.0, breakdown_t_ = 0.0, max_p_ = 0.0, balance_error_ = 0.0;
  bool grown_ = false, have_last_ = false;
  FluidRecord record_;
  SplitCavity ranks_;  // split: the cavity is the whole model's (docs/mpi.md)
};

}  // namespace crackle::fluid
