// Triangle adjacency, surface clean-up and triangle → medial mapping (triangle_mapping.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>
#include <string>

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

// Seeded fuzzing of the one-pass clean-up: random blob labellings (a few seeds grown over
// the triangle adjacency, then salt noise) on a sphere; afterwards every label is one
// connected piece of at least minArea (several labels exist, so each has a neighbour), the
// clean-up is idempotent, and the island hand-over is checked by hand on a tiny case below.
TEST(CleanSurfaceRegions, FuzzedLabelsAreConnectedLargeEnoughAndIdempotent) {
  const TriangleMesh m = makeIcosphere(Vec3::Zero(), 1.0, 3);
  const auto nb = triangleNeighbors(m);
  const int T = m.numTriangles();
  double total = 0.0;
  for (int t = 0; t < T; ++t) total += m.triangleArea(t);
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    Rng rng(seed);
    const int k = 2 + int(rng.below(12));
    std::vector<int> labels(std::size_t(T), -1), front;
    for (int i = 0; i < k; ++i) {
      const int t = int(rng.below(std::uint64_t(T)));
      if (labels[std::size_t(t)] < 0) {
        labels[std::size_t(t)] = i;
        front.push_back(t);
      }
    }
    for (std::size_t f = 0; f < front.size(); ++f)  // BFS growth of the blobs
      for (int u : nb[std::size_t(front[f])])
        if (labels[std::size_t(u)] < 0) {
          labels[std::size_t(u)] = labels[std::size_t(front[f])];
          front.push_back(u);
        }
    for (int& l : labels)
      if (rng.below(6) == 0) l = int(rng.below(std::uint64_t(k + 5)));
    const double minArea = 0.01 * double(rng.below(8));
    const int passes = int(rng.below(3));
    std::vector<int> out = labels;
    const int n = cleanSurfaceRegions(m, out, minArea, passes);
    SCOPED_TRACE("seed " + std::to_string(seed));
    expectConnectedCompact(m, out, n);
    std::vector<double> area(std::size_t(n), 0.0);
    for (int t = 0; t < T; ++t) area[std::size_t(out[std::size_t(t)])] += m.triangleArea(t);
    if (n > 1) {
      for (double a : area) EXPECT_GE(a, minArea * total);
    }
    std::vector<int> twice = out;
    EXPECT_EQ(cleanSurfaceRegions(m, twice, minArea, 0), n);
    EXPECT_EQ(twice, out);
    std::vector<int> again = labels;
    cleanSurfaceRegions(m, again, minArea, passes);
    EXPECT_EQ(again, out);
  }
}

// Hand-made: a strip of 2·8 triangles (unit quads 0..7 along x), labels by quad.
TEST(CleanSurfaceRegions, IslandsFirstThenSmallLabelsToTheLongestBoundary) {
  TriangleMesh m;
  for (int i = 0; i <= 8; ++i) {
    m.vertices.push_back(Vec3(i, 0, 0));
    m.vertices.push_back(Vec3(i, 1, 0));
  }
  for (int i = 0; i < 8; ++i) {
    const int a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
    m.triangles.push_back({a, c, d});  // triangle 2i: its edge x = i+1 faces quad i+1
    m.triangles.push_back({a, d, b});  // triangle 2i+1: its edge x = i faces quad i−1
  }
  auto byQuad = [](const std::array<int, 8>& q) {
    std::vector<int> l;
    for (int x : q) l.insert(l.end(), {x, x});
    return l;
  };
  // A A A B A A C C: A's smaller piece (quads 4–5) is an island; it shares one unit edge with
  // B and one with C, the tie goes to the lower label B. Then every label has ≥ 2/8 > 0.2.
  std::vector<int> labels = byQuad({0, 0, 0, 1, 0, 0, 2, 2});
  EXPECT_EQ(cleanSurfaceRegions(m, labels, 0.2, 0), 3);
  for (int t = 0; t < 16; ++t) EXPECT_EQ(labels[std::size_t(t)], t < 6 ? 0 : t < 12 ? 1 : 2) << t;
  // A A A B C C C C with triangle 7 (quad 3's left half) made C: triangle 7 is an island of
  // C touching A (unit edge) and B (the diagonal, √2) → B. Then B is quad 3 (1/8 < 0.2)
  // with one unit edge to A and one to C: the tie goes to the lower label A.
  labels = byQuad({0, 0, 0, 1, 2, 2, 2, 2});
  labels[7] = 2;
  EXPECT_EQ(cleanSurfaceRegions(m, labels, 0.2, 0), 2);
  for (int t = 0; t < 16; ++t) EXPECT_EQ(labels[std::size_t(t)], t < 8 ? 0 : 1) << t;
  // With triangle 6 made C instead it is part of C's main piece (its right edge faces quad
  // 4); B = triangle 7 (1/16) touches A (unit edge) and C (the diagonal, √2) → C.
  labels = byQuad({0, 0, 0, 1, 2, 2, 2, 2});
  labels[6] = 2;
  EXPECT_EQ(cleanSurfaceRegions(m, labels, 0.2, 0), 2);
  for (int t = 0; t < 16; ++t) EXPECT_EQ(labels[std::size_t(t)], t < 6 ? 0 : 1) << t;
  // A A B B B B B B: A (2/8 = 0.25) stays at 0.2 and goes to B at 0.3.
  labels = byQuad({0, 0, 1, 1, 1, 1, 1, 1});
  EXPECT_EQ(cleanSurfaceRegions(m, labels, 0.2, 0), 2);
  EXPECT_EQ(cleanSurfaceRegions(m, labels, 0.3, 0), 1);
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
