#include <metis.h>

#include <algorithm>
#include <stdexcept>

#include "crackle/split_run.hpp"

namespace crackle {

std::vector<int> partitionWithMetis(const Model& w, int ranks) {
  // The triangles' graph: two triangles are neighbours when a crack element joins them or they
  // share a node; each weighs as partitionAlongCurve counts its work.
  const Index nt = w.triangles.size();
  std::vector<std::vector<idx_t>> next(static_cast<size_t>(nt));
  for (Index c = 0; c < w.cracks.size(); ++c) {
    next[w.cracks.tri_a[c]].push_back(w.cracks.tri_b[c]);
    next[w.cracks.tri_b[c]].push_back(w.cracks.tri_a[c]);
  }
  std::vector<std::vector<Index>> at_node(static_cast<size_t>(w.nodes.size()));
  for (Index t = 0; t < nt; ++t)
    for (Index n : w.triangles.nodes[t]) at_node[n].push_back(t);
  for (const auto& ts : at_node)
    for (Index a : ts)
      for (Index b : ts)
        if (a != b) next[a].push_back(b);
  std::vector<idx_t> xadj{0}, adjncy, weight(static_cast<size_t>(nt), 1);
  for (auto& v : next) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    adjncy.insert(adjncy.end(), v.begin(), v.end());
    xadj.push_back(static_cast<idx_t>(adjncy.size()));
  }
  for (const Model::Tile& tile : w.tiles)  // a crack element's work on its first triangle
    for (Index c = tile.cracks.begin; c < tile.cracks.end; ++c)
      ++weight[std::min(w.cracks.tri_a[c], w.cracks.tri_b[c])];
  idx_t n = nt, constraints = 1, parts = ranks, cut = 0;
  std::vector<idx_t> part(static_cast<size_t>(nt), 0);
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;  // the same split every run
  if (ranks > 1 && METIS_PartGraphKway(&n, &constraints, xadj.data(), adjncy.data(), weight.data(), nullptr, nullptr,
                                       &parts, nullptr, nullptr, options, &cut, part.data()) != METIS_OK)
    throw std::runtime_error("METIS could not partition the mesh");
  return {part.begin(), part.end()};
}

}  // namespace crackle
