// The post-processing pipeline: validate every entry, select its population, run it.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <set>

#include "crackle/params.hpp"
#include "crackle/post_processor.hpp"

namespace crackle {

namespace {

ParamSpec filterSpec() {
  ParamSpec s("Selects the population an entry works on; all given conditions must hold.");
  s.stringList("interface", {}, "interfaces kept: intact_rock, bedding, pre_existing (empty: all)");
  s.stringList("mode", {}, "failure modes kept: I, II, I-II (empty: all)");
  s.realOptional("t_min", "s", "earliest event time kept");
  s.realOptional("t_max", "s", "latest event time kept");
  s.realOptional("m_min", "", "smallest magnitude kept");
  s.realOptional("m_max", "", "largest magnitude kept");
  s.stringList("fracture", {},
               "fractures kept (of an earlier spatial_clustering): their ids, or largest, the fracture with the most "
               "raw events (the main hydraulic fracture, as the seed's example 3 takes D)");
  s.stringList("cluster", {},
               "perforation clusters kept (a stage's events.csv): their names, or none for the events no cluster's "
               "fluid reached");
  return s;
}

struct Filter {
  std::vector<Interface> interfaces;
  std::vector<FailureMode> modes;
  double t_min = -std::numeric_limits<double>::infinity(), t_max = std::numeric_limits<double>::infinity();
  double m_min = -std::numeric_limits<double>::infinity(), m_max = std::numeric_limits<double>::infinity();
  std::vector<long> fractures;        // spatial_clustering's ids kept (empty: all)
  bool largest_fracture = false;      // and the one with the most raw events, found when the entry runs
  std::vector<std::string> clusters;  // cluster names kept (empty: all)
  nlohmann::json describe = nlohmann::json::object();
  bool byFracture() const { return largest_fracture || !fractures.empty(); }
};

Filter readFilter(const Params& entry, Diagnostics& diags) {
  Filter f;
  if (!entry.has("filter")) return f;
  const Params& p = entry.block("filter");
  for (const std::string& s : p.stringList("interface")) try {
      f.interfaces.push_back(parseInterface(s));
    } catch (const std::invalid_argument& e) {
      diags.error(p.place("interface"), e.what());
    }
  for (const std::string& s : p.stringList("mode")) try {
      f.modes.push_back(parseMode(s));
    } catch (const std::invalid_argument& e) {
      diags.error(p.place("mode"), e.what());
    }
  for (const std::string& s : p.stringList("fracture")) {
    char* end = nullptr;
    const long id = std::strtol(s.c_str(), &end, 10);
    if (s == "largest") f.largest_fracture = true;
    else if (!s.empty() && *end == '\0' && id >= 0) f.fractures.push_back(id);
    else
      diags.error(p.place("fracture"),
                  "'" + s + "' is no fracture: give largest or an id of spatial_clustering's (0, 1, ...)");
  }
  if (f.byFracture()) f.describe["fracture"] = p.stringList("fracture");
  f.clusters = p.stringList("cluster");
  if (!f.clusters.empty()) f.describe["cluster"] = f.clusters;
  if (!f.interfaces.empty()) f.describe["interface"] = p.stringList("interface");
  if (!f.modes.empty()) f.describe["mode"] = p.stringList("mode");
  for (auto [key, slot] : {std::pair{"t_min", &f.t_min}, {"t_max", &f.t_max}, {"m_min", &f.m_min}, {"m_max", &f.m_max}})
    if (p.has(key)) {
      *slot = p.real(key);
      f.describe[key] = *slot;
    }
  return f;
}

// `magnitude`: the column m_min and m_max act on (the energy magnitude or Mw).
std::vector<std::size_t> select(const Catalog& c, const Filter& f, const std::vector<double>& magnitude) {
  std::vector<std::size_t> rows;
  // The kept clusters as the catalogue's indices (-1: none); a name it lacks keeps nothing.
  std::vector<std::int32_t> clusters;
  for (const std::string& name : f.clusters) {
    const auto it = std::find(c.cluster_names.begin(), c.cluster_names.end(), name);
    clusters.push_back(name == "none"                ? -1
                       : it != c.cluster_names.end() ? static_cast<std::int32_t>(it - c.cluster_names.begin())
                                                     : -2);
  }
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!clusters.empty() && std::find(clusters.begin(), clusters.end(), c.cluster[i]) == clusters.end()) continue;
    if (!f.interfaces.empty() &&
        std::find(f.interfaces.begin(), f.interfaces.end(), c.interface[i]) == f.interfaces.end())
      continue;
    if (!f.modes.empty() && std::find(f.modes.begin(), f.modes.end(), c.mode[i]) == f.modes.end()) continue;
    if (c.time[i] < f.t_min || c.time[i] > f.t_max) continue;
    if (magnitude[i] < f.m_min || magnitude[i] > f.m_max) continue;
    if (!f.fractures.empty() &&
        std::find(f.fractures.begin(), f.fractures.end(), c.fracture_id[i]) == f.fractures.end())
      continue;
    rows.push_back(i);
  }
  return rows;
}

// The fracture with the most raw events (ties: the first), or -1 when none was found.
long largestFracture(const std::vector<long>& fracture_of_event) {
  std::map<long, long> events;
  for (long f : fracture_of_event)
    if (f >= 0) ++events[f];
  long best = -1, most = 0;
  for (const auto& [f, n] : events)
    if (n > most) best = f, most = n;
  return best;
}

// The entry's filter with `largest` resolved on this run's fractures.
Filter resolved(const Filter& f, const PostState& st) {
  Filter out = f;
  if (!f.largest_fracture) return out;
  const long id = largestFracture(st.raw.fracture_id);
  // No fracture found: an id that no event has (-1 would keep the events of no fracture).
  out.fractures.push_back(id >= 0 ? id : std::numeric_limits<long>::min());
  out.describe["fracture_id"] = id;
  return out;
}

struct Entry {
  std::string name, type;
  Params params;
  Place place;
  Filter filter;
  std::shared_ptr<PostProcessor> object;
  std::vector<std::string> gives;  // the result keys its type declares
};

// The keys an entry reads from an earlier one (ParamDecl::readsResult) against what that one's
// type declares it gives: a reader swapped in or a source swapped out fails at `check`, not
// after the run.
void checkResultsRead(const ParamSpec& spec, const Entry& e, const std::vector<Entry>& earlier, Diagnostics& diags) {
  for (const ParamDecl& d : spec.decls()) {
    if (d.reads.empty()) continue;
    const std::string& source = e.params.string(d.name);
    const auto it = std::find_if(earlier.begin(), earlier.end(), [&](const Entry& x) { return x.name == source; });
    if (it == earlier.end()) {
      std::vector<std::string> names;
      for (const Entry& x : earlier) names.push_back(x.name);
      const std::string near = didYouMean(source, names);
      diags.error(e.params.place(d.name), "post." + e.name + ": no earlier pipeline entry named '" + source + "'" +
                                              (near.empty() ? "" : " (did you mean '" + near + "'?)"));
      continue;
    }
    std::string missing;
    for (const std::string& key : d.reads)
      if (std::find(it->gives.begin(), it->gives.end(), key) == it->gives.end())
        missing += (missing.empty() ? "" : ", ") + key;
    if (missing.empty()) continue;
    std::string given;
    for (const std::string& key : it->gives) given += (given.empty() ? "" : ", ") + key;
    diags.error(e.params.place(d.name),
                "post." + e.name + " (" + e.type + ") reads " + missing + " from the result of '" + source + "' (" +
                    it->type + "), which " + (given.empty() ? "declares no result keys" : "declares only " + given) +
                    ": name an entry whose type gives them, or declare them in its type (ParamSpec::gives)");
  }
}

std::string knownTypes(const Registry& reg) {
  std::string s;
  for (const TypeEntry* t : reg.ofKind(PostProcessor::kKind)) s += (s.empty() ? "" : ", ") + t->name;
  return s.empty() ? "none loaded (searched: " + std::to_string(reg.searched().size()) + " folders)" : s;
}

}  // namespace

YAML::Node defaultPipeline() {
  return YAML::Load(
      "- {name: b_value, type: b_value, bin: 0.1, mc: maxc, method: utsu}\n"
      "- {name: d_value, type: d_value}\n"
      "- {name: fmd, type: fmd_figure, b_value: b_value}\n");
}

namespace {

// Every entry checked (all errors into `diags`, with did-you-mean) and made; an entry with an
// error is left out.
std::vector<Entry> readPipeline(const YAML::Node& pipeline, const std::string& file, Diagnostics& diags) {
  Registry& reg = Registry::instance();
  if (reg.ofKind(PostProcessor::kKind).empty()) PluginLoader(reg).loadDefault();
  const bool given = pipeline.IsDefined() && !pipeline.IsNull();
  const YAML::Node list = given ? pipeline : defaultPipeline();
  const std::string source = given ? file : "<default pipeline>";
  std::vector<Entry> entries;
  if (!list.IsSequence()) {
    diags.error(placeOf(list, source), "the post-processing pipeline must be a list of {name, type, ...}");
    return entries;
  }
  std::set<std::string> names;
  bool makes_clustered = false;  // an earlier entry makes equivalent events
  bool makes_fractures = false;  // an earlier entry numbers the fractures
  for (const YAML::Node& node : list) {
    const Place where = placeOf(node, source);
    if (!node.IsMap()) {
      diags.error(where, "a pipeline entry must be a block {name, type, ...}");
      continue;
    }
    const YAML::Node type_node = node["type"], name_node = node["name"];
    if (!type_node || !type_node.IsScalar()) {
      diags.error(where, "pipeline entry without 'type' (post-processor types: " + knownTypes(reg) + ")");
      continue;
    }
    const std::string type = type_node.Scalar();
    const std::string name = name_node && name_node.IsScalar() ? name_node.Scalar() : type;
    if (!names.insert(name).second) {
      diags.error(placeOf(name_node ? name_node : node, source), "duplicate pipeline entry name '" + name + "'");
      continue;
    }
    const TypeEntry* te = reg.find(PostProcessor::kKind, type);
    if (!te) {
      std::vector<std::string> known;
      for (const TypeEntry* t : reg.ofKind(PostProcessor::kKind)) known.push_back(t->name);
      const std::string near = didYouMean(type, known);
      diags.error(placeOf(type_node, source), "unknown post-processor type '" + type + "'" +
                                                  (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                                                  "; known: " + knownTypes(reg));
      continue;
    }
    ParamSpec spec = te->params;
    spec.allowKey("name");
    spec.allowKey("type");
    spec.block("filter", filterSpec(), "population this entry works on");
    spec.choice("events", "auto", {"auto", "raw", "clustered"},
                "raw events, equivalent events, or auto: equivalent events once an earlier entry made them");
    spec.choice("magnitude", "energy", {"energy", "moment"},
                "the magnitude this entry reads: energy (Gutenberg, from the kinetic energy) or moment (Mw from "
                "the source's scalar moment; events without one are left out)");
    const std::size_t before = diags.list().size();
    Entry e{name, type, validate(spec, node, source, "post." + name, diags), where, {}, {}, te->params.given()};
    e.filter = readFilter(e.params, diags);
    if (diags.list().size() == before) checkResultsRead(spec, e, entries, diags);
    if (diags.list().size() == before && e.params.string("events") == "clustered" && !makes_clustered)
      diags.error(e.params.place("events"),
                  "post." + name + ": 'events: clustered' needs an equivalent_events entry before it");
    if (diags.list().size() == before && e.filter.byFracture() && !makes_fractures)
      diags.error(e.params.block("filter").place("fracture"),
                  "post." + name + ": 'filter.fracture' needs a spatial_clustering entry before it");
    makes_clustered |= type == "equivalent_events";
    makes_fractures |= type == "spatial_clustering";
    if (diags.list().size() != before) continue;
    // The type's own checks of its parameters together (its constructor).
    try {
      e.object = reg.create<PostProcessor>(e.type, e.params, e.name);
    } catch (const InputError& err) {
      for (const auto& d : err.diagnostics()) diags.error(d.place.file.empty() ? where : d.place, d.message);
      if (err.diagnostics().empty()) diags.error(where, "post." + name + ": " + err.what());
      continue;
    }
    entries.push_back(std::move(e));
  }
  return entries;
}

}  // namespace

void validatePipeline(const YAML::Node& pipeline, const std::string& file, Diagnostics& diags) {
  readPipeline(pipeline, file, diags);
}

nlohmann::json runPipeline(PostState& st, const YAML::Node& pipeline, const std::string& file) {
  Diagnostics diags;
  std::vector<Entry> entries = readPipeline(pipeline, file, diags);
  diags.throwIfAny();

  for (Entry& e : entries) {
    const std::string events = e.params.string("events");
    // 'clustered' has an equivalent_events entry before it (checked above), which may have
    // made nothing (too few events): this entry then has no population.
    const bool clustered = events == "clustered" || (events == "auto" && st.clustered);
    const Catalog& src = clustered && st.clustered ? st.clustered->events : st.raw;
    const bool moment = e.params.string("magnitude") == "moment";
    const Filter filter = resolved(e.filter, st);
    std::vector<std::size_t> rows =
        clustered && !st.clustered ? std::vector<std::size_t>{} : select(src, filter, moment ? src.mw : src.magnitude);
    if (moment) std::erase_if(rows, [&](std::size_t r) { return !std::isfinite(src.mw[r]); });
    // Every event, in order, and the magnitudes as read: the entry works on the catalogue itself
    // (a copy would double the memory of a large catalogue).
    bool whole = !moment && rows.size() == src.size();
    for (std::size_t k = 0; whole && k < rows.size(); ++k) whole = rows[k] == k;
    Catalog selected;
    if (!whole) selected = src.subset(rows);
    if (moment) selected.magnitude = selected.mw;
    const Catalog& population = whole ? src : selected;
    PostContext ctx{st, population, rows, clustered, e.name, e.place};
    nlohmann::json result;
    try {
      if (clustered && !st.clustered) throw InputError("no equivalent events (the equivalent_events entry made none)");
      if (population.empty()) throw InputError("no events in this population");
      result = e.object->run(ctx);
      // What the type declares it gives, others read: a result without it is the type's bug.
      for (const std::string& key : e.gives)
        if (!result.contains(key))
          throw std::logic_error("its result has no '" + key + "', which its type declares it gives");
    } catch (const InputError& err) {
      // The data cannot give this result (too few events, no magnitude spread): reported.
      std::cerr << e.place.str() << ": warning: post." << e.name << " (" << e.type << "): " << err.what() << "\n";
      result = {{"error", err.what()}};
    } catch (const std::exception& err) {
      // The entry failed (a figure's script, a plugin's bug): the others' results are kept, and
      // the command ends with exit status 1 naming it (failedEntries).
      std::cerr << e.place.str() << ": error: post." << e.name << " (" << e.type << ") failed: " << err.what() << "\n";
      result = {{"error", err.what()}, {"failed", true}};
    }
    if (!result.is_object()) result = {{"value", result}};
    result["type"] = e.type;
    result["population"] = {{"source", clustered ? "clustered" : "raw"}, {"events", population.size()}};
    if (moment) result["population"]["magnitude"] = "moment";
    if (!filter.describe.empty()) result["population"]["filter"] = filter.describe;
    st.results[e.name] = std::move(result);
  }
  return st.results;
}

namespace {
bool hasDataRows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
  return false;
}
}  // namespace

nlohmann::json postProcessRun(const std::string& run_dir, const YAML::Node& pipeline, const std::string& file,
                              const std::string& out_dir, long& clustered_count) {
  namespace fs = std::filesystem;
  const std::string events = (fs::path(run_dir) / "events.csv").string();
  if (!fs::exists(events)) throw InputError(Place{events}, "the run folder has no events.csv");
  if (!hasDataRows(events)) return {{"note", "no events: nothing to post-process"}};
  PostState st;
  st.run_dir = run_dir;
  st.out_dir = out_dir;
  st.share_dir = shareDir();
  fs::create_directories(out_dir);
  CatalogReport report;
  st.raw = readEventsCsv(events, report);
  // The run's results.h5 gets the raw events too, now that its writer has closed it
  // (only in place: post-processing into another folder leaves the run untouched).
  const fs::path h5 = fs::path(run_dir) / "results.h5";
  if (fs::exists(h5) && fs::equivalent(fs::path(run_dir), fs::path(out_dir))) writeEventsH5(h5.string(), st.raw);
  nlohmann::json post = runPipeline(st, pipeline, file);
  if (st.clustered) clustered_count = static_cast<long>(st.clustered->events.size());
  return post;
}

nlohmann::json postProcessCatalog(const std::string& csv, const YAML::Node& catalog, const YAML::Node& pipeline,
                                  const std::string& file, const std::function<std::string()>& out_dir) {
  const bool mapped = catalog.IsDefined() && !catalog.IsNull();
  const CatalogMapping mapping = mapped ? readCatalogMapping(catalog, file) : CatalogMapping{};
  PostState st;
  CatalogReport report;
  st.raw = readCatalogCsv(csv, mapping, report);
  st.out_dir = out_dir();
  st.share_dir = shareDir();
  nlohmann::json summary = {{"source", csv},
                            {"rows", report.rows},
                            {"events", st.raw.size()},
                            {"dimensions", st.raw.dimensions},
                            {"skipped_rows", report.skipped_rows},
                            {"duplicates", report.duplicates},
                            {"duplicate_lines", report.duplicate_lines},
                            {"catalogue_bytes", st.raw.bytes()}};
  summary["post"] = runPipeline(st, pipeline, file);
  if (st.clustered) summary["clustered_events"] = st.clustered->events.size();
  return summary;
}

}  // namespace crackle
