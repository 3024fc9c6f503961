#pragma once
// The post-processor plugin kind and the pipeline that chains them. Each pipeline entry is
// {name, type, filter: {...}, events: raw|clustered|auto, the type's own parameters}; the
// pipeline handles `filter` and `events`, so that every type works on any population.
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "crackle/catalog.hpp"
#include "crackle/error.hpp"
#include "crackle/plugin.hpp"
#include "crackle/post.hpp"

namespace YAML {
class Node;
}

namespace crackle {

// What the entries of one pipeline share.
struct PostState {
  std::string run_dir;  // "" for an external catalogue
  std::string out_dir;
  std::string share_dir;  // plotting scripts (executableDir()/../share/crackle)
  std::string python = "/usr/bin/python3";
  Catalog raw;                             // every event, as read
  std::vector<long> fracture, segment;     // per raw event, once spatial / temporal clustering ran
  std::map<long, KdeResult> fracture_kde;  // fracture id -> density of its failure times
  std::optional<EquivalentEvents> clustered;
  nlohmann::json results = nlohmann::json::object();  // keyed by entry name
};

struct PostContext {
  PostState& state;
  const Catalog& events;                 // the population this entry works on
  const std::vector<std::size_t>& rows;  // its rows in the source catalogue
  bool clustered = false;                // source: the equivalent events, else raw events
  std::string name;                      // the entry's name
  Place place;                           // where the entry was written
  std::string outPath(const std::string& file_name) const;
  // Runs share_dir/<script> with state.python; throws std::runtime_error naming the
  // interpreter and the script when either is missing or the script fails.
  void runScript(const std::string& script, const std::vector<std::string>& args) const;
};

class PostProcessor : public Object {
 public:
  static constexpr const char* kKind = "post_processor";
  ~PostProcessor() override;
  // Returns the entry's result object (summary.json post.<name>). Not enough data for the
  // method: InputError, which the pipeline records as {"error": ...} and goes on.
  virtual nlohmann::json run(PostContext& ctx) = 0;
};

// The pipeline without --pipeline: b-value (Aki-Utsu, MAXC, bin 0.1), D-value (automatic
// range) and the FMD figure.
YAML::Node defaultPipeline();
// Validates every entry first (all errors together, with did-you-mean), then runs them in
// order. Loads the default plugin folders when no post-processor type is registered.
nlohmann::json runPipeline(PostState& state, const YAML::Node& pipeline, const std::string& file);
// The validation step of runPipeline alone, into `diags`: entry blocks and names, types (with
// did-you-mean), parameters, filters, 'events: clustered' after an equivalent_events entry, and
// each type's own checks (its constructor). A scene's `post:` is checked with the scene, so that
// `check` finds what `run` would find only after the simulation.
void validatePipeline(const YAML::Node& pipeline, const std::string& file, Diagnostics& diags);
// The `catalog:` block of a POST.yaml: column names (time or datetime over six columns, x, y,
// z, magnitude, energy) and duplicate tolerances. Unknown keys: InputError with did-you-mean.
CatalogMapping readCatalogMapping(const YAML::Node& block, const std::string& file);

}  // namespace crackle
