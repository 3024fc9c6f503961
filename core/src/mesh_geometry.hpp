#pragma once
// Internal to the core: the geometry block read into plain shapes (SI units, radians),
// checked before anything is handed to Gmsh.
#include <algorithm>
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
  // Largest coordinate magnitude: the scale of geometric tolerances.
  double scale() const {
    return disc ? std::hypot(cx, cy) + r : std::max({std::abs(x0), std::abs(x1), std::abs(y0), std::abs(y1)});
  }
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

// Reads and checks the block (all problems reported together as one InputError).
Geometry readGeometry(const Params& geometry);

}  // namespace crackle::mesh_detail
