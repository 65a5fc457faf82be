#include "ssv/approx/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "ssv/geometry/assert.h"

namespace ssv::approx {

int workerCount(int threads) {
  return threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
}

void parallelRows(int rows, int threads, const std::function<void(int)>& body) {
  threads = std::max(1, std::min(workerCount(threads), rows));
  if (threads <= 1) {
    for (int r = 0; r < rows; ++r) body(r);
    return;
  }
  // Dynamic chunks: every row's output is independent of which worker computes it. The first
  // exception of any worker (e.g. std::bad_alloc) stops the others and is rethrown here, so it
  // reaches the command's handler instead of std::terminate.
  std::atomic<int> next{0};
  const int chunk = std::max(1, rows / (threads * 16));
  std::mutex mutex;
  std::exception_ptr failure;
  auto worker = [&]() {
    try {
      for (;;) {
        const int begin = next.fetch_add(chunk);
        if (begin >= rows) return;
        const int end = std::min(rows, begin + chunk);
        for (int r = begin; r < end; ++r) body(r);
      }
    } catch (...) {
      next = rows;
      std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(std::size_t(threads - 1));
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
}

void parallelRanges(int count, int chunk, int threads,
                    const std::function<void(int, int, int)>& body) {
  SSV_ASSERT(chunk > 0);
  const int chunks = count > 0 ? (count + chunk - 1) / chunk : 0;
  parallelRows(chunks, threads, [&](int c) {
    const int begin = c * chunk;
    body(c, begin, std::min(count, begin + chunk));
  });
}

}  // namespace ssv::approx
