// The geometry block -> checked shapes: domain, holes with rings, polylines, mesh options.
#include "mesh_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

namespace crackle::mesh_detail {

namespace {
constexpr double kMaxTriangles = 5e7;
}  // namespace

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
  if (g.has("fracture_sets")) {
    const Domain& d = geo.domain;
    const double bx0 = d.disc ? d.cx - d.r : d.x0, bx1 = d.disc ? d.cx + d.r : d.x1;
    const double by0 = d.disc ? d.cy - d.r : d.y0, by1 = d.disc ? d.cy + d.r : d.y1;
    const double cx = 0.5 * (bx0 + bx1), cy = 0.5 * (by0 + by1);
    const double half = 0.5 * std::hypot(bx1 - bx0, by1 - by0);  // covers the box at any angle
    for (const Params& f : g.blocks("fracture_sets")) {
      const std::string name = f.string("name");
      claimName(name, f.where());
      const double theta = f.real("orientation"), spacing = f.real("spacing"), length = f.real("length");
      const double gap = f.has("gap") ? f.real("gap") : length;
      const double size = f.has("size") ? f.real("size") : geo.mesh.size;
      const double dx = std::cos(theta), dy = std::sin(theta), nx = -dy, ny = dx;
      const double traces = 2 * half / spacing, per_trace = 2 * half / (length + gap) + 1;
      if (traces * per_trace > 20000) {
        diags.error(f.where(), "geometry.fracture_sets: set '" + name + "' would make about " +
                                   std::to_string(static_cast<long>(traces * per_trace)) +
                                   " segments (at most 20000): increase spacing or length");
        continue;
      }
      std::mt19937_64 rng(static_cast<std::uint64_t>(f.integer("seed")));
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      for (double s = -half + spacing * unit(rng); s < half; s += spacing)
        for (double t = -half - (length + gap) * unit(rng); t < half; t += length + gap) {
          const double ax = cx + s * nx + t * dx, ay = cy + s * ny + t * dy;
          const double bx = ax + length * dx, by = ay + length * dy;
          // Segments wholly outside the solid's box are left out; the rest is clipped in meshing.
          if (std::max(ax, bx) < bx0 || std::min(ax, bx) > bx1 || std::max(ay, by) < by0 || std::min(ay, by) > by1)
            continue;
          geo.polylines.push_back(Polyline{name, {ax, ay, bx, by}, size});
        }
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

}  // namespace crackle::mesh_detail
