#pragma once
// The seismicity plugin: the crack_break event detector and the post-processor types.
// One source file per type; the statistics themselves live in the seismology library beside it
// (crackle/post.hpp, seismology/).
#include <cstdio>
#include <string>
#include <vector>

#include "crackle/post_processor.hpp"
#include "crackle/process.hpp"

namespace crackle::seismicity {

// The results of the estimators that other entries read (their figures): each type declares
// them with ParamSpec::gives, the pipeline checks every result it returns against them, and a
// reader's keys (ParamDecl::readsResult) against its source's at `check`.
inline const std::vector<std::string> kBValueResult = {
    "b", "sigma_b", "sigma_b_aki", "mc", "a", "n", "mean_magnitude", "bin", "method", "mc_method", "fmd"};
inline const std::vector<std::string> kDValueResult = {"D",         "r_min", "r_max",      "n_pairs",  "r2",   "n_fit",
                                                       "intercept", "range", "dimensions", "n_points", "curve"};

// Every crack element that breaks is one raw event (physics.md section 11), appended to
// events.csv as the run goes, once its source window has passed: the jump across it then
// gives its moment tensor (moment_tensor.hpp).
class CrackBreak final : public EventDetector {
 public:
  static constexpr const char* kType = "crack_break";
  static std::string doc();
  static ParamSpec validParams();
  explicit CrackBreak(const Params& p);
  ~CrackBreak() override;
  bool setup(Model& model, RunContext& ctx) override;
  void afterStep(Model& model, RunContext& ctx) override;
  void finish(Model& model, RunContext& ctx, nlohmann::json& summary) override;
  // The counters, and events.csv's length: a restart cuts off the rows written after it.
  void saveState(StateWriter& w) const override;
  void loadState(StateReader& r) override;
  bool runsAcrossRanks() const override { return true; }

 private:
  template <class Self, class Visit>
  static void stateFields(Self& self, Visit&& visit);  // the checkpointed members (state.hpp)
  // An event waiting for its jump to settle; plain values, saved as bytes in a checkpoint.
  struct Pending {
    Event event;
    double jump0_x = 0, jump0_y = 0;  // jump at the break
    double sum_x = 0, sum_y = 0;      // over the second half of the window
    long samples = 0;
    double t_half = 0, t_end = 0;
    double nx = 0, ny = 0, lambda = 0, mu = 0;
  };
  void emit(Pending& p, const Model& model, bool truncated);
  static void takeCluster(Pending& p, const Model& model);
  void writeBuffer();
  void gatherEvents();  // a split run: every rank's events to rank 0, in the serial run's order

  double thickness_;
  double window_ = -1.0, width_ = -1.0;     // given source window (s), extent (m); < 0: default
  std::vector<Pending> pending_;            // in id order
  std::vector<std::string> cluster_names_;  // the model's perforation clusters, for the cluster column
  long truncated_ = 0, with_source_ = 0;
  long mode_table_[4][4] = {};  // [law mode][source mode]
  std::string path_;
  std::FILE* file_ = nullptr;
  std::string buffer_;  // one step's rows; its capacity is kept between steps
  long count_ = 0;
  double energy_sum_ = 0.0, magnitude_min_, magnitude_max_;
  const Communicator* comm_ = nullptr;  // a split run's ranks
  std::vector<Event> split_events_;     // a split run's: written at the end
};

// A post-processor type with no state but its parameters.
#define CRACKLE_POST_TYPE(Class, type_name)         \
  class Class final : public PostProcessor {        \
   public:                                          \
    static constexpr const char* kType = type_name; \
    static std::string doc();                       \
    static ParamSpec validParams();                 \
    explicit Class(const Params& p) : p_(p) {}      \
    nlohmann::json run(PostContext& ctx) override;  \
                                                    \
   private:                                         \
    Params p_;                                      \
  };

CRACKLE_POST_TYPE(SpatialClustering, "spatial_clustering")
CRACKLE_POST_TYPE(KdeTemporalClustering, "kde_temporal_clustering")
CRACKLE_POST_TYPE(EquivalentEventsPost, "equivalent_events")
CRACKLE_POST_TYPE(BValuePost, "b_value")
CRACKLE_POST_TYPE(DValuePost, "d_value")
CRACKLE_POST_TYPE(FmdFigure, "fmd_figure")
CRACKLE_POST_TYPE(DensityFigure, "density_figure")
CRACKLE_POST_TYPE(FractureMapFigure, "fracture_map_figure")
CRACKLE_POST_TYPE(CorrelationFigure, "correlation_figure")

#undef CRACKLE_POST_TYPE

// The result object of an earlier pipeline entry named by the parameter `key`.
const nlohmann::json& earlierResult(const PostContext& ctx, const Params& p, const std::string& key);
// Writes `data` as <out>/<stem>.plot.json for a plotting script and returns the path.
std::string writeFigureInput(const PostContext& ctx, const std::string& stem, const nlohmann::json& data);

}  // namespace crackle::seismicity
