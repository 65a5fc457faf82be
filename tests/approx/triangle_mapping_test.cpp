// Triangle adjacency, surface clean-up and triangle → medial mapping (triangle_mapping.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "ssv/approx/medial_segmentation.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/geometry/random.h"

namespace ssv::approx {
namespace {

bool sharesEdge(const TriangleMesh& m, int t, int e, int u) {
  const auto& a = m.triangles[std::size_t(t)];
  const int v0 = a[std::size_t(e)], v1 = a[std::size_t((e + 1) % 3)];
  const auto& b = m.triangles[std::size_t(u)];
  const bool h0 = std::find(b.begin(), b.end(), v0) != b.end();
  const bool h1 = std::find(b.begin(), b.end(), v1) != b.end();
  return h0 && h1;
}

TEST(TriangleNeighbors, MatchesBruteForceOnClosedMeshes) {
  for (const TriangleMesh& m : {makeIcosphere(Vec3::Zero(), 1.0, 2), makeTorus(1.0, 0.3, 16, 8),
                                makeCapsule(Vec3(0, 0, 0), Vec3(1, 0, 0), 0.3, 12, 4)}) {
    const auto nb = triangleNeighbors(m);
    ASSERT_EQ(int(nb.size()), m.numTriangles());
    for (int t = 0; t < m.numTriangles(); ++t)
      for (int e = 0; e < 3; ++e) {
        // Brute force: the unique other triangle containing edge e.
        int other = -1, count = 0;
        for (int u = 0; u < m.numTriangles(); ++u)
          if (u != t && sharesEdge(m, t, e, u)) {
            other = u;
            ++count;
          }
        ASSERT_EQ(count, 1);
        EXPECT_EQ(nb[std::size_t(t)][std::size_t(e)], other);
      }
  }
}

TEST(TriangleNeighbors, BoundaryEdgesAreMinusOne) {
  TriangleMesh m;
  m.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)};
  m.triangles = {{0, 1, 2}, {2, 1, 3}};
  const auto nb = triangleNeighbors(m);
  EXPECT_EQ(nb[0][0], -1);
  EXPECT_EQ(nb[0][1], 1);
  EXPECT_EQ(nb[0][2], -1);
  EXPECT_EQ(nb[1][0], 0);
  EXPECT_EQ(nb[1][1], -1);
  EXPECT_EQ(nb[1][2], -1);
}

// Every label is one edge-connected piece; labels are 0..n−1 in order of first triangle.
void expectConnectedCompact(const TriangleMesh& m, const std::vector<int>& labels, int n) {
  const auto nb = triangleNeighbors(m);
  int next = 0;
  for (int l : labels) {
    ASSERT_GE(l, 0);
    ASSERT_LT(l, n);
    if (l == next) ++next;
    ASSERT_LT(l, next) << "labels not in order of first triangle";
  }
  EXPECT_EQ(next, n);
  std::vector<int> seen(labels.size(), 0);
  std::set<int> done;
  for (std::size_t t = 0; t < labels.size(); ++t) {
    if (seen[t]) continue;
    EXPECT_TRUE(done.insert(labels[t]).second) << "label " << labels[t] << " has two pieces";
    std::vector<int> stack{int(t)};
    seen[t] = 1;
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      for (int v : nb[std::size_t(u)])
        if (v >= 0 && !seen[std::size_t(v)] && labels[std::size_t(v)] == labels[std::size_t(u)]) {
          seen[std::size_t(v)] = 1;
          stack.push_back(v);
        }
    }
  }
}

TEST(CleanSurfaceRegions, NoisyLabelsBecomeConnectedAndLargeEnough) {
  const TriangleMesh m = makeIcosphere(Vec3::Zero(), 1.0, 3);
  Rng rng(7);
  std::vector<int> labels(m.triangles.size());
  for (std::size_t t = 0; t < labels.size(); ++t) {
    const Vec3 c = m.triangleCentroid(int(t));
    labels[t] = (c.x() > 0 ? 1 : 0) + (c.y() > 0.3 ? 2 : 0);  // four patches
    if (rng.below(10) == 0) labels[t] = int(rng.below(4)) + 10;  // noise
  }
  const int n = cleanSurfaceRegions(m, labels, 0.05, 2);
  EXPECT_EQ(n, 4);
  expectConnectedCompact(m, labels, n);
  std::vector<double> area(std::size_t(n), 0.0);
  double total = 0.0;
  for (int t = 0; t < m.numTriangles(); ++t) {
    area[std::size_t(labels[std::size_t(t)])] += m.triangleArea(t);
    total += m.triangleArea(t);
  }
  for (double a : area) EXPECT_GE(a, 0.05 * total);
  // Deterministic: a second run on the same input gives the same labels.
  std::vector<int> again(m.triangles.size());
  Rng rng2(7);
  for (std::size_t t = 0; t < again.size(); ++t) {
    const Vec3 c = m.triangleCentroid(int(t));
    again[t] = (c.x() > 0 ? 1 : 0) + (c.y() > 0.3 ? 2 : 0);
    if (rng2.below(10) == 0) again[t] = int(rng2.below(4)) + 10;
  }
  cleanSurfaceRegions(m, again, 0.05, 2);
  EXPECT_EQ(again, labels);
}

TEST(CleanSurfaceRegions, TwoComponentsKeepTheirLabels) {
  TriangleMesh a = makeIcosphere(Vec3::Zero(), 1.0, 2);
  const TriangleMesh b = makeIcosphere(Vec3(5, 0, 0), 0.5, 2);
  const int off = int(a.vertices.size());
  const int ta = a.numTriangles();
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) a.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  std::vector<int> labels(a.triangles.size(), 0);
  const int n = cleanSurfaceRegions(a, labels, 0.3, 1);  // one label on two components
  EXPECT_EQ(n, 2);  // the smaller component has no neighbouring label: it gets its own
  for (int t = 0; t < a.numTriangles(); ++t) EXPECT_EQ(labels[std::size_t(t)], t < ta ? 0 : 1);
}

TEST(MapTrianglesToMedial, CapsuleTrianglesMapToTheirOwnPartOfTheAxis) {
  const TriangleMesh m = makeCapsule(Vec3(-1, 0, 0), Vec3(1, 0, 0), 0.3, 24, 6);
  DistanceFieldOptions fo;
  fo.grid = 40;
  const DistanceField f = computeDistanceField(m, fo);
  const MedialAxis ma = computeMedialAxis(f);
  ASSERT_GT(ma.size(), 10);
  const std::vector<int> owner = mapTrianglesToMedial(m, f, ma);
  ASSERT_EQ(int(owner.size()), m.numTriangles());
  const double h = f.grid.cellSize;
  for (int t = 0; t < m.numTriangles(); ++t) {
    const int o = owner[std::size_t(t)];
    ASSERT_GE(o, 0);
    ASSERT_LT(o, ma.size());
    const Vec3 c = m.triangleCentroid(t);
    const Vec3& x = ma.points[std::size_t(o)];
    // The owning ball touches the triangle (within the grid resolution) ...
    EXPECT_LT(std::abs((c - x).norm() - ma.radius[std::size_t(o)]), 2.0 * h);
    // ... and sits beside it along the axis (cylinder part: same x within a few cells).
    if (std::abs(c.x()) < 0.9) {
      EXPECT_LT(std::abs(c.x() - x.x()), 3.0 * h) << t;
    }
  }
  const std::vector<int> none = mapTrianglesToMedial(m, f, MedialAxis{});
  ASSERT_EQ(none.size(), m.triangles.size());
  for (int o : none) EXPECT_EQ(o, -1);
}

}  // namespace
}  // namespace ssv::approx
