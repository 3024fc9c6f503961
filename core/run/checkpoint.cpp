// checkpoint.h5: the kernel's and every plugin object's state, for `crackle run --restart`.
#include "crackle/checkpoint.hpp"

#include "crackle/communicator.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "crackle/compiler_id.hpp"
#include "crackle/state.hpp"
#include "crackle/version.hpp"

namespace crackle {
namespace fs = std::filesystem;

namespace {

// Raised when the layout below changes: an older checkpoint is then refused, not misread.
// 2: the header of checksums before the HDF5 file, the build, texts as datasets, the appended
// files' lines and checksums. 3: the plugins' members one dataset each (their stateFields lists).
constexpr long kFormat = 4;

// The crackle that wrote a checkpoint: a restart continues bit for bit only on the same one.
const char* const kBuild = "crackle " CRACKLE_VERSION_STRING " (" CRACKLE_COMPILER_ID ")";

// A text as a dataset of bytes (so that the header's checksums name it when it changes).
void writeText(H5::Group& g, const std::string& name, const std::string& text) {
  StateWriter w(&g, name);
  w.putBytes(name, text.data(), text.size(), 1);
}

std::string readText(H5::Group& g, const std::string& name) {
  const std::vector<unsigned char> b = StateReader(&g, name).bytes(name, 1);
  return {b.begin(), b.end()};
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

// The kernel's carried state as one list, walked with SaveFields to write and LoadFields to read
// (the step counter of broken elements and the viscous work go through Simulation's setters).
template <class M, class Runner, class Visit>
void kernelFields(M& m, Runner& runner, Visit&& visit) {
  const long nn = m.nodes.size(), nc = m.cracks.size();
  visit("time", m.time);
  visit("dt", m.dt);
  visit("step", m.step);
  visit("ux", m.nodes.ux, nn);
  visit("uy", m.nodes.uy, nn);
  visit("vx", m.nodes.vx, nn);
  visit("vy", m.nodes.vy, nn);
  visit("damage_I", m.cracks.damage_I, nc);
  visit("damage_II", m.cracks.damage_II, nc);
  visit("damage", m.cracks.damage, nc);
  visit("broken", m.cracks.broken, nc);
  visit("mode", m.cracks.mode, nc);
  visit("t_break", m.cracks.t_break, nc);
  visit("next_output", runner.next_output);
  visit("last_output", runner.last_output);
  visit("outputs", runner.outputs);
  visit("planned_steps", runner.steps);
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

// --- The header: checksums that a restart checks before HDF5 reads the file -----------------
//
// The HDF5 file begins after a user block (which HDF5 skips); in it crackle writes, once the file
// is closed, a text header: the format, the user block's size, the file's length, the FNV-1a of
// each dataset's stored bytes (by where they lie in the file) and of all the other bytes after
// the user block (HDF5's structure: superblock, object headers with the attributes, heaps and
// B-trees). HDF5 1.10 is not safe on a damaged file (fuzz_checkpoint found huge allocations and
// leaks in it), so it only ever reads a file whose bytes are those crackle wrote.

const char* const kMagic = "crackle checkpoint\n";
// HDF5's signature, at the start of a file without a user block.
constexpr unsigned char kHdf5Signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
constexpr std::uint64_t kFirstUserBlock = 8192, kMaxUserBlock = std::uint64_t(1) << 24;

// An HDF5 identifier of any kind, released when it goes.
class Id {
 public:
  explicit Id(hid_t id) : id_(id) {}
  ~Id() {
    if (id_ >= 0) H5Idec_ref(id_);
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
};

std::string hex(std::uint64_t h) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

// One dataset's stored bytes, [offset, offset + bytes) of the file, and their checksum.
struct Stored {
  std::string path;
  std::uint64_t offset = 0, bytes = 0, hash = 0;
};

struct Header {
  long format = 0;
  std::uint64_t userblock = 0, length = 0, structure = 0;
  std::vector<Stored> datasets;  // by path
};

std::string headerText(const Header& h) {
  std::string t = kMagic;
  t += "format " + std::to_string(h.format) + "\n";
  t += "userblock " + std::to_string(h.userblock) + "\n";
  t += "length " + std::to_string(h.length) + "\n";
  t += "structure " + hex(h.structure) + "\n";
  t += "datasets " + std::to_string(h.datasets.size()) + "\n";
  for (const Stored& d : h.datasets)
    t += hex(d.hash) + " " + std::to_string(d.offset) + " " + std::to_string(d.bytes) + " " + d.path + "\n";
  return t;
}

// Reads headerText's lines back; false with the reason when they are not that. The format is
// read first, so that another format is named as such.
bool parseHeader(const std::string& text, Header& h, std::string& why) {
  std::istringstream in(text.substr(std::strlen(kMagic)));
  std::string line;
  auto field = [&](const char* key, auto& value) {
    std::string word;
    if (!std::getline(in, line) || !(std::istringstream(line) >> word >> value) || word != key) {
      why = std::string("no '") + key + "' line where it belongs";
      return false;
    }
    return true;
  };
  std::string structure;
  std::size_t count = 0;
  if (!field("format", h.format)) return false;
  if (h.format != kFormat) return true;
  if (!field("userblock", h.userblock) || !field("length", h.length) || !field("structure", structure) ||
      !field("datasets", count))
    return false;
  auto isHex = [](const std::string& w) {
    return w.size() == 16 && w.find_first_not_of("0123456789abcdef") == std::string::npos;
  };
  if (!isHex(structure)) return why = "its 'structure' is not a checksum", false;
  h.structure = std::stoull(structure, nullptr, 16);
  if (count > h.length / 8 + 1) return why = "more datasets than the file can hold", false;
  for (std::size_t i = 0; i < count; ++i) {
    Stored d;
    std::string hash;
    std::istringstream fields;
    if (!std::getline(in, line)) return why = "fewer datasets than it counts", false;
    fields.str(line);
    if (!(fields >> hash >> d.offset >> d.bytes) || !isHex(hash) || fields.get() != ' ' ||
        !std::getline(fields, d.path) || d.path.empty())
      return why = "dataset line " + std::to_string(i + 1) + " is not 'checksum offset bytes path'", false;
    d.hash = std::stoull(hash, nullptr, 16);
    h.datasets.push_back(d);
  }
  return true;
}

// Reads `n` bytes of `in` into the checksum `h`; false when the file ends first.
bool hashBytes(std::istream& in, std::uint64_t n, std::uint64_t& h) {
  std::vector<char> buffer(static_cast<std::size_t>(std::min<std::uint64_t>(n, 1 << 16)));
  for (std::uint64_t left = n; left > 0;) {
    const auto k = static_cast<std::streamsize>(std::min<std::uint64_t>(left, buffer.size()));
    if (!in.read(buffer.data(), k)) return false;
    h = fnv1a64(buffer.data(), static_cast<std::size_t>(k), h);
    left -= static_cast<std::uint64_t>(k);
  }
  return true;
}

// The checksums of the file at `path` as `h` places them: each dataset's into `datasets` (in
// h.datasets' order), all other bytes from the user block's end to h.length into `structure`.
// The datasets' ranges lie in [userblock, length) and do not overlap; false when they do not,
// or when the file is shorter.
bool hashFile(const std::string& path, const Header& h, std::vector<std::uint64_t>& datasets,
              std::uint64_t& structure) {
  std::vector<std::size_t> order(h.datasets.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return h.datasets[a].offset < h.datasets[b].offset; });
  std::ifstream in(path, std::ios::binary);
  if (!in.seekg(static_cast<std::streamoff>(h.userblock))) return false;
  datasets.assign(h.datasets.size(), kFnv1aBasis);
  structure = kFnv1aBasis;
  std::uint64_t at = h.userblock;
  for (const std::size_t i : order) {
    const Stored& d = h.datasets[i];
    if (d.bytes == 0) continue;
    if (d.offset < at || d.bytes > h.length || d.offset > h.length - d.bytes) return false;
    if (!hashBytes(in, d.offset - at, structure) || !hashBytes(in, d.bytes, datasets[i])) return false;
    at = d.offset + d.bytes;
  }
  return hashBytes(in, h.length - at, structure);
}

// H5Lvisit's visitor: each dataset with where its bytes lie, into a std::vector<Stored>.
herr_t listDataset(hid_t group, const char* name, const H5L_info_t* info, void* data) {
  if (info->type != H5L_TYPE_HARD) return 0;
  const Id object(H5Oopen(group, name, H5P_DEFAULT));
  if (!object.ok()) return -1;
  if (H5Iget_type(object.get()) != H5I_DATASET) return 0;
  Stored d;
  d.path = "/";  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "/" + std::string(...)
  d.path += name;
  const haddr_t offset = H5Dget_offset(object.get());
  if (offset != HADDR_UNDEF) {  // else no bytes, or kept in its object header: the structure
    d.offset = offset;
    d.bytes = H5Dget_storage_size(object.get());
  }
  static_cast<std::vector<Stored>*>(data)->push_back(d);
  return 0;
}

// The header of the closed HDF5 file at `path`, written after a user block of `userblock` bytes.
Header headerOf(const std::string& path, std::uint64_t userblock) {
  Header h;
  h.format = kFormat;
  h.userblock = userblock;
  h.length = fs::file_size(path);
  {
    const Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    if (!file.ok() || H5Lvisit(file.get(), H5_INDEX_NAME, H5_ITER_INC, listDataset, &h.datasets) < 0)
      throw std::runtime_error("cannot list its datasets");
  }
  std::sort(h.datasets.begin(), h.datasets.end(), [](const Stored& a, const Stored& b) { return a.path < b.path; });
  std::vector<std::uint64_t> hashes;
  if (!hashFile(path, h, hashes, h.structure)) throw std::runtime_error("cannot read it back");
  for (std::size_t i = 0; i < hashes.size(); ++i) h.datasets[i].hash = hashes[i];
  return h;
}

// What identifies the scene: its resolved YAML, its objects, the file, the build, the mesh.
void writeScene(H5::H5File& file, const Scene& S, const std::string& where) {
  const Model& m = S.sim->model();
  H5::Group scene = file.createGroup("/scene");
  writeText(scene, "yaml", YAML::Dump(S.root));
  writeText(scene, "objects", memberList(S));
  writeText(scene, "file", S.file);
  writeText(scene, "build", kBuild);
  StateWriter w(&scene, where + " /scene");
  w.value("nodes", static_cast<long>(m.nodes.size()));
  w.value("triangles", static_cast<long>(m.triangles.size()));
  w.value("crack_elements", static_cast<long>(m.cracks.size()));
  w.value("ranks", static_cast<long>(S.comm ? S.comm->size() : 1));  // a split run's: a part each
  w.array("X", m.nodes.X);
  w.array("Y", m.nodes.Y);
}

void writeKernel(H5::H5File& file, const Scene& S, const RunnerState& runner, const EnergyBalance& energy,
                 const std::string& where) {
  const Model& m = S.sim->model();
  H5::Group kernel = file.createGroup("/kernel");
  kernel.createGroup("series");
  StateWriter w(&kernel, where + " /kernel");
  RunnerState planned = runner;
  planned.steps = S.max_steps;
  kernelFields(m, planned, SaveFields{w});
  w.value("broken_count", S.sim->ownBrokenCount());
  w.value("viscous_work", S.sim->ownViscousWork());
  energyFields(energy.state(), [&](const char* key, const auto& field) { put(w, key, field); });
  for (const TimeSeries& series : m.series) w.array("series/" + series.name, series.rows);
}

// The HDF5 file after a user block of `userblock` bytes: scene, kernel, each plugin object's state.
void writeCheckpointFile(const fs::path& temp, hsize_t userblock, const Scene& S, const RunnerState& runner,
                         const EnergyBalance& energy) {
  const std::string where = temp.string();
  H5::FileCreatPropList properties;
  properties.setUserblock(userblock);
  H5::H5File file(temp.string(), H5F_ACC_TRUNC, properties);
  H5::Group root = file.openGroup("/");
  {
    StateWriter w(&root, where);
    w.value("format", kFormat);
  }
  writeScene(file, S, where);
  writeKernel(file, S, runner, energy, where);
  file.createGroup("/plugins");
  for (const char* kind : {"/plugins/bulk", "/plugins/crack", "/plugins/process"}) file.createGroup(kind);
  for (const Member& mb : members(S)) {
    H5::Group g = file.createGroup("/plugins/" + mb.group);
    StateWriter w(&g, where + " /plugins/" + mb.group + " (" + describe(*mb.object) + ")");
    mb.object->saveState(w);
  }
  file.flush(H5F_SCOPE_GLOBAL);
  file.close();
}

}  // namespace

std::string checkpointName(const Scene& S) {
  if (!S.comm || S.comm->rank() == 0) return kCheckpointName;
  return "checkpoint.rank" + std::to_string(S.comm->rank()) + ".h5";
}

void writeCheckpoint(const std::string& dir, const Scene& S, const RunnerState& runner, const EnergyBalance& energy) {
  const fs::path target = fs::path(dir) / checkpointName(S);
  const fs::path temp = fs::path(dir) / (checkpointName(S) + ".tmp");
  auto failed = [&](const std::string& why) {
    std::error_code ec;
    fs::remove(temp, ec);
    const int err = errno;
    return std::runtime_error(temp.string() + ": cannot write the checkpoint: " + why +
                              (err ? std::string(" (") + std::strerror(err) + ")" : ""));
  };
  try {
    H5::Exception::dontPrint();
    errno = 0;
    // Then the header into the user block, written again with a larger one if it does not fit.
    for (std::uint64_t userblock = kFirstUserBlock;; userblock *= 8) {
      writeCheckpointFile(temp, userblock, S, runner, energy);
      const std::string text = headerText(headerOf(temp.string(), userblock));
      if (text.size() < userblock) {
        std::fstream out(temp, std::ios::in | std::ios::out | std::ios::binary);
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
        out.close();
        if (!out) throw std::runtime_error("cannot write its header");
        break;
      }
      if (userblock >= kMaxUserBlock)
        throw std::runtime_error("its header needs more than " + std::to_string(userblock) + " bytes");
    }
  } catch (const H5::Exception& e) {
    throw failed(e.getDetailMsg());
  } catch (const std::exception& e) {  // reading it back for the header
    throw failed(e.what());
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
  verifyCheckpoint(path, fs::path(path).parent_path().string());
  try {
    H5::Exception::dontPrint();
    H5::H5File file(path, H5F_ACC_RDONLY);
    H5::Group scene = file.openGroup("/scene");
    const std::string d = firstDifference(YAML::Load(readText(scene, "yaml")), S.root, "");
    if (!d.empty()) refuse(d);
    StateReader r(&scene, path + " /scene");
    long ranks = 1;
    r.value("ranks", ranks);
    if (const long here = S.comm ? S.comm->size() : 1; ranks != here)
      throw InputError(Place{path}, "this checkpoint is of a run on " + std::to_string(ranks) +
                                        " rank(s), this one has " + std::to_string(here) + ": restart it " +
                                        (ranks > 1 ? "with mpirun -np " + std::to_string(ranks) : "without mpirun"));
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
    kernelFields(m, runner, LoadFields{r});
    S.max_steps = runner.steps;  // as the stopped run had it (the automatic step may have shrunk)
    long broken = 0;
    r.value("broken_count", broken);
    S.sim->setBrokenCount(broken);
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

// A file the stopped run appended to, as the checkpoint's dataset `key` recorded it.
void checkAppended(const std::string& checkpoint, H5::H5File& file, const std::string& key, const fs::path& dir) {
  H5::DataSet set = file.openDataSet(key);
  std::int64_t length = -1, lines = 0;
  std::uint64_t hash = 0;
  std::string name;
  set.read(&length, H5::PredType::NATIVE_INT64);
  H5::Attribute a = set.openAttribute("file");
  a.read(a.getStrType(), name);
  set.openAttribute("lines").read(H5::PredType::NATIVE_INT64, &lines);
  set.openAttribute("prefix_fnv1a64").read(H5::PredType::NATIVE_UINT64, &hash);
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos || length < 0)
    throw InputError(Place{checkpoint}, "not a crackle checkpoint: '" + key + "' names no file of its folder");
  const fs::path path = dir / name;
  const std::string shown = path.string();
  auto rows = [](long n) {
    return n <= 1 ? std::string(n == 1 ? "only its header" : "nothing") : std::to_string(n - 1) + " rows";
  };
  const std::string expected = rows(lines) + " (" + std::to_string(length) + " bytes) that it had at the checkpoint";
  const std::string hint = ": --restart takes a stopped run's folder as the run left it";
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(Place{shown},
                     "is missing; the checkpoint (" + checkpoint + ") continues it from the " + expected + hint);
  const std::uintmax_t size = fs::file_size(path, ec);
  std::uint64_t now_hash = 0;
  long now_lines = 0;
  if (ec || size < static_cast<std::uintmax_t>(length)) {
    if (ec || !filePrefix(shown, static_cast<long>(size), now_hash, now_lines)) now_lines = 0;
    throw InputError(Place{shown}, "is cut short: it holds " + rows(now_lines) + " (" + std::to_string(size) +
                                       " bytes), fewer than the " + expected + hint);
  }
  if (!filePrefix(shown, static_cast<long>(length), now_hash, now_lines))
    throw InputError(Place{shown}, "cannot be read");
  if (now_hash != hash || now_lines != lines)
    throw InputError(Place{shown},
                     "was changed: its first " + std::to_string(length) + " bytes differ from the " + expected + hint);
}

}  // namespace

void verifyCheckpoint(const std::string& path, const std::string& files_dir) {
  auto refuse = [&](const std::string& why) { throw InputError(Place{path}, why); };
  const std::string foreign = "not a crackle checkpoint: ";
  const std::string changed =
      " (the file was changed after crackle wrote it, or is damaged): a restart from it would not continue the run "
      "that wrote it";
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) refuse("cannot be read: " + ec.message());
  if (size == 0) refuse(foreign + "the file is empty");
  // The header, read before HDF5 reads anything.
  Header h;
  {
    std::string text(static_cast<std::size_t>(std::min<std::uintmax_t>(size, kMaxUserBlock)), '\0');
    std::ifstream in(path, std::ios::binary);
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
    if (text.compare(0, std::strlen(kMagic), kMagic) != 0) {
      if (text.compare(0, sizeof kHdf5Signature, reinterpret_cast<const char*>(kHdf5Signature),
                       sizeof kHdf5Signature) == 0)
        refuse(foreign +
               "an HDF5 file without the header crackle writes before it (another program's file, or a "
               "checkpoint of a crackle before format " +
               std::to_string(kFormat) + ")");
      refuse(foreign + "not an HDF5 file");
    }
    text.resize(std::min(text.find('\0'), text.size()));
    std::string why;
    if (!parseHeader(text, h, why)) {
      if (text.size() + 1 >= size)
        refuse("truncated: the file holds only " + std::to_string(size) + " bytes of its header");
      refuse(foreign + "its header is damaged (" + why + ")" + changed);
    }
    if (h.format != kFormat)
      refuse("checkpoint format " + std::to_string(h.format) + ", this crackle reads format " +
             std::to_string(kFormat) + " (a checkpoint of another crackle version)");
  }
  if (h.length > size)
    refuse("truncated: the file holds " + std::to_string(size) + " bytes, crackle wrote " + std::to_string(h.length) +
           " (a copy or a disk that was cut short)");
  if (h.userblock < 512 || h.userblock > kMaxUserBlock || (h.userblock & (h.userblock - 1)) != 0 ||
      h.length < h.userblock)
    refuse(foreign + "its header is damaged (a user block of " + std::to_string(h.userblock) + " bytes)" + changed);
  std::vector<std::uint64_t> hashes;
  std::uint64_t structure = 0;
  if (!hashFile(path, h, hashes, structure))
    refuse(foreign + "its header is damaged (datasets that overlap or lie outside the file)" + changed);
  for (std::size_t i = 0; i < hashes.size(); ++i)
    if (hashes[i] != h.datasets[i].hash)
      refuse("'" + h.datasets[i].path + "' differs from what crackle wrote: its checksum (FNV-1a) is " +
             hex(hashes[i]) + ", the checkpoint's header says " + hex(h.datasets[i].hash) + changed);
  if (structure != h.structure)
    refuse(
        "its HDF5 structure differs from what crackle wrote (a dataset or attribute added, removed, renamed or "
        "retyped, or an attribute changed): its checksum (FNV-1a) is " +
        hex(structure) + ", the checkpoint's header says " + hex(h.structure) + changed);
  // The bytes are those crackle wrote: HDF5 reads them.
  try {
    H5::Exception::dontPrint();
    H5::H5File file(path, H5F_ACC_RDONLY);
    H5::Group root = file.openGroup("/");
    long format = 0;
    StateReader(&root, path).value("format", format);
    if (format != kFormat) refuse(foreign + "its header and its 'format' disagree");
    H5::Group scene = file.openGroup("/scene");
    const std::string build = readText(scene, "build");
    if (build != kBuild)
      refuse("this checkpoint was written by " + build + ", this is " + kBuild +
             ": a run continues bit for bit only on the build that began it; restart with that crackle");
    for (const Stored& d : h.datasets)
      if (file.openDataSet(d.path).attrExists("file")) checkAppended(path, file, d.path, files_dir);
  } catch (const H5::Exception& e) {
    refuse(foreign + "HDF5 cannot read it (" + e.getDetailMsg() + ")");
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {  // a StateReader's: a missing or retyped dataset
    refuse(foreign + e.what());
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
  // The checkpoint a restart takes: a stopped restart's (staged) wins, with the files beside it.
  for (const fs::path& dir : {fs::path(source) / kStaged, fs::path(source)})
    if (fs::is_regular_file(dir / kCheckpointName)) return verifyCheckpoint((dir / kCheckpointName).string(), dir);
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
