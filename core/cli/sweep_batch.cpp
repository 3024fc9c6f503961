// crackle sweep on a cluster: the variants as commands a scheduler runs (a Slurm job array, or
// one line each for GNU parallel or xargs), and the gathering of their runs into the same
// sweep.csv and sweep.png as a local sweep. The scheduler is the user's: crackle only writes
// what it runs and reads what it left.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "crackle/plugin.hpp"
#include "crackle/runner.hpp"
#include "sweep.hpp"

namespace fs = std::filesystem;

namespace crackle::cli::sweep {
namespace {

constexpr const char* kManifest = "sweep.json";

// A word for a POSIX shell: itself when it holds only characters no shell reads specially,
// else single-quoted.
std::string shellWord(const std::string& w) {
  const bool plain = !w.empty() && w.find_first_not_of(
                                       "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                       "0123456789_./=:,+-@%") == std::string::npos;
  if (plain) return w;
  std::string q = "'";
  for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string variantName(size_t k) { return "variant_" + std::to_string(k); }

// Variant k as one shell line: crackle run on the sweep's scene (its relative paths stay valid)
// with the variant's --set options, into OUT/variant_k, its output in OUT/logs/variant_k.log.
// The crackle that emits the sweep runs it: the same build, wherever the jobs start.
std::string runCommand(const SweepFile& S, const Variants& V, size_t k, const fs::path& out, int threads) {
  std::vector<std::string> words = {executablePath(),
                                    "run",
                                    fs::absolute(S.scene).lexically_normal().string(),
                                    "--out",
                                    (out / variantName(k)).string(),
                                    "--quiet"};
  if (threads > 0) words.insert(words.end(), {"--threads", std::to_string(threads)});
  for (const std::string& set : V.sets[k]) words.insert(words.end(), {"--set", set});
  std::string line;
  for (const std::string& w : words) line += (line.empty() ? "" : " ") + shellWord(w);
  return line + " > " + shellWord((out / "logs" / (variantName(k) + ".log")).string()) + " 2>&1";
}

// A job array of one task per variant: task k runs line k + 1 of commands.txt.
std::string slurmScript(const fs::path& out, const std::string& name, size_t variants, int threads) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# crackle sweep's job array: task k runs variant k, line k + 1 of commands.txt. Submit with\n"
    << "# sbatch " << shellWord((out / "sweep.slurm").string()) << "; when the tasks are done,\n"
    << "# crackle sweep --collect " << shellWord(out.string()) << " writes sweep.csv and sweep.png.\n"
    << "#SBATCH --job-name=" << shellWord("crackle-" + name) << "\n"
    << "#SBATCH --array=0-" << variants - 1 << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << (threads > 0 ? threads : 1) << "\n"
    << "#SBATCH --output=" << (out / "logs" / "slurm-%A_%a.out").string() << "\n"
    << "set -eu\n"
    << "export OMP_NUM_THREADS=\"${SLURM_CPUS_PER_TASK:-1}\"\n"
    << "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " << shellWord((out / "commands.txt").string()) << ")\n"
    << "exec bash -c \"$line\"\n";
  return s.str();
}

nlohmann::json manifest(const SweepFile& S, const Variants& V) {
  nlohmann::json keys = nlohmann::json::array();
  for (const auto& p : S.parameters) keys.push_back(p.key);
  return {{"sweep", fs::absolute(S.file).lexically_normal().string()},
          {"scene", fs::absolute(S.scene).lexically_normal().string()},
          {"parameters", keys},
          {"variants", V.values},
          {"labels", V.labels}};
}

// The last line of a variant's log that says what went wrong ("" when none does), without
// crackle's prefixes, as the local sweep's status says it.
std::string failureOf(const fs::path& log) {
  std::ifstream in(log);
  std::string line, error;
  while (std::getline(in, line))
    if (line.find("error") != std::string::npos || line.find("unstable") != std::string::npos) error = line;
  for (const char* prefix : {"crackle: ", "error: "})
    if (error.rfind(prefix, 0) == 0) error.erase(0, std::string(prefix).size());
  return error;
}

// What the scheduler left of variant k: its summary (ok), a checkpoint (stopped), a log that
// ends in an error (failed; the folder of a failed run is kept for the diagnosis), a run
// folder still being written, or nothing yet.
Row collectVariant(const fs::path& dir, size_t k, std::vector<std::string> values) {
  Row row;
  row.values = std::move(values);
  const fs::path done = dir / variantName(k) / "summary.json";
  const fs::path partial = dir / (variantName(k) + ".partial");
  const fs::path log = dir / "logs" / (variantName(k) + ".log");
  const std::string error = fs::exists(log) ? failureOf(log) : "";
  if (fs::exists(done)) {
    std::ifstream in(done);
    row.summary = nlohmann::json::parse(in, nullptr, false);
    if (row.summary.is_discarded()) {
      row.summary = nlohmann::json::object();
      row.status = "failed: " + done.string() + " is not JSON";
    }
  } else if (fs::exists(partial / "checkpoint.h5")) {
    row.status = "stopped: its checkpoint is in " + partial.string() + " (crackle run --restart)";
  } else if (!error.empty()) {
    row.status = "failed: " + error;
  } else if (fs::exists(partial)) {
    row.status = "running: " + partial.string() + " is being written (or its run was killed)";
  } else {
    row.status = "missing: not run yet (no " + (dir / variantName(k)).string() + ")";
  }
  return row;
}

}  // namespace

int emitSweep(const SweepFile& S, const Variants& V, const SweepOptions& o) {
  OutputFolder folder(o.out, {o.sweep_file, S.scene});
  const fs::path out = fs::absolute(folder.target()).lexically_normal();
  const fs::path staged = folder.path();
  fs::create_directories(staged / "logs");
  std::string commands;
  for (size_t k = 0; k < V.values.size(); ++k) commands += runCommand(S, V, k, out, o.threads) + "\n";
  writeFileChecked((staged / "commands.txt").string(), commands);
  writeFileChecked((staged / kManifest).string(), manifest(S, V).dump(2) + "\n");
  const std::string name = fs::path(o.sweep_file).stem().string();
  if (o.emit == "slurm") {
    const fs::path script = staged / "sweep.slurm";
    writeFileChecked(script.string(), slurmScript(out, name, V.values.size(), o.threads));
    fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  }
  folder.commit();
  if (o.emit == "list") {
    std::cout << commands;  // for `| parallel` or `| xargs -I{} sh -c {}`: nothing else on stdout
  } else if (!o.quiet) {
    std::cout << "wrote " << (out / "sweep.slurm").string() << " (" << V.values.size() << " variants): sbatch "
              << shellWord((out / "sweep.slurm").string()) << ", then crackle sweep --collect "
              << shellWord(out.string()) << "\n";
  }
  return 0;
}

int collectSweep(const std::string& dir_name, bool quiet) {
  const fs::path dir = dir_name;
  const fs::path file = dir / kManifest;
  if (!fs::exists(file))
    throw InputError(Place{file.string()}, "no such file: --collect takes a folder that crackle sweep --emit wrote");
  std::ifstream in(file);
  const nlohmann::json m = nlohmann::json::parse(in, nullptr, false);
  if (m.is_discarded() || !m.contains("parameters") || !m.contains("variants") || !m["variants"].is_array())
    throw InputError(Place{file.string()}, "not a sweep manifest of crackle sweep --emit");
  SweepFile S;
  S.file = m.value("sweep", "");
  S.scene = m.value("scene", "");
  for (const auto& key : m["parameters"]) S.parameters.push_back({key.get<std::string>(), {}, {}});
  std::vector<Row> rows;
  long ok = 0;
  for (size_t k = 0; k < m["variants"].size(); ++k) {
    rows.push_back(collectVariant(dir, k, m["variants"][k].get<std::vector<std::string>>()));
    if (rows.back().status == "ok") ++ok;
    else std::cerr << "crackle sweep: " << variantName(k) << ": " << rows.back().status << "\n";
  }
  const std::string csv = (dir / "sweep.csv").string();
  writeCsv(csv, S, rows);
  plot(csv, (dir / "sweep.png").string(), (dir / "sweep.png").string(), quiet);
  if (!quiet) std::cout << "wrote " << csv << " (" << rows.size() << " variants, " << ok << " finished)\n";
  return ok == static_cast<long>(rows.size()) ? 0 : 1;
}

}  // namespace crackle::cli::sweep
