#pragma once
// Scenes loaded through the kernel with this build's plugins and stepped without output; the
// fluid driver's series read back from the model, and the cavity measured independently.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "crackle/scene.hpp"
#include "crackle_test.hpp"

namespace fluid_fixture {

inline std::unique_ptr<crackle::Scene> load(const std::string& relative, std::vector<std::string> overrides = {}) {
  return crackle::test::loadSourceScene(relative, std::move(overrides));
}

inline const crackle::TimeSeries& fluidSeries(const crackle::Model& m) {
  auto it =
      std::find_if(m.series.begin(), m.series.end(), [](const crackle::TimeSeries& s) { return s.name == "fluid"; });
  REQUIRE(it != m.series.end());
  return *it;
}

// The last row of the fluid driver's series: time_s, pressure_Pa, rate_m2_s, injected_m2,
// cavity_m2, wet_elements.
inline std::vector<double> lastFluidRow(const crackle::Model& m) {
  const auto& rows = fluidSeries(m).rows;
  REQUIRE(rows.size() >= 6);
  return std::vector<double>(rows.end() - 6, rows.end());
}

inline std::vector<double> field(const crackle::Model& m, const std::string& name) {
  auto it =
      std::find_if(m.fields.begin(), m.fields.end(), [&](const crackle::FieldSource& f) { return f.name == name; });
  REQUIRE(it != m.fields.end());
  std::vector<double> out(static_cast<std::size_t>(m.cracks.size()) * static_cast<std::size_t>(it->components), 0.0);
  it->fill(out);
  return out;
}

// The cavity's volume written out again from the node positions: the area enclosed by the
// source group's free edges (the solid on their left) plus each wet crack element's area
// between its faces (at least zero) and its initial aperture times its length.
inline double cavityVolume(const crackle::Model& m, const std::string& source) {
  double twice = 0.0;
  const crackle::Index g = m.boundaryGroup(source);
  // The wall as a closed polygon: each edge, and the mouth from its end to the start of the
  // edge that follows at the same mesh vertex (FDEM nodes are the triangles' own).
  std::map<crackle::Index, crackle::Index> start_at_vertex;
  for (crackle::Index e = 0; e < m.boundary.size(); ++e)
    if (m.boundary.group[e] == g) start_at_vertex[m.nodes.vertex[m.boundary.nodes[e][0]]] = m.boundary.nodes[e][0];
  for (crackle::Index e = 0; e < m.boundary.size(); ++e) {
    if (m.boundary.group[e] != g) continue;
    const auto [a, b] = m.boundary.nodes[e];
    const crackle::Index c = start_at_vertex.at(m.nodes.vertex[b]);
    twice -= m.nodes.x(a) * m.nodes.y(b) - m.nodes.x(b) * m.nodes.y(a);
    twice -= m.nodes.x(b) * m.nodes.y(c) - m.nodes.x(c) * m.nodes.y(b);
  }
  double v = 0.5 * twice;
  const std::vector<double> wet = field(m, "wet");
  for (crackle::Index c = 0; c < m.cracks.size(); ++c) {
    if (wet[static_cast<std::size_t>(c)] == 0.0) continue;
    const auto [a1, a2, b1, b2] = m.cracks.nodes[c];
    // Polygon a1, a2, b2, b1 by the shoelace formula, clockwise when open.
    const crackle::Index poly[4] = {a1, a2, b2, b1};
    double s = 0.0;
    for (int k = 0; k < 4; ++k) {
      const crackle::Index i = poly[k], j = poly[(k + 1) % 4];
      s += m.nodes.x(i) * m.nodes.y(j) - m.nodes.x(j) * m.nodes.y(i);
    }
    v += std::max(-0.5 * s, 0.0) + m.cracks.aperture0[c] * m.cracks.length0[c];
  }
  return v;
}

}  // namespace fluid_fixture
