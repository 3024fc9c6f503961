#pragma once
// Internal to the core: the geometry block read into plain shapes (SI units, radians),
// checked before anything is handed to Gmsh.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "crackle/params.hpp"

namespace crackle::mesh_detail {

inline constexpr double kTwoPi = 6.283185307179586;

// A named part of a disc's rim: angles in radians, 0 <= from < 2 pi, from < to <= from + 2 pi.
struct Arc {
  std::string name;
  double from = 0, to = 0;
  bool holds(double angle) const { return std::fmod(angle - from + 2 * kTwoPi, kTwoPi) < to - from; }
};

struct Domain {
  bool disc = false;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // rectangle
  double cx = 0, cy = 0, r = 0;           // disc
  std::vector<Arc> arcs;                  // disc
  double extent() const { return disc ? 2 * r : std::min(x1 - x0, y1 - y0); }
  // Largest coordinate magnitude: the scale of geometric tolerances.
  double scale() const {
    return disc ? std::hypot(cx, cy) + r : std::max({std::abs(x0), std::abs(x1), std::abs(y0), std::abs(y1)});
  }
  bool contains(double x, double y, double tol) const {
    if (disc) return std::hypot(x - cx, y - cy) <= r + tol;
    return x >= x0 - tol && x <= x1 + tol && y >= y0 - tol && y <= y1 + tol;
  }
};

// A slot cut from the hole wall through the rings into the rock: empty, like the hole.
struct Perforation {
  double direction = 0, length = 0, width = 0;  // radians from +x; radial from the wall
};

struct Hole {
  std::string name;
  double cx = 0, cy = 0;
  std::vector<double> radii;           // hole, then the outer radius of each ring
  std::vector<std::string> materials;  // one per ring
  double size = 0;
  std::vector<Perforation> perforations;

  // A slot's rectangle, in coordinates along it (s, from the centre) and across it (t). It
  // starts inside the hole, clear of the wall, so that its inner end cuts nothing kept.
  double slotStart(const Perforation& p) const {
    return 0.5 * std::sqrt(radii[0] * radii[0] - 0.25 * p.width * p.width);
  }
  double slotEnd(const Perforation& p) const { return radii[0] + p.length; }
  std::array<double, 2> alongAcross(const Perforation& p, double x, double y) const {
    const double c = std::cos(p.direction), s = std::sin(p.direction);
    return {(x - cx) * c + (y - cy) * s, -(x - cx) * s + (y - cy) * c};
  }
  // Corners counter-clockwise: start right, end right, end left, start left.
  std::array<std::array<double, 2>, 4> slotCorners(const Perforation& p) const {
    const double c = std::cos(p.direction), s = std::sin(p.direction), h = 0.5 * p.width;
    std::array<std::array<double, 2>, 4> out;
    const double st[4][2] = {{slotStart(p), -h}, {slotEnd(p), -h}, {slotEnd(p), h}, {slotStart(p), h}};
    for (int k = 0; k < 4; ++k) out[k] = {cx + st[k][0] * c - st[k][1] * s, cy + st[k][0] * s + st[k][1] * c};
    return out;
  }
  bool inSlot(const Perforation& p, double x, double y, double tol) const {
    const auto [a, t] = alongAcross(p, x, y);
    return a > slotStart(p) + tol && a < slotEnd(p) - tol && std::abs(t) < 0.5 * p.width - tol;
  }
  bool onSlot(const Perforation& p, double x, double y, double tol) const {
    const auto [a, t] = alongAcross(p, x, y);
    const bool side = std::abs(std::abs(t) - 0.5 * p.width) < tol && a > slotStart(p) - tol && a < slotEnd(p) + tol;
    const bool end = std::abs(a - slotEnd(p)) < tol && std::abs(t) < 0.5 * p.width + tol;
    return side || end;
  }
};

struct Polyline {
  std::string name;
  std::vector<double> points;
  double size = 0;
};

// A well's perforation cluster; its notch is one of the geometry's polylines.
struct Cluster {
  std::string name;
  double x = 0, y = 0;  // on the well
  long perforations = 0;
  double diameter = 0, aperture = 0;
};

struct Well {
  std::string name;
  std::vector<Cluster> clusters;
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
  std::vector<Well> wells;
  MeshOptions mesh;
};

// Estimated triangle counts: the domain at mesh.size, then what each hole and each polyline
// adds by its finer size (graded over the near distance as Gmsh's Threshold field does).
std::vector<double> triangleEstimates(const Geometry& geo);

// Reads and checks the block (all problems reported together as one InputError).
Geometry readGeometry(const Params& geometry);

}  // namespace crackle::mesh_detail
