// parallelRows / parallelRanges (parallel.h): every index exactly once, ranges and their
// indices as documented, any thread count.
#include "ssv/approx/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <new>
#include <stdexcept>
#include <vector>

namespace ssv::approx {
namespace {

TEST(Parallel, RangesCoverEveryIndexOnceWithTheirChunkIndex) {
  for (int threads : {1, 2, 3}) {
    for (int count : {0, 1, 255, 256, 257, 1000}) {
      std::vector<std::atomic<int>> seen(std::size_t(count) + 1);
      std::vector<std::atomic<int>> chunkOf(std::size_t(count) + 1);
      parallelRanges(count, 256, threads, [&](int c, int begin, int end) {
        EXPECT_EQ(begin, 256 * c);
        EXPECT_LT(begin, end);
        EXPECT_LE(end - begin, 256);
        for (int i = begin; i < end; ++i) {
          seen[std::size_t(i)].fetch_add(1);
          chunkOf[std::size_t(i)].store(c);
        }
      });
      for (int i = 0; i < count; ++i) {
        ASSERT_EQ(seen[std::size_t(i)].load(), 1) << "count " << count << " index " << i;
        ASSERT_EQ(chunkOf[std::size_t(i)].load(), i / 256);
      }
    }
  }
}

TEST(Parallel, RowsRunEveryRowOnceAndWorkerCountResolvesZero) {
  std::vector<std::atomic<int>> seen(100);
  parallelRows(100, 2, [&](int r) { seen[std::size_t(r)].fetch_add(1); });
  for (const auto& s : seen) EXPECT_EQ(s.load(), 1);
  EXPECT_EQ(workerCount(3), 3);
  EXPECT_GE(workerCount(0), 1);
}

TEST(Parallel, AWorkersExceptionReachesTheCaller) {
  // std::bad_alloc in one row (on a worker thread or the caller's) is rethrown by
  // parallelRows, not std::terminate; the other workers stop taking rows.
  for (int threads : {1, 2, 4}) {
    std::atomic<int> ran{0};
    EXPECT_THROW(parallelRows(10000, threads,
                              [&](int r) {
                                ran.fetch_add(1);
                                if (r == 37) throw std::bad_alloc();
                              }),
                 std::bad_alloc)
        << threads << " threads";
    EXPECT_LT(ran.load(), 10000) << threads << " threads";
  }
  EXPECT_THROW(parallelRanges(100, 7, 3,
                              [](int, int b, int) {
                                if (b >= 50) throw std::runtime_error("range");
                              }),
               std::runtime_error);
}

}  // namespace
}  // namespace ssv::approx
