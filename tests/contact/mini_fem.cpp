#include "mini_fem.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace contact_test {
using crackle::Interface;

Index addNode(Model& m, double x, double y) {
  auto& n = m.nodes;
  n.X.push_back(x);
  n.Y.push_back(y);
  for (auto* v : {&n.ux, &n.uy, &n.vx, &n.vy, &n.fx, &n.fy, &n.mass}) v->push_back(0.0);
  n.vertex.push_back(static_cast<Index>(n.vertex.size()));
  return static_cast<Index>(n.X.size() - 1);
}

Index addTriangle(Model& m, Index a, Index b, Index c) {
  const auto& n = m.nodes;
  const double x1 = n.X[b] - n.X[a], y1 = n.Y[b] - n.Y[a];
  const double x2 = n.X[c] - n.X[a], y2 = n.Y[c] - n.Y[a];
  double det = x1 * y2 - x2 * y1;
  std::array<Index, 3> v{a, b, c};
  if (det < 0.0) {  // keep the kernel's convention: counter-clockwise
    std::swap(v[1], v[2]);
    return addTriangle(m, v[0], v[1], v[2]);
  }
  auto& t = m.triangles;
  t.nodes.push_back(v);
  // Inverse of [X1-X0, X2-X0], column-major (a00, a10, a01, a11).
  t.inv_ref.push_back({y2 / det, -y1 / det, -x2 / det, x1 / det});
  t.area0.push_back(0.5 * det);
  const double longest = std::max({std::hypot(x1, y1), std::hypot(x2, y2), std::hypot(x2 - x1, y2 - y1)});
  t.h.push_back(det / longest);
  t.material.push_back(0);
  t.region.push_back(0);
  for (auto* s : {&t.s0xx, &t.s0yy, &t.s0xy}) s->push_back(0.0);
  return t.size() - 1;
}

Index boundaryGroup(Model& m, const std::string& name) {
  const auto it = std::find(m.boundary_names.begin(), m.boundary_names.end(), name);
  if (it != m.boundary_names.end()) return static_cast<Index>(it - m.boundary_names.begin());
  m.boundary_names.push_back(name);
  return static_cast<Index>(m.boundary_names.size() - 1);
}

void addBoundaryEdge(Model& m, Index a, Index b, Index tri, Index group) {
  m.boundary.nodes.push_back({a, b});
  m.boundary.tri.push_back(tri);
  m.boundary.group.push_back(group);
}

Index addCrack(Model& m, std::array<Index, 4> nodes, Index ta, Index tb, Interface kind) {
  auto& c = m.cracks;
  c.nodes.push_back(nodes);
  c.tri_a.push_back(ta);
  c.tri_b.push_back(tb);
  c.vertex.push_back({m.nodes.vertex[nodes[0]], m.nodes.vertex[nodes[1]]});
  const double len = std::hypot(m.nodes.X[nodes[1]] - m.nodes.X[nodes[0]], m.nodes.Y[nodes[1]] - m.nodes.Y[nodes[0]]);
  c.length0.push_back(len);
  c.h.push_back(0.5 * (m.triangles.h[ta] + m.triangles.h[tb]));
  c.law.push_back(0);
  c.interface.push_back(kind);
  c.group.push_back(crackle::kNone);
  for (auto* s : {&c.damage_I, &c.damage_II, &c.damage, &c.t_break}) s->push_back(0.0);
  c.broken.push_back(0);
  c.mode.push_back(crackle::FailureMode::None);
  return c.size() - 1;
}

namespace {
// Vertex (i, j) of an nx x ny grid; each square is cut along alternating diagonals.
template <class Tri>
void forEachGridTriangle(int nx, int ny, Tri&& tri) {
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2 == 0) {
        tri(a, b, c);
        tri(a, c, d);
      } else {
        tri(a, b, d);
        tri(b, c, d);
      }
    }
}
}  // namespace

Block addBlock(Model& m, double x0, double y0, double width, double height, int nx, int ny, const std::string& group) {
  Block blk;
  blk.first_node = m.nodes.size();
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) addNode(m, x0 + width * i / nx, y0 + height * j / ny);
  blk.last_node = m.nodes.size();
  blk.first_tri = m.triangles.size();
  const Index base = blk.first_node;
  std::map<std::pair<Index, Index>, Index> edge_tri;  // directed edge -> triangle
  forEachGridTriangle(nx, ny, [&](int a, int b, int c) {
    const Index t = addTriangle(m, base + a, base + b, base + c);
    const auto& v = m.triangles.nodes[t];
    for (int k = 0; k < 3; ++k) edge_tri[{v[k], v[(k + 1) % 3]}] = t;
  });
  blk.last_tri = m.triangles.size();
  const Index g = boundaryGroup(m, group);
  for (const auto& [e, t] : edge_tri)
    if (!edge_tri.count({e.second, e.first})) addBoundaryEdge(m, e.first, e.second, t, g);
  for (int i = 0; i <= nx; ++i) {
    blk.bottom.push_back(base + i);
    blk.top.push_back(base + ny * (nx + 1) + i);
  }
  for (int i = 0; i < nx; ++i) {
    blk.bottom_tri.push_back(edge_tri.at({blk.bottom[i], blk.bottom[i + 1]}));
    blk.top_tri.push_back(edge_tri.at({blk.top[i + 1], blk.top[i]}));  // counter-clockwise: right to left
  }
  return blk;
}

void addFdemBlock(Model& m, double x0, double y0, double width, double height, int nx, int ny) {
  Index vertex0 = 0;
  for (Index v : m.nodes.vertex) vertex0 = std::max(vertex0, v + 1);
  std::map<std::pair<int, int>, std::pair<Index, std::array<Index, 2>>> open;  // vertex edge -> tri, nodes
  forEachGridTriangle(nx, ny, [&](int a, int b, int c) {
    const int ids[3] = {a, b, c};
    Index nodes[3];
    for (int k = 0; k < 3; ++k) {
      nodes[k] = addNode(m, x0 + width * (ids[k] % (nx + 1)) / nx, y0 + height * (ids[k] / (nx + 1)) / ny);
      m.nodes.vertex[nodes[k]] = vertex0 + ids[k];  // the grid vertex it copies
    }
    const Index t = addTriangle(m, nodes[0], nodes[1], nodes[2]);
    for (int k = 0; k < 3; ++k) {
      const int p = ids[k], q = ids[(k + 1) % 3];
      const auto key = std::minmax(p, q);
      const auto it = open.find(key);
      if (it == open.end()) {
        open[key] = {t, {nodes[k], nodes[(k + 1) % 3]}};
        continue;
      }
      // The other triangle holds this edge from q to p: its nodes (q', p') face (p, q) reversed.
      const auto [ta, an] = it->second;
      const Index b_on_a0 = nodes[(k + 1) % 3], b_on_a1 = nodes[k];
      addCrack(m, {an[0], an[1], b_on_a0, b_on_a1}, ta, t, Interface::IntactRock);
      open.erase(it);
    }
  });
}

void lumpMass(Model& m, const Elastic& mat) {
  std::fill(m.nodes.mass.begin(), m.nodes.mass.end(), 0.0);
  for (Index t = 0; t < m.triangles.size(); ++t)
    for (Index i : m.triangles.nodes[t]) m.nodes.mass[i] += mat.rho * m.triangles.area0[t] / 3.0;
}

namespace {
struct Gradients {
  double gx[3], gy[3];
};
Gradients gradients(const Model& m, Index t) {
  const auto& a = m.triangles.inv_ref[t];  // rows of the inverse are grad N1, grad N2
  Gradients g;
  g.gx[1] = a[0];
  g.gy[1] = a[2];
  g.gx[2] = a[1];
  g.gy[2] = a[3];
  g.gx[0] = -g.gx[1] - g.gx[2];
  g.gy[0] = -g.gy[1] - g.gy[2];
  return g;
}
void strainOf(const Model& m, Index t, const Gradients& g, const std::vector<double>& ux, const std::vector<double>& uy,
              double& exx, double& eyy, double& gxy) {
  exx = eyy = gxy = 0.0;
  for (int k = 0; k < 3; ++k) {
    const Index i = m.triangles.nodes[t][k];
    exx += ux[i] * g.gx[k];
    eyy += uy[i] * g.gy[k];
    gxy += ux[i] * g.gy[k] + uy[i] * g.gx[k];
  }
}
}  // namespace

void addElasticForces(Model& m, const Elastic& mat) {
  const double lambda = mat.E * mat.nu / ((1 + mat.nu) * (1 - 2 * mat.nu));
  const double mu = mat.E / (2 * (1 + mat.nu));
  for (Index t = 0; t < m.triangles.size(); ++t) {
    const Gradients g = gradients(m, t);
    double exx, eyy, gxy, dxx, dyy, dxy;
    strainOf(m, t, g, m.nodes.ux, m.nodes.uy, exx, eyy, gxy);
    strainOf(m, t, g, m.nodes.vx, m.nodes.vy, dxx, dyy, dxy);
    const double sxx = lambda * (exx + eyy) + 2 * mu * exx + 2 * mat.eta * dxx;
    const double syy = lambda * (exx + eyy) + 2 * mu * eyy + 2 * mat.eta * dyy;
    const double sxy = mu * gxy + mat.eta * dxy;
    const double a = m.triangles.area0[t];
    for (int k = 0; k < 3; ++k) {
      const Index i = m.triangles.nodes[t][k];
      m.nodes.fx[i] -= a * (sxx * g.gx[k] + sxy * g.gy[k]);
      m.nodes.fy[i] -= a * (sxy * g.gx[k] + syy * g.gy[k]);
    }
  }
}

double strainEnergy(const Model& m, const Elastic& mat) {
  const double lambda = mat.E * mat.nu / ((1 + mat.nu) * (1 - 2 * mat.nu));
  const double mu = mat.E / (2 * (1 + mat.nu));
  double w = 0.0;
  for (Index t = 0; t < m.triangles.size(); ++t) {
    double exx, eyy, gxy;
    strainOf(m, t, gradients(m, t), m.nodes.ux, m.nodes.uy, exx, eyy, gxy);
    const double tr = exx + eyy;
    w += m.triangles.area0[t] * (0.5 * lambda * tr * tr + mu * (exx * exx + eyy * eyy + 0.5 * gxy * gxy));
  }
  return w;
}

double kineticEnergy(const Model& m) {
  double k = 0.0;
  for (Index i = 0; i < m.nodes.size(); ++i)
    k += 0.5 * m.nodes.mass[i] * (m.nodes.vx[i] * m.nodes.vx[i] + m.nodes.vy[i] * m.nodes.vy[i]);
  return k;
}

double elasticTimeStep(const Model& m, const Elastic& mat) {
  const double lambda = mat.E * mat.nu / ((1 + mat.nu) * (1 - 2 * mat.nu));
  const double mu = mat.E / (2 * (1 + mat.nu));
  const double cp = std::sqrt((lambda + 2 * mu) / mat.rho);
  return *std::min_element(m.triangles.h.begin(), m.triangles.h.end()) / cp;
}

void integrate(Model& m, double dt, const std::vector<std::uint8_t>& held) {
  auto& n = m.nodes;
  for (Index i = 0; i < n.size(); ++i) {
    if (!held.empty() && held[i]) {
      n.vx[i] = n.vy[i] = 0.0;
      continue;
    }
    n.vx[i] += dt * n.fx[i] / n.mass[i];
    n.vy[i] += dt * n.fy[i] / n.mass[i];
    n.ux[i] += dt * n.vx[i];
    n.uy[i] += dt * n.vy[i];
  }
  m.time += dt;
  ++m.step;
}

void clearForces(Model& m) {
  std::fill(m.nodes.fx.begin(), m.nodes.fx.end(), 0.0);
  std::fill(m.nodes.fy.begin(), m.nodes.fy.end(), 0.0);
}

}  // namespace contact_test
