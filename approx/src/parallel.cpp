#include "ssv/approx/parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>

#include "parallel_invoke.h"
#include "ssv/geometry/assert.h"

namespace ssv::approx {

int workerCount(int threads) {
  return threads > 0 ? threads : std::max(1, tbb::info::default_concurrency());
}

void parallelRows(int rows, int threads, const std::function<void(int)>& body) {
  const int wanted = workerCount(threads);
  threads = std::max(1, std::min(wanted, rows));
  if (threads <= 1) {
    for (int r = 0; r < rows; ++r) body(r);
    return;
  }
  // Dynamic chunks: every row's output is independent of which worker computes it. TBB cancels
  // the other chunks on the first exception (e.g. std::bad_alloc) and rethrows it here, so it
  // reaches the command's handler.
  const auto loop = [&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, rows), [&](const tbb::blocked_range<int>& range) {
      for (int r = range.begin(); r < range.end(); ++r) body(r);
    });
  };
  // As many workers as the calling thread's arena has, or more (the default, all cores): the
  // loop runs in that arena, where the worker threads already are (a new arena per call can
  // leave them spinning in the one they were in, and the loop on the calling thread alone).
  // Fewer workers than the arena has: an arena of that many.
  if (wanted >= tbb::this_task_arena::max_concurrency()) {
    loop();
    return;
  }
  tbb::task_arena arena(threads);
  arena.execute(loop);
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

namespace detail {

void parallelInvoke(int threads, const std::function<void()>& a, const std::function<void()>& b) {
  parallelRows(2, threads, [&](int row) { row == 0 ? a() : b(); });
}

bool mayRunBeside(int threads) {
  const int wanted = workerCount(threads);
  return wanted >= 2 && wanted >= tbb::this_task_arena::max_concurrency();
}

}  // namespace detail

}  // namespace ssv::approx
