// Reading meshes through the Gmsh API: the process-wide session and the conversion of a
// Gmsh model's mesh into MeshData.
#include <gmsh.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unordered_map>
#include <unordered_set>

#include "gmsh_session.hpp"

namespace crackle {
namespace gmsh_detail {

namespace {
std::mutex& gmshMutex() {
  static std::mutex m;
  return m;
}

constexpr int kLine2 = 1;      // Gmsh element type: 2-node line
constexpr int kTriangle3 = 2;  // 3-node triangle

Index nameIndex(std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) return static_cast<Index>(it - names.begin());
  names.push_back(name);
  return static_cast<Index>(names.size() - 1);
}

std::string physicalName(int dim, int tag, const char* fallback) {
  std::string name;
  gmsh::model::getPhysicalName(dim, tag, name);
  return name.empty() ? fallback + std::to_string(tag) : name;
}
}  // namespace

Session::Session() : lock_(gmshMutex()) {
  static bool initialised = false;
  if (!initialised) {
    gmsh::initialize(0, nullptr, false);
    initialised = true;
  }
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.Verbosity", 1);
  gmsh::option::setNumber("General.AbortOnError", 0);
  gmsh::clear();
  gmsh::logger::stop();
  gmsh::logger::start();
  std::vector<std::string> log;
  gmsh::logger::get(log);
  log_seen_ = log.size();
}

Session::~Session() {
  gmsh::clear();
  gmsh::logger::stop();
}

std::string Session::errors() {
  std::vector<std::string> log;
  gmsh::logger::get(log);
  std::string joined;
  for (std::size_t i = log_seen_; i < log.size(); ++i) {
    const std::string& line = log[i];
    if (line.rfind("Error", 0) != 0) continue;
    auto colon = line.find(':');
    std::string text = colon == std::string::npos ? line : line.substr(colon + 1);
    text.erase(0, text.find_first_not_of(' '));
    if (!joined.empty()) joined += "; ";
    joined += text;
  }
  log_seen_ = log.size();
  return joined;
}

namespace {
// Triangles of the given surface entities, appended with their region; element tags already
// taken (an entity in two physical surfaces) are skipped.
void appendTriangles(const std::string& source, const std::vector<int>& surfaces, Index region,
                     std::unordered_set<std::size_t>& taken, std::vector<std::size_t>& tri_nodes,
                     std::vector<Index>& tri_region) {
  for (int surface : surfaces) {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> tags, nodes;
    gmsh::model::mesh::getElements(types, tags, nodes, 2, surface);
    for (std::size_t t = 0; t < types.size(); ++t) {
      if (types[t] != kTriangle3) {
        std::string type_name;
        int dim = 0, order = 0, num_nodes = 0, num_primary = 0;
        std::vector<double> local;
        gmsh::model::mesh::getElementProperties(types[t], type_name, dim, order, num_nodes, local, num_primary);
        throw InputError(source + ": surface " + std::to_string(surface) + " holds " + type_name +
                         " elements; crackle needs 3-node triangles");
      }
      for (std::size_t e = 0; e < tags[t].size(); ++e) {
        if (!taken.insert(tags[t][e]).second) continue;
        tri_nodes.insert(tri_nodes.end(), nodes[t].begin() + static_cast<long>(3 * e),
                         nodes[t].begin() + static_cast<long>(3 * e + 3));
        tri_region.push_back(region);
      }
    }
  }
}

using VertexIndex = std::unordered_map<std::size_t, Index>;  // Gmsh node tag -> vertex

// The triangles of every physical surface (of every surface when there are none), as Gmsh
// node tags, three per triangle, with their regions in `mesh`.
std::vector<std::size_t> gatherTriangles(const std::string& source, MeshData& mesh) {
  std::vector<std::size_t> tri_nodes;
  std::unordered_set<std::size_t> taken;
  gmsh::vectorpair surface_groups;
  gmsh::model::getPhysicalGroups(surface_groups, 2);
  if (surface_groups.empty()) {
    gmsh::vectorpair surfaces;
    gmsh::model::getEntities(surfaces, 2);
    for (const auto& [dim, tag] : surfaces) {
      Index region = nameIndex(mesh.region_names, "surface" + std::to_string(tag));
      appendTriangles(source, {tag}, region, taken, tri_nodes, mesh.triangle_region);
    }
  }
  for (const auto& [dim, tag] : surface_groups) {
    Index region = nameIndex(mesh.region_names, physicalName(dim, tag, "region"));
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
    appendTriangles(source, entities, region, taken, tri_nodes, mesh.triangle_region);
  }
  if (tri_nodes.empty()) throw InputError(source + ": the mesh holds no triangles");
  return tri_nodes;
}

// Compact vertex numbering: the nodes used by triangles, in tag order.
VertexIndex numberVertices(const std::vector<std::size_t>& tri_nodes) {
  std::vector<std::size_t> used(tri_nodes);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  VertexIndex vertex_of;
  vertex_of.reserve(used.size());
  for (std::size_t i = 0; i < used.size(); ++i) vertex_of.emplace(used[i], static_cast<Index>(i));
  return vertex_of;
}

// The vertices' coordinates into `mesh`, each vertex defined and the mesh planar; returns the
// largest coordinate magnitude, the scale of the zero-area test.
double readCoordinates(const std::string& source, const VertexIndex& vertex_of, MeshData& mesh) {
  std::vector<std::size_t> node_tags;
  std::vector<double> coords, param;
  gmsh::model::mesh::getNodes(node_tags, coords, param, -1, -1, false, false);
  mesh.x.assign(vertex_of.size(), 0.0);
  mesh.y.assign(vertex_of.size(), 0.0);
  std::vector<char> found(vertex_of.size(), 0);
  double max_abs_z = 0.0, extent = 0.0;
  for (std::size_t i = 0; i < node_tags.size(); ++i) {
    auto it = vertex_of.find(node_tags[i]);
    if (it == vertex_of.end()) continue;
    mesh.x[it->second] = coords[3 * i];
    mesh.y[it->second] = coords[3 * i + 1];
    found[it->second] = 1;
    max_abs_z = std::max(max_abs_z, std::abs(coords[3 * i + 2]));
    extent = std::max({extent, std::abs(coords[3 * i]), std::abs(coords[3 * i + 1])});
  }
  if (std::find(found.begin(), found.end(), 0) != found.end())
    throw InputError(source + ": a triangle refers to a node the mesh does not define");
  if (max_abs_z > 1e-9 * std::max(extent, 1.0)) throw InputError(source + ": the mesh is not planar (nodes off z = 0)");
  return extent;
}

// The triangles in vertex numbers, counter-clockwise; a zero-area one is an error.
void orientTriangles(const std::string& source, const std::vector<std::size_t>& tri_nodes, const VertexIndex& vertex_of,
                     double extent, MeshData& mesh) {
  const std::size_t n_tri = tri_nodes.size() / 3;
  mesh.triangles.resize(n_tri);
  const double degenerate = 1e-14 * extent * extent;
  for (std::size_t t = 0; t < n_tri; ++t) {
    std::array<Index, 3> tri{vertex_of.at(tri_nodes[3 * t]), vertex_of.at(tri_nodes[3 * t + 1]),
                             vertex_of.at(tri_nodes[3 * t + 2])};
    const double twice_area = (mesh.x[tri[1]] - mesh.x[tri[0]]) * (mesh.y[tri[2]] - mesh.y[tri[0]]) -
                              (mesh.x[tri[2]] - mesh.x[tri[0]]) * (mesh.y[tri[1]] - mesh.y[tri[0]]);
    if (std::abs(twice_area) <= degenerate)
      throw InputError(source + ": triangle " + std::to_string(t + 1) + " has zero area");
    if (twice_area < 0) std::swap(tri[1], tri[2]);
    mesh.triangles[t] = tri;
  }
}

// The line elements of every physical curve as edges of its group; each edge's nodes must be
// vertices of triangles.
void readEdgeGroups(const std::string& source, const VertexIndex& vertex_of, MeshData& mesh) {
  gmsh::vectorpair curve_groups;
  gmsh::model::getPhysicalGroups(curve_groups, 1);
  for (const auto& [dim, tag] : curve_groups) {
    const std::string name = physicalName(dim, tag, "curve");
    Index group = nameIndex(mesh.edge_group_names, name);
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
    for (int curve : entities) {
      std::vector<std::size_t> tags, nodes;
      gmsh::model::mesh::getElementsByType(kLine2, tags, nodes, curve);
      for (std::size_t e = 0; e < tags.size(); ++e) {
        auto a = vertex_of.find(nodes[2 * e]), b = vertex_of.find(nodes[2 * e + 1]);
        if (a == vertex_of.end() || b == vertex_of.end())
          throw InputError(source + ": curve group '" + name + "' has an edge whose nodes are on no triangle");
        mesh.edges.push_back({a->second, b->second});
        mesh.edge_group.push_back(group);
      }
    }
  }
}
}  // namespace

MeshData extractMesh(const std::string& source) {
  MeshData mesh;
  const std::vector<std::size_t> tri_nodes = gatherTriangles(source, mesh);
  const VertexIndex vertex_of = numberVertices(tri_nodes);
  const double extent = readCoordinates(source, vertex_of, mesh);
  orientTriangles(source, tri_nodes, vertex_of, extent, mesh);
  readEdgeGroups(source, vertex_of, mesh);
  return mesh;
}

}  // namespace gmsh_detail

namespace {
// Gmsh reads a file by its content as well as its name, and a .geo script it finds runs
// (`SystemCall` included). A scene's mesh must be a mesh: its first line is $MeshFormat and the
// version 4.1, checked here before Gmsh sees the file.
void requireMsh41(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::string first, version;
  std::getline(in, first);
  std::getline(in, version);
  auto trim = [](std::string& s) {
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
  };
  trim(first);
  trim(version);
  if (!in || first != "$MeshFormat")
    throw InputError(file +
                     ":1: not a Gmsh .msh file (its first line must be $MeshFormat; scripts such as .geo "
                     "files are refused: a mesh file must not run anything)");
  if (version.rfind("4.1 ", 0) != 0)
    throw InputError(file + ":2: .msh version '" + version.substr(0, 12) +
                     "' is not supported; crackle reads version 4.1 (save with Mesh.MshFileVersion = 4.1)");
}

// Gmsh 4.8's reader trusts the tags and counts of an ASCII 4.1 file: an element naming a node
// that is not in $Nodes (or a negative one) indexes its node table out of bounds and a declared
// tag range sizes its tables (both found by tests/fuzz/fuzz_msh: a segfault, not an error). So
// $Nodes and $Elements are read here first: counts and tag ranges as declared, every element's
// nodes defined. Binary files are refused: Gmsh's binary reader, given a corrupt one (or text
// flagged binary), throws out of gmsh::open or reads past its buffers.
class MshTokens {
 public:
  explicit MshTokens(const std::string& file) : file_(file), in_(file) {}
  bool next(std::string& word) { return static_cast<bool>(in_ >> word); }
  // A whole number in [lo, hi].
  long long number(const char* what, long long lo, long long hi) {
    std::string word;
    long long v = 0;
    if (!(in_ >> word)) fail(std::string("it ends inside ") + what);
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
    if (ec != std::errc{} || end != word.data() + word.size() || v < lo || v > hi)
      fail(std::string(what) + ": '" + word.substr(0, 20) + "' is not a whole number in [" + std::to_string(lo) + ", " +
           std::to_string(hi) + "]");
    return v;
  }
  // The rest of the current line, without its line ending.
  std::string restOfLine() {
    std::string line;
    std::getline(in_, line);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
    return line;
  }
  void expect(const char* marker) {
    std::string word;
    if (!(in_ >> word) || word != marker)
      fail(std::string("expected ") + marker + " where it has '" + word.substr(0, 20) + "'");
  }
  void skip(long long n, const char* what) {
    std::string word;
    for (long long i = 0; i < n; ++i)
      if (!(in_ >> word)) fail(std::string("it ends inside ") + what);
  }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(file_ + ": cannot read the mesh: " + what); }

 private:
  std::string file_;
  std::ifstream in_;
};

// Nodes of the element types a 2-D mesh file may hold (Gmsh's numbering), 0 for others.
int nodesOfElementType(long long type) {
  switch (type) {
    case 15: return 1;  // point
    case 1: return 2;   // line
    case 2: return 3;   // triangle
    case 3: return 4;   // quadrangle
    case 8: return 3;   // 3-node line
    case 9: return 6;   // 6-node triangle
    case 10: return 9;  // 9-node quadrangle
    case 16: return 8;  // 8-node quadrangle
    default: return 0;
  }
}

// Gmsh takes a line beginning with a section's name as that section ("$PhysicalNames" followed
// by anything): so does this check, or a name with a suffix would be read by Gmsh alone.
bool section(const std::string& word, const char* name) { return word.rfind(name, 0) == 0; }

constexpr long long kMaxTag = 2147483647;  // Gmsh holds tags as int

// Gmsh 4.8 reads as many names as the count says, past the section's end (a segfault in
// GModel::setPhysicalName, found by fuzz_msh): each entry is `dim tag "name"` on its line.
void checkPhysicalNames(MshTokens& t) {
  const long long count = t.number("$PhysicalNames", 0, kMaxTag);
  for (long long i = 0; i < count; ++i) {
    t.number("$PhysicalNames (a dimension)", 0, 3);
    t.number("$PhysicalNames (a physical tag)", 1, kMaxTag);
    std::string name = t.restOfLine();
    const auto start = name.find_first_not_of(" \t");
    name = start == std::string::npos ? std::string() : name.substr(start);
    if (name.size() < 2 || name.front() != '"' || name.back() != '"' || name.find('"', 1) != name.size() - 1)
      t.fail("$PhysicalNames entry " + std::to_string(i + 1) + " of " + std::to_string(count) +
             ": the name must be one quoted string, it is '" + name.substr(0, 40) + "'");
  }
  t.expect("$EndPhysicalNames");
}

// Counts Gmsh sizes its loops by: every counted item must be in the file.
void checkEntities(MshTokens& t) {
  const long long points = t.number("$Entities", 0, kMaxTag), curves = t.number("$Entities", 0, kMaxTag);
  const long long surfaces = t.number("$Entities", 0, kMaxTag), volumes = t.number("$Entities", 0, kMaxTag);
  const long long per_dim[4] = {points, curves, surfaces, volumes};
  for (int dim = 0; dim < 4; ++dim)
    for (long long i = 0; i < per_dim[dim]; ++i) {
      t.number("$Entities (an entity tag)", 1, kMaxTag);
      t.skip(dim == 0 ? 3 : 6, "$Entities (a bounding box)");
      t.skip(t.number("$Entities (a physical-tag count)", 0, kMaxTag), "$Entities (physical tags)");
      if (dim > 0) t.skip(t.number("$Entities (a bounding-entity count)", 0, kMaxTag), "$Entities (bounding entities)");
    }
  t.expect("$EndEntities");
}

// Node tags as declared (count and tag range) and each defined once; adds them to `nodes`.
void checkNodes(MshTokens& t, std::unordered_set<long long>& nodes) {
  const long long blocks = t.number("$Nodes", 0, kMaxTag), count = t.number("$Nodes", 0, kMaxTag);
  const long long min_tag = t.number("$Nodes", 0, kMaxTag), max_tag = t.number("$Nodes", 0, kMaxTag);
  long long seen = 0, lo = kMaxTag, hi = 0;
  for (long long b = 0; b < blocks; ++b) {
    const long long dim = t.number("$Nodes", 0, 3);
    t.number("$Nodes", -kMaxTag, kMaxTag);  // entity tag
    const long long parametric = t.number("$Nodes", 0, 1), n = t.number("$Nodes", 0, count - seen);
    for (long long i = 0; i < n; ++i) {
      const long long tag = t.number("$Nodes (a node tag)", 1, kMaxTag);
      if (!nodes.insert(tag).second) t.fail("node " + std::to_string(tag) + " is defined twice");
      lo = std::min(lo, tag), hi = std::max(hi, tag);
    }
    t.skip(n * (3 + parametric * dim), "$Nodes");
    seen += n;
  }
  if (seen != count || (count > 0 && (lo != min_tag || hi != max_tag)))
    t.fail("$Nodes declares " + std::to_string(count) + " nodes tagged " + std::to_string(min_tag) + " to " +
           std::to_string(max_tag) + ", its blocks hold " + std::to_string(seen));
  t.expect("$EndNodes");
}

// Elements as counted, of 2-D types, every node they name among `nodes` (those read so far).
void checkElements(MshTokens& t, const std::unordered_set<long long>& nodes) {
  const long long blocks = t.number("$Elements", 0, kMaxTag), count = t.number("$Elements", 0, kMaxTag);
  t.number("$Elements", 0, kMaxTag);  // tag range: Gmsh does not size tables by it
  t.number("$Elements", 0, kMaxTag);
  long long seen = 0;
  for (long long b = 0; b < blocks; ++b) {
    t.number("$Elements", 0, 3);               // entity dimension
    t.number("$Elements", -kMaxTag, kMaxTag);  // entity tag
    const long long type = t.number("$Elements", 0, kMaxTag);
    const int per = nodesOfElementType(type);
    if (per == 0) t.fail("element type " + std::to_string(type) + " is not one of a 2-D mesh");
    const long long n = t.number("$Elements", 0, count - seen);
    for (long long i = 0; i < n; ++i) {
      t.number("$Elements (an element tag)", 1, kMaxTag);
      for (int k = 0; k < per; ++k) {
        const long long tag = t.number("$Elements (a node tag)", 1, kMaxTag);
        if (!nodes.count(tag))
          t.fail("an element refers to node " + std::to_string(tag) + ", which $Nodes does not define");
      }
    }
    seen += n;
  }
  if (seen != count)
    t.fail("$Elements declares " + std::to_string(count) + " elements, its blocks hold " + std::to_string(seen));
  t.expect("$EndElements");
}

// The header must say ASCII; then each section Gmsh trusts is checked, others are skipped.
void requireConsistentAsciiMsh(const std::string& file) {
  MshTokens t(file);
  std::string word;
  t.next(word);  // $MeshFormat
  t.next(word);  // 4.1
  if (t.number("$MeshFormat", 0, 1) != 0)
    throw InputError(file + ":2: binary .msh files are not read; save the mesh as ASCII (Mesh.Binary = 0)");
  std::unordered_set<long long> nodes;
  while (t.next(word)) {
    if (section(word, "$PhysicalNames")) checkPhysicalNames(t);
    else if (section(word, "$Entities")) checkEntities(t);
    else if (section(word, "$Nodes")) checkNodes(t, nodes);
    else if (section(word, "$Elements")) checkElements(t, nodes);
  }
}
}  // namespace

MeshData readMsh(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw InputError(file + ": is a folder, not a mesh file");
  if (!std::filesystem::is_regular_file(file, ec)) throw InputError(file + ": no such mesh file");
  requireMsh41(file);
  requireConsistentAsciiMsh(file);
  gmsh_detail::Session session;
  gmsh::open(file);
  if (std::string errors = session.errors(); !errors.empty())
    throw InputError(file + ": cannot read the mesh: " + errors);
  return gmsh_detail::extractMesh(file);
}

}  // namespace crackle
