#include "face_grid.hpp"

#include <algorithm>

namespace crackle::contact {
namespace {
std::size_t bucketCount(Index faces) {
  std::size_t n = 16;
  while (n < 2 * static_cast<std::size_t>(faces)) n *= 2;
  return n;
}
}  // namespace

void FaceGrid::reserve(Index faces) {
  const std::size_t nb = bucketCount(faces);
  start_.reserve(nb + 1);
  cursor_.reserve(nb);
  items_.reserve(static_cast<std::size_t>(faces));
  bucket_of_.reserve(static_cast<std::size_t>(faces));
}

void FaceGrid::build(const Model& m, const Faces& f, double cell) {
  inv_cell_ = 1.0 / cell;
  const Index n = f.size();
  const std::size_t nb = bucketCount(n);
  mask_ = nb - 1;
  start_.assign(nb + 1, 0);
  bucket_of_.resize(static_cast<std::size_t>(n));
  items_.resize(static_cast<std::size_t>(n));
  const auto& nd = m.nodes;
  for (Index i = 0; i < n; ++i) {
    const Index a = f.n0[i], b = f.n1[i];
    const double cx = 0.5 * (nd.x(a) + nd.x(b)), cy = 0.5 * (nd.y(a) + nd.y(b));
    bucket_of_[i] = bucket(cellOf(cx), cellOf(cy));
    ++start_[bucket_of_[i] + 1];
  }
  for (std::size_t b = 0; b < nb; ++b) start_[b + 1] += start_[b];
  cursor_.assign(start_.begin(), start_.end() - 1);
  for (Index i = 0; i < n; ++i) items_[cursor_[bucket_of_[i]]++] = i;  // stable: face order kept
}

}  // namespace crackle::contact
