// checkpoint.h5: the kernel's and every plugin object's state, for `crackle run --restart`.
#include "crackle/checkpoint.hpp"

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
// 2: the contents' checksums (/contents), the build, the appended files' lines and checksums.
constexpr long kFormat = 2;

// The crackle that wrote a checkpoint: a restart continues bit for bit only on the same one.
const char* const kBuild = "crackle " CRACKLE_VERSION_STRING " (" CRACKLE_COMPILER_ID ")";

// The checkpoint's own table of contents: one line per object and attribute, with its checksum.
const char* const kContents = "contents";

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

// --- The contents' checksums --------------------------------------------------------------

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

// One object (attribute empty) or one attribute of an object, with its checksum.
struct Entry {
  std::string path, attribute;
  std::uint64_t hash = 0;
};

std::string shownEntry(const std::string& path, const std::string& attribute) {
  return attribute.empty() ? "'" + path + "'" : "attribute '" + attribute + "' of '" + path + "'";
}

std::string hex(std::uint64_t h) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

struct Walk {
  std::uintmax_t limit = 0;  // the file's size: no array of a checkpoint holds more bytes
  std::vector<Entry> entries;
  std::vector<std::string> appended;  // datasets with a "file" attribute: files appended to
};

// The checksum of a dataset or attribute: FNV-1a over its kind ("dataset", "attribute"), its
// type's HDF5 encoding (H5Tencode), its rank (int64) and dimensions (uint64 each), and its
// stored bytes read in its own type (no conversion), all little-endian (docs/geometry-and-output.md). What HDF5 keeps
// elsewhere (variable-length data, references) and arrays larger than the file are not read: the checksum then differs
// from any that crackle wrote.
template <class Read>
std::uint64_t hashValue(const char* kind, hid_t type, hid_t space, std::uintmax_t limit, Read&& read) {
  std::uint64_t h = fnv1a64(kind, std::strlen(kind));
  std::size_t encoded = 0;
  if (H5Tencode(type, nullptr, &encoded) >= 0 && encoded > 0 && encoded < (1u << 16)) {
    std::vector<unsigned char> code(encoded);
    if (H5Tencode(type, code.data(), &encoded) >= 0) h = fnv1a64(code.data(), code.size(), h);
  }
  const int ndims = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(ndims, 0)));
  if (ndims > 0 && H5Sget_simple_extent_dims(space, dims.data(), nullptr) < 0) return ~h;
  const std::int64_t rank = ndims;
  h = fnv1a64(&rank, sizeof rank, h);
  if (!dims.empty()) h = fnv1a64(dims.data(), dims.size() * sizeof(hsize_t), h);
  const H5T_class_t cls = H5Tget_class(type);
  if (cls == H5T_REFERENCE || H5Tdetect_class(type, H5T_VLEN) != 0 || H5Tis_variable_str(type) != 0) return ~h;
  const hssize_t points = H5Sget_simple_extent_npoints(space);
  const std::size_t size = H5Tget_size(type);
  if (points < 0 || size == 0 || static_cast<std::uintmax_t>(points) > limit / size) return ~h;
  std::vector<unsigned char> bytes(static_cast<std::size_t>(points) * size);
  if (!bytes.empty() && read(type, bytes.data()) < 0) return ~h;
  return fnv1a64(bytes.data(), bytes.size(), h);
}

herr_t visitAttribute(hid_t object, const char* name, const H5A_info_t*, void* data) {
  auto& [walk, path] = *static_cast<std::pair<Walk*, std::string>*>(data);
  const Id attribute(H5Aopen(object, name, H5P_DEFAULT));
  if (!attribute.ok()) return -1;
  const Id type(H5Aget_type(attribute.get())), space(H5Aget_space(attribute.get()));
  if (!type.ok() || !space.ok()) return -1;
  try {
    const std::uint64_t h = hashValue("attribute", type.get(), space.get(), walk->limit,
                                      [&](hid_t t, void* buffer) { return H5Aread(attribute.get(), t, buffer); });
    walk->entries.push_back({path, name, h});
  } catch (const std::exception&) {
    return -1;
  }
  return 0;
}

// The object at `path` (opened as `object`) and its attributes.
herr_t visitObject(hid_t object, const std::string& path, Walk& walk) {
  const H5I_type_t kind = H5Iget_type(object);
  const char* word = kind == H5I_GROUP ? "group" : "other";
  std::uint64_t h = fnv1a64(word, std::strlen(word));
  if (kind == H5I_DATASET) {
    const Id type(H5Dget_type(object)), space(H5Dget_space(object));
    if (!type.ok() || !space.ok()) return -1;
    h = hashValue("dataset", type.get(), space.get(), walk.limit,
                  [&](hid_t t, void* buffer) { return H5Dread(object, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer); });
    if (H5Aexists(object, "file") > 0) walk.appended.push_back(path);
  }
  walk.entries.push_back({path, "", h});
  std::pair<Walk*, std::string> data{&walk, path};
  hsize_t index = 0;
  return H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, &index, visitAttribute, &data);
}

herr_t visitLink(hid_t group, const char* name, const H5L_info_t* info, void* data) {
  Walk& walk = *static_cast<Walk*>(data);
  if (std::strcmp(name, kContents) == 0) return 0;
  std::string path = "/";  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "/" + std::string(...)
  path += name;
  if (info->type != H5L_TYPE_HARD) {  // never followed: an external link would open another file
    walk.entries.push_back({path, "", ~kFnv1aBasis});
    return 0;
  }
  const Id object(H5Oopen(group, name, H5P_DEFAULT));
  if (!object.ok()) return -1;
  try {
    return visitObject(object.get(), path, walk);
  } catch (const std::exception&) {
    return -1;
  }
}

// Every object and attribute of the open file but the table of contents, by path.
Walk contentsOf(hid_t file, std::uintmax_t limit) {
  Walk walk;
  walk.limit = limit;
  const Id root(H5Gopen2(file, "/", H5P_DEFAULT));
  if (!root.ok() || visitObject(root.get(), "/", walk) < 0 ||
      H5Lvisit(root.get(), H5_INDEX_NAME, H5_ITER_INC, visitLink, &walk) < 0)
    throw std::runtime_error("HDF5 cannot read its objects");
  std::sort(walk.entries.begin(), walk.entries.end(), [](const Entry& a, const Entry& b) {
    return a.path != b.path ? a.path < b.path : a.attribute < b.attribute;
  });
  return walk;
}

// The table of contents: one line per entry, "checksum TAB path TAB attribute".
std::string contentsText(const std::vector<Entry>& entries) {
  std::string text;
  for (const Entry& e : entries) text += hex(e.hash) + "\t" + e.path + "\t" + e.attribute + "\n";
  return text;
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
    writeText(scene, "build", kBuild);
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
    // Last, the checksums of all the above (read back from the file as a restart reads them).
    {
      const std::string text = contentsText(contentsOf(file.getId(), ~std::uintmax_t(0)).entries);
      StateWriter w(&root, where);
      w.putBytes(kContents, text.data(), text.size(), 1);
    }
    file.flush(H5F_SCOPE_GLOBAL);
    file.close();
  } catch (const H5::Exception& e) {
    std::error_code ec;
    fs::remove(temp, ec);
    const int err = errno;
    throw std::runtime_error(where + ": cannot write the checkpoint: " + e.getDetailMsg() +
                             (err ? std::string(" (") + std::strerror(err) + ")" : ""));
  } catch (const std::runtime_error& e) {  // its contents could not be read back
    std::error_code ec;
    fs::remove(temp, ec);
    throw std::runtime_error(where + ": cannot write the checkpoint: " + e.what());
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

std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ULL;
  }
  return h;
}

bool filePrefix(const std::string& path, long length, std::uint64_t& hash, long& lines) {
  std::ifstream in(path, std::ios::binary);
  if (!in || length < 0) return false;
  hash = kFnv1aBasis;
  lines = 0;
  std::vector<char> buffer(1 << 16);
  for (long left = length; left > 0;) {
    const long n = std::min<long>(left, static_cast<long>(buffer.size()));
    if (!in.read(buffer.data(), n)) return false;
    hash = fnv1a64(buffer.data(), static_cast<std::size_t>(n), hash);
    lines += std::count(buffer.begin(), buffer.begin() + n, '\n');
    left -= n;
  }
  return true;
}

namespace {

// HDF5's signature, at the start of every file crackle writes (no user block).
constexpr unsigned char kHdf5Signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};

// The file's length that HDF5's superblock records (base address plus end-of-file address, both
// versions of the superblock's layout); 0 when it records none, -1 when the header is cut short.
long long superblockEnd(const unsigned char* b, std::size_t n) {
  if (n < 9) return -1;
  std::size_t at = 0, offsets = 0;
  if (b[8] <= 1) {
    if (n < 16) return -1;
    offsets = b[13];
    at = b[8] == 0 ? 24 : 28;
  } else if (b[8] <= 3) {
    if (n < 10) return -1;
    offsets = b[9];
    at = 12;
  } else {
    return 0;
  }
  if (offsets != 2 && offsets != 4 && offsets != 8) return 0;
  if (n < at + 3 * offsets) return -1;
  auto address = [&](std::size_t k) {
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < offsets; ++i) v |= static_cast<std::uint64_t>(b[k + i]) << (8 * i);
    return v;
  };
  const std::uint64_t undefined = offsets == 8 ? ~std::uint64_t(0) : (std::uint64_t(1) << (8 * offsets)) - 1;
  const std::uint64_t base = address(at), eof = address(at + 2 * offsets);
  if (base == undefined || eof == undefined || base > (1ULL << 62) || eof > (1ULL << 62)) return 0;
  return static_cast<long long>(base + eof);
}

// A file the stopped run appended to, as the checkpoint's dataset `key` recorded it.
void checkAppended(const std::string& checkpoint, H5::H5File& file, const std::string& key, const fs::path& dir) {
  H5::DataSet set = file.openDataSet(key);
  std::int64_t length = -1, lines = 0;
  std::uint64_t hash = 0;
  std::string name;
  if (set.getSpace().getSimpleExtentNpoints() != 1 || set.getDataType().getSize() != 8)
    throw InputError(Place{checkpoint}, "not a crackle checkpoint: '" + key + "' is not a file's length");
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
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) refuse("cannot be read: " + ec.message());
  if (size == 0) refuse(foreign + "the file is empty");
  unsigned char header[64] = {};
  {
    std::ifstream in(path, std::ios::binary);
    in.read(reinterpret_cast<char*>(header), sizeof header);
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got < sizeof kHdf5Signature || std::memcmp(header, kHdf5Signature, sizeof kHdf5Signature) != 0)
      refuse(foreign + "not an HDF5 file");
    const long long end = superblockEnd(header, got);
    if (end < 0 || static_cast<unsigned long long>(end) > size)
      refuse("truncated: the file holds " + std::to_string(size) + " bytes, " +
             (end < 0 ? std::string("less than its HDF5 header") : "where HDF5 wrote " + std::to_string(end)) +
             " (a copy or a disk that was cut short)");
  }
  try {
    H5::Exception::dontPrint();
    H5::H5File file;
    try {
      file.openFile(path, H5F_ACC_RDONLY);
    } catch (const H5::Exception& e) {
      refuse(foreign + "HDF5 cannot open it (" + e.getDetailMsg() + ")");
    }
    H5::Group root = file.openGroup("/");
    if (!root.nameExists("format") || root.childObjType("format") != H5O_TYPE_DATASET)
      refuse(foreign + "it has no 'format'");
    H5::DataSet format_set = root.openDataSet("format");
    if (format_set.getSpace().getSimpleExtentNpoints() != 1 || format_set.getDataType().getClass() != H5T_INTEGER)
      refuse(foreign + "its 'format' is not a number");
    std::int64_t format = 0;
    format_set.read(&format, H5::PredType::NATIVE_INT64);
    if (format != kFormat)
      refuse("checkpoint format " + std::to_string(format) + ", this crackle reads format " + std::to_string(kFormat) +
             " (a checkpoint of another crackle version)");
    if (!root.nameExists(kContents) || root.childObjType(kContents) != H5O_TYPE_DATASET)
      refuse(foreign + "it has no table of contents ('" + kContents + "')");
    std::string stored;
    {
      H5::DataSet set = root.openDataSet(kContents);
      const hssize_t n = set.getSpace().getSimpleExtentNpoints();
      if (set.getDataType().getSize() != 1 || n < 0 || static_cast<std::uintmax_t>(n) > size)
        refuse(foreign + "its table of contents is not text");
      stored.resize(static_cast<std::size_t>(n));
      if (n > 0) set.read(stored.data(), H5::PredType::NATIVE_UINT8);
    }
    Walk walk;
    try {
      walk = contentsOf(file.getId(), size);
    } catch (const std::runtime_error& e) {
      refuse(foreign + e.what());
    }
    // The stored table against the file's contents, line by line: the first entry that differs.
    std::vector<Entry> expected;
    for (std::size_t begin = 0; begin < stored.size();) {
      std::size_t end = stored.find('\n', begin);
      if (end == std::string::npos) end = stored.size();
      const std::string line = stored.substr(begin, end - begin);
      const std::size_t tab1 = line.find('\t'), tab2 = tab1 == std::string::npos ? tab1 : line.find('\t', tab1 + 1);
      if (tab1 != 16 || tab2 == std::string::npos || line.find_first_not_of("0123456789abcdef") < 16)
        refuse("its table of contents is damaged at line " + std::to_string(expected.size() + 1) +
               " (the file was changed after crackle wrote it)");
      expected.push_back({line.substr(tab1 + 1, tab2 - tab1 - 1), line.substr(tab2 + 1),
                          std::stoull(line.substr(0, 16), nullptr, 16)});
      begin = end + 1;
    }
    const std::string changed =
        " (the file was changed after crackle wrote it, or is damaged): a restart from it "
        "would not continue the run that wrote it";
    std::size_t i = 0, j = 0;
    const std::vector<Entry>& found = walk.entries;
    auto before = [](const Entry& a, const Entry& b) {
      return a.path != b.path ? a.path < b.path : a.attribute < b.attribute;
    };
    while (i < expected.size() || j < found.size()) {
      if (j == found.size() || (i < expected.size() && before(expected[i], found[j])))
        refuse(shownEntry(expected[i].path, expected[i].attribute) + " is missing" + changed);
      if (i == expected.size() || before(found[j], expected[i]))
        refuse(shownEntry(found[j].path, found[j].attribute) + " was not written by crackle" + changed);
      if (expected[i].hash != found[j].hash)
        refuse(shownEntry(found[j].path, found[j].attribute) + " differs from what crackle wrote: its checksum " +
               "(FNV-1a) is " + hex(found[j].hash) + ", the checkpoint's table of contents says " +
               hex(expected[i].hash) + changed);
      ++i;
      ++j;
    }
    for (const std::string& key : walk.appended) checkAppended(path, file, key, files_dir);
    H5::Group scene = file.openGroup("/scene");
    const std::string build = readText(scene, "build");
    if (build != kBuild)
      refuse("this checkpoint was written by " + build + ", this is " + kBuild +
             ": a run continues bit for bit only on the build that began it; restart with that crackle");
  } catch (const H5::Exception& e) {
    refuse(foreign + "HDF5 cannot read it (" + e.getDetailMsg() + ")");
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
