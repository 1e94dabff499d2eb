#include "runtime/interpreter/thread_pool.h"

#include <algorithm>
#include <thread>
#include <vector>

namespace ps1x::interp {

int WorkerCount(size_t pixels, int requested) {
  int threads = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
  // Below a few thousand pixels a thread costs more than it saves.
  constexpr size_t kPixelsPerThread = 4096;
  return static_cast<int>(
      std::clamp<size_t>(pixels / kPixelsPerThread, 1, static_cast<size_t>(std::max(threads, 1))));
}

void RunWorkers(int workers, const std::function<void(int)>& worker) {
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(worker, w);
  worker(0);
  for (std::thread& t : pool) t.join();
}

}  // namespace ps1x::interp
