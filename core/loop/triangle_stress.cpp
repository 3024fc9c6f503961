#include <stdexcept>
#include <string>

#include "crackle/bulk_law.hpp"

namespace crackle {

void triangleStress(const Model& m, std::vector<double>& out) {
  out.assign(4 * static_cast<std::size_t>(m.triangles.size()), 0.0);
  for (const MaterialGroup& g : m.materials) {
    if (g.batches.empty()) continue;
    if (!g.law) throw std::logic_error("triangleStress: material '" + g.name + "' has no bulk law attached");
    for (const Range& r : g.batches) g.law->stress(m, r, out.data());
  }
}

}  // namespace crackle
