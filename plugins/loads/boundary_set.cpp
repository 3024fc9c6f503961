#include "boundary_set.hpp"

#include <algorithm>

#include "crackle/error.hpp"

namespace crackle::loads {

BoundarySet boundarySet(const Model& m, const Params& p, const std::string& key) {
  BoundarySet out;
  for (const std::string& name : p.stringList(key)) {
    const Index g = m.boundaryGroup(name);
    if (g == kNone) {
      std::string known;
      for (const auto& b : m.boundary_names) known += (known.empty() ? "" : ", ") + b;
      std::string near = didYouMean(name, m.boundary_names);
      throw InputError(p.place(key), "no boundary group '" + name + "'" +
                                         (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                                         "; the mesh has: " + known);
    }
    for (Index e = 0; e < m.boundary.size(); ++e)
      if (m.boundary.group[e] == g) out.edges.push_back(e);
  }
  // An edge listed through two groups acts once.
  std::sort(out.edges.begin(), out.edges.end(),
            [&](Index a, Index b) { return m.boundary.nodes[a] < m.boundary.nodes[b]; });
  out.edges.erase(std::unique(out.edges.begin(), out.edges.end(),
                              [&](Index a, Index b) { return m.boundary.nodes[a] == m.boundary.nodes[b]; }),
                  out.edges.end());
  for (Index e : out.edges)
    for (Index n : m.boundary.nodes[e]) out.nodes.push_back(n);
  std::sort(out.nodes.begin(), out.nodes.end());
  out.nodes.erase(std::unique(out.nodes.begin(), out.nodes.end()), out.nodes.end());
  return out;
}

std::vector<char> materialSet(const Model& m, const Params& p, const std::string& key) {
  const auto& names = p.stringList(key);
  std::vector<char> use(m.materials.size(), names.empty());
  std::vector<std::string> known;
  for (const auto& g : m.materials) known.push_back(g.name);
  for (const auto& name : names) {
    const auto it = std::find(known.begin(), known.end(), name);
    if (it == known.end()) {
      const std::string near = didYouMean(name, known);
      throw InputError(p.place(key),
                       "no material '" + name + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
    use[static_cast<size_t>(it - known.begin())] = 1;
  }
  return use;
}

}  // namespace crackle::loads
