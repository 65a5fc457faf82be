// The canonical half-edge order (approx/src/half_edges.h) against a comparison sort by
// (lo, hi, tri, k), on a mesh with short buckets and a fan whose apex has a long one.
#include "../../approx/src/half_edges.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>
#include <vector>

#include "ssv/geometry/random.h"

namespace ssv::approx {
namespace {

TEST(SortedHalfEdges, MatchesAComparisonSort) {
  TriangleMesh mesh;
  Rng rng(5);
  for (int i = 0; i < 300; ++i) mesh.vertices.emplace_back(rng.uniform(0, 1), rng.uniform(0, 1), 0);
  for (int t = 0; t < 400; ++t)  // random triangles: buckets of a few edges each
    mesh.triangles.push_back({int(rng.below(300)), int(rng.below(300)), int(rng.below(300))});
  for (int i = 1; i < 120; ++i)  // a fan around vertex 0: its bucket holds over 200 edges
    mesh.triangles.push_back({0, 1 + (i * 7) % 299, 1 + (i * 13) % 299});
  const std::vector<detail::HalfEdge> he = detail::sortedHalfEdges(mesh);
  std::vector<detail::HalfEdge> ref;
  for (int t = 0; t < mesh.numTriangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int u = mesh.triangles[std::size_t(t)][std::size_t(k)];
      const int v = mesh.triangles[std::size_t(t)][std::size_t((k + 1) % 3)];
      ref.push_back({std::min(u, v), std::max(u, v), t, k, u < v});
    }
  std::sort(ref.begin(), ref.end(), [](const detail::HalfEdge& a, const detail::HalfEdge& b) {
    return std::tie(a.lo, a.hi, a.tri, a.k) < std::tie(b.lo, b.hi, b.tri, b.k);
  });
  ASSERT_EQ(he.size(), ref.size());
  int longest = 0;
  for (std::size_t i = 0; i < he.size(); ++i) {
    EXPECT_EQ(he[i].lo, ref[i].lo) << i;
    EXPECT_EQ(he[i].hi, ref[i].hi) << i;
    EXPECT_EQ(he[i].tri, ref[i].tri) << i;
    EXPECT_EQ(he[i].k, ref[i].k) << i;
    EXPECT_EQ(he[i].forward, ref[i].forward) << i;
    if (he[i].lo == 0) ++longest;
  }
  EXPECT_GT(longest, 32);  // the long bucket's path ran
}

}  // namespace
}  // namespace ssv::approx
