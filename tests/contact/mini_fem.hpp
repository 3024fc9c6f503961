#pragma once
// Hand-built models for the contact tests: structured blocks of linear constant-strain
// triangles and the kernel's central-difference update (v += dt f/m; u += dt v).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "crackle/model.hpp"

namespace contact_test {
using crackle::Index;
using crackle::Model;

Index addNode(Model& m, double x, double y);
// Adds a triangle (reordered counter-clockwise) with its reference inverse, area and altitude.
Index addTriangle(Model& m, Index a, Index b, Index c);
Index boundaryGroup(Model& m, const std::string& name);  // found or added
void addBoundaryEdge(Model& m, Index a, Index b, Index tri, Index group);
// Crack element between edge (a1, a2) of triangle ta and edge (b1, b2) of triangle tb.
Index addCrack(Model& m, std::array<Index, 4> nodes, Index ta, Index tb, crackle::Interface kind);

// A rectangle of nx x ny squares, each cut into two triangles, sharing nodes (plain FEM).
// Its outer boundary edges go counter-clockwise into boundary group `group`.
struct Block {
  Index first_node = 0, last_node = 0;  // [first, last)
  Index first_tri = 0, last_tri = 0;
  std::vector<Index> bottom, top;          // nodes along the sides, left to right
  std::vector<Index> bottom_tri, top_tri;  // triangle of each edge (bottom[i], bottom[i+1]), same on top
};
Block addBlock(Model& m, double x0, double y0, double width, double height, int nx, int ny, const std::string& group);

// The same rectangle in FDEM form: every triangle has its own nodes, and a crack element
// (IntactRock) sits between every two triangles that share an edge.
void addFdemBlock(Model& m, double x0, double y0, double width, double height, int nx, int ny);

struct Elastic {
  double E = 10e9, nu = 0.25, rho = 2500.0;
  double eta = 0.0;  // viscous damping stress 2 eta D (Pa s)
};
void lumpMass(Model& m, const Elastic& mat);
// Small-strain plane-strain forces (and damping) of every triangle, added to fx/fy.
void addElasticForces(Model& m, const Elastic& mat);
double strainEnergy(const Model& m, const Elastic& mat);
double kineticEnergy(const Model& m);
// Stable step of the triangles: min h / c_p.
double elasticTimeStep(const Model& m, const Elastic& mat);
// v += dt f/m, u += dt v for nodes not held; held nodes keep zero velocity.
void integrate(Model& m, double dt, const std::vector<std::uint8_t>& held);
void clearForces(Model& m);

}  // namespace contact_test
