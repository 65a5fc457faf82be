// Exact nearest-point queries of the fit's warm-started tree (approx/src/nearest_tree.h)
// against brute force, bit for bit on the squared distance, with good, bad and missing hints;
// the slot returned holds a nearest point.
#include "../../approx/src/nearest_tree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "ssv/geometry/random.h"

namespace ssv::approx {
namespace {

// The documented distance: ((qx−px)² + (qy−py)²) + (qz−pz)², minimum over all points.
double bruteNearest(const std::vector<Vec3>& pts, const Vec3& q) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& p : pts) {
    const double dx = q.x() - p.x(), dy = q.y() - p.y(), dz = q.z() - p.z();
    double r = dx * dx;
    r += dy * dy;
    r += dz * dz;
    best = std::min(best, r);
  }
  return best;
}

TEST(NearestTree, BitwiseBruteForceWithWarmStarts) {
  Rng rng(7);
  // Up to 64 leaves the queries scan the leaf boxes (flat), beyond it they walk the tree: sizes
  // on both sides.
  for (int n : {1, 2, 15, 16, 17, 33, 47, 48, 49, 95, 96, 97, 193, 500, 3000, 9000}) {
    std::vector<Vec3> pts;
    for (int i = 0; i < n; ++i) {
      // Points on a wavy sheet (like surface vertices), some duplicated and on grid lines.
      const double u = rng.uniform(-1, 1), v = rng.uniform(-1, 1);
      pts.emplace_back(i % 7 == 0 ? std::round(u * 8) / 8 : u, v, 0.1 * std::sin(3 * u));
      if (i % 11 == 0) pts.push_back(pts.back());
    }
    for (bool avx2 : {true, false}) {  // the AVX2 scan where the CPU has it, and SSE2
      const detail::NearestTree tree(pts, avx2);
      ASSERT_EQ(tree.size(), int(pts.size()));
      std::vector<int> hint(40, -1);
      Vec3 q0(0.1, -0.2, 0.3);
      for (int step = 0; step < 60; ++step) {
        for (int k = 0; k < 40; ++k) {
          // A "sample" moving a little per step (warm start), jumping sometimes, far now and then.
          const double far = (k % 13 == 0) ? 50.0 : 1.0;
          const Vec3 q =
              q0 + far * Vec3(0.05 * k - 1.0, 0.02 * step - 0.5, 0.3 * std::cos(k + 0.1 * step));
          if (k % 17 == 5) hint[std::size_t(k)] = int(rng.below(std::uint64_t(tree.size())));
          const double d = tree.nearestSquared(q, &hint[std::size_t(k)]);
          ASSERT_EQ(d, bruteNearest(pts, q)) << n << " " << step << " " << k;
          ASSERT_GE(hint[std::size_t(k)], 0);
          // The returned slot holds a nearest point (the next query's hint).
          ASSERT_EQ(bruteNearest({tree.slotPoint(hint[std::size_t(k)])}, q), d)
              << n << " " << step << " " << k;
        }
      }
    }
  }
}

TEST(NearestTree, Empty) {
  const detail::NearestTree tree(std::vector<Vec3>{});
  EXPECT_TRUE(tree.empty());
  int slot = 3;
  EXPECT_EQ(tree.nearestSquared(Vec3(1, 2, 3), &slot), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace ssv::approx
