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

namespace crackle {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kMaxTriangles = 5e7;

// A named part of a disc's rim: angles in radians, 0 <= from < 2 pi, from < to <= from + 2 pi.
struct Arc {
  std::string name;
  double from = 0, to = 0;
  bool holds(double angle) const {
    return std::fmod(angle - from + 2 * kTwoPi, kTwoPi) < to - from;
  }
};

struct Domain {
  bool disc = false;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // rectangle
  double cx = 0, cy = 0, r = 0;           // disc
  std::vector<Arc> arcs;                  // disc
  double extent() const { return disc ? 2 * r : std::min(x1 - x0, y1 - y0); }
  double scale() const { return disc ? std::hypot(cx, cy) + r : std::max({std::abs(x0), std::abs(x1), std::abs(y0), std::abs(y1)}); }
  bool contains(double x, double y, double tol) const {
    if (disc) return std::hypot(x - cx, y - cy) <= r + tol;
    return x >= x0 - tol && x <= x1 + tol && y >= y0 - tol && y <= y1 + tol;
  }
};

struct Hole {
  std::string name;
  double cx = 0, cy = 0;
  std::vector<double> radii;            // hole, then the outer radius of each ring
  std::vector<std::string> materials;   // one per ring
  double size = 0;
};

struct Polyline {
  std::string name;
  std::vector<double> points;
  double size = 0;
};

struct MeshOptions {
  double size = 0, near_distance = 0;
  int algorithm = 6;
  int seed = 1;
};

struct Geometry {
  Domain domain;
  std::string region;
  std::vector<Hole> holes;
  std::vector<Polyline> polylines;
  MeshOptions mesh;
};

Geometry readGeometry(const Params& g) {
  Diagnostics diags;
  Geometry geo;
  const Params& dom = g.block("domain");
  const bool rect = dom.has("rectangle"), disc = dom.has("disc");
  if (rect == disc) {
    throw InputError(dom.where(), "geometry.domain: give exactly one of `rectangle` or `disc`");
  }
  if (rect) {
    const Params& r = dom.block("rectangle");
    const auto &lo = r.realList("min"), &hi = r.realList("max");
    geo.domain = Domain{false, lo[0], lo[1], hi[0], hi[1], 0, 0, 0, {}};
    if (!(hi[0] > lo[0] && hi[1] > lo[1]))
      diags.error(r.where(), "geometry.domain.rectangle: `max` must exceed `min` in x and y");
  } else {
    const Params& d = dom.block("disc");
    const auto& c = d.realList("center");
    geo.domain = Domain{true, 0, 0, 0, 0, c[0], c[1], d.real("radius"), {}};
    if (d.has("arcs")) {
      for (const Params& a : d.blocks("arcs")) {
        const double from = std::fmod(std::fmod(a.real("from"), kTwoPi) + kTwoPi, kTwoPi);
        double span = std::fmod(std::fmod(a.real("to") - a.real("from"), kTwoPi) + kTwoPi, kTwoPi);
        if (span < 1e-9) span = kTwoPi;  // from == to: the whole rim
        geo.domain.arcs.push_back({a.string("name"), from, from + span});
      }
    }
  }
  geo.region = g.string("region");

  const Params& m = g.block("mesh");
  geo.mesh.size = m.real("size") > 0 ? m.real("size") : geo.domain.extent() / 40.0;
  geo.mesh.near_distance = m.real("near_distance");
  const std::string& algorithm = m.string("algorithm");
  geo.mesh.algorithm = algorithm == "meshadapt" ? 1 : algorithm == "delaunay" ? 5 : 6;
  geo.mesh.seed = static_cast<int>(m.integer("seed"));

  std::vector<std::string> names{"outer", "hole"};
  if (rect) names.insert(names.end(), {"left", "right", "bottom", "top"});
  auto claimName = [&](const std::string& name, const Place& place) {
    if (std::find(names.begin(), names.end(), name) != names.end())
      diags.error(place, "geometry: the edge group name '" + name + "' is used twice");
    names.push_back(name);
  };
  if (disc)
    for (std::size_t i = 0; i < geo.domain.arcs.size(); ++i)
      claimName(geo.domain.arcs[i].name, dom.block("disc").blocks("arcs")[i].where());

  if (g.has("holes")) {
    const auto& holes = g.blocks("holes");
    for (std::size_t i = 0; i < holes.size(); ++i) {
      const Params& h = holes[i];
      Hole hole;
      hole.name = h.string("name").empty() ? "hole" + std::to_string(i + 1) : h.string("name");
      hole.cx = h.realList("center")[0];
      hole.cy = h.realList("center")[1];
      hole.radii.push_back(h.real("radius"));
      hole.size = h.has("size") ? h.real("size") : geo.mesh.size;
      if (h.has("rings")) {
        for (const Params& ring : h.blocks("rings")) {
          hole.radii.push_back(hole.radii.back() + ring.real("thickness"));
          hole.materials.push_back(ring.string("material"));
        }
      }
      claimName(hole.name, h.where());
      for (std::size_t k = 1; k < hole.radii.size(); ++k)
        claimName(hole.name + "_ring" + std::to_string(k), h.where());
      const double outer = hole.radii.back();
      const Domain& d = geo.domain;
      const bool inside = d.disc ? std::hypot(hole.cx - d.cx, hole.cy - d.cy) + outer < d.r
                                 : hole.cx - outer > d.x0 && hole.cx + outer < d.x1 &&
                                       hole.cy - outer > d.y0 && hole.cy + outer < d.y1;
      if (!inside)
        diags.error(h.where(), "geometry.holes: hole '" + hole.name +
                                   "' (with its rings) must lie strictly inside the domain");
      for (const Hole& other : geo.holes) {
        if (std::hypot(hole.cx - other.cx, hole.cy - other.cy) <= outer + other.radii.back())
          diags.error(h.where(), "geometry.holes: hole '" + hole.name + "' overlaps hole '" +
                                     other.name + "'");
      }
      geo.holes.push_back(std::move(hole));
    }
  }
  if (g.has("polylines")) {
    for (const Params& p : g.blocks("polylines")) {
      Polyline line{p.string("name"), p.realList("points"),
                    p.has("size") ? p.real("size") : geo.mesh.size};
      claimName(line.name, p.where());
      const auto& pts = line.points;
      if (pts.size() < 4 || pts.size() % 2 != 0)
        diags.error(p.place("points"), "geometry.polylines: polyline '" + line.name +
                                           "' needs x, y pairs of two points or more");
      for (std::size_t i = 2; i + 1 < pts.size(); i += 2)
        if (std::hypot(pts[i] - pts[i - 2], pts[i + 1] - pts[i - 1]) <= 1e-12 * geo.domain.extent())
          diags.error(p.place("points"), "geometry.polylines: polyline '" + line.name +
                                             "' repeats the point (" + std::to_string(pts[i]) + ", " +
                                             std::to_string(pts[i + 1]) + ")");
      geo.polylines.push_back(std::move(line));
    }
  }
  // Refuse what would exhaust memory rather than let Gmsh try (an equilateral triangle of
  // side h has area 0.433 h^2).
  const Domain& d = geo.domain;
  const double area = d.disc ? 3.14159 * d.r * d.r : (d.x1 - d.x0) * (d.y1 - d.y0);
  const double estimate = area / (0.433 * geo.mesh.size * geo.mesh.size);
  if (estimate > kMaxTriangles)
    diags.error(m.place("size"), "geometry.mesh.size: " + std::to_string(geo.mesh.size) +
                                     " m would make about " + std::to_string(static_cast<long>(estimate)) +
                                     " triangles (at most " + std::to_string(static_cast<long>(kMaxTriangles)) +
                                     ")");
  diags.throwIfAny();
  return geo;
}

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
  const double near = options.near_distance > 0 ? options.near_distance
                                                : 5.0 * std::abs(options.size - size);
  if (curves.empty() || near <= 0) return -1;
  double longest = 0;
  for (int c : curves) longest = std::max(longest, curveLength(c));
  const int distance = gmsh::model::mesh::field::add("Distance");
  gmsh::model::mesh::field::setNumbers(distance, "CurvesList",
                                       std::vector<double>(curves.begin(), curves.end()));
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
  breaks.erase(std::unique(breaks.begin(), breaks.end(),
                           [](double a, double b) { return b - a < 1e-9; }),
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

MeshData meshGeometry(const Geometry& geo, const std::string& source, const std::string& save_msh) {
  gmsh_detail::Session session;
  namespace occ = gmsh::model::occ;
  gmsh::model::add("crackle");
  const Domain& d = geo.domain;
  const int domain = !d.disc ? occ::addRectangle(d.x0, d.y0, 0, d.x1 - d.x0, d.y1 - d.y0)
                   : d.arcs.empty() ? occ::addDisk(d.cx, d.cy, 0, d.r, d.r)
                                    : discWithArcs(d);
  gmsh::vectorpair tools;
  std::vector<std::vector<std::size_t>> hole_disks(geo.holes.size());  // index into tools
  for (std::size_t h = 0; h < geo.holes.size(); ++h) {
    for (double radius : geo.holes[h].radii) {
      hole_disks[h].push_back(tools.size());
      tools.emplace_back(2, occ::addDisk(geo.holes[h].cx, geo.holes[h].cy, 0, radius, radius));
    }
  }
  std::vector<std::vector<std::size_t>> line_tools(geo.polylines.size());
  for (std::size_t p = 0; p < geo.polylines.size(); ++p) {
    const auto& pts = geo.polylines[p].points;
    int previous = occ::addPoint(pts[0], pts[1], 0);
    for (std::size_t i = 2; i + 1 < pts.size(); i += 2) {
      const int next = occ::addPoint(pts[i], pts[i + 1], 0);
      line_tools[p].push_back(tools.size());
      tools.emplace_back(1, occ::addLine(previous, next));
      previous = next;
    }
  }
  gmsh::vectorpair out;
  std::vector<gmsh::vectorpair> pieces{{{2, domain}}};  // per input: domain, then tools
  if (!tools.empty()) occ::fragment({{2, domain}}, tools, out, pieces);
  occ::synchronize();
  if (std::string errors = session.errors(); !errors.empty())
    throw InputError(source + ": the geometry could not be built: " + errors);

  // Regions: a piece of the domain belongs to the innermost disk of a hole that holds it.
  std::map<std::string, std::vector<int>> region_surfaces;
  std::vector<std::string> region_order{geo.region};
  gmsh::vectorpair discard;
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  for (const auto& [dim, tag] : surfaces) {
    if (!contains(pieces[0], dim, tag)) {
      discard.emplace_back(dim, tag);
      continue;
    }
    std::string region = geo.region;
    bool empty = false;
    for (std::size_t h = 0; h < geo.holes.size(); ++h) {
      for (std::size_t k = 0; k < hole_disks[h].size(); ++k) {
        if (!contains(pieces[1 + hole_disks[h][k]], dim, tag)) continue;
        empty = k == 0;
        if (!empty) region = geo.holes[h].materials[k - 1];
        break;
      }
    }
    if (empty) {
      discard.emplace_back(dim, tag);
      continue;
    }
    if (std::find(region_order.begin(), region_order.end(), region) == region_order.end())
      region_order.push_back(region);
    region_surfaces[region].push_back(tag);
  }

  // Edge groups: polyline pieces by origin, the rest by where their midpoint lies.
  const double tol = 1e-9 * std::max(d.scale(), 1e-3);
  auto inHole = [&](const std::array<double, 3>& m) {
    for (const Hole& h : geo.holes)
      if (std::hypot(m[0] - h.cx, m[1] - h.cy) < h.radii[0] - tol) return true;
    return false;
  };
  CurveGroups groups;
  std::vector<std::vector<int>> polyline_curves(geo.polylines.size());
  std::vector<int> line_pieces;
  for (std::size_t p = 0; p < geo.polylines.size(); ++p) {
    for (std::size_t t : line_tools[p]) {
      for (const auto& [dim, tag] : pieces[1 + t]) {
        if (dim != 1 || std::find(line_pieces.begin(), line_pieces.end(), tag) != line_pieces.end())
          continue;
        line_pieces.push_back(tag);
        const auto m = midpoint(tag);
        if (!d.contains(m[0], m[1], tol) || inHole(m)) {
          discard.emplace_back(1, tag);
          continue;
        }
        polyline_curves[p].push_back(tag);
      }
    }
  }
  std::vector<std::vector<int>> hole_curves(geo.holes.size());
  gmsh::vectorpair curves;
  gmsh::model::getEntities(curves, 1);
  if (d.disc) {
    groups.names = {"outer"};
    for (const Arc& a : d.arcs) groups.names.push_back(a.name);
  }
  else groups.names = {"outer", "left", "right", "bottom", "top"};
  for (const Hole& h : geo.holes) {
    if (std::find(groups.names.begin(), groups.names.end(), "hole") == groups.names.end())
      groups.names.push_back("hole");
    groups.names.push_back(h.name);
    for (std::size_t k = 1; k < h.radii.size(); ++k)
      groups.names.push_back(h.name + "_ring" + std::to_string(k));
  }
  for (const Polyline& p : geo.polylines) groups.names.push_back(p.name);
  for (const auto& [dim, tag] : curves) {
    if (std::find(line_pieces.begin(), line_pieces.end(), tag) != line_pieces.end()) continue;
    const auto m = midpoint(tag);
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
    for (std::size_t h = 0; h < geo.holes.size(); ++h) {
      const Hole& hole = geo.holes[h];
      const double rho = std::hypot(m[0] - hole.cx, m[1] - hole.cy);
      for (std::size_t k = 0; k < hole.radii.size(); ++k) {
        if (std::abs(rho - hole.radii[k]) >= tol) continue;
        if (k == 0) {
          groups.add("hole", tag);
          groups.add(hole.name, tag);
          hole_curves[h].push_back(tag);
        } else {
          groups.add(hole.name + "_ring" + std::to_string(k), tag);
        }
      }
    }
  }
  for (std::size_t p = 0; p < geo.polylines.size(); ++p)
    for (int c : polyline_curves[p]) groups.add(geo.polylines[p].name, c);

  if (!discard.empty()) {
    occ::remove(discard, false);
    occ::synchronize();
  }
  for (const std::string& region : region_order) {
    if (!region_surfaces.count(region)) continue;
    const int tag = gmsh::model::addPhysicalGroup(2, region_surfaces[region]);
    gmsh::model::setPhysicalName(2, tag, region);
  }
  for (const std::string& name : groups.names) {
    if (!groups.curves.count(name)) continue;
    const int tag = gmsh::model::addPhysicalGroup(1, groups.curves[name]);
    gmsh::model::setPhysicalName(1, tag, name);
  }

  std::vector<double> thresholds;
  double smallest = geo.mesh.size;
  for (std::size_t h = 0; h < geo.holes.size(); ++h) {
    smallest = std::min(smallest, geo.holes[h].size);
    if (int f = gradingField(hole_curves[h], geo.holes[h].size, geo.mesh); f > 0)
      thresholds.push_back(f);
  }
  for (std::size_t p = 0; p < geo.polylines.size(); ++p) {
    smallest = std::min(smallest, geo.polylines[p].size);
    if (int f = gradingField(polyline_curves[p], geo.polylines[p].size, geo.mesh); f > 0)
      thresholds.push_back(f);
  }
  if (!thresholds.empty()) {
    const int least = gmsh::model::mesh::field::add("Min");
    gmsh::model::mesh::field::setNumbers(least, "FieldsList", thresholds);
    gmsh::model::mesh::field::setAsBackgroundMesh(least);
  }
  gmsh::option::setNumber("Mesh.MeshSizeMax", geo.mesh.size);
  gmsh::option::setNumber("Mesh.MeshSizeMin", std::min(smallest, geo.mesh.size));
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.Algorithm", geo.mesh.algorithm);
  gmsh::option::setNumber("Mesh.RandomSeed", geo.mesh.seed);
  gmsh::option::setNumber("Mesh.ElementOrder", 1);
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::model::mesh::generate(2);
  if (std::string errors = session.errors(); !errors.empty())
    throw InputError(source + ": meshing failed: " + errors);
  if (!save_msh.empty()) {
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::write(save_msh);
    if (std::string errors = session.errors(); !errors.empty())
      throw InputError(save_msh + ": cannot write the mesh: " + errors);
  }
  return gmsh_detail::extractMesh(source);
}

}  // namespace

MeshData buildMesh(const Params& geometry, const std::string& scene_dir) {
  return buildMesh(geometry, scene_dir, "");
}

MeshData buildMesh(const Params& geometry, const std::string& scene_dir, const std::string& save_msh) {
  const std::string& file = geometry.string("file");
  if (!file.empty()) {
    if (geometry.has("domain") || geometry.given("holes") || geometry.given("polylines"))
      throw InputError(geometry.place("file"),
                       "geometry: `file` replaces `domain`, `holes` and `polylines`; give one or "
                       "the other");
    std::filesystem::path path(file);
    if (path.is_relative() && !scene_dir.empty()) path = std::filesystem::path(scene_dir) / path;
    MeshData mesh = readMsh(path.string());
    if (!save_msh.empty()) std::filesystem::copy_file(path, save_msh, std::filesystem::copy_options::overwrite_existing);
    return mesh;
  }
  if (!geometry.has("domain"))
    throw InputError(geometry.where(), "geometry: give a `domain` (rectangle or disc) or a `file`");
  const Geometry geo = readGeometry(geometry);
  return meshGeometry(geo, geometry.where().str() + ": geometry", save_msh);
}

}  // namespace crackle
