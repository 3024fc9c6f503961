#pragma once
// The order in which a team of threads runs the step's tiles, and what each tile waits for.
//
// A node's forces are added tile by tile in colour order (and within a tile in its batches'
// order): that order, not which thread runs a tile, fixes every sum. So a tile need not wait
// for a whole colour to finish (a barrier per colour) but only for the tiles of earlier colours
// it shares a node with. Each thread runs its own tiles in colour order and waits, tile by tile,
// for those few: no thread idles at the end of a colour for another's last tile, and a colour's
// tiles need not split evenly between the threads, only their sum over the colours. The sums
// stay those of the serial order, for any number of threads.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "crackle/model.hpp"

namespace crackle {

class TileSchedule {
 public:
  // Tiles numbered colour by colour; `colour_first` the first tile of each colour (and the
  // count at the end); `nodes_of(k, visit)` calls visit(n) for each node tile k adds forces to;
  // `work[k]` the tile's work in any unit (elements), for sharing the tiles between threads. The
  // node passes run over the first `moved` nodes in chunks of `chunk`.
  // `along` holds the tiles in the order of the space-filling curve.
  template <class NodesOf>
  void build(const std::vector<Index>& colour_first, Index nodes, Index moved, Index chunk,
             const std::vector<double>& work, const std::vector<Index>& along, NodesOf nodes_of) {
    const Index nt = colour_first.back();
    std::vector<Index> last(static_cast<size_t>(nodes), kNone);  // the latest tile that touched a node
    after_first_.assign(1, 0);
    after_.clear();
    std::vector<Index> mine;
    for (Index k = 0; k < nt; ++k) {
      mine.clear();
      nodes_of(k, [&](Index n) {
        if (last[n] != kNone && last[n] != k) mine.push_back(last[n]);
        last[n] = k;
      });
      std::sort(mine.begin(), mine.end());
      mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
      after_.insert(after_.end(), mine.begin(), mine.end());
      after_first_.push_back(static_cast<Index>(after_.size()));
    }
    // Per chunk of the node passes, how many of its nodes each tile touched last: the thread
    // that ran that tile has them in its cache, and should move them.
    const Index nchunks = (moved + chunk - 1) / chunk;
    last_first_.assign(1, 0);
    last_tile_.clear();
    last_count_.clear();
    for (Index c = 0; c < nchunks; ++c) {
      mine.clear();
      for (Index n = c * chunk; n < std::min(moved, (c + 1) * chunk); ++n)
        if (last[n] != kNone) mine.push_back(last[n]);
      std::sort(mine.begin(), mine.end());
      for (size_t i = 0; i < mine.size();) {
        size_t j = i;
        while (j < mine.size() && mine[j] == mine[i]) ++j;
        last_tile_.push_back(mine[i]);
        last_count_.push_back(static_cast<Index>(j - i));
        i = j;
      }
      last_first_.push_back(static_cast<Index>(last_tile_.size()));
    }
    colour_first_ = colour_first;
    work_ = work;
    along_ = along;
    done_ = std::make_unique<Flag[]>(static_cast<size_t>(nt));
    planned_threads_ = 0;
  }

  // Each thread's tiles for a team of `threads` (recomputed only when the team changes).
  void plan(int threads);  // and splitChunks()
  int plannedThreads() const { return planned_threads_; }
  // The tiles thread t runs, in order, as indices into the colour-ordered tiles.
  const Index* begin(int t) const { return order_.data() + order_first_[t]; }
  const Index* end(int t) const { return order_.data() + order_first_[t + 1]; }
  // The chunks of the node passes thread t runs: those whose nodes its tiles touched last, so
  // that the forces they hold are read where they were made. A node written by one core and read
  // by another costs a transfer between their caches: on a 2-core virtual machine the velocity
  // update took 40 us a step at 1e4 triangles with about this split, 115 us with its halves
  // swapped.
  Range chunks(int t) const { return {chunk_first_[t], chunk_first_[t + 1]}; }

  void startStep() { ++epoch_; }  // before the parallel region
  // Blocks until the tiles that must precede tile k this step are done.
  void waitBefore(Index k) const;
  void markDone(Index k);

 private:
  void splitChunks(size_t threads);  // chunk_first_ from owner_
  struct alignas(64) Flag {          // a cache line a tile: written by the thread that ran it
    std::atomic<std::uint32_t> epoch{0};
  };
  std::vector<Index> colour_first_;
  std::vector<double> work_;
  std::vector<Index> after_first_, after_;                  // per tile, the tiles it waits for (CSR)
  std::vector<Index> order_first_, order_;                  // per thread, its tiles in order (CSR)
  std::unique_ptr<Flag[]> done_;                            // per tile, the last step it was done in
  std::vector<Index> last_first_, last_tile_, last_count_;  // per chunk, (tile, nodes it touched last)
  std::vector<Index> chunk_first_;                          // per thread, its first chunk
  std::vector<Index> owner_;                                // per tile, its thread (plan()'s)
  std::vector<Index> chunk_cost_, best_, from_;             // splitChunks()'s
  std::vector<Index> along_;                                // the tiles in the curve's order
  std::uint32_t epoch_ = 0;
  int planned_threads_ = 0;
};

}  // namespace crackle
