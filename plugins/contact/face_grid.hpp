#pragma once
// A uniform cell grid over face midpoints, stored as a spatial hash so that time and memory
// are O(number of faces) however far apart the faces lie. Rebuilt at each candidate search.
#include <cmath>
#include <cstdint>
#include <vector>

#include "contact_surface.hpp"

namespace crackle::contact {

class FaceGrid {
 public:
  void reserve(Index faces);
  // Hashes the current midpoint of every face into square cells of side `cell` (m).
  void build(const Model& m, const Faces& f, double cell);

  // Calls visit(face) once for every face whose midpoint lies in the 3 x 3 cells around (x, y),
  // in increasing face order within a cell. A face within `cell - L/2` of the point (L its
  // length) is always visited; other faces may be visited too.
  template <class Visit>
  void forNear(double x, double y, Visit&& visit) const {
    const std::int64_t ix = cellOf(x), iy = cellOf(y);
    std::uint32_t seen[9];
    int n_seen = 0;
    for (std::int64_t dy = -1; dy <= 1; ++dy) {
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        const std::uint32_t b = bucket(ix + dx, iy + dy);
        bool repeated = false;  // two cells may hash to one bucket: visit it once
        for (int i = 0; i < n_seen; ++i) repeated = repeated || seen[i] == b;
        if (repeated) continue;
        seen[n_seen++] = b;
        for (Index k = start_[b]; k < start_[b + 1]; ++k) visit(items_[k]);
      }
    }
  }

 private:
  std::int64_t cellOf(double x) const { return static_cast<std::int64_t>(std::floor(x * inv_cell_)); }
  std::uint32_t bucket(std::int64_t ix, std::int64_t iy) const {
    std::uint64_t h =
        static_cast<std::uint64_t>(ix) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(iy) * 0xC2B2AE3D27D4EB4Full;
    h ^= h >> 29;
    return static_cast<std::uint32_t>(h & mask_);
  }
  double inv_cell_ = 1.0;
  std::uint64_t mask_ = 0;
  std::vector<Index> start_;              // per bucket, into items_ (size buckets + 1)
  std::vector<Index> items_;              // faces, grouped by bucket
  std::vector<std::uint32_t> bucket_of_;  // per face
  std::vector<Index> cursor_;
};

}  // namespace crackle::contact
