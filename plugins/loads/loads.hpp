#pragma once
// Loads and boundary conditions: each a `load` type acting on named boundary groups.
#include <array>
#include <vector>

#include "boundary_set.hpp"
#include "crackle/nodal_work.hpp"
#include "crackle/process.hpp"
#include "crackle/state.hpp"
#include "time_history.hpp"

namespace crackle::loads {

// A load whose only state between steps is the work it did (a NodalWork holds no more): that
// work for the energy balance and the checkpoint.
class WorkingLoad : public Load {
 public:
  double externalWork() const override { return work_.work(); }
  // Its forces and constraints act on the part's nodes; NodalWork counts the owned ones.
  bool runsAcrossRanks() const override { return true; }
  void saveState(StateWriter& w) const override { w.value("work", work_.work()); }
  void loadState(StateReader& r) override {
    double v = 0.0;
    r.value("work", v);
    work_.setWork(v);
  }

 protected:
  NodalWork work_;
};

// Nodal forces: their work is closed after each step.
class ForceLoad : public WorkingLoad {
 public:
  void afterStep(Model& m, RunContext&) override { work_.close(m); }
};

// Velocities set on `nodes_`: their velocities before the update are kept for the work.
class ConstraintLoad : public WorkingLoad {
 public:
  void addForces(Model& m) override { work_.before(m, nodes_); }

 protected:
  std::vector<Index> nodes_;
};

// Initial stress in every triangle (of the listed materials) with the matching tractions
// sigma_0 n on the listed boundaries, so that the initial state is in equilibrium; excavated
// groups (a borehole) lose theirs smoothly over the excavation time.
class InSituStress final : public ForceLoad {
 public:
  static constexpr const char* kType = "in_situ_stress";
  static std::string doc();
  static ParamSpec validParams();
  explicit InSituStress(const Params& p);
  bool setup(Model& m, RunContext&) override;
  void addForces(Model& m) override;
  std::array<double, 3> stressAt(double x, double y) const;  // sigma_0 there: xx, yy, xy

 private:
  Params p_;
  double sxx_, syy_, sxy_, excavation_time_;
  std::array<double, 6> grad_{};  // d/dx and d/dy of xx, yy, xy
  std::array<double, 2> origin_{};
  bool varies_ = false;
  std::vector<Index> nodes_, dug_nodes_;
  std::vector<double> fx_, fy_, dug_fx_, dug_fy_;  // per node: sigma_0 n of its edges
};

// A velocity given to part of the model at the start (a projectile, a block sent into another).
class InitialVelocity final : public Load {
 public:
  static constexpr const char* kType = "initial_velocity";
  static std::string doc();
  static ParamSpec validParams();
  explicit InitialVelocity(const Params& p);
  bool setup(Model& m, RunContext&) override;
  bool runsAcrossRanks() const override { return true; }

 private:
  Params p_;
  double vx_, vy_;
};

// Fixed displacement (zero velocity) in x and/or y on boundary nodes.
class FixedBoundary final : public ConstraintLoad {
 public:
  static constexpr const char* kType = "fixed";
  static std::string doc();
  static ParamSpec validParams();
  explicit FixedBoundary(const Params& p);
  bool setup(Model& m, RunContext&) override;
  void constrain(Model& m) override;

 private:
  Params p_;
  bool x_, y_;
};

// Prescribed velocity (times a history) on boundary nodes.
class PrescribedVelocity final : public ConstraintLoad {
 public:
  static constexpr const char* kType = "prescribed_velocity";
  static std::string doc();
  static ParamSpec validParams();
  explicit PrescribedVelocity(const Params& p);
  bool setup(Model& m, RunContext&) override;
  void constrain(Model& m) override;

 private:
  Params p_;
  bool has_x_, has_y_;
  double vx_, vy_;
  TimeHistory history_;
};

// Pressure (follower, normal to the current edge) and/or a fixed traction vector, times a
// history, on boundary edges.
class BoundaryTraction final : public ForceLoad {
 public:
  static constexpr const char* kType = "boundary_traction";
  static std::string doc();
  static ParamSpec validParams();
  explicit BoundaryTraction(const Params& p);
  bool setup(Model& m, RunContext&) override;
  void addForces(Model& m) override;

 private:
  Params p_;
  double pressure_, tx_, ty_;
  TimeHistory history_;
  std::vector<std::array<Index, 2>> edges_;
};

// Lysmer-Kuhlemeyer absorbing boundary: tractions -rho c_p v_n n - rho c_s v_t t.
class AbsorbingBoundary final : public ConstraintLoad {
 public:
  static constexpr const char* kType = "absorbing_boundary";
  static std::string doc();
  static ParamSpec validParams();
  explicit AbsorbingBoundary(const Params& p);
  bool setup(Model& m, RunContext&) override;
  void constrain(Model& m) override;
  // Its work (externalWork) is the dashpots': negative, what the waves took out of the model.

 private:
  Params p_;
  std::vector<double> cxx_, cxy_, cyy_;  // per node: f = -C v
};

}  // namespace crackle::loads
