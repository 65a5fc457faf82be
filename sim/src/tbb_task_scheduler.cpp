#include "tbb_task_scheduler.h"

#if BT_THREADSAFE

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <vector>

#include "ssv/geometry/assert.h"

namespace ssv::sim::detail {
namespace {

// btParallelFor's ranges run as TBB tasks of at least `grainSize` indices each, in the arena of
// the calling thread. btParallelSum adds the range's per-index sums in index order, so a sum
// (the solver's residual) is the same whatever the thread count and the split.
class TbbTaskScheduler final : public btITaskScheduler {
 public:
  TbbTaskScheduler() : btITaskScheduler("ssv-tbb") {}

  int getMaxNumThreads() const override { return std::max(1, tbb::info::default_concurrency()); }
  /// The concurrency of the calling thread's arena (a World's `threads`).
  int getNumThreads() const override {
    return std::max(1, tbb::this_task_arena::max_concurrency());
  }
  /// The thread count belongs to each World's arena: nothing to set here.
  void setNumThreads(int /*numThreads*/) override {}

  void parallelFor(int iBegin, int iEnd, int grainSize, const btIParallelForBody& body) override {
    if (iEnd <= iBegin) return;
    const auto grain = static_cast<size_t>(std::max(1, grainSize));
    tbb::parallel_for(
        tbb::blocked_range<int>(iBegin, iEnd, grain),
        [&body](const tbb::blocked_range<int>& r) { body.forLoop(r.begin(), r.end()); });
  }

  btScalar parallelSum(int iBegin, int iEnd, int grainSize,
                       const btIParallelSumBody& body) override {
    if (iEnd <= iBegin) return btScalar(0);
    std::vector<btScalar> part(static_cast<size_t>(iEnd - iBegin));
    const auto grain = static_cast<size_t>(std::max(1, grainSize));
    tbb::parallel_for(tbb::blocked_range<int>(iBegin, iEnd, grain),
                      [&](const tbb::blocked_range<int>& r) {
                        for (int i = r.begin(); i != r.end(); ++i)
                          part[static_cast<size_t>(i - iBegin)] = body.sumLoop(i, i + 1);
                      });
    btScalar sum(0);
    for (btScalar s : part) sum += s;
    return sum;
  }
};

}  // namespace

btITaskScheduler* installTbbTaskScheduler() {
  static TbbTaskScheduler scheduler;
  static const bool installed = [] {
    btSetTaskScheduler(&scheduler);
    return btGetTaskScheduler() == &scheduler;
  }();
  SSV_ASSERT(installed);
  return &scheduler;
}

}  // namespace ssv::sim::detail

#endif
