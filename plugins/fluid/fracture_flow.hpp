#pragma once
// `fracture_flow`: viscous fluid in the wet crack network (docs/fluid.md). One pressure per wet
// crack element and one in the well (the source: a hole and/or the crack elements of an
// interface, lumped); flow between elements that share a mesh vertex by the cubic law with
// a = max(opening, min_aperture); mass kept per element with the fluid's compressibility; Carter
// leak-off (optional). The flow is explicit, sub-cycled inside each mechanical step at its own
// stable limit. WetCavity decides which elements are wet; the pressure of each acts on its faces.
#include <cstdio>
#include <string>
#include <vector>

#include "crackle/process.hpp"
#include "crackle/state.hpp"
#include "flow_network.hpp"
#include "fluid_record.hpp"
#include "split_cavity.hpp"
#include "time_history.hpp"
#include "wet_cavity.hpp"

namespace crackle::fluid {

class FractureFlow final : public FluidDriver {
 public:
  static constexpr const char* kType = "fracture_flow";
  static std::string doc();
  static ParamSpec validParams();
  explicit FractureFlow(const Params& p);
  ~FractureFlow() override;

  bool setup(Model& m, RunContext& ctx) override;
  double stableTimeStep(const Model& m, std::string& who) const override;
  void addForces(Model& m) override;
  bool hasFlow() const override { return true; }
  void advanceFlow(Model& m) override;
  void afterStep(Model& m, RunContext& ctx) override;
  void finish(Model& m, RunContext& ctx, nlohmann::json& summary) override;
  double externalWork() const override { return work_; }
  void saveState(StateWriter& w) const override;
  void loadState(StateReader& r) override;
  // Split, every rank runs the whole model's network alike (docs/mpi.md, "Contact and the fluid
  // across ranks").
  bool runsAcrossRanks() const override { return true; }
  bool runsOnWholeModel() const override { return true; }
  bool refusesAcrossRanks(Place& where, std::string& why) const override;

 private:
  template <class Self, class Visit>
  static void stateFields(Self& self, Visit&& visit);  // the checkpointed members (state.hpp)
  void setupSource(Model& m, WetWhen when);
  void measureInletSprings(Model& m);
  void pushInlets(Model& m);
  void noteStage(Model& m);
  void syncClusters(Model& m);
  std::vector<double> clusterColumns() const;
  nlohmann::json clusterSummary(const Model& m) const;
  void noteRegime(Model& m);
  void addFields(Model& m);
  void rebuildNetwork(const Model& m);
  void measure(const Model& m);  // volumes and conductances from the current geometry
  // The well's pressure: the inlet cell's, or with clusters the wellbore's behind their perforations.
  double wellPressure() const { return well_mode_ ? split_.well_pressure : net_.pressure[0]; }
  // Inlet i's crack elements among the wet list: its source's (one source without a well).
  Index inletBegin(std::size_t i) const { return cavity_.sourceStart(i); }
  Index inletEnd(std::size_t i) const { return cavity_.sourceStart(i + 1); }
  double storedTotal() const;
  double cellOmega2(const Model& m, std::size_t cell) const;
  void record(Model& m, bool force);
  void writeProfile(const Model& m);
  std::string substepMessage(const Model& m) const;

  Params params_;
  bool rate_control_;
  double value_, bulk_modulus_, viscosity_, min_aperture_, system_volume_;
  long max_substeps_allowed_;
  double leak_coefficient_ = 0.0;
  loads::TimeHistory history_;
  WetCavity cavity_;
  FlowNetwork net_;
  // Cells 0 .. inlets_ - 1 are the well (one, or one per cluster of a well `source`: then fed
  // through the perforations by split_); cell k >= inlets_ is crack element crack_of_[k]
  // (kNone for the inlets).
  std::size_t inlets_ = 1;
  bool well_mode_ = false;
  double height_ = 0.0;
  PerforationSplit split_;
  std::vector<std::size_t> cluster_index_;  // per inlet, into Model::clusters (well mode)
  std::size_t synced_ = 0;                  // wet-list entries copied into Model::crack_cluster
  std::vector<Index> crack_of_, cell_of_crack_;
  std::vector<double> wet_since_;  // time fluid first reached each cell (-1: not yet), for Carter
  std::vector<int> junction_of_vertex_;
  std::vector<double> inlet_omega2_;  // sum |dV/dx|^2 / m over each inlet's faces
  double start_omega2_ = 0.0;
  double injected_ = 0.0, leaked_ = 0.0, stored0_ = 0.0, rate_ = 0.0, work_ = 0.0;
  double breakdown_p_ = 0.0, breakdown_t_ = 0.0, max_p_ = 0.0, balance_error_ = 0.0;
  std::vector<double> geometric_, last_geometric_, last_pressure_;  // per cell, for the work
  double km_ = 0.0;
  bool grown_ = false;
  long substeps_ = 0, max_substeps_ = 0, steps_ = 0;
  FluidRecord record_;
  double next_profile_ = 0.0;
  bool profile_scheduled_ = false;
  long profiles_ = 0;
  double source_x_ = 0.0, source_y_ = 0.0;
  std::FILE* profile_ = nullptr;
  std::string profile_path_;
  Model* model_ = nullptr;  // the model the network is on, for loadState's rebuild of it
  Model* part_ = nullptr;   // this rank's part (the model itself unsplit)
  SplitCavity ranks_;       // split: the network is the whole model's (docs/mpi.md)
};

}  // namespace crackle::fluid
