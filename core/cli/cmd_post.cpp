// crackle post RUN_DIR | --catalog FILE.csv [--pipeline POST.yaml] [--out DIR]
#include <yaml-cpp/yaml.h>

#include <boost/program_options.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.hpp"
#include "crackle/params.hpp"
#include "crackle/plugin.hpp"
#include "crackle/runner.hpp"
#include "errors.hpp"
#include "parse.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace crackle::cli {

namespace {

struct PostFile {
  YAML::Node pipeline;  // null: the default pipeline
  YAML::Node catalog;   // null: the default columns
  bool has_catalog = false;
};

// POST.yaml is either a list of entries, or {catalog: {...}, post: [...]}.
PostFile readPostFile(const std::string& file) {
  PostFile pf;
  if (file.empty()) return pf;
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw InputError(Place{file}, "cannot read the pipeline file");
  } catch (const YAML::Exception& e) {
    throw InputError(Place{file, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  Diagnostics duplicates;  // yaml-cpp keeps the last of two equal keys without a word
  checkDuplicateKeys(root, file, duplicates);
  duplicates.throwIfAny();
  if (root.IsSequence()) {
    pf.pipeline = root;
    return pf;
  }
  if (!root.IsMap()) throw InputError(placeOf(root, file), "expected a list of post-processors or {catalog, post}");
  Diagnostics diags;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key == "post") {
      pf.pipeline = kv.second;
    } else if (key == "catalog") {
      pf.catalog = kv.second;
      pf.has_catalog = true;
    } else {
      const std::string near = didYouMean(key, {"post", "catalog"});
      diags.error(placeOf(kv.first, file), "unknown key '" + key + "'" +
                                               (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                                               "; a POST.yaml holds 'catalog' and 'post'");
    }
  }
  diags.throwIfAny();
  return pf;
}

void writeSummary(const fs::path& out_dir, const nlohmann::json& summary) {
  writeFileChecked((out_dir / "summary.json").string(), summary.dump(2) + "\n");
}

// In place (crackle post RUN_DIR): summary.json is written aside and renamed over the run's,
// so that a failed write leaves the run's summary as it was.
void replaceSummary(const fs::path& run_dir, const nlohmann::json& summary) {
  const fs::path target = run_dir / "summary.json", temp = run_dir / "summary.json.partial";
  writeFileChecked(temp.string(), summary.dump(2) + "\n");
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp);
    throw std::runtime_error(target.string() + ": cannot write: " + ec.message());
  }
}

bool sameFolder(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec);
}

}  // namespace

int reportFailedPost(const nlohmann::json& post, const std::string& out_dir) {
  std::string failed;
  if (post.is_object())
    for (const auto& [name, result] : post.items())
      if (result.is_object() && result.value("failed", false))
        failed += (failed.empty() ? "" : ", ") + name + " (" + result.value("type", std::string("?")) + ")";
  if (failed.empty()) return 0;
  std::cerr << "crackle: post-processing failed for " << failed << " (the error of each in " << out_dir
            << "/summary.json); the other entries' results are there\n";
  return 1;
}

namespace {

// The post-processing plugin's stage (libcrackle_seismicity provides it).
const PostRunStage& postStage() {
  Registry& reg = Registry::instance();
  if (!reg.postRunStage()) PluginLoader(reg).loadDefault();
  const PostRunStage* stage = reg.postRunStage();
  if (!stage || !stage->catalog) {
    std::string folders;
    for (const std::string& f : reg.searched()) folders += (folders.empty() ? "" : ", ") + f;
    throw InputError(Place{"crackle post"},
                     "no plugin provides post-processing (libcrackle_seismicity); plugin "
                     "folders searched: " +
                         (folders.empty() ? "none" : folders));
  }
  return *stage;
}

int postCatalog(const std::string& csv, const std::string& pipeline_file, std::string out_dir) {
  const PostFile pf = readPostFile(pipeline_file);
  if (out_dir.empty()) out_dir = (fs::path("out") / fs::path(csv).stem()).string();
  std::optional<OutputFolder> folder;  // written aside once the catalogue is read, replaces out_dir at the end
  const nlohmann::json summary = postStage().catalog(csv, pf.catalog, pf.pipeline, pipeline_file, [&] {
    folder.emplace(out_dir, std::vector<std::string>{csv, pipeline_file});
    return folder->path();
  });
  writeSummary(folder->path(), summary);
  folder->commit();
  std::cout << "crackle post: " << summary["events"] << " events from " << csv << " (" << summary["skipped_rows"]
            << " rows skipped, " << summary["duplicates"] << " duplicates) -> " << out_dir << "/summary.json\n";
  return reportFailedPost(summary["post"], out_dir);
}

int postRun(const std::string& run_dir, const std::string& pipeline_file, std::string out_dir) {
  if (!fs::is_directory(run_dir)) throw InputError(Place{run_dir}, "not a run folder");
  const PostFile pf = readPostFile(pipeline_file);
  if (pf.has_catalog) throw InputError(placeOf(pf.catalog, pipeline_file), "'catalog' applies to --catalog only");
  YAML::Node pipeline = pf.pipeline;
  std::string source = pipeline_file;
  const fs::path old_summary = fs::path(run_dir) / "summary.json";
  nlohmann::json summary = nlohmann::json::object();
  if (fs::exists(old_summary)) {
    std::ifstream in(old_summary);
    summary = nlohmann::json::parse(in, nullptr, false);
    if (summary.is_discarded()) summary = nlohmann::json::object();
  }
  // Without --pipeline, the run's own scene pipeline when summary.json names the scene.
  if (pipeline_file.empty() && summary.contains("scene") && summary["scene"].is_string() &&
      fs::exists(summary["scene"].get<std::string>())) {
    source = summary["scene"].get<std::string>();
    pipeline = YAML::LoadFile(source)["post"];
  }
  if (out_dir.empty()) out_dir = run_dir;
  // Into the run's own folder: an update in place. Elsewhere: a folder of its own, written
  // aside and replacing out_dir at the end, like a run's.
  const bool in_place = sameFolder(out_dir, run_dir);
  std::optional<OutputFolder> folder;
  if (!in_place) folder.emplace(out_dir, std::vector<std::string>{run_dir, pipeline_file, source});
  const std::string write_dir = in_place ? run_dir : folder->path();
  long clustered = 0;
  nlohmann::json post = postStage().run(run_dir, pipeline, source, write_dir, clustered);
  if (!in_place) summary = {{"run", run_dir}};
  summary["post"] = post;
  if (!summary.contains("events") || !summary["events"].is_object()) summary["events"] = nlohmann::json::object();
  summary["events"]["clustered"] = clustered;
  if (in_place) {
    replaceSummary(run_dir, summary);
  } else {
    writeSummary(write_dir, summary);
    folder->commit();
  }
  std::cout << "crackle post: " << run_dir << " -> " << out_dir << "/summary.json\n";
  return reportFailedPost(post, out_dir);
}

}  // namespace

int cmdPost(int argc, char** argv) {
  return guarded([&] {
    std::string run_dir, catalog, pipeline, out;
    po::options_description opts(
        "crackle post RUN_DIR [--pipeline POST.yaml] [--out DIR]\n"
        "crackle post --catalog FILE.csv [--pipeline POST.yaml] [--out DIR]\n\n"
        "Post-processes a finished run's events.csv, or an event catalogue (simulated or field),\n"
        "with a pipeline of post-processors (default: b-value, D-value, FMD figure)");
    opts.add_options()("help,h", "this help")("catalog", po::value(&catalog), "event catalogue CSV")(
        "pipeline", po::value(&pipeline), "POST.yaml: a list of {name, type, ...}, or {catalog: {...}, post: [...]}")(
        "out", po::value(&out), "output folder (default: RUN_DIR, or out/<catalogue stem>)");
    po::variables_map vm;
    if (!parseCommandLine(argc, argv, opts, run_dir, "crackle post", vm)) return 0;
    if (run_dir.empty() == catalog.empty())
      throw InputError(Place{"crackle post"}, "give either RUN_DIR or --catalog FILE.csv (see --help)");
    return catalog.empty() ? postRun(run_dir, pipeline, out) : postCatalog(catalog, pipeline, out);
  });
}

}  // namespace crackle::cli
