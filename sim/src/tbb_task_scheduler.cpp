#include "tbb_task_scheduler.h"

#if BT_THREADSAFE

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <vector>

#include "ssv/geometry/assert.h"

namespace ssv::sim::detail {
namespace {

// btParallelFor's ranges run as TBB tasks of at least `grainSize` indices each, in the arena of
// the calling thread. btParallelSum adds the range's per-index sums in index order, so a sum
// (the solver's residual) is the same whatever the thread count and the split.
class TbbTaskScheduler final : public btITaskScheduler {
  /// parallelSum keeps up to this many per-index sums on the stack (8 kB in double).
  static constexpr size_t kStackSums = 1024;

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
    // The per-index sums on the stack when they fit (the solver calls this every iteration:
    // no allocation in the step), else on the heap. Not thread_local: a waiting thread may run
    // another parallelSum's tasks.
    const auto n = static_cast<size_t>(iEnd - iBegin);
    std::array<btScalar, kStackSums> onStack;
    std::vector<btScalar> onHeap(n > kStackSums ? n : 0);
    btScalar* part = n > kStackSums ? onHeap.data() : onStack.data();
    const auto grain = static_cast<size_t>(std::max(1, grainSize));
    tbb::parallel_for(tbb::blocked_range<int>(iBegin, iEnd, grain),
                      [&](const tbb::blocked_range<int>& r) {
                        for (int i = r.begin(); i != r.end(); ++i)
                          part[static_cast<size_t>(i - iBegin)] = body.sumLoop(i, i + 1);
                      });
    btScalar sum(0);
    for (size_t i = 0; i < n; ++i) sum += part[i];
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
