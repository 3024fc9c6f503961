// Patch test: a uniform deformation imposed on an irregular Gmsh mesh is reproduced exactly:
// every triangle has the stress of that deformation, every interior node is in equilibrium.
#include <doctest/doctest.h>

#include <yaml-cpp/yaml.h>
#include <cmath>

#include "crackle/bulk_law.hpp"
#include "crackle/mesh_data.hpp"
#include "crackle_test.hpp"

using namespace crackle;

TEST_CASE("patch test: a uniform strain field is reproduced to 1e-12 on an irregular Gmsh mesh") {
  const MeshData mesh = test::meshOf(R"({
      domain: {rectangle: {min: [0, 0], max: [1.0, 0.7]}},
      holes: [{name: cavity, center: [0.45, 0.35], radius: 0.12, size: 0.02}],
      mesh: {size: 0.08, near_distance: 0.3}})");
  REQUIRE(mesh.triangles.size() > 100);
  auto sim = test::makeSimulation(mesh, test::kRock);
  Model& m = sim->model();
  // u = H X with a general (non-symmetric) gradient: stretch, shear and rotation together.
  const double H00 = 1.2e-3, H01 = -0.7e-3, H10 = 0.4e-3, H11 = -0.9e-3;
  for (Index i = 0; i < m.nodes.size(); ++i) {
    m.nodes.ux[i] = H00 * m.nodes.X[i] + H01 * m.nodes.Y[i];
    m.nodes.uy[i] = H10 * m.nodes.X[i] + H11 * m.nodes.Y[i];
    m.nodes.fx[i] = m.nodes.fy[i] = 0;
  }
  for (const auto& gr : m.materials)
    for (const Range& r : gr.batches) gr.law->addForces(m, r);
  // Closed form: sigma = (mu/J)(B - I) + (lambda/J) ln J I.
  const double E = 30e9, nu = 0.25, lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  const double F00 = 1 + H00, F01 = H01, F10 = H10, F11 = 1 + H11, J = F00 * F11 - F01 * F10;
  const double sxx = (mu * (F00 * F00 + F01 * F01 - 1) + lambda * std::log(J)) / J;
  const double syy = (mu * (F10 * F10 + F11 * F11 - 1) + lambda * std::log(J)) / J;
  const double sxy = mu * (F00 * F10 + F01 * F11) / J;
  const double scale = std::max({std::abs(sxx), std::abs(syy), std::abs(sxy)});
  std::vector<double> stress;
  triangleStress(m, stress);
  double worst = 0;
  for (Index t = 0; t < m.triangles.size(); ++t)
    worst = std::max(
        {worst, std::abs(stress[4 * t] - sxx), std::abs(stress[4 * t + 1] - syy), std::abs(stress[4 * t + 2] - sxy)});
  MESSAGE("largest stress error / stress: " << worst / scale);
  CHECK(worst / scale < 1e-12);
  // Interior nodes: the forces of the surrounding triangles cancel.
  std::vector<char> on_boundary(m.nodes.size(), 0);
  for (const auto& e : m.boundary.nodes) on_boundary[e[0]] = on_boundary[e[1]] = 1;
  double fworst = 0, h = 0.02;
  for (Index i = 0; i < m.nodes.size(); ++i)
    if (!on_boundary[i]) fworst = std::max({fworst, std::abs(m.nodes.fx[i]), std::abs(m.nodes.fy[i])});
  MESSAGE("largest interior force / (stress h): " << fworst / (scale * h));
  CHECK(fworst / (scale * h) < 1e-12);
}
