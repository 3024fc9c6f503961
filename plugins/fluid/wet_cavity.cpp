#include "wet_cavity.hpp"

#include <algorithm>
#include <cmath>

#include "crackle/crack_geometry.hpp"
#include "crackle/params.hpp"

namespace crackle::fluid {

void WetCavity::start(const Model& m, WetWhen when) {
  when_ = when;
  const Index nc = m.cracks.size();
  Index n_vertices = 0;
  for (Index v : m.nodes.vertex) n_vertices = std::max(n_vertices, v + 1);
  wet_.assign(static_cast<std::size_t>(nc), 0);
  wet_vertex_.assign(static_cast<std::size_t>(n_vertices), 0);
  cluster_.assign(static_cast<std::size_t>(nc), -1);
  vertex_cluster_.assign(static_cast<std::size_t>(n_vertices), -1);
  source_vertex_.assign(static_cast<std::size_t>(n_vertices), 0);
  slot_.assign(static_cast<std::size_t>(m.nodes.size()), kNone);
  indexCracksByVertex(m, n_vertices);
}

// Wets the crack elements of the interface group `source` as source k; their vertices are k's.
Index WetCavity::addSourceCracks(const Model& m, const std::string& source, int k, std::vector<Index>& vertices) {
  Index igroup = kNone;
  for (std::size_t g = 0; g < m.interface_names.size(); ++g)
    if (m.interface_names[g] == source) igroup = static_cast<Index>(g);
  Index count = 0;
  const std::size_t first = vertices.size();
  if (igroup != kNone)
    for (Index c = 0; c < m.cracks.size(); ++c)
      if (m.cracks.group[c] == igroup) {
        wet(m, c, k, vertices);
        ++count;
      }
  for (std::size_t i = first; i < vertices.size(); ++i) source_vertex_[static_cast<std::size_t>(vertices[i])] = k + 1;
  source_start_.push_back(source_start_.back() + count);
  return count;
}

void WetCavity::setup(const Model& m, const std::string& source, WetWhen when, const Place& where) {
  start(m, when);
  // The source: boundary edges of that group (a hole, its perforations) and/or crack
  // elements of an interface of that name (a pre-existing crack to pressurise).
  std::vector<Index> vertices;
  Index n_vertices = static_cast<Index>(wet_vertex_.size());
  addSourceEdges(m, m.boundaryGroup(source), n_vertices, vertices);
  for (Index v : vertices) source_vertex_[static_cast<std::size_t>(v)] = 1;
  const Index source_cracks = addSourceCracks(m, source, 0, vertices);
  if (source_edges_.empty() && source_cracks == 0) refuseSource(m, source, where);
  if (!source_edges_.empty()) {
    double area = 0.0;  // the solid is on the left of each edge: a cavity's area comes out negative
    for (const auto& [a, b] : source_edges_) area += m.nodes.x(a) * m.nodes.y(b) - m.nodes.x(b) * m.nodes.y(a);
    if (!(-0.5 * area > 0.0))
      throw InputError(where,
                       "the free edges of '" + source +
                           "' enclose no cavity (a fluid source is a hole or an interface, not the outer boundary)");
  }
  for (Index v : vertices) vertex_cluster_[static_cast<std::size_t>(v)] = 0;
  double unused = 0.0;
  Index joined = 0;
  visit(m, vertices, joined, unused);
}

void WetCavity::setup(const Model& m, const std::vector<std::string>& sources, WetWhen when, const Place& where) {
  start(m, when);
  std::vector<Index> vertices;
  for (std::size_t k = 0; k < sources.size(); ++k) {
    const std::size_t first = vertices.size();
    if (addSourceCracks(m, sources[k], static_cast<int>(k), vertices) == 0) refuseSource(m, sources[k], where);
    for (std::size_t i = first; i < vertices.size(); ++i)
      vertex_cluster_[static_cast<std::size_t>(vertices[i])] = static_cast<int>(k);
  }
  double unused = 0.0;
  Index joined = 0;
  visit(m, vertices, joined, unused);
}

void WetCavity::indexCracksByVertex(const Model& m, Index n_vertices) {
  // Mesh vertex -> the crack elements on it, for the connectivity of the network.
  const CrackElements& C = m.cracks;
  vertex_start_.assign(static_cast<std::size_t>(n_vertices) + 1, 0);
  for (Index c = 0; c < C.size(); ++c)
    for (Index v : C.vertex[c]) ++vertex_start_[static_cast<std::size_t>(v) + 1];
  for (std::size_t v = 0; v < static_cast<std::size_t>(n_vertices); ++v) vertex_start_[v + 1] += vertex_start_[v];
  vertex_cracks_.assign(static_cast<std::size_t>(vertex_start_.back()), kNone);
  std::vector<Index> fill(vertex_start_.begin(), vertex_start_.end() - 1);
  for (Index c = 0; c < C.size(); ++c)
    for (Index v : C.vertex[c]) vertex_cracks_[static_cast<std::size_t>(fill[static_cast<std::size_t>(v)]++)] = c;
}

void WetCavity::addSourceEdges(const Model& m, Index bgroup, Index n_vertices, std::vector<Index>& vertices) {
  if (bgroup != kNone)
    for (Index e = 0; e < m.boundary.size(); ++e)
      if (m.boundary.group[e] == bgroup) {
        source_edges_.push_back(m.boundary.nodes[e]);
        for (Index n : m.boundary.nodes[e]) {
          addNode(n);
          vertices.push_back(m.nodes.vertex[n]);
        }
      }
  // In FDEM the wall's edges have nodes of their own, one edge's end and the next edge's start
  // held together by a crack element's spring: the mouths between them close the wall into a
  // polygon, whose area does not depend on the origin and whose gradient is the force on it.
  std::vector<Index> starting_at(static_cast<std::size_t>(n_vertices), kNone);
  for (const auto& [a, b] : source_edges_) starting_at[static_cast<std::size_t>(m.nodes.vertex[a])] = a;
  for (const auto& [a, b] : source_edges_) {
    const Index c = starting_at[static_cast<std::size_t>(m.nodes.vertex[b])];
    if (c != kNone && c != b) mouths_.push_back({b, c});
  }
}

// A source with neither free edges nor crack elements: says which of the two the group lacks,
// or which groups the mesh has.
void WetCavity::refuseSource(const Model& m, const std::string& source, const Place& where) {
  std::vector<std::string> known;
  for (const auto& b : m.boundary_names)
    if (b != "boundary") known.push_back(b);
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  if (std::find(known.begin(), known.end(), source) != known.end())
    throw InputError(
        where,
        "the edge group '" + source +
            "' is in the mesh, but a fluid source needs free edges (a hole) or crack elements along it, and it "
            "has neither: its edges lie inside the solid, and " +
            (m.cracks.size() == 0 ? std::string("the scene has no crack elements at all")
                                  : "no crack element lies along them: list it under cracks.interfaces (a pre_existing "
                                    "fracture with an 'aperture', or a bedding interface), or give cracks.bulk: true"));
  const std::string near = didYouMean(source, known);
  throw InputError(where, "no edge group '" + source + "' with free edges or crack elements" +
                              (near.empty() ? "" : " (did you mean '" + near + "'?)") + "; the mesh has: " + list);
}

bool WetCavity::open(const Model& m, Index c) const {
  return m.cracks.broken[c] != 0 || (when_ == WetWhen::Opened && m.cracks.damage_I[c] > 0.0);
}

void WetCavity::addNode(Index n) {
  if (slot_[static_cast<std::size_t>(n)] != kNone) return;
  slot_[static_cast<std::size_t>(n)] = static_cast<Index>(cavity_nodes_.size());
  cavity_nodes_.push_back(n);
  gx_.push_back(0.0);
  gy_.push_back(0.0);
}

void WetCavity::wet(const Model& m, Index c, int cluster, std::vector<Index>& vertices) {
  wet_[static_cast<std::size_t>(c)] = 1;
  cluster_[static_cast<std::size_t>(c)] = cluster;
  wet_list_.push_back(c);
  for (Index n : m.cracks.nodes[c]) addNode(n);
  for (Index v : m.cracks.vertex[c]) {
    vertices.push_back(v);
    std::int32_t& vc = vertex_cluster_[static_cast<std::size_t>(v)];
    if (vc < 0) vc = cluster;  // the first fluid to reach a vertex names it
  }
}

// Marks `vertices` wet and wets every open element reachable from them; the dry ones seen
// stay on the frontier, to be checked again each step.
void WetCavity::visit(const Model& m, std::vector<Index>& vertices, Index& joined, double& joined_volume) {
  while (!vertices.empty()) {
    const Index v = vertices.back();
    vertices.pop_back();
    // A vertex seen before has each of its elements wet or on the frontier already.
    if (wet_vertex_[static_cast<std::size_t>(v)]) continue;
    wet_vertex_[static_cast<std::size_t>(v)] = 1;
    for (Index k = vertex_start_[static_cast<std::size_t>(v)]; k < vertex_start_[static_cast<std::size_t>(v) + 1];
         ++k) {
      const Index c = vertex_cracks_[static_cast<std::size_t>(k)];
      std::uint8_t& state = wet_[static_cast<std::size_t>(c)];
      if (state == 1) continue;
      if (open(m, c)) {  // dry, or on the frontier (grow() drops it from there)
        wet(m, c, vertex_cluster_[static_cast<std::size_t>(v)], vertices);
        ++joined;
        joined_volume += elementVolume(m, c);
        joined_broken_ += m.cracks.broken[c] && m.cracks.interface[c] != Interface::PreExisting;
      } else if (state == 0) {
        state = 2;  // on the frontier
        frontier_.push_back(c);
      }
    }
  }
}

Index WetCavity::grow(const Model& m, double& joined_volume, Index& joined_broken) {
  joined_volume = 0.0;
  joined_broken_ = 0;
  Index joined = 0;
  std::vector<Index> vertices;
  for (std::size_t k = 0; k < frontier_.size();) {
    const Index c = frontier_[k];
    const bool wetted = wet_[static_cast<std::size_t>(c)] == 1;  // by a chain through another vertex
    if (wetted || open(m, c)) {
      frontier_[k] = frontier_.back();
      frontier_.pop_back();
      if (wetted) continue;
      // It joins through a wet vertex: the first of its vertices the fluid reached names it.
      int cluster = -1;
      for (Index v : m.cracks.vertex[c])
        if (cluster < 0 && wet_vertex_[static_cast<std::size_t>(v)])
          cluster = vertex_cluster_[static_cast<std::size_t>(v)];
      wet(m, c, cluster, vertices);
      ++joined;
      joined_volume += elementVolume(m, c);
      joined_broken_ += m.cracks.broken[c] && m.cracks.interface[c] != Interface::PreExisting;
      visit(m, vertices, joined, joined_volume);
    } else {
      ++k;
    }
  }
  joined_broken = joined_broken_;
  return joined;
}

// The area between the faces, plus what an initial aperture holds.
double WetCavity::elementVolume(const Model& m, Index c) const {
  return crackArea(m, c) + m.cracks.aperture0[c] * m.cracks.length0[c];
}

double WetCavity::volume(const Model& m, bool gradient) {
  const Nodes& N = m.nodes;
  if (gradient) {
    std::fill(gx_.begin(), gx_.end(), 0.0);
    std::fill(gy_.begin(), gy_.end(), 0.0);
  }
  // A face i -> j with the solid on its left: pressure pushes it by p (L/2) (-dy, dx) at each
  // end, which is p dV/dx of the enclosed area.
  auto face = [&](Index i, Index j) {
    const double dx = N.x(j) - N.x(i), dy = N.y(j) - N.y(i);
    const std::size_t si = static_cast<std::size_t>(slot_[static_cast<std::size_t>(i)]);
    const std::size_t sj = static_cast<std::size_t>(slot_[static_cast<std::size_t>(j)]);
    gx_[si] -= 0.5 * dy;
    gy_[si] += 0.5 * dx;
    gx_[sj] -= 0.5 * dy;
    gy_[sj] += 0.5 * dx;
  };
  double twice = 0.0;
  for (const auto& edges : {&source_edges_, &mouths_})
    for (const auto& [a, b] : *edges) {
      twice += N.x(a) * N.y(b) - N.x(b) * N.y(a);
      if (gradient) face(a, b);
    }
  double v = -0.5 * twice;
  for (Index c : wet_list_) {
    v += elementVolume(m, c);
    if (gradient) {
      const auto [a1, a2, b1, b2] = m.cracks.nodes[c];
      face(a1, a2);  // A's face, A on the left
      face(b2, b1);  // B's face, B on the left going back
    }
  }
  return v;
}

double WetCavity::sourceArea(const Model& m) const {
  const Nodes& N = m.nodes;
  double twice = 0.0;
  for (const auto& edges : {&source_edges_, &mouths_})
    for (const auto& [a, b] : *edges) twice += N.x(a) * N.y(b) - N.x(b) * N.y(a);
  return -0.5 * twice;
}

void WetCavity::addSourceForces(Model& m, double p) const {
  Nodes& N = m.nodes;
  for (const auto& edges : {&source_edges_, &mouths_})
    for (const auto& [i, j] : *edges) {
      // p (L/2) (-dy, dx) at each end: p dV/dx of the enclosed area (the solid on the left).
      const double fx = -0.5 * p * (N.y(j) - N.y(i)), fy = 0.5 * p * (N.x(j) - N.x(i));
      N.fx[i] += fx;
      N.fy[i] += fy;
      N.fx[j] += fx;
      N.fy[j] += fy;
    }
}

void WetCavity::addForces(Model& m, double p) const {
  double* fx = m.nodes.fx.data();
  double* fy = m.nodes.fy.data();
  for (std::size_t s = 0; s < cavity_nodes_.size(); ++s) {
    fx[cavity_nodes_[s]] += p * gx_[s];
    fy[cavity_nodes_[s]] += p * gy_[s];
  }
}

double WetCavity::stiffnessSum(const Model& m) const {
  double sum = 0.0;
  for (std::size_t s = 0; s < cavity_nodes_.size(); ++s)
    sum += (gx_[s] * gx_[s] + gy_[s] * gy_[s]) / m.nodes.mass[static_cast<std::size_t>(cavity_nodes_[s])];
  return sum;
}

template <class Self, class Visit>
void WetCavity::stateFields(Self& self, Visit&& visit) {
  visit("wet_list", self.wet_list_);
  visit("wet", self.wet_, static_cast<long>(self.wet_.size()));
  visit("wet_vertex", self.wet_vertex_, static_cast<long>(self.wet_vertex_.size()));
  visit("frontier", self.frontier_);
  visit("cavity_nodes", self.cavity_nodes_);
  visit("slot", self.slot_, static_cast<long>(self.slot_.size()));
  visit("gx", self.gx_, static_cast<long>(self.cavity_nodes_.size()));
  visit("gy", self.gy_, static_cast<long>(self.cavity_nodes_.size()));
  visit("cluster", self.cluster_, static_cast<long>(self.cluster_.size()));
  visit("vertex_cluster", self.vertex_cluster_, static_cast<long>(self.vertex_cluster_.size()));
}

void WetCavity::save(StateWriter& w) const { stateFields(*this, SaveFields{w}); }
void WetCavity::load(const StateReader& r) { stateFields(*this, LoadFields{r}); }

}  // namespace crackle::fluid
