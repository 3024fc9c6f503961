// checkpoint.h5: the kernel's and every plugin object's state, for `crackle run --restart`.
#include "crackle/checkpoint.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "crackle/state.hpp"

namespace crackle {
namespace fs = std::filesystem;

namespace {

// Raised when the layout below changes: an older checkpoint is then refused, not misread.
constexpr long kFormat = 1;

void writeText(H5::Group& g, const std::string& name, const std::string& text) {
  H5::StrType type(H5::PredType::C_S1, std::max<std::size_t>(text.size(), 1));
  g.createAttribute(name, type, H5::DataSpace(H5S_SCALAR)).write(type, text.empty() ? std::string(" ") : text);
}

std::string readText(const H5::Group& g, const std::string& name) {
  H5::Attribute a = g.openAttribute(name);
  std::string text;
  a.read(a.getStrType(), text);
  return text == " " ? std::string() : text;
}

// The energy balance's carried state as one table, which both the writer and the reader walk:
// a field of EnergyBalance::State named here is saved and restored alike. visit(key, field).
template <class State, class Visit>
void energyFields(State& e, Visit&& visit) {
  visit("energy_initial", e.initial);
  visit("energy_scale", e.scale);
  visit("energy_max_relative", e.max_relative);
  visit("energy_max_rayleigh", e.max_rayleigh);
  visit("energy_checks", e.checks);
  visit("energy_overlap_warned", e.overlap_warned);
  visit("energy_warnings", e.warnings);
}

// A value of the table; a list of lines is saved as their bytes, one '\n' after each.
template <class T>
void put(StateWriter& w, const std::string& key, const T& v) {
  w.value(key, v);
}
void put(StateWriter& w, const std::string& key, const std::vector<std::string>& lines) {
  std::vector<char> bytes;
  for (const std::string& text : lines) {
    bytes.insert(bytes.end(), text.begin(), text.end());
    bytes.push_back('\n');
  }
  w.putBytes(key, bytes.data(), bytes.size(), 1);
}
template <class T>
void get(const StateReader& r, const std::string& key, T& v) {
  r.value(key, v);
}
void get(const StateReader& r, const std::string& key, std::vector<std::string>& lines) {
  const std::vector<unsigned char> text = r.bytes(key, 1);
  for (auto begin = text.begin(), end = begin; end != text.end(); begin = ++end) {
    end = std::find(begin, text.end(), '\n');
    lines.emplace_back(begin, end);
  }
}

// The plugin objects of a scene, in a fixed order: bulk laws, crack laws, processes.
struct Member {
  std::string group;  // "bulk/0", "crack/1", "process/3"
  Object* object;
};
std::vector<Member> members(const Scene& S) {
  std::vector<Member> out;
  const Model& m = S.sim->model();
  for (std::size_t i = 0; i < m.materials.size(); ++i)
    out.push_back({"bulk/" + std::to_string(i), static_cast<Object*>(m.materials[i].law)});
  for (std::size_t i = 0; i < m.crack_laws.size(); ++i)
    out.push_back({"crack/" + std::to_string(i), static_cast<Object*>(m.crack_laws[i].law)});
  const auto& processes = S.sim->processes();
  for (std::size_t i = 0; i < processes.size(); ++i)
    out.push_back({"process/" + std::to_string(i), processes[i].get()});
  return out;
}

std::string describe(const Object& o) { return o.typeName() + (o.name().empty() ? "" : " '" + o.name() + "'"); }

// "type 'name'" of each plugin object, one per line: what the checkpoint's objects must match.
std::string memberList(const Scene& S) {
  std::string out;
  for (const Member& mb : members(S)) out += mb.group + " " + describe(*mb.object) + "\n";
  return out;
}

// The first dotted key at which two scenes differ, with both values ("" when equal).
std::string firstDifference(const YAML::Node& a, const YAML::Node& b, const std::string& path) {
  auto shown = [](const YAML::Node& n) {
    if (!n.IsDefined() || n.IsNull()) return std::string("nothing");
    YAML::Emitter e;
    e << YAML::Flow << n;
    std::string s = "'";  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "'" + std::string(...)
    s += e.c_str();
    s += '\'';
    return s;
  };
  auto here = [&](const std::string& key) { return path.empty() ? key : path + "." + key; };
  const std::string where = path.empty() ? "the scene" : "'" + path + "'";
  if (a.Type() != b.Type()) return where + ": " + shown(b) + " in this scene, " + shown(a) + " in the checkpoint's";
  if (a.IsMap()) {
    for (const auto& kv : a) {
      const std::string key = kv.first.as<std::string>();
      if (!b[key]) return "'" + here(key) + "': nothing in this scene, " + shown(kv.second) + " in the checkpoint's";
      const std::string d = firstDifference(kv.second, b[key], here(key));
      if (!d.empty()) return d;
    }
    for (const auto& kv : b) {
      const std::string key = kv.first.as<std::string>();
      if (!a[key]) return "'" + here(key) + "': " + shown(kv.second) + " in this scene, nothing in the checkpoint's";
    }
    return "";
  }
  if (a.IsSequence()) {
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
      const std::string d = firstDifference(a[i], b[i], here(std::to_string(i)));
      if (!d.empty()) return d;
    }
    if (a.size() != b.size())
      return where + ": " + std::to_string(b.size()) + " entries in this scene, " + std::to_string(a.size()) +
             " in the checkpoint's";
    return "";
  }
  if (a.IsScalar() && a.Scalar() != b.Scalar())
    return where + ": " + shown(b) + " in this scene, " + shown(a) + " in the checkpoint's";
  return "";
}

}  // namespace

void writeCheckpoint(const std::string& dir, const Scene& S, const RunnerState& runner, const EnergyBalance& energy) {
  const fs::path target = fs::path(dir) / kCheckpointName;
  const fs::path temp = fs::path(dir) / (std::string(kCheckpointName) + ".tmp");
  const Model& m = S.sim->model();
  std::string where = temp.string();
  try {
    H5::Exception::dontPrint();
    errno = 0;
    H5::H5File file(temp.string(), H5F_ACC_TRUNC);
    H5::Group root = file.openGroup("/");
    {
      StateWriter w(&root, where);
      w.value("format", kFormat);
    }
    // What identifies the scene.
    H5::Group scene = file.createGroup("/scene");
    writeText(scene, "yaml", YAML::Dump(S.root));
    writeText(scene, "objects", memberList(S));
    writeText(scene, "file", S.file);
    {
      StateWriter w(&scene, where + " /scene");
      w.value("nodes", static_cast<long>(m.nodes.size()));
      w.value("triangles", static_cast<long>(m.triangles.size()));
      w.value("crack_elements", static_cast<long>(m.cracks.size()));
      w.array("X", m.nodes.X);
      w.array("Y", m.nodes.Y);
    }
    // The kernel's state.
    H5::Group kernel = file.createGroup("/kernel");
    kernel.createGroup("series");
    {
      StateWriter w(&kernel, where + " /kernel");
      w.value("time", m.time);
      w.value("dt", m.dt);
      w.value("step", m.step);
      w.value("broken_count", S.sim->brokenCount());
      w.array("ux", m.nodes.ux);
      w.array("uy", m.nodes.uy);
      w.array("vx", m.nodes.vx);
      w.array("vy", m.nodes.vy);
      w.array("damage_I", m.cracks.damage_I);
      w.array("damage_II", m.cracks.damage_II);
      w.array("damage", m.cracks.damage);
      w.array("broken", m.cracks.broken);
      w.array("mode", m.cracks.mode);
      w.array("t_break", m.cracks.t_break);
      w.value("next_output", runner.next_output);
      w.value("last_output", runner.last_output);
      w.value("outputs", runner.outputs);
      w.value("viscous_work", S.sim->viscousWork());
      energyFields(energy.state(), [&](const char* key, const auto& field) { put(w, key, field); });
      for (const TimeSeries& series : m.series) w.array("series/" + series.name, series.rows);
    }
    // Each plugin object's own state.
    file.createGroup("/plugins");
    for (const char* kind : {"/plugins/bulk", "/plugins/crack", "/plugins/process"}) file.createGroup(kind);
    for (const Member& mb : members(S)) {
      H5::Group g = file.createGroup("/plugins/" + mb.group);
      StateWriter w(&g, where + " /plugins/" + mb.group + " (" + describe(*mb.object) + ")");
      mb.object->saveState(w);
    }
    file.flush(H5F_SCOPE_GLOBAL);
    file.close();
  } catch (const H5::Exception& e) {
    std::error_code ec;
    fs::remove(temp, ec);
    const int err = errno;
    throw std::runtime_error(where + ": cannot write the checkpoint: " + e.getDetailMsg() +
                             (err ? std::string(" (") + std::strerror(err) + ")" : ""));
  }
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) throw std::runtime_error(target.string() + ": cannot write the checkpoint: " + ec.message());
}

void checkCheckpointScene(const std::string& path, const Scene& S) {
  const Model& m = S.sim->model();
  auto refuse = [&](const std::string& what) {
    throw InputError(Place{path}, "this checkpoint is of another scene: " + what +
                                      "; restart with the scene and --set options the stopped run had");
  };
  try {
    H5::Exception::dontPrint();
    H5::H5File file(path, H5F_ACC_RDONLY);
    H5::Group root = file.openGroup("/");
    StateReader top(&root, path);
    long format = 0;
    top.value("format", format);
    if (format != kFormat)
      throw InputError(Place{path}, "checkpoint format " + std::to_string(format) + ", this crackle reads format " +
                                        std::to_string(kFormat));
    H5::Group scene = file.openGroup("/scene");
    const std::string d = firstDifference(YAML::Load(readText(scene, "yaml")), S.root, "");
    if (!d.empty()) refuse(d);
    StateReader r(&scene, path + " /scene");
    auto count = [&](const char* key, long here) {
      long there = 0;
      r.value(key, there);
      if (there != here)
        refuse("the mesh has " + std::to_string(here) + " " + std::string(key) + " here, " + std::to_string(there) +
               " in the checkpoint's (the geometry or its mesh file changed)");
    };
    count("nodes", m.nodes.size());
    count("triangles", m.triangles.size());
    count("crack_elements", m.cracks.size());
    const std::vector<double> X = r.doubles("X", m.nodes.size()), Y = r.doubles("Y", m.nodes.size());
    for (Index i = 0; i < m.nodes.size(); ++i)
      if (X[i] != m.nodes.X[i] || Y[i] != m.nodes.Y[i]) {
        std::ostringstream s;
        s.precision(17);
        s << "node " << i << " is at (" << m.nodes.X[i] << ", " << m.nodes.Y[i] << ") m here, at (" << X[i] << ", "
          << Y[i] << ") m in the checkpoint's (the geometry or its mesh file changed)";
        refuse(s.str());
      }
    const std::string objects = readText(scene, "objects"), here = memberList(S);
    if (objects != here) refuse("its plugin objects are\n" + objects + "and this scene's are\n" + here);
  } catch (const H5::Exception& e) {
    throw std::runtime_error(path + ": cannot read the checkpoint: " + e.getDetailMsg());
  }
}

RunnerState readCheckpoint(const std::string& path, Scene& S) {
  Model& m = S.sim->model();
  RunnerState runner;
  try {
    H5::Exception::dontPrint();
    H5::H5File file(path, H5F_ACC_RDONLY);
    H5::Group kernel = file.openGroup("/kernel");
    StateReader r(&kernel, path + " /kernel");
    const long nn = m.nodes.size(), nc = m.cracks.size();
    r.value("time", m.time);
    r.value("dt", m.dt);
    r.value("step", m.step);
    long broken = 0;
    r.value("broken_count", broken);
    S.sim->setBrokenCount(broken);
    r.array("ux", m.nodes.ux, nn);
    r.array("uy", m.nodes.uy, nn);
    r.array("vx", m.nodes.vx, nn);
    r.array("vy", m.nodes.vy, nn);
    r.array("damage_I", m.cracks.damage_I, nc);
    r.array("damage_II", m.cracks.damage_II, nc);
    r.array("damage", m.cracks.damage, nc);
    r.array("broken", m.cracks.broken, nc);
    r.array("mode", m.cracks.mode, nc);
    r.array("t_break", m.cracks.t_break, nc);
    r.value("next_output", runner.next_output);
    r.value("last_output", runner.last_output);
    r.value("outputs", runner.outputs);
    for (const Member& mb : members(S)) {
      H5::Group g = file.openGroup("/plugins/" + mb.group);
      StateReader pr(&g, path + " /plugins/" + mb.group + " (" + describe(*mb.object) + ")");
      mb.object->loadState(pr);
    }
  } catch (const H5::Exception& e) {
    throw std::runtime_error(path + ": cannot read the checkpoint: " + e.getDetailMsg());
  }
  return runner;
}

void readCheckpointBalance(const std::string& path, Scene& S, EnergyBalance& energy) {
  Model& m = S.sim->model();
  try {
    H5::Exception::dontPrint();
    H5::H5File file(path, H5F_ACC_RDONLY);
    H5::Group kernel = file.openGroup("/kernel");
    StateReader r(&kernel, path + " /kernel");
    double viscous = 0.0;
    r.value("viscous_work", viscous);
    S.sim->setViscousWork(viscous);
    EnergyBalance::State e;
    energyFields(e, [&](const char* key, auto& field) { get(r, key, field); });
    energy.setState(e);  // and begins its open check again, on the restored viscous work
    for (TimeSeries& series : m.series) r.array("series/" + series.name, series.rows);
  } catch (const H5::Exception& e) {
    throw std::runtime_error(path + ": cannot read the checkpoint: " + e.getDetailMsg());
  }
}

namespace {

const char* kStaged = ".restart";

// Files of a run folder that a restart carries: all but the folder's mark and temporaries.
bool carried(const fs::directory_entry& e) {
  const std::string name = e.path().filename().string();
  return e.is_regular_file() && name != ".crackle-partial" && name.size() > 0 &&
         !(name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0);
}

}  // namespace

void requireCheckpoint(const std::string& source) {
  const fs::path from(source);
  if (!fs::is_regular_file(from / kCheckpointName) && !fs::is_regular_file(from / kStaged / kCheckpointName))
    throw InputError(Place{source}, std::string("holds no ") + kCheckpointName +
                                        ": --restart takes the folder of a run stopped by SIGINT or SIGTERM, or one "
                                        "that wrote checkpoints (--checkpoint-steps, --checkpoint-minutes)");
}

void stageRestart(const std::string& source, const std::string& run_dir) {
  const fs::path from(source), staged = fs::path(run_dir) / kStaged;
  std::error_code ec;
  const bool in_place = fs::equivalent(from, run_dir, ec);
  if (in_place && fs::is_regular_file(staged / kCheckpointName)) return;  // a restart that was itself stopped
  requireCheckpoint(source);
  fs::create_directories(staged, ec);
  if (ec) throw std::runtime_error(staged.string() + ": cannot create the folder: " + ec.message());
  auto take = [&](const fs::path& dir) {
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
      if (!carried(e)) continue;
      const fs::path to = staged / e.path().filename();
      if (in_place) fs::rename(e.path(), to, ec);
      else fs::copy_file(e.path(), to, fs::copy_options::overwrite_existing, ec);
      if (ec) throw std::runtime_error(e.path().string() + ": cannot carry to " + to.string() + ": " + ec.message());
    }
  };
  take(from);
  if (!in_place && fs::is_directory(from / kStaged)) take(from / kStaged);  // a stopped restart's files win
}

void unstageRestart(const std::string& run_dir) {
  const fs::path staged = fs::path(run_dir) / kStaged;
  std::error_code ec;
  if (!fs::is_directory(staged)) return;
  for (const fs::directory_entry& e : fs::directory_iterator(staged)) {
    const fs::path to = fs::path(run_dir) / e.path().filename();
    fs::rename(e.path(), to, ec);  // replaces what setup wrote there
    if (ec) throw std::runtime_error(e.path().string() + ": cannot move back to " + to.string() + ": " + ec.message());
  }
  fs::remove(staged, ec);
}

}  // namespace crackle
