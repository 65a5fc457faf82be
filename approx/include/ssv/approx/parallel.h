#pragma once
/// \file
/// The approximation's one thread pool idiom: indices or index ranges spread over a few
/// workers, each writing only the output it owns, so results never depend on the thread count.

#include <functional>

namespace ssv::approx {

/// Workers for a `threads` option: itself when > 0, else std::thread::hardware_concurrency()
/// (at least 1).
int workerCount(int threads);

/// Runs `body(row)` for row = 0..rows−1 on `threads` workers (0 = hardware concurrency),
/// dynamic assignment. `body` must only write state owned by its row.
void parallelRows(int rows, int threads, const std::function<void(int)>& body);

/// Splits [0, count) into ranges of `chunk` indices (the last one shorter) and runs
/// `body(chunkIndex, begin, end)` for each through parallelRows.
void parallelRanges(int count, int chunk, int threads,
                    const std::function<void(int, int, int)>& body);

}  // namespace ssv::approx
