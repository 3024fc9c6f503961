// Scene loading: YAML -> validated blocks -> mesh -> registries -> Simulation.
#include "crackle/scene.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "crackle/discretise.hpp"
#include "crackle/output.hpp"
#include "crackle/runner.hpp"
#include "crackle/split_run.hpp"

namespace crackle {
namespace fs = std::filesystem;

ParamSpec timeSpec() {
  ParamSpec s("time integration: explicit central differences");
  s.realOptional("end", "s", "simulated time at which the run stops").above(0);
  s.integer("steps", 0, "number of steps (0: until 'end')").atLeast(0);
  s.realOptional("dt", "s",
                 "time step, checked against the stable limit with every crack element broken; left out: the "
                 "automatic step, safety * the stable limit of the faces that can touch, shrinking as elements break")
      .above(0);
  s.real("safety", 0.9, "",
         "fraction of the stable limit used by the automatic step (the limit is a bound, 1.2 to 3 times below the "
         "measured one: docs/stability.md); above 1 only to measure that margin: the guards stop what goes unstable")
      .above(0)
      .atMost(4);
  return s;
}

ParamSpec outputSpec() {
  ParamSpec s("fields written to results.h5 / results.xdmf");
  s.realOptional("every", "s", "simulated time between outputs (default: end / 20)").above(0);
  s.stringList("fields", {}, "fields to write (default: all the scene offers)");
  s.boolean("enabled", true, "write results.h5 / results.xdmf");
  return s;
}

ParamSpec guardsSpec() {
  ParamSpec s("checks made while the run goes, which stop it (exit 3) with a diagnosis");
  s.real("energy_tolerance", 0.05, "",
         "largest energy-balance residual, relative to the run's energy scale, before the run stops")
      .above(0);
  s.integer("energy_every", 100, "steps between energy-balance checks").atLeast(1);
  return s;
}

ParamSpec cracksSpec() {
  ParamSpec interface("a mesh curve group whose edges are crack elements of their own kind");
  interface.stringRequired("group", "edge group of the mesh (a polyline name, or a physical curve of a .msh)");
  interface.choice("kind", "bedding", {"bedding", "pre_existing"},
                   "bedding: crack elements with their own law; pre_existing: no cohesion, contact and friction only");
  interface.block("law", ParamSpec("crack law of the interface: {type: ..., parameters}").validatedByOwner(),
                  "law (bedding only)");
  interface.real("aperture", 0.0, "m",
                 "pre_existing only: initial aperture of a partly open fracture; its faces close by this "
                 "much before contact pushes back")
      .atLeast(0.0);
  ParamSpec s("4-node cohesive crack elements between triangles (FDEM)");
  s.stringList("region", {}, "regions (materials) with crack elements between all their triangles (default: all)");
  s.boolean("bulk", true,
            "false: crack elements only along `interfaces` (a Sneddon crack, a KGD path), plain FEM "
            "triangles elsewhere, whose penalty compliance would otherwise soften the whole solid");
  s.block("law",
          ParamSpec("crack law: {type: ..., parameters}; without a type, the default crack law its plugin declares")
              .validatedByOwner(),
          "crack law of intact rock");
  s.blockList("interfaces", interface, "bedding planes and pre-existing fractures");
  return s;
}

namespace {

ParamSpec topSpec() {
  ParamSpec s("a crackle scene");
  s.string("description", "", "free text");
  s.real("thickness", 1.0, "m", "out-of-plane thickness: energies in J are per metre times this").above(0);
  ParamSpec dyn("see the block's own reference");
  for (const char* b : {"geometry", "materials", "cracks", "contact", "fluid", "loads", "events", "monitors", "time",
                        "output", "post", "plugins", "guards"})
    s.block(b, dyn, "");
  return s;
}

YAML::Node orEmptyMap(const YAML::Node& n) { return n ? n : YAML::Node(YAML::NodeType::Map); }

// A plugin block {type: ..., params}: validated against its type's declaration.
template <class Base>
std::shared_ptr<Base> makePlugin(const YAML::Node& node, const std::string& file, const std::string& path,
                                 const std::string& instance, Diagnostics& diags, bool use_default_type = false) {
  const Registry& reg = Registry::instance();
  // The type a plugin declared the default for this kind (the crack law of a `law` without one).
  const std::string default_type = use_default_type ? reg.defaultType(Base::kKind) : std::string();
  if (!node.IsMap()) {
    diags.error(placeOf(node, file), "'" + path + "' must be a mapping {type: ..., ...}");
    return nullptr;
  }
  std::string type;
  Place type_place = placeOf(node, file);
  if (node["type"]) {
    type = node["type"].as<std::string>();
    type_place = placeOf(node["type"], file);
  } else if (!default_type.empty()) {
    type = default_type;
  } else {
    diags.error(placeOf(node, file),
                "'" + path + "' needs a 'type'" +
                    (use_default_type ? " (no plugin loaded declares a default " + std::string(Base::kKind) + ")"
                                      : std::string()));
    return nullptr;
  }
  const TypeEntry* entry = reg.find(Base::kKind, type);
  if (!entry) {
    diags.error(type_place, reg.unknownTypeMessage(Base::kKind, type));
    return nullptr;
  }
  ParamSpec spec = entry->params;
  spec.allowKey("type");
  const size_t before = diags.list().size();
  Params p = validate(spec, node, file, path, diags);
  if (diags.list().size() != before) return nullptr;
  try {
    return reg.create<Base>(type, p, instance);
  } catch (const InputError& e) {
    for (const auto& d : e.diagnostics()) diags.error(d.place.file.empty() ? placeOf(node, file) : d.place, d.message);
    if (e.diagnostics().empty()) diags.error(placeOf(node, file), e.what());
  }
  return nullptr;
}

Index indexIn(const std::vector<std::string>& v, const std::string& s) {
  auto it = std::find(v.begin(), v.end(), s);
  return it == v.end() ? kNone : static_cast<Index>(it - v.begin());
}

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out.empty() ? "none" : out;
}

// "'rok' (did you mean 'rock'?); regions: rock, steel": a name the mesh lacks, and what it has.
std::string andKnown(const std::string& name, const std::vector<std::string>& known, const std::string& what) {
  const std::string near = didYouMean(name, known);
  return "'" + name + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") + "; " + what + ": " +
         joined(known);
}

}  // namespace

namespace {

// Every node of a --set value is placed at the option: their marks are those of its text.
void noteOverride(const YAML::Node& node, const Place& option, std::vector<YAML::Node>& noted) {
  for (const auto& n : noted)
    if (n.is(node)) return;  // an alias: noted once, not expanded
  noted.push_back(node);
  notePlace(node, option);
  if (node.IsSequence()) {
    for (const auto& item : node) noteOverride(item, option, noted);
  } else if (node.IsMap()) {
    for (const auto& kv : node) {
      noteOverride(kv.first, option, noted);
      noteOverride(kv.second, option, noted);
    }
  }
}

// `node` with the value at parts[i..] set, as a copy of each container on the path: the other
// nodes are shared, so that an anchor's other aliases keep their value, and keep their marks.
YAML::Node withValue(const YAML::Node& node, const std::vector<std::string>& parts, size_t i, const YAML::Node& value,
                     const std::string& file, const Place& option, const std::string& key) {
  if (i == parts.size()) return value;
  const std::string& part = parts[i];
  std::string parent;  // what parts[..i) names, for the messages
  for (size_t j = 0; j < i; ++j) parent += (j ? "." : "") + parts[j];
  parent = i == 0 ? "the scene" : "'" + parent + "'";
  YAML::Node out;
  if (node.IsSequence()) {
    if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos)
      throw InputError(option, "'" + key + "': " + parent + " is a list: '" + part + "' must be an index 0, 1, ...");
    const size_t k = std::stoul(part);
    if (k >= node.size())
      throw InputError(option, "'" + key + "': index " + part + " is past the end of " + parent + " (length " +
                                   std::to_string(node.size()) + ")");
    out = YAML::Node(YAML::NodeType::Sequence);
    for (size_t j = 0; j < node.size(); ++j)
      out.push_back(j == k ? withValue(node[j], parts, i + 1, value, file, option, key) : node[j]);
  } else if (!node.IsDefined() || node.IsNull() || node.IsMap()) {
    out = YAML::Node(YAML::NodeType::Map);
    bool found = false;
    if (node.IsMap())
      for (const auto& kv : node) {
        const bool here = !found && kv.first.IsScalar() && kv.first.Scalar() == part;
        out.force_insert(kv.first, here ? withValue(kv.second, parts, i + 1, value, file, option, key) : kv.second);
        found = found || here;
      }
    if (!found) {
      YAML::Node name(part);
      notePlace(name, option);
      out.force_insert(name, withValue(YAML::Node(), parts, i + 1, value, file, option, key));
    }
  } else {
    throw InputError(option, "'" + key + "': " + parent + " is the value '" + node.Scalar() +
                                 "', not a block: it has no '" + part + "' to set");
  }
  notePlace(out, node.IsDefined() && node.Mark().line >= 0 ? placeOf(node, file) : option);
  return out;
}

}  // namespace

double defaultMemoryLimit() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? 0.5 * static_cast<double>(pages) * static_cast<double>(page) : 8.0 * (1u << 30);
}

double parseMemorySize(const std::string& text, const std::string& option_name) {
  const Place option{option_name + " " + text};
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  std::string unit = text.substr(used);
  unit.erase(0, unit.find_first_not_of(' '));
  static const std::vector<std::pair<std::string, double>> units = {
      {"", 1.0},          {"B", 1.0},          {"K", 1024.0},         {"KiB", 1024.0},        {"M", 1048576.0},
      {"MiB", 1048576.0}, {"G", 1073741824.0}, {"GiB", 1073741824.0}, {"T", 1099511627776.0}, {"TiB", 1099511627776.0}};
  for (const auto& [name, factor] : units)
    if (used > 0 && unit == name && value > 0.0 && std::isfinite(value)) return value * factor;
  throw InputError(option, "the limit is a size above 0: bytes, or a number with K, M, G or T (KiB ... TiB)");
}

double estimatedWallSeconds(double steps, const Model& m) {
  return 25e-9 * steps * static_cast<double>(m.triangles.size() + m.cracks.size());
}

std::string formatDuration(double seconds) {
  char text[64];
  if (seconds < 2 * 3600.0) std::snprintf(text, sizeof text, "%.3g s", seconds);
  else if (seconds < 2 * 86400.0) std::snprintf(text, sizeof text, "%.3g hours", seconds / 3600.0);
  else if (seconds < 2 * 3.156e7) std::snprintf(text, sizeof text, "%.3g days", seconds / 86400.0);
  else std::snprintf(text, sizeof text, "%.3g years", seconds / 3.156e7);
  return text;
}

std::string formatBytes(double bytes) {
  static const char* names[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int k = 0;
  while (bytes >= 1024.0 && k < 6) bytes /= 1024.0, ++k;
  char text[48];
  std::snprintf(text, sizeof text, "%.3g %s", bytes, names[k]);
  return text;
}

void applyOverride(YAML::Node& root, const std::string& assignment, const std::string& file) {
  const Place option{"--set " + assignment};
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(option, "'" + assignment + "' is not KEY=VALUE (e.g. --set time.end=2ms)");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(option, "cannot read the value of '" + key + "': " + e.msg);
  }
  std::vector<YAML::Node> noted;
  noteOverride(value, option, noted);
  // Dotted names; a list index as `.0` or as `[0]`, the spelling every message prints.
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) {
    const auto open = part.find('[');
    if (open == std::string::npos) {
      parts.push_back(part);
      continue;
    }
    if (open > 0) parts.push_back(part.substr(0, open));
    for (std::size_t at = open; at < part.size();) {
      const auto close = part.find(']', at);
      const std::string index = close == std::string::npos ? "" : part.substr(at + 1, close - at - 1);
      if (part[at] != '[' || index.empty() || index.find_first_not_of("0123456789") != std::string::npos)
        throw InputError(option, "'" + key + "': '" + part.substr(at) +
                                     "' is not a list index: write [N] or .N with N a whole number");
      parts.push_back(index);
      at = close + 1;
    }
  }
  if (key.back() == '.') parts.emplace_back();
  for (const auto& part : parts)
    if (part.empty()) throw InputError(option, "'" + key + "' has an empty name between its dots");
  root = withValue(root, parts, 0, value, file, option, key);
}

namespace {

// What the scene's blocks give before the mesh exists: validated parameters and the plugin
// objects they name.
struct SceneBlocks {
  Params top, geometry, cracks;
  std::vector<std::string> material_names, crack_law_names;
  std::vector<std::shared_ptr<BulkLaw>> bulk;
  std::vector<std::shared_ptr<CrackLaw>> crack_laws;
  std::vector<std::shared_ptr<Process>> processes;
  bool has_cracks = false, bulk_cracks = true;
  Index bedding_laws = 0;
};

// The file as a YAML mapping; a file that is not one is an error naming it.
YAML::Node readSceneFile(const std::string& file) {
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (!fs::exists(status)) throw InputError(Place{file}, "no such scene file");
  if (fs::is_directory(status)) throw InputError(Place{file}, "is a directory, not a scene file");
  if (!fs::is_regular_file(status)) throw InputError(Place{file}, "not a regular file: a scene is a YAML file");
  std::ifstream in(file);
  if (!in) throw InputError(Place{file}, std::string("cannot read the scene: ") + std::strerror(errno));
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::ParserException& e) {
    throw InputError(Place{file, e.mark.line + 1, e.mark.column + 1}, "YAML syntax: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(Place{file}, std::string("cannot read the scene: ") + e.what());
  }
  if (!root.IsMap()) throw InputError(Place{file}, "a scene is a YAML mapping of blocks (geometry, materials, ...)");
  return root;
}

// Top level: unknown blocks get "did you mean"; the blocks are validated by their owners.
Params readTopLevel(const YAML::Node& R, const std::string& file, Diagnostics& diags) {
  const ParamSpec top = topSpec();
  YAML::Node shallow(YAML::NodeType::Map);
  for (const auto& kv : R) {
    const ParamDecl* d = kv.first.IsScalar() ? top.find(kv.first.Scalar()) : nullptr;
    if (d && d->type == ParamType::Block) continue;  // validated below by its owner
    shallow[kv.first] = kv.second;
  }
  return validate(top, shallow, file, "", diags);
}

// Plugins: the default places, then the scene's own folders.
// plugins.paths: folders (or library files) relative to the scene, searched after the default
// places. One that is not there is a search place that holds nothing, like a PATH entry: harmless
// while every type the scene names is found elsewhere (the build tree's lib/crackle holds the SDK
// examples' plugins too), and the likely cause when one is not. So it is returned, one error each
// at its entry, for loadScene to report only when the blocks that name plugin types have errors.
std::vector<Diagnostic> loadScenePlugins(const YAML::Node& R, const std::string& file, const std::string& dir,
                                         PluginLoader& loader, Diagnostics& diags) {
  std::vector<Diagnostic> missing;
  loader.loadDefault();
  if (!R["plugins"]) return missing;
  ParamSpec ps("plugin libraries to load besides the default places");
  ps.stringList("paths", {}, "folders (or library files) relative to the scene");
  const Params pp = validate(ps, R["plugins"], file, "plugins", diags);
  if (!pp.has("paths")) return missing;
  const std::vector<std::string> paths = pp.stringList("paths");
  const YAML::Node list = R["plugins"]["paths"];
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const std::string key = "plugins.paths[" + std::to_string(k) + "]";
    const Place place = list.IsSequence() && k < list.size() ? placeOf(list[k], file) : pp.place("paths");
    const fs::path p =
        (fs::path(paths[k]).is_absolute() ? fs::path(paths[k]) : fs::path(dir) / paths[k]).lexically_normal();
    std::error_code ec;
    if (!fs::exists(p, ec)) {
      std::string msg =
          key + ": no folder or library file '" + paths[k] + "' (" + p.string() + "): no plugin was loaded from it";
      if (fs::exists(fs::path(dir) / "CMakeLists.txt", ec))
        msg +=
            "; the scene's folder has a CMakeLists.txt: build its plugin first, against an installed crackle: cmake "
            "-S " +
            dir + " -B " + p.string() + " -DCMAKE_PREFIX_PATH=<crackle's install prefix> && cmake --build " +
            p.string() + " (sdk/README.md)";
      missing.push_back({place, msg});
      continue;
    }
    try {
      if (fs::is_directory(p, ec)) loader.loadDirectory(p.string());
      else loader.loadLibrary(p.string());
    } catch (const InputError& e) {
      for (const Diagnostic& d : e.diagnostics())
        diags.error(place, key + ": " + (d.place.file.empty() ? d.message : d.place.str() + ": " + d.message));
    }
  }
  return missing;
}

// The kernel's own blocks: geometry, time, output, guards.
void readKernelBlocks(const YAML::Node& R, const std::string& file, Scene& S, SceneBlocks& B, Diagnostics& diags) {
  if (!R["geometry"]) diags.error(Place{file}, "the scene needs a 'geometry' block");
  B.geometry = validate(geometrySpec(), orEmptyMap(R["geometry"]), file, "geometry", diags);
  S.time = validate(timeSpec(), orEmptyMap(R["time"]), file, "time", diags);
  S.output = validate(outputSpec(), orEmptyMap(R["output"]), file, "output", diags);
  S.guards = validate(guardsSpec(), orEmptyMap(R["guards"]), file, "guards", diags);
  if (!S.time.has("end") && S.time.integer("steps") == 0)
    diags.error(placeOf(orEmptyMap(R["time"]), file), "'time' needs 'end' or 'steps'");
}

// Materials: a map of name -> bulk-law block.
void readMaterials(const YAML::Node& R, const std::string& file, SceneBlocks& B, Diagnostics& diags) {
  if (!R["materials"] || !R["materials"].IsMap() || R["materials"].size() == 0) {
    diags.error(R["materials"] ? placeOf(R["materials"], file) : Place{file},
                "the scene needs a 'materials' mapping: name -> {type: neo_hookean, E: ..., ...}");
    return;
  }
  for (const auto& kv : R["materials"]) {
    const auto name = kv.first.as<std::string>();
    B.material_names.push_back(name);
    B.bulk.push_back(makePlugin<BulkLaw>(kv.second, file, "materials." + name, name, diags));
  }
}

// Cracks: regions and interfaces with their laws.
void readCracks(const YAML::Node& R, const std::string& file, SceneBlocks& B, Diagnostics& diags) {
  B.has_cracks = static_cast<bool>(R["cracks"]);
  if (!B.has_cracks) return;
  B.cracks = validate(cracksSpec(), R["cracks"], file, "cracks", diags);  // the laws by their types, below
  const YAML::Node law = R["cracks"]["law"] ? R["cracks"]["law"] : YAML::Node(YAML::NodeType::Map);
  // With bulk: false and no law given, no crack element is of intact rock: no law to make.
  B.bulk_cracks = !B.cracks.has("bulk") || B.cracks.boolean("bulk");
  if (B.bulk_cracks || R["cracks"]["law"]) {
    B.crack_law_names.push_back("rock");
    B.crack_laws.push_back(makePlugin<CrackLaw>(law, file, "cracks.law", "rock", diags, true));
  }
  if (!R["cracks"]["interfaces"]) return;
  size_t k = 0;
  for (const auto& i : R["cracks"]["interfaces"]) {
    const std::string path = "cracks.interfaces[" + std::to_string(k++) + "]";
    if (!i["kind"] || i["kind"].as<std::string>() == "bedding") {
      if (!i["law"]) {
        diags.error(placeOf(i, file), path + ": a bedding interface needs a 'law'");
        continue;
      }
      const std::string name = i["group"] ? i["group"].as<std::string>() : path;
      ++B.bedding_laws;
      B.crack_law_names.push_back(name);
      B.crack_laws.push_back(makePlugin<CrackLaw>(i["law"], file, path + ".law", name, diags, true));
    } else if (i["law"]) {
      diags.error(placeOf(i["law"], file),
                  path + ": a pre_existing fracture has no cohesive law (contact and friction only)");
    }
  }
}

// A list block of processes ({type: ..., ...} each), as `path[k]`.
template <class Base>
void readProcessList(const YAML::Node& R, const char* block, const std::string& file, SceneBlocks& B,
                     Diagnostics& diags) {
  if (!R[block]) return;
  if (!R[block].IsSequence()) {
    diags.error(placeOf(R[block], file), std::string("'") + block + "' is a list of {type: ..., ...}");
    return;
  }
  size_t k = 0;
  for (const auto& l : R[block]) {
    const std::string path = std::string(block) + "[" + std::to_string(k++) + "]";
    B.processes.push_back(makePlugin<Base>(l, file, path, path, diags));
  }
}

// Processes: loads, monitors, contact, fluid, event detectors.
void readProcesses(const YAML::Node& R, const std::string& file, SceneBlocks& B, Diagnostics& diags) {
  readProcessList<Load>(R, "loads", file, B, diags);
  readProcessList<Monitor>(R, "monitors", file, B, diags);
  if (R["contact"]) B.processes.push_back(makePlugin<Contact>(R["contact"], file, "contact", "contact", diags));
  if (R["fluid"]) B.processes.push_back(makePlugin<FluidDriver>(R["fluid"], file, "fluid", "fluid", diags));
  if (R["events"]) {
    B.processes.push_back(makePlugin<EventDetector>(R["events"], file, "events", "events", diags));
  } else if (const std::string detector = Registry::instance().defaultType(EventDetector::kKind);
             B.has_cracks && !detector.empty()) {
    // Detection is on whenever there are cracks, with the detector a plugin declared the default.
    if (const TypeEntry* te = Registry::instance().find(EventDetector::kKind, detector))
      B.processes.push_back(Registry::instance().create<EventDetector>(
          detector, validate(te->params, YAML::Node(YAML::NodeType::Map), file, "events", diags), "events"));
  }
}

// The post-processing pipeline runs after the simulation: its mistakes are found now.
void validatePost(const YAML::Node& R, const std::string& file, Diagnostics& diags) {
  if (!R["post"] || R["post"].IsNull()) return;
  if (const PostRunStage* post = Registry::instance().postRunStage()) {
    post->validate(R["post"], file, diags);
    return;
  }
  std::string folders;
  for (const std::string& d : Registry::instance().searched()) folders += (folders.empty() ? "" : ", ") + d;
  diags.error(placeOf(R["post"], file),
              "'post' is given but no plugin library loaded provides post-processing"
              " (plugin folders searched: " +
                  (folders.empty() ? "none" : folders) + ")");
}

// Regions -> materials and crack laws, edge groups -> interfaces; every region needs a material,
// every material a region, every named region and group must be in the mesh.
DiscretiseOptions mapMeshToLaws(const YAML::Node& R, const std::string& file, const MeshData& mesh,
                                const SceneBlocks& B, Diagnostics& diags) {
  DiscretiseOptions opt;
  opt.material_names = B.material_names;
  opt.region_material.assign(mesh.region_names.size(), kNone);
  const Place mat_place = placeOf(R["materials"], file);
  for (size_t r = 0; r < mesh.region_names.size(); ++r) {
    opt.region_material[r] = indexIn(B.material_names, mesh.region_names[r]);
    if (opt.region_material[r] == kNone)
      diags.error(mat_place,
                  "no material for the mesh region " + andKnown(mesh.region_names[r], B.material_names, "materials"));
  }
  for (const auto& name : B.material_names)
    if (indexIn(mesh.region_names, name) == kNone)
      diags.error(placeOf(R["materials"][name], file),
                  "no region of the mesh uses the material " + andKnown(name, mesh.region_names, "regions"));
  if (!B.has_cracks) {
    if (!mesh.clusters.empty())
      diags.error(placeOf(R["geometry"]["wells"], file),
                  "geometry.wells: a cluster's notch is a fracture of crack elements, and the scene has no `cracks` "
                  "block: add one (with `bulk: true` for the fractures to grow from the notches)");
    return opt;
  }
  const Params& cracks = B.cracks;
  opt.crack_law_names = B.crack_law_names;
  opt.region_crack_law.assign(mesh.region_names.size(), kNone);
  const auto& regions = cracks.stringList("region");
  for (size_t r = 0; r < mesh.region_names.size() && B.bulk_cracks; ++r)
    if (regions.empty() || indexIn(regions, mesh.region_names[r]) != kNone) opt.region_crack_law[r] = 0;
  if (!B.bulk_cracks && !regions.empty())
    diags.error(cracks.place("region"), "cracks.region names regions for bulk crack elements, but 'bulk' is false");
  for (size_t k = 0; k < regions.size(); ++k)
    if (indexIn(mesh.region_names, regions[k]) == kNone)
      diags.error(placeOf(R["cracks"]["region"][k], file),
                  "cracks.region: no mesh region " + andKnown(regions[k], mesh.region_names, "regions"));
  opt.group_crack_law.assign(mesh.edge_group_names.size(), kNone);
  opt.group_interface.assign(mesh.edge_group_names.size(), Interface::IntactRock);
  opt.group_aperture.assign(mesh.edge_group_names.size(), 0.0);
  Index law = static_cast<Index>(B.crack_law_names.size()) - B.bedding_laws;  // the first bedding law
  for (const Params& i : cracks.blocks("interfaces")) {
    const Index g = indexIn(mesh.edge_group_names, i.string("group"));
    const bool bedding = i.string("kind") == "bedding";
    if (g == kNone) {
      diags.error(i.place("group"), i.dottedPath() + ": no edge group in the mesh named " +
                                        andKnown(i.string("group"), mesh.edge_group_names, "groups"));
    } else {
      opt.group_crack_law[g] = bedding ? law : kPreExistingLaw;
      opt.group_interface[g] = bedding ? Interface::Bedding : Interface::PreExisting;
      if (!bedding) opt.group_aperture[g] = i.real("aperture");
    }
    if (bedding && i.real("aperture") > 0.0)
      diags.error(i.place("aperture"),
                  "cracks.interfaces: 'aperture' is for pre_existing fractures; a bedding "
                  "interface opens through its law");
    if (bedding) ++law;
  }
  // A cluster's notch is a pre-existing fracture of its initial aperture, unless the scene says
  // otherwise under cracks.interfaces.
  for (const PerforationCluster& c : mesh.clusters) {
    const Index g = indexIn(mesh.edge_group_names, c.name);
    if (g == kNone || opt.group_interface[g] != Interface::IntactRock) continue;
    opt.group_crack_law[g] = kPreExistingLaw;
    opt.group_interface[g] = Interface::PreExisting;
    opt.group_aperture[g] = c.aperture;
  }
  return opt;
}

// output.fields, once the processes have added theirs in setup (the fluid's wet, ...).
void checkOutputFields(const YAML::Node& R, const std::string& file, const Model& model, Diagnostics& diags) {
  if (!(R["output"] && R["output"].IsMap() && R["output"]["fields"] && R["output"]["fields"].IsSequence())) return;
  std::vector<std::string> known;
  for (const FieldSource& f : model.fields) known.push_back(f.name);
  for (const auto& f : R["output"]["fields"]) {
    const std::string name = f.IsScalar() ? f.Scalar() : "";
    if (indexIn(known, name) != kNone) continue;
    const std::string near = didYouMean(name, known);
    diags.error(placeOf(f, file), "output.fields: unknown field '" + name + "'" +
                                      (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                                      "; available: " + joined(known));
  }
  diags.throwIfAny();
}

// A run longer than the limit is refused before its first step, with the estimate and where it
// comes from: the key that sets the length, the step and what sets it.
void checkRunLength(const Scene& S, double steps, const SceneLimits& limits) {
  if (!(steps > static_cast<double>(limits.max_steps))) return;
  const Model& model = S.sim->model();
  const bool by_steps = S.time.integer("steps") > 0;
  char text[640];
  if (by_steps) {
    std::snprintf(text, sizeof text, "'time.steps' = %ld is more than the limit of %ld steps", S.time.integer("steps"),
                  limits.max_steps);
  } else {
    const double element_steps = steps * static_cast<double>(model.triangles.size() + model.cracks.size());
    std::snprintf(text, sizeof text,
                  "'time.end' = %.6g s at a step of %.3g s (%s) makes %.3g steps, more than the limit of %ld "
                  "(with %ld triangles and %ld crack elements, %.3g element-steps: about %s on one core)",
                  S.end_time, model.dt,
                  S.user_dt ? "time.dt" : ("time.safety x the stable limit, set by " + S.stable_who).c_str(), steps,
                  limits.max_steps, static_cast<long>(model.triangles.size()), static_cast<long>(model.cracks.size()),
                  element_steps, formatDuration(estimatedWallSeconds(steps, model)).c_str());
  }
  throw InputError(
      S.time.place(by_steps ? "steps" : "end"),
      std::string(text) + ": shorten the run, or coarsen or soften what sets the step; --max-steps N raises the limit");
}

// Post-processors that read what a monitor records: a `waveform_location` entry reads the
// geophone traces (results.h5 /series/geophones), which only a geophones monitor writes; without
// one it would fail after the run, as a warning.
// A post entry's `filter.cluster` names the scene's perforation clusters (or none): a name it
// lacks would keep no events, as silently as a cluster that took no fluid.
void checkClusterFilters(const YAML::Node& R, const std::string& file, const Model& model, Diagnostics& diags) {
  std::vector<std::string> known{"none"};
  for (const PerforationCluster& c : model.clusters) known.push_back(c.name);
  for (const auto& entry : R["post"]) {
    if (!(entry.IsMap() && entry["filter"] && entry["filter"].IsMap() && entry["filter"]["cluster"] &&
          entry["filter"]["cluster"].IsSequence()))
      continue;
    const std::string name = entry["name"] && entry["name"].IsScalar() ? entry["name"].Scalar() : "entry";
    for (const auto& c : entry["filter"]["cluster"]) {
      if (!c.IsScalar() || indexIn(known, c.Scalar()) != kNone) continue;
      diags.error(placeOf(c, file), "post." + name + ".filter.cluster: no perforation cluster " +
                                        andKnown(c.Scalar(), known, "clusters (geometry.wells) and none"));
    }
  }
}

void checkPostSources(const YAML::Node& R, const std::string& file, const Model& model, Diagnostics& diags) {
  if (!(R["post"] && R["post"].IsSequence())) return;
  bool traces = false;
  for (const TimeSeries& s : model.series) traces = traces || s.name == "geophones";
  for (const auto& entry : R["post"]) {
    if (!(entry.IsMap() && entry["type"] && entry["type"].IsScalar())) continue;
    if (entry["type"].Scalar() != "waveform_location" || traces) continue;
    const std::string name = entry["name"] && entry["name"].IsScalar() ? entry["name"].Scalar() : "waveform_location";
    diags.error(placeOf(entry["type"], file),
                "post." + name +
                    ": waveform_location locates events on the geophone traces, but the scene records none: add "
                    "a geophones monitor (monitors: [{type: geophones, receivers: [...], every: ...}])");
  }
  checkClusterFilters(R, file, model, diags);
  diags.throwIfAny();
}

// The memory a run will hold: the model, and the records that grow to the end. A geophones
// monitor keeps (1 + 2 receivers) doubles per sample to the end and copies them into its
// miniSEED traces there: twice that. Refused beyond the limit, at the key that costs the most.
void checkRunMemory(const YAML::Node& R, const std::string& file, Scene& S, const SceneLimits& limits) {
  const double limit = limits.max_memory_bytes > 0.0 ? limits.max_memory_bytes : defaultMemoryLimit();
  // A split run's part, and the whole model where the rank keeps it (rank 0 for the output's mesh,
  // every rank for a process replicated on it).
  const double model =
      static_cast<double>(modelBytes(S.sim->model())) + (S.whole ? static_cast<double>(modelBytes(*S.whole)) : 0.0);
  double records = 0.0, worst = 0.0;
  Place worst_place{file};
  std::string worst_text;
  const TypeEntry* geophones = Registry::instance().find(Monitor::kKind, "geophones");
  if (geophones && R["monitors"] && R["monitors"].IsSequence())
    for (std::size_t k = 0; k < R["monitors"].size(); ++k) {
      const YAML::Node node = R["monitors"][k];
      if (!(node.IsMap() && node["type"] && node["type"].IsScalar() && node["type"].Scalar() == "geophones")) continue;
      ParamSpec spec = geophones->params;
      spec.allowKey("type");
      Diagnostics ignored;  // the block was validated when its monitor was made
      const std::string path = "monitors[" + std::to_string(k) + "]";
      const Params p = validate(spec, node, file, path, ignored);
      double receivers = p.has("receivers") ? static_cast<double>(p.blocks("receivers").size()) : 0.0;
      if (p.has("line")) receivers += static_cast<double>(p.block("line").integer("count"));
      const double samples = std::ceil(S.end_time / p.real("every")) + 2.0;
      const double bytes = 2.0 * 8.0 * samples * (1.0 + 2.0 * receivers);
      records += bytes;
      if (bytes > worst) {
        worst = bytes;
        worst_place = p.place("every");
        char text[320];
        std::snprintf(text, sizeof text,
                      "the geophone records of %s (%.3g samples at every = %.3g s to t = %.6g s, of 1 + 2 x %.0f "
                      "receivers, doubles, kept to the end and copied into miniSEED there) %s",
                      path.c_str(), samples, p.real("every"), S.end_time, receivers, formatBytes(bytes).c_str());
        worst_text = text;
        S.record_place = worst_place;
      }
    }
  S.record_bytes = records;
  if (model + records <= limit) return;
  std::string message = "the run would hold about " + formatBytes(model + records) + " of memory: the model " +
                        formatBytes(model) + (worst_text.empty() ? "" : ", " + worst_text) +
                        "; more than the limit of " + formatBytes(limit) +
                        (limits.max_memory_bytes > 0.0 ? " (--max-memory)"
                                                       : " (half this machine's physical memory; --max-memory sets "
                                                         "another)");
  throw InputError(worst_text.empty() ? Place{file} : worst_place, message);
}

// The time step (the scene's or safety x the stable one), the step count and the outputs.
void setTimeAndOutput(Scene& S, const SceneLimits& limits) {
  const Model& model = S.sim->model();
  if (S.time.has("dt")) {
    S.user_dt = true;
    S.stable_dt = S.sim->stableTimeStep(S.stable_who);
    S.sim->setTimeStep(S.time.real("dt"), S.time.place("dt"));
  } else {
    S.stable_dt = S.sim->setAutomaticTimeStep(S.time.real("safety"), S.stable_who);
  }
  const double dt = model.dt;
  S.max_steps = S.time.integer("steps");
  S.end_time = S.time.has("end") ? S.time.real("end") : static_cast<double>(S.max_steps) * dt;
  const double steps = S.max_steps > 0 ? static_cast<double>(S.max_steps) : std::ceil(S.end_time / dt - 1e-9);
  checkRunLength(S, steps, limits);  // before the count is made an integer: it may exceed any
  if (S.max_steps == 0) S.max_steps = static_cast<long>(steps);
  S.ctx.end_time = S.end_time;
  S.output_every = 0;
  if (S.output.boolean("enabled")) S.output_every = S.output.has("every") ? S.output.real("every") : S.end_time / 20;
  S.output_fields = S.output.stringList("fields");
  S.ctx.output_every = S.output_every;
}

}  // namespace

std::unique_ptr<Scene> loadScene(const std::string& file, const std::vector<std::string>& overrides,
                                 const std::string& out_dir, PluginLoader& loader, const SceneLimits& limits,
                                 const RankSplit& split) {
  const Communicator* comm = split.comm;
  if (limits.max_steps < 1) throw InputError(Place{"--max-steps"}, "the step limit must be at least 1");
  auto scene = std::make_unique<Scene>();
  Scene& S = *scene;
  S.file = file;
  S.dir = fs::absolute(file).parent_path().string();
  S.stem = fs::path(file).stem().string();
  S.root = readSceneFile(file);
  Diagnostics diags;
  checkDuplicateKeys(S.root, file, diags);  // before --set, which would hide one of the two
  diags.throwIfAny();
  const NotedPlaces override_places;  // --set values are placed at their option
  for (const auto& o : overrides) applyOverride(S.root, o, file);
  const YAML::Node& R = S.root;

  // Every block is validated and its plugins made before meshing, which is the slow part.
  SceneBlocks B;
  B.top = readTopLevel(R, file, diags);
  const std::vector<Diagnostic> missing_plugin_paths = loadScenePlugins(R, file, S.dir, loader, diags);
  readKernelBlocks(R, file, S, B, diags);
  const std::size_t before_plugin_blocks = diags.list().size();
  readMaterials(R, file, B, diags);
  readCracks(R, file, B, diags);
  readProcesses(R, file, B, diags);
  validatePost(R, file, diags);
  if (diags.list().size() > before_plugin_blocks)  // the cause before what it caused
    diags.insert(before_plugin_blocks, missing_plugin_paths);
  diags.throwIfAny();

  if (comm) refuseUnsplittable(R, file, B.processes, diags);
  diags.throwIfAny();

  S.mesh = buildMesh(B.geometry, S.dir);
  const DiscretiseOptions opt = mapMeshToLaws(R, file, S.mesh, B, diags);
  diags.throwIfAny();

  S.sim = std::make_unique<Simulation>();
  Model& model = S.sim->model();
  model.thickness = B.top.real("thickness");
  discretise(S.mesh, opt, model);
  model.clusters = S.mesh.clusters;
  if (comm)
    splitAcrossRanks(S, *comm, split.metis, std::any_of(B.processes.begin(), B.processes.end(), [](const auto& p) {
                       return p && p->runsOnWholeModel();
                     }));
  S.sim->setMaterials(B.bulk);
  S.sim->setCrackLaws(B.crack_laws);
  for (auto& p : B.processes) S.sim->addProcess(p);
  addStandardFields(model);

  S.ctx.out_dir = comm && comm->rank() != 0 ? std::string() : out_dir;
  S.ctx.scene_file = file;
  if (!out_dir.empty()) fs::create_directories(out_dir);  // detectors open their files in setup
  // The run's end where the scene gives it, for processes that reserve their records in setup
  // (the geophones); with `time.steps` it is known only once the step is (setTimeAndOutput).
  S.ctx.end_time = S.time.has("end") ? S.time.real("end") : 0.0;
  S.sim->initialise(S.ctx);
  checkOutputFields(R, file, model, diags);
  checkPostSources(R, file, model, diags);
  setTimeAndOutput(S, limits);
  // Each rank's own part: the ranks agree before one refuses (split_run.hpp).
  agreeAcrossRanks(comm, file, [&] {
    checkRunMemory(R, file, S, limits);
    checkRunDisk(S, limits, out_dir);
  });
  return scene;
}

}  // namespace crackle
