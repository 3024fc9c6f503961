#pragma once
// Everything else that takes part in a time step: loads and boundaries, contact, fluid drivers,
// event detectors. Each works on the whole model (its own loops inside), in its stage.
#include <limits>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "crackle/model.hpp"
#include "crackle/plugin.hpp"

namespace crackle {

class Communicator;
class WholeReplica;

// Timing buckets of summary.json's stage_seconds, and the order of the force stages.
// FluidFlow is no process's stage: the kernel clocks a fluid driver's advanceFlow() into it, apart
// from the rest of the driver's work (Fluid). Halo: a split run's exchange between ranks.
enum class Stage { Bulk = 0, Cracks, Contact, Fluid, FluidFlow, Events, Output, Other, Halo, Count };
const char* toString(Stage);

// What a process may use while it sets up and at the end of a run.
struct RunContext {
  std::string out_dir;     // the run's output folder ("" when not writing, e.g. check)
  std::string scene_file;  // for messages
  double end_time = 0.0;
  double output_every = 0.0;  // simulated time between field outputs (0: none); set before the first step
  // Crack elements that broke in the current step, in index order (filled by the kernel).
  const std::vector<Index>* broke_this_step = nullptr;
  // A run split across ranks (docs/mpi.md): its ranks; null when not split. A process that
  // declares runsAcrossRanks() uses it for what it sums or writes over the whole model.
  const Communicator* comm = nullptr;
  // On a split run with a process that runsOnWholeModel(): the whole model on this rank.
  WholeReplica* replica = nullptr;
  // In finish(): the run stops before its end (a signal, --stop-after-steps) and will be
  // continued; a verdict on the whole run (a monitor's) waits for the end of the restart.
  bool stopped = false;
};

class Process : public Object {
 public:
  ~Process() override;
  virtual Stage stage() const = 0;
  // After the mesh, materials and crack laws are in place. Returns false if this process has
  // nothing to do in this scene (e.g. contact with nothing that can touch): it is then dropped,
  // so the scene pays nothing for it.
  virtual bool setup(Model&, RunContext&) { return true; }
  // Smallest stable step this process imposes now (penalty springs); `who` names its origin.
  // The automatic step asks again after every step in which crack elements broke (a limit may
  // shrink as they break, contact's does): keep it cheap.
  virtual double stableTimeStep(const Model&, std::string& /*who*/) const {
    return std::numeric_limits<double>::infinity();
  }
  // The smallest it can become over the run (every crack element broken): what a scene's fixed
  // time.dt is checked against. By default the limit of now, for a limit that does not change.
  virtual double worstStableTimeStep(const Model& m, std::string& who) const { return stableTimeStep(m, who); }
  virtual void addForces(Model&) {}  // in its stage, after the bulk and crack forces
  // After the velocity update, before positions move; on one thread inside the kernel's parallel
  // region of the node passes (an `omp parallel` in it runs on that thread alone).
  virtual void constrain(Model&) {}
  virtual void afterStep(Model&, RunContext&) {}  // state changes of the step are final here
  virtual void finish(Model&, RunContext&, nlohmann::json& /*summary*/) {}
  // Work done on the model by this process so far (J per metre), for the energy balance.
  virtual double externalWork() const { return 0.0; }
  // Whether it works on one rank's part of a split model (Model::partition, docs/mpi.md): its
  // forces and constraints on the nodes the part holds, its sums and records over the nodes and
  // elements the rank owns (NodalWork counts only those), anything over the whole model through
  // RunContext::comm. A process that does not say so is refused in a split run.
  virtual bool runsAcrossRanks() const { return false; }
  // Whether, split, it computes over the whole model on every rank alike (RunContext::replica,
  // crackle/whole_replica.hpp): contact, whose surface any two ranks' fragments share.
  virtual bool runsOnWholeModel() const { return false; }
  // Whether a process that runs across ranks cannot with its parameters: then `where` and `why`
  // say which key and why (a fluid driver's `wet: opened`), for the refusal at check and run.
  virtual bool refusesAcrossRanks(Place& /*where*/, std::string& /*why*/) const { return false; }
};

class Load : public Process {
 public:
  static constexpr const char* kKind = "load";
  ~Load() override;
  Stage stage() const override { return Stage::Other; }
};

class Contact : public Process {
 public:
  static constexpr const char* kKind = "contact";
  ~Contact() override;
  Stage stage() const override { return Stage::Contact; }
};

class FluidDriver : public Process {
 public:
  static constexpr const char* kKind = "fluid";
  ~FluidDriver() override;
  Stage stage() const override { return Stage::Fluid; }
  // A driver whose fluid moves by a flow of its own (sub-cycled inside the step) says so, and
  // advances it in advanceFlow(), which the kernel calls right after the driver's addForces()
  // and clocks as stage_seconds' fluid_flow: what the flow costs, apart from the driver's forces.
  virtual bool hasFlow() const { return false; }
  virtual void advanceFlow(Model&) {}
};

class EventDetector : public Process {
 public:
  static constexpr const char* kKind = "event_detector";
  ~EventDetector() override;
  Stage stage() const override { return Stage::Events; }
};

// Observes the run and reports measurements (wave arrivals, openings against a closed form)
// into summary.json in finish(); it changes nothing.
class Monitor : public Process {
 public:
  static constexpr const char* kKind = "monitor";
  ~Monitor() override;
  Stage stage() const override { return Stage::Events; }
};

}  // namespace crackle
