// crackle sweep: runs one scene for every combination of parameter values, each in its own
// folder, and collects the metrics (error against the closed form, wall time, steps, element
// counts) into one CSV and one figure.

#include <yaml-cpp/yaml.h>
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "commands.hpp"
#include "crackle/child_process.hpp"
#include "crackle/plugin.hpp"
#include "crackle/runner.hpp"
#include "errors.hpp"
#include "limit_options.hpp"
#include "parse.hpp"
#include "sweep.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace crackle::cli::sweep {

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// "5 mm" -> 5 and "mm"; false when the text does not start with a number.
bool splitQuantity(const std::string& text, double& value, std::string& unit) {
  const char* begin = text.c_str();
  char* end = nullptr;
  value = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(value)) return false;
  unit = std::string(end);
  unit.erase(0, unit.find_first_not_of(" \t"));
  unit.erase(unit.find_last_not_of(" \t") + 1);
  return true;
}

// {from, to, count, scale}: evenly spaced values, in linear or logarithmic steps.
std::vector<std::string> rangeValues(const YAML::Node& node, const std::string& file, const std::string& key,
                                     long max_variants, Diagnostics& diags) {
  static const std::vector<std::string> keys = {"from", "to", "count", "scale"};
  for (const auto& kv : node) {
    const std::string k = kv.first.as<std::string>();
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
      const std::string near = didYouMean(k, keys);
      diags.error(placeOf(kv.first, file), "unknown key '" + k + "' in the range of '" + key + "'" +
                                               (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                                               "; a range is {from, to, count, scale: linear|log}");
    }
  }
  for (const char* k : {"from", "to", "count"})
    if (!node[k] || !node[k].IsScalar()) {
      diags.error(placeOf(node, file), "the range of '" + key + "' needs '" + k + "'");
      return {};
    }
  double from = 0, to = 0, count_value = 0;
  std::string from_unit, to_unit, count_unit;
  if (!splitQuantity(node["from"].Scalar(), from, from_unit)) {
    diags.error(placeOf(node["from"], file), "'" + key + ".from' must be a number (with a unit or none)");
    return {};
  }
  if (!splitQuantity(node["to"].Scalar(), to, to_unit)) {
    diags.error(placeOf(node["to"], file), "'" + key + ".to' must be a number (with a unit or none)");
    return {};
  }
  if (from_unit != to_unit) {
    diags.error(placeOf(node["to"], file), "'" + key + "': 'from' and 'to' must be written in one unit ('" + from_unit +
                                               "' and '" + to_unit + "')");
    return {};
  }
  if (!splitQuantity(node["count"].Scalar(), count_value, count_unit) || !count_unit.empty() || count_value < 1 ||
      count_value != std::floor(count_value)) {
    diags.error(placeOf(node["count"], file), "'" + key + ".count' must be a whole number >= 1");
    return {};
  }
  if (count_value > static_cast<double>(max_variants)) {  // before a value is made
    diags.error(placeOf(node["count"], file), "'" + key + ".count' = " + node["count"].Scalar() +
                                                  " values: more than the limit of " + std::to_string(max_variants) +
                                                  " variants of a sweep (--max-variants raises it)");
    return {};
  }
  std::string scale = node["scale"] ? node["scale"].Scalar() : "linear";
  if (scale != "linear" && scale != "log") {
    diags.error(placeOf(node["scale"], file), "'" + key + ".scale' is 'linear' or 'log', not '" + scale + "'");
    return {};
  }
  if (scale == "log" && !(from > 0 && to > 0)) {
    diags.error(placeOf(node, file), "'" + key + "': a log range needs 'from' and 'to' above 0");
    return {};
  }
  const auto count = static_cast<long>(count_value);
  std::vector<std::string> values;
  for (long k = 0; k < count; ++k) {
    const double f = count == 1 ? 0.0 : static_cast<double>(k) / static_cast<double>(count - 1);
    const double v = scale == "log" ? from * std::pow(to / from, f) : from + f * (to - from);
    values.push_back(formatNumber(v) + (from_unit.empty() ? "" : " " + from_unit));
  }
  return values;
}

SweepFile readSweep(const std::string& file, long max_variants) {
  if (!fs::exists(file)) throw InputError(Place{file}, "no such sweep file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw InputError(Place{file, e.mark.line + 1, e.mark.column + 1}, "cannot read the sweep file: " + e.msg);
  }
  Diagnostics diags;
  checkDuplicateKeys(root, file, diags);  // yaml-cpp keeps the last of two equal keys without a word
  diags.throwIfAny();
  if (!root.IsMap()) throw InputError(placeOf(root, file), "a sweep file is a mapping {scene, parameters, mode}");
  static const std::vector<std::string> top = {"scene", "parameters", "mode", "description"};
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    if (std::find(top.begin(), top.end(), k) == top.end()) {
      const std::string near = didYouMean(k, top);
      diags.error(placeOf(kv.first, file), "unknown key '" + k + "' in a sweep file" +
                                               (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                                               "; known: scene, parameters, mode, description");
    }
  }
  SweepFile S;
  S.file = file;
  if (!root["scene"] || !root["scene"].IsScalar()) {
    diags.error(placeOf(root, file), "a sweep file needs 'scene: PATH' (relative to the sweep file)");
  } else {
    S.scene = (fs::path(file).parent_path() / root["scene"].Scalar()).lexically_normal().string();
    if (!fs::exists(S.scene)) diags.error(placeOf(root["scene"], file), "no such scene file '" + S.scene + "'");
  }
  if (root["mode"]) {
    const std::string mode = root["mode"].IsScalar() ? root["mode"].Scalar() : "";
    if (mode != "grid" && mode != "zip")
      diags.error(placeOf(root["mode"], file),
                  "'mode' is 'grid' (every combination) or 'zip' (the i-th values together)");
    S.zip = mode == "zip";
  }
  const YAML::Node params = root["parameters"];
  if (!params || !params.IsMap() || params.size() == 0) {
    diags.error(placeOf(params ? params : root, file),
                "'parameters' is a mapping {dotted.key: [values...]} or {dotted.key: {from, to, count, scale}}");
  } else {
    for (const auto& kv : params) {
      SweepParameter p;
      p.key = kv.first.as<std::string>();
      p.place = placeOf(kv.first, file);
      const YAML::Node& v = kv.second;
      if (v.IsSequence()) {
        for (const auto& item : v) {
          if (item.IsScalar()) {
            p.values.push_back(item.Scalar());
          } else {
            diags.error(placeOf(item, file),
                        "values of '" + p.key + "' must be scalars (numbers with or without a unit)");
          }
        }
      } else if (v.IsMap()) {
        p.values = rangeValues(v, file, p.key, max_variants, diags);
      } else {
        diags.error(placeOf(v, file), "'" + p.key + "' takes a list of values or a range {from, to, count, scale}");
      }
      if (v.IsSequence() && v.size() == 0) diags.error(placeOf(v, file), "'" + p.key + "' has no values");
      S.parameters.push_back(std::move(p));
    }
  }
  if (diags.empty() && S.zip)
    for (const auto& p : S.parameters)
      if (p.values.size() != S.parameters.front().values.size())
        diags.error(p.place, "mode zip: '" + p.key + "' has " + std::to_string(p.values.size()) + " values, '" +
                                 S.parameters.front().key + "' has " +
                                 std::to_string(S.parameters.front().values.size()));
  diags.throwIfAny();
  return S;
}

// A sweep of more variants than the limit is refused before any is made or checked, with the
// estimate: the count, and variant 0's steps and wall time (as `check` makes it) times it.
void refuseTooManyVariants(const SweepFile& S, long max_variants, const SceneLimits& limits, PluginLoader& loader) {
  double count = S.zip ? static_cast<double>(S.parameters.front().values.size()) : 1.0;
  if (!S.zip)
    for (const auto& p : S.parameters) count *= static_cast<double>(p.values.size());
  if (count <= static_cast<double>(max_variants)) return;
  char text[512];
  std::snprintf(text, sizeof text,
                "the sweep makes %.6g variants, more than the limit of %ld (--max-variants raises it)", count,
                max_variants);
  std::string message = text;
  std::vector<std::string> sets;
  for (const auto& p : S.parameters) sets.push_back(p.key + "=" + p.values.front());
  try {
    const auto first = loadScene(S.scene, sets, "", loader, limits);
    const double seconds = estimatedWallSeconds(static_cast<double>(first->max_steps), first->sim->model());
    std::snprintf(text, sizeof text, "; variant 0 alone is %ld steps, about %s on one core: the sweep about %s",
                  first->max_steps, formatDuration(seconds).c_str(), formatDuration(seconds * count).c_str());
    message += text;
  } catch (const InputError&) {
    // variant 0 is not a valid scene: the count alone says enough
  }
  throw InputError(S.parameters.front().place, message);
}

// The values of each variant, one per parameter: the cartesian product (grid, the last
// parameter varying fastest) or the i-th values together (zip).
std::vector<std::vector<std::string>> variants(const SweepFile& S) {
  std::vector<std::vector<std::string>> out;
  if (S.zip) {
    for (size_t i = 0; i < S.parameters.front().values.size(); ++i) {
      out.emplace_back();
      for (const auto& p : S.parameters) out.back().push_back(p.values[i]);
    }
    return out;
  }
  out.emplace_back();
  for (const auto& p : S.parameters) {
    std::vector<std::vector<std::string>> next;
    for (const auto& partial : out)
      for (const auto& v : p.values) {
        next.push_back(partial);
        next.back().push_back(v);
      }
    out = std::move(next);
  }
  return out;
}

std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string jsonCell(const nlohmann::json& j) {
  if (j.is_null()) return "";
  if (j.is_number_float()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", j.get<double>());
    return buf;
  }
  if (j.is_string()) return csvCell(j.get<std::string>());
  return csvCell(j.dump());
}

void writeCsv(const std::string& path, const SweepFile& S, const std::vector<Row>& rows) {
  bool verified = false;
  for (const auto& r : rows) verified |= r.summary.contains("verification");
  std::ostringstream os;
  os << "variant";
  for (const auto& p : S.parameters) os << "," << csvCell(p.key);
  os << ",status,steps,dt_s,triangles,crack_elements,wall_time_s,simulated_time_s";
  if (verified) os << ",quantity,measured,expected,error";
  os << "\n";
  for (size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    const nlohmann::json& s = r.summary;
    auto field = [&](const nlohmann::json& obj, const char* key) {
      return obj.contains(key) ? jsonCell(obj[key]) : "";
    };
    const nlohmann::json counts = s.contains("counts") ? s["counts"] : nlohmann::json::object();
    os << k;
    for (const auto& v : r.values) os << "," << csvCell(v);
    os << "," << csvCell(r.status) << "," << field(s, "steps") << "," << field(s, "dt_s") << ","
       << field(counts, "triangles") << "," << field(counts, "crack_elements") << "," << field(s, "wall_time_s") << ","
       << field(s, "simulated_time_s");
    if (verified) {
      const nlohmann::json v = s.contains("verification") ? s["verification"] : nlohmann::json::object();
      os << "," << field(v, "quantity") << "," << field(v, "measured") << "," << field(v, "expected") << ","
         << field(v, "error");
    }
    os << "\n";
  }
  writeFileChecked(path, os.str());
}

void plot(const std::string& csv, const std::string& png, const std::string& shown_png, bool quiet) {
  const fs::path script = fs::path(shareDir()) / "plot_sweep.py";
  const std::string python = "/usr/bin/python3";
  if (!fs::exists(script) || !fs::exists(python)) {
    std::cerr << "crackle sweep: warning: no figure (needs " << python << " and " << script.string() << ")\n";
    return;
  }
  int status = -1;
  try {
    // No shell: a path with a quote in it is a path, not a command.
    status = runChildProcess({python, script.string(), csv, png}, "crackle sweep: ");
  } catch (const std::runtime_error& e) {
    std::cerr << e.what() << "\n";
  }
  if (status != 0) std::cerr << "crackle sweep: warning: plot_sweep.py failed; " << csv << " is complete\n";
  else if (!quiet) std::cout << "wrote " << shown_png << "\n";
}

// Reads the command line into o; false after --help (printed), an InputError when it is wrong.
bool parseSweepOptions(int argc, char** argv, SweepOptions& o) {
  po::options_description opts("crackle sweep SWEEP.yaml [options]");
  opts.add_options()("help,h", "this help")("out,o", po::value(&o.out), "output folder (default out/<sweep stem>)")(
      "threads,t", po::value(&o.threads), "OpenMP threads of each run (default: all cores)")(
      "quiet,q", "no progress output")("max-variants", po::value(&o.max_variants),
                                       "refuse a sweep of more variants than this (default 1000)")(
      "emit", po::value(&o.emit),
      "slurm|list: write OUT/commands.txt (one crackle run per variant) and, for slurm, the job-array script "
      "OUT/sweep.slurm, instead of running the variants")(
      "collect", po::value(&o.collect), "DIR: gather DIR's finished variants (of --emit) into DIR/sweep.csv");
  o.limit_options.addTo(opts, "a variant");
  po::variables_map vm;
  if (!parseCommandLine(argc, argv, opts, o.sweep_file, "crackle sweep", vm)) {
    std::cout << "SWEEP.yaml: {scene: PATH (relative to SWEEP.yaml), mode: grid|zip,\n"
              << "  parameters: {dotted.key: [v1, v2, ...] | {from, to, count, scale: linear|log}}}\n"
              << "Writes OUT/variant_<k>/ (one run each), OUT/sweep.csv and OUT/sweep.png.\n"
              << "On a cluster: crackle sweep SWEEP.yaml --emit slurm --out DIR; sbatch DIR/sweep.slurm;\n"
              << "  then crackle sweep --collect DIR (the same sweep.csv and sweep.png).\n";
    return false;
  }
  if (!o.collect.empty()) {
    if (!o.sweep_file.empty() || !o.emit.empty())
      throw InputError(Place{"--collect"}, "--collect DIR reads DIR's sweep.json: give no sweep file and no --emit");
    return true;
  }
  if (o.sweep_file.empty()) throw InputError(Place{"crackle sweep"}, "no sweep file given (crackle sweep SWEEP.yaml)");
  if (!o.emit.empty() && o.emit != "slurm" && o.emit != "list")
    throw InputError(Place{"--emit"}, "'" + o.emit + "' is not a batch format: --emit slurm or --emit list");
  o.quiet = vm.count("quiet") > 0;
  if (o.max_variants < 1) throw InputError(Place{"--max-variants"}, "the variant limit must be at least 1");
  return true;
}

Variants describeVariants(const SweepFile& S) {
  Variants V;
  V.values = variants(S);
  V.sets.resize(V.values.size());
  V.labels.resize(V.values.size());
  for (size_t k = 0; k < V.values.size(); ++k)
    for (size_t i = 0; i < S.parameters.size(); ++i) {
      V.sets[k].push_back(S.parameters[i].key + "=" + V.values[k][i]);
      V.labels[k] += (V.labels[k].empty() ? "" : ", ") + S.parameters[i].key + " = " + V.values[k][i];
    }
  return V;
}

// A bad value of the sweep: the sweep file's place first (of the last parameter the scene's
// messages name, else of the first parameter), then the scene's messages.
InputError invalidVariant(const SweepFile& S, const Variants& V, size_t k, const InputError& e) {
  std::vector<Diagnostic> diags{{S.parameters.front().place, "variant " + std::to_string(k) + " (" + V.labels[k] +
                                                                 ") of the sweep is not a valid scene:"}};
  std::string messages = e.what();
  for (const auto& d : e.diagnostics()) {
    diags.push_back(d);
    messages += d.message;
  }
  for (auto it = S.parameters.rbegin(); it != S.parameters.rend(); ++it)
    if (messages.find(it->key) != std::string::npos) diags.front().place = it->place;
  if (e.diagnostics().empty()) diags.push_back({Place{S.scene}, e.what()});
  return InputError(std::move(diags));
}

// Every variant is checked (as `crackle check` would) before the first runs, and before
// anything is written: a bad value of the last is not found after the others ran. What they
// would write together must fit in the space free where the sweep writes.
void checkVariants(const SweepFile& S, const Variants& V, const SweepOptions& o, PluginLoader& loader,
                   const SceneLimits& limits) {
  double disk = 0.0;  // what all the variants will write together
  for (size_t k = 0; k < V.values.size(); ++k) {
    try {
      disk += estimateDisk(*loadScene(S.scene, V.sets[k], "", loader, limits)).written();
    } catch (const InputError& e) {
      throw invalidVariant(S, V, k, e);
    }
  }
  if (const double free = freeDiskBytes(o.out); disk > free)
    throw InputError(Place{o.sweep_file}, "the " + std::to_string(V.values.size()) + " variants would write about " +
                                              formatBytes(disk) +
                                              " (crackle check gives each one's estimate), more "
                                              "than the " +
                                              formatBytes(free) + " free where the sweep writes (" + o.out + ")");
}

// Variant k run into dir, quietly: its row of the CSV. An unstable or failed run is a row with
// that status; an invalid scene stops the sweep.
Row runVariant(const SweepFile& S, const Variants& V, size_t k, const std::string& dir, const SweepOptions& o,
               PluginLoader& loader, const SceneLimits& limits) {
  Row row;
  row.values = V.values[k];
  try {
    auto scene = loadScene(S.scene, V.sets[k], dir, loader, limits);
    RunOptions ro;
    ro.out_dir = dir;
    ro.quiet = true;
    ro.threads = o.threads;
    row.summary = runScene(*scene, ro);
  } catch (const InputError& e) {
    throw invalidVariant(S, V, k, e);
  } catch (const InstabilityError& e) {
    row.status = std::string("unstable: ") + e.what();
  } catch (const std::exception& e) {
    row.status = std::string("failed: ") + e.what();
  }
  return row;
}

// The progress line of a variant that ran: its steps, triangles, wall time and error, or its status.
void printOutcome(const Row& row) {
  if (row.status == "ok") {
    std::cout << "  " << row.summary["steps"] << " steps, " << row.summary["counts"]["triangles"] << " triangles, "
              << row.summary["wall_time_s"].get<double>() << " s";
    if (row.summary.contains("verification"))
      std::cout << ", error " << 100 * row.summary["verification"]["error"].get<double>() << " %";
    std::cout << std::endl;
  } else {
    std::cout << "  " << row.status << std::endl;
  }
}

}  // namespace crackle::cli::sweep

namespace crackle::cli {

int cmdSweep(int argc, char** argv) {
  using namespace sweep;
  return guarded([&] {
    SweepOptions o;
    if (!parseSweepOptions(argc, argv, o)) return 0;
    if (!o.collect.empty()) return collectSweep(o.collect, o.quiet);
    const SceneLimits& limits = o.limit_options.parsed();
    const SweepFile S = readSweep(o.sweep_file, o.max_variants);
    PluginLoader loader;
    refuseTooManyVariants(S, o.max_variants, limits, loader);
    if (o.out.empty()) o.out = (fs::path("out") / fs::path(o.sweep_file).stem()).string();
    const Variants V = describeVariants(S);
    checkVariants(S, V, o, loader, limits);
    if (!o.emit.empty()) return emitSweep(S, V, o);

    // The whole sweep is written into OUT.partial and replaces OUT at the end: no variant of an
    // earlier sweep stays beside this one's (docs/geometry-and-output.md, "The output folder").
    OutputFolder folder(o.out, {o.sweep_file, S.scene});
    const std::string csv = (fs::path(folder.path()) / "sweep.csv").string();
    std::vector<Row> rows;
    bool all_ok = true;
    for (size_t k = 0; k < V.values.size(); ++k) {
      const std::string dir = (fs::path(folder.path()) / ("variant_" + std::to_string(k))).string();
      if (!o.quiet)
        std::cout << "variant_" << k << " (" << k + 1 << " of " << V.values.size() << "): " << V.labels[k] << std::endl;
      Row row = runVariant(S, V, k, dir, o, loader, limits);
      if (!o.quiet) printOutcome(row);
      all_ok = all_ok && row.status == "ok";
      rows.push_back(std::move(row));
      writeCsv(csv, S, rows);
    }
    plot(csv, (fs::path(folder.path()) / "sweep.png").string(), (fs::path(o.out) / "sweep.png").string(), o.quiet);
    folder.commit();
    if (!o.quiet)
      std::cout << "wrote " << (fs::path(o.out) / "sweep.csv").string() << " (" << rows.size() << " variants)"
                << std::endl;
    return all_ok ? 0 : 1;
  });
}

}  // namespace crackle::cli
