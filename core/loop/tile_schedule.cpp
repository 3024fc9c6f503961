#include "tile_schedule.hpp"

#include <cmath>
#include <limits>

namespace crackle {
namespace {

// A waiting thread checks this many times (a pause between) before it sleeps: tens of
// microseconds, about what a tile takes at 1e4 triangles, so that a short wait costs no system
// call, and a long one (the other thread's core taken by another process) no spinning.
constexpr int kSpins = 1000;

inline void pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

}  // namespace

void TileSchedule::plan(int threads) {
  const size_t nthreads = static_cast<size_t>(std::max(1, threads));
  // Each thread a contiguous stretch of the space-filling curve, of about equal work: its tiles
  // of every colour, and so the nodes of their triangles, are one region, and only the crack
  // elements at its edge touch another thread's nodes. (Sharing each colour apart, by work, let
  // a thread's tiles of different colours lie in different places: their nodes went from one
  // core's cache to the other's, and a tile cost up to 1.6 times as much on the other thread.)
  // Within a colour the tiles follow the curve, so a thread's tiles of a colour are a block.
  const size_t nt = work_.size();
  double total = 0.0;
  for (double w : work_) total += w;
  owner_.resize(nt);
  double before = 0.0;  // the work of the tiles before this one along the curve
  for (Index k : along_) {
    // The thread whose share holds the tile's middle.
    const double middle = (before + 0.5 * work_[k]) / (total > 0 ? total : 1.0);
    owner_[k] =
        std::min<Index>(static_cast<Index>(nthreads) - 1, static_cast<Index>(middle * static_cast<double>(nthreads)));
    before += work_[k];
  }
  // Odd threads run their blocks backwards: two neighbours then both end a colour at the tiles
  // they share nodes with, and start the next one away from them.
  const size_t ncolours = colour_first_.size() - 1;
  order_.clear();
  order_first_.assign(1, 0);
  for (size_t t = 0; t < nthreads; ++t) {
    for (size_t c = 0; c < ncolours; ++c) {
      const Index first = colour_first_[c], end = colour_first_[c + 1];
      if (t % 2 == 0) {
        for (Index k = first; k < end; ++k)
          if (owner_[k] == static_cast<Index>(t)) order_.push_back(k);
      } else {
        for (Index k = end; k > first; --k)
          if (owner_[k - 1] == static_cast<Index>(t)) order_.push_back(k - 1);
      }
    }
    order_first_.push_back(static_cast<Index>(order_.size()));
  }
  splitChunks(nthreads);
  planned_threads_ = static_cast<int>(nthreads);
}

void TileSchedule::splitChunks(size_t nthreads) {
  // Contiguous runs of chunks, thread 0 first, that leave the fewest nodes on a thread other
  // than the one that touched them last: cost[c][t] summed, by dynamic programming over the
  // chunks (best[t]: the least cost of the chunks so far with the last on thread t).
  const size_t nchunks = last_first_.size() - 1;
  chunk_cost_.assign(nchunks * nthreads, 0);
  for (size_t c = 0; c < nchunks; ++c) {
    Index all = 0;
    for (Index i = last_first_[c]; i < last_first_[c + 1]; ++i) all += last_count_[i];
    for (size_t t = 0; t < nthreads; ++t) chunk_cost_[c * nthreads + t] = all;
    for (Index i = last_first_[c]; i < last_first_[c + 1]; ++i)
      chunk_cost_[c * nthreads + static_cast<size_t>(owner_[last_tile_[i]])] -= last_count_[i];
  }
  // from_[c * nthreads + t]: the thread of chunk c - 1 on the best path with chunk c on t.
  best_.assign(nthreads, 0);
  from_.assign(nchunks * nthreads, 0);
  for (size_t c = 0; c < nchunks; ++c) {
    Index lowest = std::numeric_limits<Index>::max();
    size_t arg = 0;
    for (size_t t = 0; t < nthreads; ++t) {
      if (c == 0) {
        lowest = 0;
      } else if (best_[t] < lowest) {  // best_[t] still the chunk before's
        lowest = best_[t];
        arg = t;
      }
      from_[c * nthreads + t] = static_cast<Index>(arg);
      best_[t] = lowest + chunk_cost_[c * nthreads + t];
    }
  }
  // Back along the best path: chunk_first_[u] is the number of chunks on threads before u.
  chunk_first_.assign(nthreads + 1, 0);
  if (nchunks == 0) return;
  size_t t = static_cast<size_t>(std::min_element(best_.begin(), best_.end()) - best_.begin());
  for (size_t c = nchunks; c-- > 0;) {
    for (size_t u = t + 1; u <= nthreads; ++u) ++chunk_first_[u];
    t = static_cast<size_t>(from_[c * nthreads + t]);
  }
}

void TileSchedule::waitBefore(Index k) const {
  const std::uint32_t now = epoch_;
  for (Index i = after_first_[k]; i < after_first_[k + 1]; ++i) {
    const std::atomic<std::uint32_t>& f = done_[after_[i]].epoch;
    int spins = 0;
    for (std::uint32_t seen; (seen = f.load(std::memory_order_acquire)) != now;) {
      if (++spins < kSpins) pause();
      else f.wait(seen, std::memory_order_acquire);
    }
  }
}

void TileSchedule::markDone(Index k) {
  done_[k].epoch.store(epoch_, std::memory_order_release);
  done_[k].epoch.notify_all();
}

}  // namespace crackle
