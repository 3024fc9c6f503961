#pragma once
// The kernel's time loop: explicit central differences over the registries, with a stage list
// that holds only the stages the scene's plugins fill.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "crackle/bulk_law.hpp"
#include "crackle/crack_law.hpp"
#include "crackle/model.hpp"
#include "crackle/process.hpp"

namespace crackle {

class Communicator;
class StageClock;
class TileSchedule;
using StageSeconds = std::array<double, static_cast<size_t>(Stage::Count)>;

class Simulation {
 public:
  Simulation();
  ~Simulation();
  Model& model() { return model_; }
  const Model& model() const { return model_; }

  // Laws by index: materials_[i] serves model.materials[i], crack laws likewise.
  void setMaterials(std::vector<std::shared_ptr<BulkLaw>> laws);
  void setCrackLaws(std::vector<std::shared_ptr<CrackLaw>> laws);
  void addProcess(std::shared_ptr<Process> p);
  // A model split across ranks (Model::partition): the ranks, before initialise(). The
  // energies, counts and the stable step are then over every rank (collective calls), and each
  // step ends with the halo exchange (Stage::Halo).
  void setCommunicator(const Communicator* comm) { comm_ = comm; }
  const Communicator* communicator() const { return comm_; }
  // The whole model on this rank, for the processes that runsOnWholeModel() (null: none).
  void setReplica(WholeReplica* replica) { replica_ = replica; }

  // Masses, crack-law setup, process setup (processes with nothing to do are dropped),
  // work lists. Call once after the model's registries are filled.
  void initialise(RunContext& ctx);
  // Smallest stable step over every element, penalty spring and process; `who` names it. Now,
  // or the smallest it can become (`worst`: every crack element broken, Process::worstStableTimeStep).
  double stableTimeStep(std::string& who, bool worst = false) const;
  // A fixed step; refuses (InputError) a step above the worst stable limit, naming the limit and
  // the element or process that sets it.
  void setTimeStep(double dt, const Place& where = {});
  // The automatic step: safety x the stable limit of now, followed as it shrinks (after each
  // step in which elements broke, the processes' limits are asked again). Returns the limit of
  // now, `who` what sets it.
  double setAutomaticTimeStep(double safety, std::string& who);
  // One step: forces, velocity update, constraints, positions, detectors.
  // Throws InstabilityError on an inverted element or a non-finite velocity.
  void step(RunContext& ctx);

  double kineticEnergy() const;
  double strainEnergy() const;
  // The initial stress's potential (BulkLaw::prestressEnergy) over the model.
  double prestressEnergy() const;
  // The work the crack laws' tractions did on the crack elements (stored plus dissipated);
  // `complete` is false when a law does not keep it (its elements are then left out).
  double crackWork(bool& complete) const;
  // The work of the bulk laws' viscous forces so far (<= 0: minus what damping dissipated).
  double viscousWork() const;
  void setViscousWork(double w) { viscous_work_ = w; }  // for a restart
  // dt/4 f_v . (v(n+1/2) - v(n-1/2)) of the last step's viscous forces: what the energy balance's
  // E(n) misses of their work, which matters near a damped step's limit (energy_balance.cpp).
  double viscousPairing() const;
  const StageSeconds& stageSeconds() const { return stage_seconds_; }
  StageSeconds& stageSeconds() { return stage_seconds_; }
  // Names of the stages that run in this scene, in order.
  std::vector<std::string> activeStages() const;
  const std::vector<std::shared_ptr<Process>>& processes() const { return processes_; }
  long brokenCount() const;
  // This rank's share of brokenCount() and viscousWork() (all of them, unless split): what its
  // checkpoint keeps.
  long ownBrokenCount() const { return broken_count_; }
  double ownViscousWork() const { return viscous_work_; }
  void setBrokenCount(long n) { broken_count_ = n; }  // a restart (checkpoint.hpp)

 private:
  struct Task {
    Index law;
    Range range;
  };
  // The batches of one tile, run serially by one thread: its triangles, then its cracks.
  struct TileWork {
    std::vector<Task> bulk, cracks;
  };
  // The stages of step(), in order, each charging its time to the clock.
  void addTileForces(StageClock& clock);     // bulk and crack forces tile by tile, into broke_
                                             // the elements that broke; throws on an inverted triangle
  void addProcessForces(StageClock& clock);  // each process's forces, and a fluid driver's flow
  void integrate(StageClock& clock);         // velocities, constraints, positions, time
  void orderByStage();                       // the processes in the data flow's order (initialise)
  void buildWorkLists();                     // the tiles' batches per colour, their slots (initialise)
  void prepareRates();                       // dt / m per node, when the step has changed
  // stableTimeStep, and the bulk and crack parts' 1/dt^2 as summed there.
  double stableTimeStep(std::string& who, bool worst, double& fixed_inverse_square) const;
  void followStableStep();   // the automatic step after a step with breakages
  Range nodeChunks() const;  // the chunks of nodes the calling thread moves in integrate()
  // v += dt f / m (and the viscous work's partial sums) over these chunks; clears the forces.
  void updateVelocities(Range chunks);
  void sumViscousWork();  // the partial sums into the viscous work, once a step
  // A split model: the owned nodes' motion to the ranks that hold them as ghosts (after the
  // position update), or the masses (once, in initialise()).
  void exchangeHalo(StageClock& clock);
  void exchangeMasses();
  // The triangles (crack elements) of law i whose energies this rank counts: its batches, or
  // on a split model the owned runs of them.
  const std::vector<Range>& countedBulk(size_t i) const;
  const std::vector<Range>& countedCracks(size_t i) const;
  std::string globalName(const char* what, Index local) const;  // "triangle 12", by the whole model's index

  Model model_;
  std::vector<std::shared_ptr<BulkLaw>> bulk_;
  std::vector<std::shared_ptr<CrackLaw>> crack_;
  std::vector<std::shared_ptr<Process>> processes_;
  std::vector<FluidDriver*> flow_of_;       // per process: the fluid driver with a flow of its own, or null
  std::vector<TileWork> tiles_;             // colour by colour: the slots of the lists below
  std::unique_ptr<TileSchedule> schedule_;  // which thread runs which tile, what each waits for
  bool parallel_tiles_ = false;             // some colour has enough tiles to share
  bool has_crack_tasks_ = false;
  std::vector<std::array<double, 2>> seconds_per_task_;  // per tile: bulk, cracks thread-seconds of the step
  std::vector<std::vector<Index>> broke_per_task_;
  std::vector<Index> broke_;
  std::vector<Index> inverted_per_task_;
  std::vector<double> dt_over_mass_;     // for the velocity update, at step dt_of_rates_
  std::vector<double> viscous_partial_;  // per node chunk: the viscous work of the step
  double viscous_work_ = 0.0, viscous_pairing_ = 0.0;
  double dt_of_rates_ = 0.0;
  double automatic_safety_ = 0.0;      // 0: a fixed step
  double fixed_inverse_square_ = 0.0;  // the bulk and crack parts of the limit, 1/dt^2 (they do not change)
  StageSeconds stage_seconds_{};
  long broken_count_ = 0;
  bool initialised_ = false;
  const Communicator* comm_ = nullptr;
  WholeReplica* replica_ = nullptr;
  Index updated_nodes_ = 0;  // the nodes the velocity and position updates move: all, or the owned
  std::vector<std::vector<Range>> counted_bulk_, counted_cracks_;  // split model: per law, owned runs
  std::vector<std::vector<double>> halo_send_, halo_receive_;
  std::vector<double> process_dts_;  // followStableStep's
};

// Chunk size of every parallel loop: fixed, so that partial sums and work splits do not depend
// on the number of threads and results are bit-identical for any thread count.
inline constexpr Index kChunk = 2048;

}  // namespace crackle
