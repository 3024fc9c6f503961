// buildMesh: areas, boundary groups, orientation, sizes, rings and conforming polylines.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "mesh_test_util.hpp"

using namespace crackle;
using namespace crackle::test;

namespace {
constexpr double kPi = std::numbers::pi;

bool hasGroup(const MeshData& m, const std::string& name) {
  return std::find(m.edge_group_names.begin(), m.edge_group_names.end(), name) != m.edge_group_names.end();
}

// Every vertex used, every triangle counter-clockwise with positive area.
void checkWellFormed(const MeshData& m) {
  REQUIRE(m.x.size() == m.y.size());
  REQUIRE(m.triangle_region.size() == m.triangles.size());
  std::vector<char> used(m.x.size(), 0);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    for (Index v : m.triangles[t]) {
      REQUIRE(v >= 0);
      REQUIRE(static_cast<std::size_t>(v) < m.x.size());
      used[v] = 1;
    }
    CHECK(triangleArea(m, t) > 0);
  }
  CHECK(std::count(used.begin(), used.end(), 0) == 0);
}

// The triangulation's boundary edges (on one triangle only), as sorted pairs.
std::set<std::pair<Index, Index>> boundaryEdges(const MeshData& m) {
  std::set<std::pair<Index, Index>> out;
  for (const auto& [edge, tris] : edgeTriangles(m))
    if (tris.size() == 1) out.insert(edge);
  return out;
}

std::set<std::pair<Index, Index>> edgeSet(const MeshData& m, const std::vector<std::string>& groups) {
  std::set<std::pair<Index, Index>> out;
  for (const auto& g : groups)
    for (const auto& e : groupEdges(m, g)) out.insert({std::min(e[0], e[1]), std::max(e[0], e[1])});
  return out;
}

double distanceToSegment(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay;
  const double s = std::clamp(((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(px - ax - s * dx, py - ay - s * dy);
}

void fails(const std::string& yaml, const std::string& words) {
  try {
    buildMesh(geometryParams(yaml), "");
    FAIL("no error for " << yaml);
  } catch (const InputError& e) {
    CHECK_MESSAGE(std::string(e.what()).find(words) != std::string::npos, std::string(e.what()));
  }
}

// Area enclosed by a group of boundary edges, each taken in the direction of its triangle
// (counter-clockwise around the solid), so the result does not depend on how Gmsh oriented
// the curves: positive around the solid, negative around a hole.
double signedAreaAround(const MeshData& m, const std::string& group) {
  const auto shared = edgeTriangles(m);
  double twice = 0;
  for (const auto& e : groupEdges(m, group)) {
    const auto& tris = shared.at({std::min(e[0], e[1]), std::max(e[0], e[1])});
    REQUIRE(tris.size() == 1);
    const auto& t = m.triangles[tris[0]];
    const int k = static_cast<int>(std::find(t.begin(), t.end(), e[0]) - t.begin());
    const bool along = t[(k + 1) % 3] == e[1];
    const Index a = along ? e[0] : e[1], b = along ? e[1] : e[0];
    twice += m.x[a] * m.y[b] - m.x[b] * m.y[a];
  }
  return 0.5 * twice;
}

const char* kPlateWithHole = R"({
  domain: {rectangle: {min: [-0.5, -0.5], max: [0.5 m, 500 mm]}},
  holes: [{name: borehole, center: [0.1, 0], radius: 0.1, size: 10 mm}],
  mesh: {size: 0.05, near_distance: 0.2}})";
}  // namespace

TEST_CASE("a rectangle with a hole: area, boundary groups, orientation and sizes") {
  const MeshData m = buildMesh(geometryParams(kPlateWithHole), "");
  checkWellFormed(m);
  CHECK(m.region_names == std::vector<std::string>{"rock"});
  for (const char* g : {"outer", "left", "right", "bottom", "top", "hole", "borehole"})
    CHECK_MESSAGE(hasGroup(m, g), g);

  // The hole is a polygon with its vertices on the circle; the mesh fills the rest exactly.
  for (const auto& e : groupEdges(m, "hole"))
    for (Index v : e) CHECK(std::abs(std::hypot(m.x[v] - 0.1, m.y[v]) - 0.1) < 1e-9);
  const double hole_area = enclosedArea(m, "hole");
  CHECK(std::abs(totalArea(m) - (1.0 - hole_area)) < 1e-12);
  CHECK(hole_area < kPi * 0.01);
  CHECK(hole_area > 0.99 * kPi * 0.01);

  // Boundary groups: the outer ones and the hole make up the whole boundary, with the
  // rectangle's exact perimeter.
  CHECK(boundaryEdges(m) == edgeSet(m, {"outer", "hole"}));
  CHECK(edgeSet(m, {"outer"}) == edgeSet(m, {"left", "right", "bottom", "top"}));
  CHECK(groupLength(m, "outer") == doctest::Approx(4.0).epsilon(1e-12));
  for (const char* side : {"left", "right", "bottom", "top"})
    CHECK(groupLength(m, side) == doctest::Approx(1.0).epsilon(1e-12));
  for (const auto& e : groupEdges(m, "left"))
    CHECK((std::abs(m.x[e[0]] + 0.5) < 1e-12 && std::abs(m.x[e[1]] + 0.5) < 1e-12));
  CHECK(groupLength(m, "borehole") == doctest::Approx(groupLength(m, "hole")).epsilon(1e-15));
  CHECK(groupLength(m, "hole") < 2 * kPi * 0.1);
  CHECK(groupLength(m, "hole") > 0.995 * 2 * kPi * 0.1);

  // Sizes: the hole's size on it, the far size away from it (within a factor 1.5).
  const double on_hole = groupLength(m, "hole") / static_cast<double>(groupEdges(m, "hole").size());
  CHECK(on_hole == doctest::Approx(0.01).epsilon(0.5));
  const double on_sides = groupLength(m, "left") / static_cast<double>(groupEdges(m, "left").size());
  CHECK(on_sides == doctest::Approx(0.05).epsilon(0.5));
  const double far = meanEdgeLength(m, [](double x, double y) { return std::hypot(x - 0.1, y) > 0.35; });
  CHECK(far == doctest::Approx(0.05).epsilon(0.5));
  const double near = meanEdgeLength(m, [](double x, double y) { return std::hypot(x - 0.1, y) < 0.115; });
  CHECK(near == doctest::Approx(0.01).epsilon(0.5));
  CHECK(far / near > 3.0);
  // Frontal-Delaunay gives well-shaped triangles: the explicit step scales with the smallest
  // altitude, so a sliver would cost the whole run.
  double min_angle = kPi;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const Index a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      const double ux = m.x[b] - m.x[a], uy = m.y[b] - m.y[a], vx = m.x[c] - m.x[a], vy = m.y[c] - m.y[a];
      min_angle = std::min(min_angle, std::atan2(ux * vy - uy * vx, ux * vx + uy * vy));
    }
  MESSAGE("smallest angle ", min_angle * 180 / kPi, " deg");
  CHECK(min_angle > 25 * kPi / 180);

  SUBCASE("the same scene gives the same mesh") {
    const MeshData again = buildMesh(geometryParams(kPlateWithHole), "");
    CHECK(again.x == m.x);
    CHECK(again.y == m.y);
    CHECK(again.triangles == m.triangles);
    CHECK(again.edges == m.edges);
  }
}

TEST_CASE("rings around a hole are annular regions with their own materials") {
  const MeshData m = buildMesh(geometryParams(R"({
    domain: {rectangle: {min: [-0.4, -0.4], max: [0.4, 0.4]}},
    region: granite,
    holes: [{name: well, center: [0, 0], radius: 0.1, size: 4 mm,
             rings: [{material: steel, thickness: 10 mm}, {material: cement, thickness: 20 mm}]}],
    mesh: {size: 0.04}})"),
                               "");
  checkWellFormed(m);
  CHECK(m.region_names == std::vector<std::string>{"granite", "steel", "cement"});
  for (const char* g : {"hole", "well", "well_ring1", "well_ring2"}) CHECK_MESSAGE(hasGroup(m, g), g);

  const auto onCircle = [&](const std::string& group, double r) {
    for (const auto& e : groupEdges(m, group))
      for (Index v : e) CHECK(std::abs(std::hypot(m.x[v], m.y[v]) - r) < 1e-9);
  };
  onCircle("hole", 0.1);
  onCircle("well_ring1", 0.11);
  onCircle("well_ring2", 0.13);
  // Region areas are the polygonal annuli between the circles' inscribed polygons.
  CHECK(regionArea(m, "steel") ==
        doctest::Approx(enclosedArea(m, "well_ring1") - enclosedArea(m, "hole")).epsilon(1e-12));
  CHECK(regionArea(m, "cement") ==
        doctest::Approx(enclosedArea(m, "well_ring2") - enclosedArea(m, "well_ring1")).epsilon(1e-12));
  CHECK(regionArea(m, "steel") == doctest::Approx(kPi * (0.11 * 0.11 - 0.01)).epsilon(0.01));
  CHECK(regionArea(m, "cement") == doctest::Approx(kPi * (0.13 * 0.13 - 0.11 * 0.11)).epsilon(0.01));
  CHECK(totalArea(m) == doctest::Approx(0.64 - enclosedArea(m, "hole")).epsilon(1e-12));

  // An interface edge lies between a triangle of each ring.
  const auto shared = edgeTriangles(m);
  const auto steel = Index{1}, cement = Index{2};
  for (const auto& e : groupEdges(m, "well_ring1")) {
    const auto& tris = shared.at({std::min(e[0], e[1]), std::max(e[0], e[1])});
    REQUIRE(tris.size() == 2);
    std::set<Index> regions{m.triangle_region[tris[0]], m.triangle_region[tris[1]]};
    CHECK(regions == std::set<Index>{steel, cement});
  }
  CHECK(boundaryEdges(m) == edgeSet(m, {"outer", "hole"}));
}

TEST_CASE("a disc domain: one outer group, the inscribed polygon's area") {
  const MeshData m =
      buildMesh(geometryParams("{domain: {disc: {center: [1, 2], radius: 25 mm}}, mesh: {size: 2 mm}}"), "");
  checkWellFormed(m);
  CHECK(m.edge_group_names == std::vector<std::string>{"outer"});
  CHECK(boundaryEdges(m) == edgeSet(m, {"outer"}));
  CHECK(totalArea(m) == doctest::Approx(enclosedArea(m, "outer")).epsilon(1e-12));
  CHECK(totalArea(m) == doctest::Approx(kPi * 0.025 * 0.025).epsilon(0.005));
  const double on_outer = groupLength(m, "outer") / static_cast<double>(groupEdges(m, "outer").size());
  CHECK(on_outer == doctest::Approx(0.002).epsilon(0.5));
}

TEST_CASE("a disc with named arcs of its rim (loading platens)") {
  const MeshData m = buildMesh(geometryParams(R"({
    domain: {disc: {radius: 25 mm, arcs: [{name: top, from: 84 deg, to: 96 deg},
                                         {name: bottom, from: 264 deg, to: 276 deg},
                                         {name: east, from: -10 deg, to: 10 deg}]}},
    mesh: {size: 2 mm}})"),
                               "");
  checkWellFormed(m);
  CHECK(m.edge_group_names == std::vector<std::string>{"outer", "top", "bottom", "east"});
  CHECK(boundaryEdges(m) == edgeSet(m, {"outer"}));
  const double deg = kPi / 180;
  const auto spans = [&](const std::string& group, double from, double to) {
    INFO(group);
    bool start = false, end = false;
    for (const auto& e : groupEdges(m, group))
      for (Index v : e) {
        const double a = std::atan2(m.y[v], m.x[v]);
        const double rel = std::fmod(a - from + 4 * kPi, 2 * kPi);
        CHECK(rel < to - from + 1e-9);
        start = start || std::abs(rel) < 1e-9 || std::abs(rel - 2 * kPi) < 1e-9;
        end = end || std::abs(rel - (to - from)) < 1e-9;
      }
    CHECK(start);
    CHECK(end);
    // A polygon inscribed in the arc: shorter than it, by less than 0.1 %.
    CHECK(groupLength(m, group) < 0.025 * (to - from));
    CHECK(groupLength(m, group) > 0.999 * 0.025 * (to - from));
  };
  spans("top", 84 * deg, 96 * deg);
  spans("bottom", 264 * deg, 276 * deg);
  spans("east", -10 * deg, 10 * deg);
}

TEST_CASE("polylines are conforming, cut where they cross and clipped to the domain") {
  const MeshData m = buildMesh(geometryParams(R"({
    domain: {rectangle: {min: [-1, -1], max: [1, 1]}},
    polylines: [{name: bedding, points: [-1.5, 0.2, 1.5, 0.2]},
                {name: fault, points: [-0.5, -0.5, 0.5, 0.5]},
                {name: vee, points: [0.3, -0.8, 0.6, -0.2, 0.9, -0.8], size: 0.02}],
    mesh: {size: 0.1, near_distance: 0.3}})"),
                               "");
  checkWellFormed(m);
  CHECK(totalArea(m) == doctest::Approx(4.0).epsilon(1e-12));
  CHECK(boundaryEdges(m) == edgeSet(m, {"outer"}));

  struct Expect {
    const char* name;
    std::vector<double> pts;
    double length;
  };
  const std::vector<Expect> lines{{"bedding", {-1.0, 0.2, 1.0, 0.2}, 2.0},
                                  {"fault", {-0.5, -0.5, 0.5, 0.5}, std::sqrt(2.0)},
                                  {"vee", {0.3, -0.8, 0.6, -0.2, 0.9, -0.8}, 2 * std::hypot(0.3, 0.6)}};
  const auto shared = edgeTriangles(m);
  for (const auto& line : lines) {
    INFO(line.name);
    const auto edges = groupEdges(m, line.name);
    REQUIRE(!edges.empty());
    CHECK(groupLength(m, line.name) == doctest::Approx(line.length).epsilon(1e-12));
    for (const auto& e : edges) {
      // A mesh edge inside the solid (two triangles), on the polyline.
      const auto it = shared.find({std::min(e[0], e[1]), std::max(e[0], e[1])});
      REQUIRE(it != shared.end());
      CHECK(it->second.size() == 2);
      for (Index v : e) {
        double d = 1e300;
        for (std::size_t i = 0; i + 3 < line.pts.size(); i += 2)
          d = std::min(
              d, distanceToSegment(m.x[v], m.y[v], line.pts[i], line.pts[i + 1], line.pts[i + 2], line.pts[i + 3]));
        CHECK(d < 1e-9);
      }
    }
  }
  // Crossing polylines share the crossing point as a vertex.
  const auto isVertexAt = [&](const std::string& group, double x, double y) {
    for (const auto& e : groupEdges(m, group))
      for (Index v : e)
        if (std::hypot(m.x[v] - x, m.y[v] - y) < 1e-12) return true;
    return false;
  };
  CHECK(isVertexAt("bedding", 0.2, 0.2));
  CHECK(isVertexAt("fault", 0.2, 0.2));
  CHECK(isVertexAt("vee", 0.6, -0.2));
  const double on_vee = groupLength(m, "vee") / static_cast<double>(groupEdges(m, "vee").size());
  CHECK(on_vee == doctest::Approx(0.02).epsilon(0.5));
}

TEST_CASE("polylines from a hole's wall and across a hole with a ring") {
  const MeshData m = buildMesh(geometryParams(R"({
    domain: {rectangle: {min: [-1, -1], max: [1, 1]}},
    holes: [{name: bh, center: [0, 0], radius: 0.1, size: 0.01, rings: [{material: steel, thickness: 0.02}]}],
    polylines: [{name: frac, points: [0.1, 0, 0.6, 0]}, {name: through, points: [-0.5, -0.5, 0.5, 0.5]}],
    mesh: {size: 0.1}})"),
                               "");
  checkWellFormed(m);
  CHECK(groupLength(m, "frac") == doctest::Approx(0.5).epsilon(1e-12));
  // The part inside the empty hole is dropped; the parts in the ring and the rock stay.
  CHECK(groupLength(m, "through") == doctest::Approx(2 * (std::sqrt(0.5) - 0.1)).epsilon(1e-12));
  for (const auto& e : groupEdges(m, "through"))
    for (Index v : e) CHECK(std::hypot(m.x[v], m.y[v]) > 0.1 - 1e-9);
  CHECK(boundaryEdges(m) == edgeSet(m, {"outer", "hole"}));
  CHECK(totalArea(m) == doctest::Approx(4.0 - enclosedArea(m, "hole")).epsilon(1e-12));
  CHECK(regionArea(m, "steel") ==
        doctest::Approx(enclosedArea(m, "bh_ring1") - enclosedArea(m, "hole")).epsilon(1e-12));
}

TEST_CASE("geometry errors are InputErrors at the block's place") {
  fails("{domain: {rectangle: {min: [0, 0], max: [1, 1]}}, holes: [{center: [0.95, 0.5], radius: 0.1}]}",
        "strictly inside");
  fails("{domain: {rectangle: {min: [0, 0], max: [1, 1]}, disc: {radius: 1}}}", "exactly one");
  fails("{domain: {rectangle: {min: [1, 0], max: [0, 1]}}}", "must exceed");
  fails("{domain: {rectangle: {min: [0, 0], max: [1, 1]}}, polylines: [{name: a, points: [0, 0, 1]}]}", "pairs");
  fails(
      "{domain: {rectangle: {min: [0, 0], max: [4, 1]}}, holes: [{center: [1, 0.5], radius: 0.2},"
      " {center: [1.3, 0.5], radius: 0.2}]}",
      "overlaps");
  fails("{domain: {disc: {radius: 1}}, polylines: [{name: outer, points: [0, 0, 0.5, 0]}]}", "used twice");
  fails("{mesh: {size: 0.1}}", "domain");
  fails("{domain: {rectangle: {min: [0, 0], max: [1, 1]}}, polylines: [{name: a, points: [0, 0, 0, 0, 1, 1]}]}",
        "repeats the point");
  fails("{domain: {rectangle: {min: [0, 0], max: [1, 1]}}, mesh: {size: 10 um}}", "would make about");
}

namespace {
// A borehole of radius 0.1 with steel and cement (to 0.13) in a 0.8 m square; perforations of
// length 0.15 and width 8 mm at the given directions (degrees).
std::string perforatedScene(const std::vector<int>& directions) {
  std::string list;
  for (int a : directions)
    list += (list.empty() ? "" : ", ") + std::string("{direction: ") + std::to_string(a) +
            " deg, length: 0.15 m, width: 8 mm}";
  return R"({
    domain: {rectangle: {min: [-0.4, -0.4], max: [0.4, 0.4]}},
    holes: [{name: borehole, center: [0, 0], radius: 0.1 m, size: 5 mm,
             rings: [{material: steel, thickness: 10 mm}, {material: cement, thickness: 20 mm}],
             perforations: [)" +
         list + R"(]}],
    mesh: {size: 0.04}})";
}

// The slots' faces: the hole wall is cut where |across| = w/2, at `along` = sqrt(r^2 - w^2/4).
struct Slots {
  double r = 0.1, length = 0.15, width = 0.008;
  std::vector<double> directions;  // radians
  double wallCut() const { return std::sqrt(r * r - 0.25 * width * width); }
  double end() const { return r + length; }
  // Along and across slot k.
  std::array<double, 2> local(std::size_t k, double x, double y) const {
    const double c = std::cos(directions[k]), s = std::sin(directions[k]);
    return {x * c + y * s, -x * s + y * c};
  }
  bool inside(double x, double y) const {
    for (std::size_t k = 0; k < directions.size(); ++k) {
      const auto [a, t] = local(k, x, y);
      if (a > 0 && a < end() && std::abs(t) < 0.5 * width) return true;
    }
    return false;
  }
  bool onFace(double x, double y) const {
    for (std::size_t k = 0; k < directions.size(); ++k) {
      const auto [a, t] = local(k, x, y);
      if (std::abs(std::abs(t) - 0.5 * width) < 1e-9 && a > wallCut() - 1e-9 && a < end() + 1e-9) return true;
      if (std::abs(a - end()) < 1e-9 && std::abs(t) < 0.5 * width + 1e-9) return true;
    }
    return false;
  }
  // The empty area: the disc less each slot's circular segment, plus each slot beyond its chord.
  double emptyArea() const {
    const double half = std::asin(0.5 * width / r);
    const double segment = r * r * half - 0.5 * width * wallCut();
    return kPi * r * r + static_cast<double>(directions.size()) * (width * (end() - wallCut()) - segment);
  }
  double faceLength() const { return static_cast<double>(directions.size()) * (2 * (end() - wallCut()) + width); }
};

// The perforated borehole's checks, shared by one slot and six.
void checkPerforated(const MeshData& m, const Slots& slots) {
  checkWellFormed(m);
  CHECK(m.region_names == std::vector<std::string>{"rock", "steel", "cement"});
  for (const char* g : {"outer", "hole", "borehole", "borehole_ring1", "borehole_ring2"})
    CHECK_MESSAGE(hasGroup(m, g), g);
  // Nothing is meshed in a slot; the hole wall and the slot faces are the whole inner boundary
  // (so the wall across a slot is no boundary) and every group edge lies on the solid.
  long in_slot = 0;
  for (const auto& t : m.triangles)
    in_slot += slots.inside((m.x[t[0]] + m.x[t[1]] + m.x[t[2]]) / 3, (m.y[t[0]] + m.y[t[1]] + m.y[t[2]]) / 3);
  CHECK(in_slot == 0);
  CHECK(boundaryEdges(m) == edgeSet(m, {"outer", "hole"}));
  CHECK(edgeSet(m, {"hole"}) == edgeSet(m, {"borehole"}));
  const auto all = edgeTriangles(m);
  for (const auto& e : m.edges) CHECK(all.count({std::min(e[0], e[1]), std::max(e[0], e[1])}) == 1);

  // Each borehole edge lies on the hole's circle (off the slots) or on a slot's face; the
  // straight faces are exact.
  double on_faces = 0;
  for (const auto& e : groupEdges(m, "borehole")) {
    const bool face = slots.onFace(m.x[e[0]], m.y[e[0]]) && slots.onFace(m.x[e[1]], m.y[e[1]]);
    if (face) on_faces += edgeLength(m, e);
    for (Index v : e) {
      const bool on_wall = std::abs(std::hypot(m.x[v], m.y[v]) - slots.r) < 1e-9 && !slots.inside(m.x[v], m.y[v]);
      CHECK((on_wall || slots.onFace(m.x[v], m.y[v])));
    }
  }
  MESSAGE("slot faces: ", on_faces, " m of ", slots.faceLength(), " m");
  CHECK(on_faces == doctest::Approx(slots.faceLength()).epsilon(1e-9));
  // The interfaces of the rings stop at the slots.
  for (const char* ring : {"borehole_ring1", "borehole_ring2"})
    for (const auto& e : groupEdges(m, ring))
      CHECK(!slots.inside(0.5 * (m.x[e[0]] + m.x[e[1]]), 0.5 * (m.y[e[0]] + m.y[e[1]])));

  // The empty area: the polygon inscribed in the circle falls short of the disc by well under
  // 0.1 %; the mesh fills the rest of the square exactly.
  const double empty = -signedAreaAround(m, "borehole");
  MESSAGE("empty area ", empty, " m^2, exact ", slots.emptyArea(), " m^2, ratio ", empty / slots.emptyArea());
  CHECK(empty < slots.emptyArea());
  CHECK(empty == doctest::Approx(slots.emptyArea()).epsilon(1e-3));
  CHECK(totalArea(m) == doctest::Approx(0.64 - empty).epsilon(1e-12));
  // The hole's size holds on the slot faces too.
  const double on_hole = groupLength(m, "borehole") / static_cast<double>(groupEdges(m, "borehole").size());
  MESSAGE("mean edge on borehole ", on_hole, " m");
  CHECK(on_hole == doctest::Approx(0.005).epsilon(0.5));
}
}  // namespace

TEST_CASE("a perforation is an empty slot through the rings whose faces join the hole's groups") {
  const MeshData m = buildMesh(geometryParams(perforatedScene({0})), "");
  Slots slots;
  slots.directions = {0.0};
  checkPerforated(m, slots);
  // The slot's end is at r + length, its sides at y = +-w/2.
  bool end = false, side = false;
  for (const auto& e : groupEdges(m, "borehole")) {
    end = end || (std::abs(m.x[e[0]] - 0.25) < 1e-9 && std::abs(m.x[e[1]] - 0.25) < 1e-9);
    side = side || (std::abs(m.y[e[0]] - 0.004) < 1e-9 && std::abs(m.y[e[1]] - 0.004) < 1e-9 && m.x[e[0]] > 0.1 &&
                    m.x[e[1]] > 0.1);
  }
  CHECK(end);
  CHECK(side);
}

TEST_CASE("six perforations around a borehole are six slots in one hole boundary") {
  const MeshData m = buildMesh(geometryParams(perforatedScene({0, 60, 120, 180, 240, 300})), "");
  Slots slots;
  for (int k = 0; k < 6; ++k) slots.directions.push_back(k * kPi / 3);
  checkPerforated(m, slots);
}

TEST_CASE("perforations that leave the domain, stop in the rings, are too wide or overlap are InputErrors") {
  const std::string domain =
      "{domain: {rectangle: {min: [-0.4, -0.4], max: [0.4, 0.4]}}, holes: [{center: [0, 0], "
      "radius: 0.1, rings: [{material: steel, thickness: 0.03}], perforations: ";
  fails(domain + "[{direction: 180 deg, length: 0.35, width: 8 mm}]}]}",
        "perforation of hole 'hole1' at 180 deg is longer than the domain");
  // Ending on the domain's edge is not strictly inside; the place is that of `length`.
  fails(domain + "[{length: 0.3, width: 8 mm}]}]}",
        "test.yaml:1:168: error: geometry.holes: the perforation of hole 'hole1' at 0 deg is longer");
  fails(domain + "[{length: 0.02, width: 8 mm}]}]}", "ends inside the rings");
  fails(domain + "[{length: 0.1, width: 0.2}]}]}", "wider than the hole");
  fails(domain + "[{length: 0.1, width: 8 mm}, {direction: 2 deg, length: 0.1, width: 8 mm}]}]}",
        "at 2 deg overlaps the one at 0 deg");
}
