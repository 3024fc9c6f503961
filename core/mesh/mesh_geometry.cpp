// The geometry block -> checked shapes: domain, holes with rings, polylines, mesh options.
#include "mesh_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <random>

namespace crackle::mesh_detail {

namespace {
constexpr double kMaxTriangles = 5e7;

using Point = std::array<double, 2>;

// The part of convex polygon `a` inside the convex quadrilateral `b` (both counter-clockwise;
// Sutherland-Hodgman).
std::vector<Point> clip(std::vector<Point> a, const std::array<Point, 4>& b) {
  for (int k = 0; k < 4 && !a.empty(); ++k) {
    const Point &p = b[k], &q = b[(k + 1) % 4];
    const auto left = [&](const Point& v) { return (q[0] - p[0]) * (v[1] - p[1]) - (q[1] - p[1]) * (v[0] - p[0]); };
    std::vector<Point> out;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const Point &u = a[i], &v = a[(i + 1) % a.size()];
      const double lu = left(u), lv = left(v);
      if (lu >= 0) out.push_back(u);
      if ((lu >= 0) != (lv >= 0)) {
        const double f = lu / (lu - lv);
        out.push_back({u[0] + f * (v[0] - u[0]), u[1] + f * (v[1] - u[1])});
      }
    }
    a = std::move(out);
  }
  return a;
}

// Triangles a feature adds to the background count by its finer size h. Gmsh's Threshold
// grows the size linearly from h to H over the near distance D; the offset of a closed curve
// of length L (or of both sides of an open one, L counted twice) at distance d has length
// L + 2 pi d, so the count 1 / (0.433 size^2) over the strip is
//   [L D / (h H) + 2 pi (D / (H - h))^2 (ln(H / h) + h / H - 1)] / 0.433,
// less the background's (L D + pi D^2) / (0.433 H^2); and a strip narrower than an element
// still holds a row of triangles of side h (2 per h of length).
double featureTriangles(double length, double h, const MeshOptions& m) {
  const double H = m.size;
  if (!(h < H)) return 0.0;  // coarser than the background: capped at H by Gmsh
  const double near = m.near_distance > 0 ? m.near_distance : 5.0 * (H - h);
  const double spread = near / (H - h);
  const double graded = length * near / (h * H) + kTwoPi * spread * spread * (std::log(H / h) + h / H - 1.0);
  const double background = (length * near + 0.5 * kTwoPi * near * near) / (H * H);
  return std::max((graded - background) / 0.433, 2.0 * length / h);
}

// Curve length of a hole's refined boundary (its wall and its slots' faces), one solid side each.
double refinedLength(const Hole& h) {
  double length = kTwoPi * h.radii[0];
  for (const Perforation& p : h.perforations) length += 2.0 * p.length + p.width;
  return length;
}

double polylineLength(const Polyline& p) {
  double length = 0;
  for (std::size_t i = 2; i + 1 < p.points.size(); i += 2)
    length += std::hypot(p.points[i] - p.points[i - 2], p.points[i + 1] - p.points[i - 1]);
  return length;
}

// Triangles of side H filling the domain (an equilateral triangle of side h has area 0.433 h^2).
double backgroundTriangles(const Domain& d, double H) {
  const double area = d.disc ? 0.5 * kTwoPi * d.r * d.r : (d.x1 - d.x0) * (d.y1 - d.y0);
  return area / (0.433 * H * H);
}

std::string count(double n) {
  char text[32];
  std::snprintf(text, sizeof text, n < 1e9 ? "%.0f" : "%.3g", n);
  return text;
}

std::string degrees(double radians) {
  char text[32];
  std::snprintf(text, sizeof text, "%g deg", radians * 360 / kTwoPi);
  return text;
}
}  // namespace

std::vector<double> triangleEstimates(const Geometry& geo) {
  std::vector<double> parts{backgroundTriangles(geo.domain, geo.mesh.size)};
  for (const Hole& h : geo.holes) parts.push_back(featureTriangles(refinedLength(h), h.size, geo.mesh));
  // A polyline has solid on both sides.
  for (const Polyline& p : geo.polylines) parts.push_back(featureTriangles(2.0 * polylineLength(p), p.size, geo.mesh));
  return parts;
}

namespace {

// Where each local size comes from, for the triangle-count check.
struct SizeSource {
  Place place;
  std::string key;
  double size;
};

// The geometry block read part by part; every error goes into `diags`, thrown at the end.
class GeometryReader {
 public:
  explicit GeometryReader(const Params& block) : g(block) {}
  Geometry read() {
    readDomain();
    readMesh();
    if (g.has("holes")) readHoles();
    if (g.has("polylines")) readPolylines();
    if (g.has("fracture_sets")) readFractureSets();
    if (g.has("wells")) readWells();
    checkTriangleCount();
    diags.throwIfAny();
    return geo;
  }

 private:
  // The domain: a rectangle, or a disc with named arcs of its rim.
  void readDomain() {
    const Params& dom = g.block("domain");
    rect = dom.has("rectangle");
    const bool disc = dom.has("disc");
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
    if (rect) names.insert(names.end(), {"left", "right", "bottom", "top"});
    if (!rect)
      for (std::size_t i = 0; i < geo.domain.arcs.size(); ++i)
        claimName(geo.domain.arcs[i].name, dom.block("disc").blocks("arcs")[i].where());
  }

  void readMesh() {
    const Params& m = g.block("mesh");
    geo.mesh.size = m.real("size") > 0 ? m.real("size") : geo.domain.extent() / 40.0;
    geo.mesh.near_distance = m.real("near_distance");
    const std::string& algorithm = m.string("algorithm");
    geo.mesh.algorithm = algorithm == "meshadapt" ? 1 : algorithm == "delaunay" ? 5 : 6;
    geo.mesh.seed = static_cast<int>(m.integer("seed"));
    sources = {{m.place("size"), "geometry.mesh.size", geo.mesh.size}};
  }

  // Holes with their casing rings and perforation slots.
  void readHoles() {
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
      const double tol = 1e-9 * std::max(geo.domain.scale(), 1e-3);
      if (h.has("perforations")) {
        for (const Params& pf : h.blocks("perforations")) {
          const Perforation p{pf.real("direction"), pf.real("length"), pf.real("width")};
          const std::string what =
              "geometry.holes: the perforation of hole '" + hole.name + "' at " + degrees(p.direction);
          if (p.width >= 2 * hole.radii[0]) {
            diags.error(pf.place("width"), what + " is wider than the hole's diameter");
            continue;
          }
          if (p.length <= hole.radii.back() - hole.radii[0])
            diags.error(pf.place("length"), what +
                                                " ends inside the rings: it must be longer "
                                                "than their thickness to reach the rock");
          const auto corners = hole.slotCorners(p);
          for (int k : {1, 2})
            if (!geo.domain.contains(corners[k][0], corners[k][1], -tol)) {
              diags.error(pf.place("length"), what +
                                                  " is longer than the domain: its end must "
                                                  "lie strictly inside the domain");
              break;
            }
          // Slots may meet inside the hole, which is empty anyway, but not in the solid.
          for (const Perforation& other : hole.perforations) {
            const auto both = clip({corners.begin(), corners.end()}, hole.slotCorners(other));
            if (std::any_of(both.begin(), both.end(), [&](const Point& v) {
                  return std::hypot(v[0] - hole.cx, v[1] - hole.cy) > hole.radii[0] - tol;
                }))
              diags.error(pf.where(), what + " overlaps the one at " + degrees(other.direction));
          }
          hole.perforations.push_back(p);
        }
      }
      claimName(hole.name, h.where());
      for (std::size_t k = 1; k < hole.radii.size(); ++k) claimName(hole.name + "_ring" + std::to_string(k), h.where());
      const double outer = hole.radii.back();
      const Domain& d = geo.domain;
      const bool inside =
          d.disc ? std::hypot(hole.cx - d.cx, hole.cy - d.cy) + outer < d.r
                 : hole.cx - outer > d.x0 && hole.cx + outer < d.x1 && hole.cy - outer > d.y0 && hole.cy + outer < d.y1;
      if (!inside)
        diags.error(h.where(),
                    "geometry.holes: hole '" + hole.name + "' (with its rings) must lie strictly inside the domain");
      for (const Hole& other : geo.holes) {
        if (std::hypot(hole.cx - other.cx, hole.cy - other.cy) <= outer + other.radii.back())
          diags.error(h.where(), "geometry.holes: hole '" + hole.name + "' overlaps hole '" + other.name + "'");
      }
      sizeSource(h, "hole '" + hole.name + "'", hole.size);
      geo.holes.push_back(std::move(hole));
    }
  }

  void readPolylines() {
    for (const Params& p : g.blocks("polylines")) {
      Polyline line{p.string("name"), p.realList("points"), p.has("size") ? p.real("size") : geo.mesh.size};
      claimName(line.name, p.where());
      const auto& pts = line.points;
      if (pts.size() < 4 || pts.size() % 2 != 0)
        diags.error(p.place("points"),
                    "geometry.polylines: polyline '" + line.name + "' needs x, y pairs of two points or more");
      for (std::size_t i = 2; i + 1 < pts.size(); i += 2)
        if (std::hypot(pts[i] - pts[i - 2], pts[i + 1] - pts[i - 1]) <= 1e-12 * geo.domain.extent())
          diags.error(p.place("points"), "geometry.polylines: polyline '" + line.name + "' repeats the point (" +
                                             std::to_string(pts[i]) + ", " + std::to_string(pts[i + 1]) + ")");
      sizeSource(p, "polyline '" + line.name + "'", line.size);
      geo.polylines.push_back(std::move(line));
    }
  }

  // Sets of parallel fractures: traces at `spacing`, segments of `length` and `gap`, seeded.
  void readFractureSets() {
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
      const std::size_t first = geo.polylines.size();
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
      if (geo.polylines.size() > first) {
        sizeSource(f, "fracture set '" + name + "'", size);
        owner.insert(owner.end(), geo.polylines.size() - first - 1, owner.back());
      }
    }
  }

  // Wells: each cluster's notch is a polyline named by the cluster, through its point on the
  // well at `direction` from the well's axis. Clusters off the well, sharing a place, or whose
  // notch leaves the solid are refused at their keys.
  void readWells() {
    const double tol = 1e-9 * std::max(geo.domain.scale(), 1e-3);
    for (const Params& w : g.blocks("wells")) {
      Well well{w.string("name"), {}};
      claimName(well.name, w.where());
      const auto& path = w.realList("path");
      const double dx = path[2] - path[0], dy = path[3] - path[1], len = std::hypot(dx, dy);
      if (!(len > tol)) {
        diags.error(w.place("path"), "geometry.wells: the path of well '" + well.name + "' has no length");
        continue;
      }
      const double size = w.has("size") ? w.real("size") : geo.mesh.size;
      const double axis = std::atan2(dy, dx), mx = 0.5 * (path[0] + path[2]), my = 0.5 * (path[1] + path[3]);
      std::vector<double> taken;  // `at` of the clusters read so far
      for (const Params& c : w.has("clusters") ? w.blocks("clusters") : std::vector<Params>{}) {
        const std::string name = c.string("name"),
                          what = "geometry.wells: cluster '" + name + "' of well '" + well.name + "'";
        claimName(name, c.where());
        const double at = c.real("at"), half = 0.5 * c.real("length"), angle = axis + c.real("direction");
        char text[256];
        if (std::abs(at) > 0.5 * len + tol) {
          std::snprintf(text, sizeof text,
                        " at %g m is off the well: its path is %g m long, so `at` lies within %g m of its middle", at,
                        len, 0.5 * len);
          diags.error(c.place("at"), what + text);
          continue;
        }
        for (std::size_t k = 0; k < taken.size(); ++k)
          if (std::abs(taken[k] - at) < size) {
            std::snprintf(text, sizeof text,
                          " is %g m from cluster '%s', closer than the element size along the notches (%g m): two "
                          "clusters need their own places",
                          std::abs(taken[k] - at), well.clusters[k].name.c_str(), size);
            diags.error(c.place("at"), what + text);
          }
        const double x = mx + at * dx / len, y = my + at * dy / len;
        const double ex = half * std::cos(angle), ey = half * std::sin(angle);
        if (!geo.domain.contains(x - ex, y - ey, -tol) || !geo.domain.contains(x + ex, y + ey, -tol))
          diags.error(c.place("length"), what + ": the notch leaves the domain; its ends must lie strictly inside");
        taken.push_back(at);
        well.clusters.push_back({name, x, y, c.integer("perforations"), c.real("diameter"), c.real("aperture")});
        geo.polylines.push_back(Polyline{name, {x - ex, y - ey, x + ex, y + ey}, size});
        // The well's size key is one source of triangles, whatever the clusters it sizes.
        if (well.clusters.size() == 1) sizeSource(w, "well '" + well.name + "'", size);
        else owner.push_back(owner.back());
      }
      geo.wells.push_back(std::move(well));
    }
  }

  // Refuse what would exhaust memory rather than let Gmsh try: every local size counts, not
  // only mesh.size. The error names the size key that adds the most triangles.
  void checkTriangleCount() {
    const std::vector<double> parts = triangleEstimates(geo);
    std::vector<double> by_source(sources.size(), 0.0);
    for (std::size_t k = 0; k < parts.size(); ++k) by_source[k == 0 ? 0 : owner[k - 1]] += parts[k];
    const double total = std::accumulate(parts.begin(), parts.end(), 0.0);
    if (total > kMaxTriangles) {
      const SizeSource& worst =
          sources[static_cast<std::size_t>(std::max_element(by_source.begin(), by_source.end()) - by_source.begin())];
      char text[160];
      std::snprintf(text, sizeof text, ": %g m would make about %s triangles (at most %s)", worst.size,
                    count(total).c_str(), count(kMaxTriangles).c_str());
      std::string message = worst.key + text;
      if (&worst != &sources[0]) {
        std::snprintf(text, sizeof text, " with mesh.size %g m", geo.mesh.size);
        message += text;
      }
      diags.error(worst.place, message);
    }
  }

  // A size key of an entry: the mesh's own (0) unless the entry gives `size`; `owner` maps each
  // hole and polyline to its source.
  void sizeSource(const Params& p, const std::string& what, double size) {
    if (p.has("size")) sources.push_back({p.place("size"), p.dottedPath() + ".size (" + what + ")", size});
    owner.push_back(p.has("size") ? sources.size() - 1 : 0);
  }
  void claimName(const std::string& name, const Place& place) {
    if (std::find(names.begin(), names.end(), name) != names.end())
      diags.error(place, "geometry: the edge group name '" + name + "' is used twice");
    names.push_back(name);
  }

  const Params& g;
  Diagnostics diags;
  Geometry geo;
  bool rect = true;
  std::vector<SizeSource> sources;
  std::vector<std::size_t> owner;
  std::vector<std::string> names{"outer", "hole"};  // the edge groups the geometry makes
};

}  // namespace

Geometry readGeometry(const Params& g) { return GeometryReader(g).read(); }

}  // namespace crackle::mesh_detail
