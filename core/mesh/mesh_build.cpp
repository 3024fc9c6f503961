// buildMesh: the scene's geometry block -> OpenCASCADE shapes in Gmsh -> a conforming
// triangle mesh. All shapes are fragmented at once, so crossing polylines and rings share
// their intersection points; each resulting piece is then classified by which input shapes
// it came from (regions) or by where it lies (edge groups).
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "gmsh_session.hpp"
#include "mesh_geometry.hpp"

namespace crackle {
namespace {
using namespace mesh_detail;

std::array<double, 3> midpoint(int curve) {
  std::vector<double> lo, hi, xyz;
  gmsh::model::getParametrizationBounds(1, curve, lo, hi);
  gmsh::model::getValue(1, curve, {0.5 * (lo[0] + hi[0])}, xyz);
  return {xyz[0], xyz[1], xyz[2]};
}

double curveLength(int curve) {
  double length = 0;
  gmsh::model::occ::getMass(1, curve, length);
  return length;
}

bool contains(const gmsh::vectorpair& pieces, int dim, int tag) {
  return std::find(pieces.begin(), pieces.end(), std::pair<int, int>{dim, tag}) != pieces.end();
}

// Curves grouped by edge group name, in a fixed order of names.
struct CurveGroups {
  std::vector<std::string> names;
  std::map<std::string, std::vector<int>> curves;
  void add(const std::string& name, int curve) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    curves[name].push_back(curve);
  }
};

// A Distance + Threshold field that grades the size from `size` on `curves` to the far
// size over the near distance; returns the Threshold's tag, or -1 when there is nothing to
// grade.
int gradingField(const std::vector<int>& curves, double size, const MeshOptions& options) {
  const double near = options.near_distance > 0 ? options.near_distance : 5.0 * std::abs(options.size - size);
  if (curves.empty() || near <= 0) return -1;
  double longest = 0;
  for (int c : curves) longest = std::max(longest, curveLength(c));
  const int distance = gmsh::model::mesh::field::add("Distance");
  gmsh::model::mesh::field::setNumbers(distance, "CurvesList", std::vector<double>(curves.begin(), curves.end()));
  // Samples four per element along the curve, so the distance is accurate to size/8.
  gmsh::model::mesh::field::setNumber(distance, "NumPointsPerCurve",
                                      std::clamp(std::ceil(4 * longest / size), 20.0, 2e5));
  const int threshold = gmsh::model::mesh::field::add("Threshold");
  gmsh::model::mesh::field::setNumber(threshold, "InField", distance);
  gmsh::model::mesh::field::setNumber(threshold, "SizeMin", size);
  gmsh::model::mesh::field::setNumber(threshold, "SizeMax", options.size);
  gmsh::model::mesh::field::setNumber(threshold, "DistMin", 0.0);
  gmsh::model::mesh::field::setNumber(threshold, "DistMax", near);
  return threshold;
}

// A disc whose rim is split at the ends of its named arcs (pieces under a quarter turn).
int discWithArcs(const Domain& d) {
  std::vector<double> breaks;
  for (const Arc& a : d.arcs) {
    breaks.push_back(a.from);
    breaks.push_back(std::fmod(a.to, kTwoPi));
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end(), [](double a, double b) { return b - a < 1e-9; }),
               breaks.end());
  if (breaks.size() > 1 && breaks.back() - breaks.front() > kTwoPi - 1e-9) breaks.pop_back();
  std::vector<double> angles;
  for (std::size_t i = 0; i < breaks.size(); ++i) {
    const double start = breaks[i];
    const double end = i + 1 < breaks.size() ? breaks[i + 1] : breaks[0] + kTwoPi;
    const int pieces = static_cast<int>(std::ceil((end - start) / (0.25 * kTwoPi)));
    for (int k = 0; k < pieces; ++k) angles.push_back(start + (end - start) * k / pieces);
  }
  // Arcs through shared points, so that the rim is one closed wire.
  namespace occ = gmsh::model::occ;
  const int centre = occ::addPoint(d.cx, d.cy, 0);
  std::vector<int> points, arcs;
  for (double a : angles) points.push_back(occ::addPoint(d.cx + d.r * std::cos(a), d.cy + d.r * std::sin(a), 0));
  for (std::size_t i = 0; i < points.size(); ++i)
    arcs.push_back(occ::addCircleArc(points[i], centre, points[(i + 1) % points.size()]));
  const int surface = occ::addPlaneSurface({occ::addCurveLoop(arcs)});
  occ::remove({{0, centre}});
  return surface;
}

// The Gmsh shapes after fragmenting: `pieces[0]` are the pieces of the domain, `pieces[1 + t]`
// those of tool t (hole disks and slots, then polyline segments).
struct Shapes {
  std::vector<std::vector<std::size_t>> hole_disks;  // per hole and radius: tool index
  std::vector<std::size_t> slots;                    // every hole's perforations: tool index
  std::vector<std::vector<std::size_t>> line_tools;  // per polyline and segment: tool index
  std::vector<gmsh::vectorpair> pieces;
};

Shapes addShapes(const Geometry& geo) {
  namespace occ = gmsh::model::occ;
  const Domain& d = geo.domain;
  const int domain = !d.disc          ? occ::addRectangle(d.x0, d.y0, 0, d.x1 - d.x0, d.y1 - d.y0)
                     : d.arcs.empty() ? occ::addDisk(d.cx, d.cy, 0, d.r, d.r)
                                      : discWithArcs(d);
  Shapes shapes;
  gmsh::vectorpair tools;
  shapes.hole_disks.resize(geo.holes.size());
  for (std::size_t h = 0; h < geo.holes.size(); ++h) {
    for (double radius : geo.holes[h].radii) {
      shapes.hole_disks[h].push_back(tools.size());
      tools.emplace_back(2, occ::addDisk(geo.holes[h].cx, geo.holes[h].cy, 0, radius, radius));
    }
    const Hole& hole = geo.holes[h];
    for (const Perforation& p : hole.perforations) {
      const double start = hole.slotStart(p);
      const int slot = occ::addRectangle(hole.cx + start, hole.cy - 0.5 * p.width, 0, hole.slotEnd(p) - start, p.width);
      occ::rotate({{2, slot}}, hole.cx, hole.cy, 0, 0, 0, 1, p.direction);
      shapes.slots.push_back(tools.size());
      tools.emplace_back(2, slot);
    }
  }
  shapes.line_tools.resize(geo.polylines.size());
  for (std::size_t p = 0; p < geo.polylines.size(); ++p) {
    const auto& pts = geo.polylines[p].points;
    int previous = occ::addPoint(pts[0], pts[1], 0);
    for (std::size_t i = 2; i + 1 < pts.size(); i += 2) {
      const int next = occ::addPoint(pts[i], pts[i + 1], 0);
      shapes.line_tools[p].push_back(tools.size());
      tools.emplace_back(1, occ::addLine(previous, next));
      previous = next;
    }
  }
  shapes.pieces = {{{2, domain}}};
  gmsh::vectorpair out;
  if (!tools.empty()) occ::fragment({{2, domain}}, tools, out, shapes.pieces);
  occ::synchronize();
  return shapes;
}

// What each piece is: a region's surface, an edge group's curve, or to be removed.
struct Classified {
  std::vector<std::string> region_order;
  std::map<std::string, std::vector<int>> region_surfaces;
  CurveGroups groups;
  std::vector<std::vector<int>> hole_curves, polyline_curves;
  gmsh::vectorpair discard;  // hole and slot interiors, polyline parts outside the solid
};

// A piece of the domain belongs to the innermost disk of a hole that holds it: the region
// around the holes, a ring, or the empty hole. A piece of a slot is empty.
void classifySurfaces(const Geometry& geo, const Shapes& shapes, Classified& c) {
  c.region_order = {geo.region};
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  for (const auto& [dim, tag] : surfaces) {
    bool empty = !contains(shapes.pieces[0], dim, tag);
    for (std::size_t t : shapes.slots) empty = empty || contains(shapes.pieces[1 + t], dim, tag);
    std::string region = geo.region;
    for (std::size_t h = 0; h < geo.holes.size() && !empty; ++h) {
      for (std::size_t k = 0; k < shapes.hole_disks[h].size(); ++k) {
        if (!contains(shapes.pieces[1 + shapes.hole_disks[h][k]], dim, tag)) continue;
        empty = k == 0;
        if (!empty) region = geo.holes[h].materials[k - 1];
        break;
      }
    }
    if (empty) {
      c.discard.emplace_back(dim, tag);
      continue;
    }
    if (std::find(c.region_order.begin(), c.region_order.end(), region) == c.region_order.end())
      c.region_order.push_back(region);
    c.region_surfaces[region].push_back(tag);
  }
}

// Edge group names in a fixed order: outline, holes and rings, polylines.
std::vector<std::string> groupNames(const Geometry& geo) {
  std::vector<std::string> names{"outer"};
  if (geo.domain.disc)
    for (const Arc& a : geo.domain.arcs) names.push_back(a.name);
  else names.insert(names.end(), {"left", "right", "bottom", "top"});
  if (!geo.holes.empty()) names.push_back("hole");
  for (const Hole& h : geo.holes) {
    names.push_back(h.name);
    for (std::size_t k = 1; k < h.radii.size(); ++k) names.push_back(h.name + "_ring" + std::to_string(k));
  }
  for (const Polyline& p : geo.polylines)  // a fracture set's segments share one name
    if (std::find(names.begin(), names.end(), p.name) == names.end()) names.push_back(p.name);
  return names;
}

// Whether a point lies inside a hole (within its innermost radius) or one of its slots.
bool inHoleOrSlot(const Geometry& geo, const std::array<double, 3>& m, double tol) {
  for (const Hole& h : geo.holes) {
    if (std::hypot(m[0] - h.cx, m[1] - h.cy) < h.radii[0] - tol) return true;
    for (const Perforation& p : h.perforations)
      if (h.inSlot(p, m[0], m[1], tol)) return true;
  }
  return false;
}

// The curves bounding the kept (region) surfaces.
gmsh::vectorpair keptBoundary(const Classified& c) {
  gmsh::vectorpair kept, bounding;
  for (const auto& [region, surfaces] : c.region_surfaces)
    for (int s : surfaces) kept.emplace_back(2, s);
  gmsh::model::getBoundary(kept, bounding, false, false, false);
  return bounding;
}

// Polyline pieces by origin, kept where their midpoint lies in the solid and removed
// elsewhere; returns every polyline piece, kept or not.
std::vector<int> classifyPolylinePieces(const Geometry& geo, const Shapes& shapes, double tol, Classified& c) {
  c.polyline_curves.resize(geo.polylines.size());
  std::vector<int> line_pieces;
  for (std::size_t p = 0; p < geo.polylines.size(); ++p) {
    for (std::size_t t : shapes.line_tools[p]) {
      for (const auto& [dim, tag] : shapes.pieces[1 + t]) {
        if (dim != 1 || std::find(line_pieces.begin(), line_pieces.end(), tag) != line_pieces.end()) continue;
        line_pieces.push_back(tag);
        const auto m = midpoint(tag);
        if (!geo.domain.contains(m[0], m[1], tol) || inHoleOrSlot(geo, m, tol)) {
          c.discard.emplace_back(1, tag);
          continue;
        }
        c.polyline_curves[p].push_back(tag);
        c.groups.add(geo.polylines[p].name, tag);
      }
    }
  }
  return line_pieces;
}

// A curve whose midpoint `m` is on the outline: "outer", and its named arc of a disc or its
// side of a rectangle.
void addOutlineGroups(const Domain& d, int tag, const std::array<double, 3>& m, double tol, CurveGroups& groups) {
  if (d.disc) {
    if (std::abs(std::hypot(m[0] - d.cx, m[1] - d.cy) - d.r) < tol) {
      groups.add("outer", tag);
      const double angle = std::atan2(m[1] - d.cy, m[0] - d.cx);
      for (const Arc& a : d.arcs)
        if (a.holds(angle)) groups.add(a.name, tag);
    }
  } else {
    const bool left = std::abs(m[0] - d.x0) < tol, right = std::abs(m[0] - d.x1) < tol;
    const bool bottom = std::abs(m[1] - d.y0) < tol, top = std::abs(m[1] - d.y1) < tol;
    if (left || right || bottom || top) groups.add("outer", tag);
    if (left) groups.add("left", tag);
    if (right) groups.add("right", tag);
    if (bottom) groups.add("bottom", tag);
    if (top) groups.add("top", tag);
  }
}

// A curve whose midpoint `m` is on a hole's wall or slot (the hole's groups and curves) or
// on a ring's outer circle (the ring's group).
void addHoleGroups(const Geometry& geo, int tag, const std::array<double, 3>& m, double tol, Classified& c) {
  for (std::size_t h = 0; h < geo.holes.size(); ++h) {
    const Hole& hole = geo.holes[h];
    const double rho = std::hypot(m[0] - hole.cx, m[1] - hole.cy);
    for (const Perforation& p : hole.perforations)
      if (hole.onSlot(p, m[0], m[1], tol)) {
        c.groups.add("hole", tag);
        c.groups.add(hole.name, tag);
        c.hole_curves[h].push_back(tag);
      }
    for (std::size_t k = 0; k < hole.radii.size(); ++k) {
      if (std::abs(rho - hole.radii[k]) >= tol) continue;
      if (k == 0) {
        c.groups.add("hole", tag);
        c.groups.add(hole.name, tag);
        c.hole_curves[h].push_back(tag);
      } else {
        c.groups.add(hole.name + "_ring" + std::to_string(k), tag);
      }
    }
  }
}

// Polyline pieces by origin, every other curve by where its midpoint lies: on the outline, on
// a hole or a slot, or on a ring's outer circle. A curve that bounds no kept surface lies
// inside a hole or slot (the hole's wall across a slot, a slot's side within the hole) and is
// removed.
void classifyCurves(const Geometry& geo, const Shapes& shapes, Classified& c) {
  const double tol = 1e-9 * std::max(geo.domain.scale(), 1e-3);
  const gmsh::vectorpair bounding = keptBoundary(c);
  c.groups.names = groupNames(geo);
  const std::vector<int> line_pieces = classifyPolylinePieces(geo, shapes, tol, c);
  c.hole_curves.resize(geo.holes.size());
  gmsh::vectorpair curves;
  gmsh::model::getEntities(curves, 1);
  for (const auto& [dim, tag] : curves) {
    if (std::find(line_pieces.begin(), line_pieces.end(), tag) != line_pieces.end()) continue;
    if (!contains(bounding, 1, tag)) {
      c.discard.emplace_back(1, tag);
      continue;
    }
    const auto m = midpoint(tag);
    addOutlineGroups(geo.domain, tag, m, tol, c.groups);
    addHoleGroups(geo, tag, m, tol, c);
  }
}

void addPhysicalGroups(Classified& c) {
  for (const std::string& region : c.region_order) {
    if (!c.region_surfaces.count(region)) continue;
    const int tag = gmsh::model::addPhysicalGroup(2, c.region_surfaces[region]);
    gmsh::model::setPhysicalName(2, tag, region);
  }
  for (const std::string& name : c.groups.names) {
    if (!c.groups.curves.count(name)) continue;
    const int tag = gmsh::model::addPhysicalGroup(1, c.groups.curves[name]);
    gmsh::model::setPhysicalName(1, tag, name);
  }
}

// The background size: the smallest of the features' graded sizes, `mesh.size` elsewhere.
void setSizes(const Geometry& geo, const Classified& c) {
  std::vector<double> thresholds;
  double smallest = geo.mesh.size;
  for (std::size_t h = 0; h < geo.holes.size(); ++h) {
    smallest = std::min(smallest, geo.holes[h].size);
    if (int f = gradingField(c.hole_curves[h], geo.holes[h].size, geo.mesh); f > 0) thresholds.push_back(f);
  }
  for (std::size_t p = 0; p < geo.polylines.size(); ++p) {
    smallest = std::min(smallest, geo.polylines[p].size);
    if (int f = gradingField(c.polyline_curves[p], geo.polylines[p].size, geo.mesh); f > 0) thresholds.push_back(f);
  }
  if (!thresholds.empty()) {
    const int least = gmsh::model::mesh::field::add("Min");
    gmsh::model::mesh::field::setNumbers(least, "FieldsList", thresholds);
    gmsh::model::mesh::field::setAsBackgroundMesh(least);
  }
  gmsh::option::setNumber("Mesh.MeshSizeMax", geo.mesh.size);
  gmsh::option::setNumber("Mesh.MeshSizeMin", smallest);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
}

MeshData meshGeometry(const Geometry& geo, const std::string& source, const std::string& save_msh) {
  gmsh_detail::Session session;
  gmsh::model::add("crackle");
  const Shapes shapes = addShapes(geo);
  if (std::string errors = session.errors(); !errors.empty())
    throw InputError(source + ": the geometry could not be built: " + errors);
  Classified classified;
  classifySurfaces(geo, shapes, classified);
  classifyCurves(geo, shapes, classified);
  if (!classified.discard.empty()) {
    gmsh::model::occ::remove(classified.discard, false);
    gmsh::model::occ::synchronize();
  }
  addPhysicalGroups(classified);
  setSizes(geo, classified);
  gmsh::option::setNumber("Mesh.Algorithm", geo.mesh.algorithm);
  gmsh::option::setNumber("Mesh.RandomSeed", geo.mesh.seed);
  gmsh::option::setNumber("Mesh.ElementOrder", 1);
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::model::mesh::generate(2);
  if (std::string errors = session.errors(); !errors.empty()) throw InputError(source + ": meshing failed: " + errors);
  if (!save_msh.empty()) {
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::write(save_msh);
    if (std::string errors = session.errors(); !errors.empty())
      throw InputError(save_msh + ": cannot write the mesh: " + errors);
  }
  return gmsh_detail::extractMesh(source);
}

}  // namespace

MeshData buildMesh(const Params& geometry, const std::string& scene_dir) { return buildMesh(geometry, scene_dir, ""); }

MeshData buildMesh(const Params& geometry, const std::string& scene_dir, const std::string& save_msh) {
  const std::string& file = geometry.string("file");
  if (!file.empty()) {
    if (geometry.has("domain") || geometry.given("holes") || geometry.given("polylines"))
      throw InputError(geometry.place("file"),
                       "geometry: `file` replaces `domain`, `holes` and `polylines`; give one or "
                       "the other");
    std::filesystem::path path(file);
    if (path.is_relative() && !scene_dir.empty()) path = std::filesystem::path(scene_dir) / path;
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(path, ec);
    const std::string shown =
        "geometry.file '" + file + "'" + (path.string() == file ? "" : " (" + path.string() + ")");
    if (std::filesystem::is_directory(status))
      throw InputError(geometry.place("file"), shown + " is a folder, not a mesh file: name the .msh file in it");
    if (!std::filesystem::exists(status)) throw InputError(geometry.place("file"), shown + ": no such mesh file");
    MeshData mesh = readMsh(path.string());
    if (!save_msh.empty() && !std::filesystem::equivalent(path, save_msh, ec))
      std::filesystem::copy_file(path, save_msh, std::filesystem::copy_options::overwrite_existing);
    return mesh;
  }
  if (!geometry.has("domain"))
    throw InputError(geometry.where(), "geometry: give a `domain` (rectangle or disc) or a `file`");
  const Geometry geo = readGeometry(geometry);
  MeshData mesh = meshGeometry(geo, geometry.where().str() + ": geometry", save_msh);
  for (const Well& w : geo.wells)
    for (const Cluster& c : w.clusters)
      mesh.clusters.push_back({w.name, c.name, c.x, c.y, c.perforations, c.diameter, c.aperture});
  return mesh;
}

}  // namespace crackle
