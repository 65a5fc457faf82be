#pragma once
/// \file
/// The approximation's one parallel idiom, on TBB (as sim's narrow phase and the batch runner):
/// indices or index ranges spread over a task arena of `threads` workers, each writing only the
/// output it owns, so results never depend on the thread count.

#include <functional>

namespace ssv::approx {

/// Workers for a `threads` option: itself when > 0, else tbb::info::default_concurrency() (the
/// cores this process may use; at least 1).
int workerCount(int threads);

/// Runs `body(row)` for row = 0..rows−1 on `threads` workers (0 = all cores; a tbb::task_arena
/// + tbb::parallel_for), dynamic assignment. `body` must only write state owned by its row. The
/// first exception thrown by `body` cancels the remaining rows and is rethrown to the caller.
void parallelRows(int rows, int threads, const std::function<void(int)>& body);

/// Splits [0, count) into ranges of `chunk` indices (the last one shorter) and runs
/// `body(chunkIndex, begin, end)` for each through parallelRows.
void parallelRanges(int count, int chunk, int threads,
                    const std::function<void(int, int, int)>& body);

}  // namespace ssv::approx
