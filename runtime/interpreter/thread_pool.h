// The interpreter's thread pool: a fixed number of workers that take tiles from a shared
// counter. Each tile is computed from its own inputs only, so which worker runs which tile
// does not change any value; the result is the same for every thread count.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>

namespace ps1x::interp {

/// Hands out the tiles [0, count) in chunks of `chunk`, in order, to whichever worker asks.
class TileQueue {
 public:
  TileQueue(size_t count, size_t chunk) : count_(count), chunk_(chunk < 1 ? 1 : chunk) {}
  /// The next chunk [*begin, *end); false when every tile has been handed out.
  bool Next(size_t* begin, size_t* end) {
    size_t b = next_.fetch_add(chunk_, std::memory_order_relaxed);
    if (b >= count_) return false;
    *begin = b;
    *end = b + chunk_ < count_ ? b + chunk_ : count_;
    return true;
  }

 private:
  std::atomic<size_t> next_{0};
  size_t count_;
  size_t chunk_;
};

/// The number of workers for `pixels` pixels when `requested` threads are asked for (0: one
/// per hardware thread): at least one, and none with fewer than 4096 pixels to do.
int WorkerCount(size_t pixels, int requested);

/// Runs worker(index) on `workers` threads (the calling thread is worker 0) and waits for all.
void RunWorkers(int workers, const std::function<void(int)>& worker);

}  // namespace ps1x::interp
