// Exact closest-point queries of the 4-wide float-culled BVH (triangle_bvh.cpp) against brute
// force over all triangles, bit for bit, including ties, degenerate triangles and far points.
#include "ssv/approx/triangle_bvh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ssv/geometry/mesh_primitives.h"
#include "ssv/geometry/random.h"

namespace ssv::approx {
namespace {

// Brute force with the documented rule: minimum squared distance, ties → smaller index.
ClosestHit brute(const TriangleMesh& m, const Vec3& p) {
  ClosestHit best;
  best.distanceSquared = std::numeric_limits<double>::infinity();
  for (int t = 0; t < m.numTriangles(); ++t) {
    const auto& tr = m.triangles[std::size_t(t)];
    const Vec3 q = closestPointOnTriangle(p, m.vertices[std::size_t(tr[0])],
                                          m.vertices[std::size_t(tr[1])],
                                          m.vertices[std::size_t(tr[2])]);
    const double d2 = (q - p).squaredNorm();
    if (d2 < best.distanceSquared) {
      best.distanceSquared = d2;
      best.point = q;
      best.triangle = t;
    }
  }
  return best;
}

void expectSame(const ClosestHit& a, const ClosestHit& b, const Vec3& p) {
  EXPECT_EQ(a.distanceSquared, b.distanceSquared) << p.transpose();
  EXPECT_EQ(a.triangle, b.triangle) << p.transpose();
  EXPECT_EQ(a.point, b.point) << p.transpose();
}

TEST(TriangleBvh, BitwiseBruteForceOnTorusWithAnyHint) {
  const TriangleMesh m = makeTorus(1.0, 0.3, 40, 12);
  const TriangleBvh bvh(m);
  Rng rng(11);
  for (int s = 0; s < 400; ++s) {
    const Vec3 p(rng.uniform(-1.6, 1.6), rng.uniform(-1.6, 1.6), rng.uniform(-0.7, 0.7));
    const ClosestHit ref = brute(m, p);
    expectSame(bvh.closest(p), ref, p);
    expectSame(bvh.closest(p, int(rng.below(std::uint64_t(m.numTriangles())))), ref, p);
    const int hints[3] = {-1, ref.triangle, int(rng.below(std::uint64_t(m.numTriangles())))};
    expectSame(bvh.closest(p, hints, 3), ref, p);
  }
}

// Above 8192 triangles the build splits the root and builds its two subtrees on two threads;
// the answers must be the brute-force ones and the same as a one-thread build.
TEST(TriangleBvh, ParallelBuildMatchesBruteForceAndOneThread) {
  const TriangleMesh m = makeTorus(1.0, 0.3, 160, 40);  // 12 800 triangles
  ASSERT_GT(m.numTriangles(), 8192);
  const TriangleBvh one(m, 1), two(m, 2);
  Rng rng(5);
  for (int s = 0; s < 200; ++s) {
    const Vec3 p(rng.uniform(-1.6, 1.6), rng.uniform(-1.6, 1.6), rng.uniform(-0.7, 0.7));
    const ClosestHit ref = brute(m, p);
    expectSame(one.closest(p), ref, p);
    expectSame(two.closest(p), ref, p);
  }
}

TEST(TriangleBvh, TiesGoToTheSmallerIndex) {
  // The centre of an icosphere is (nearly) equidistant to everything; a vertex direction gives
  // exact ties between the triangles sharing that vertex.
  const TriangleMesh m = makeIcosphere(Vec3::Zero(), 1.0, 3);
  const TriangleBvh bvh(m);
  for (std::size_t v = 0; v < m.vertices.size(); v += 7) {
    const Vec3 p = 1.5 * m.vertices[v];  // outside, closest feature = that vertex
    const ClosestHit ref = brute(m, p);
    EXPECT_EQ(ref.point, m.vertices[v]);
    expectSame(bvh.closest(p), ref, p);
    expectSame(bvh.closest(p, m.numTriangles() - 1), ref, p);
  }
  expectSame(bvh.closest(Vec3::Zero()), brute(m, Vec3::Zero()), Vec3::Zero());
}

TEST(TriangleBvh, RandomSoupWithDegenerateTrianglesAndFarPoints) {
  Rng rng(5);
  TriangleMesh m;
  for (int t = 0; t < 300; ++t) {
    const Vec3 c(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
    const int base = int(m.vertices.size());
    for (int k = 0; k < 3; ++k)
      m.vertices.push_back(c + Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)));
    if (t % 10 == 0) m.vertices[std::size_t(base + 2)] = m.vertices[std::size_t(base + 1)];  // needle
    if (t % 17 == 0) m.vertices[std::size_t(base + 1)] = m.vertices[std::size_t(base)];
    m.triangles.push_back({base, base + 1, base + 2});
  }
  const TriangleBvh bvh(m);
  EXPECT_EQ(bvh.triangleCount(), 300);
  for (int s = 0; s < 300; ++s) {
    const double r = s < 100 ? 7.0 : (s < 200 ? 1e3 : 1e7);  // inside, far, very far
    const Vec3 p(rng.uniform(-r, r), rng.uniform(-r, r), rng.uniform(-r, r));
    expectSame(bvh.closest(p, s % 300), brute(m, p), p);
  }
}

TEST(TriangleBvh, PacketsMatchBruteForceBitForBit) {
  // Packets of neighbouring grid points (as the distance field queries them), of scattered
  // and far points, partial packets, and hints that are wrong, missing or exact.
  const TriangleMesh m = makeTorus(1.0, 0.3, 48, 16);
  const TriangleBvh bvh(m);
  Rng rng(23);
  for (int s = 0; s < 300; ++s) {
    const int count = 1 + s % TriangleBvh::kPacket;
    Vec3 pts[TriangleBvh::kPacket];
    int hints[4 * TriangleBvh::kPacket];
    const Vec3 start(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-0.5, 0.5));
    for (int i = 0; i < count; ++i) {
      if (s % 5 == 4) {  // scattered, some far away
        const double r = i % 2 ? 2.0 : 1e4;
        pts[i] = Vec3(rng.uniform(-r, r), rng.uniform(-r, r), rng.uniform(-r, r));
      } else {
        pts[i] = start + Vec3(0.03 * i, 0.0, 0.0);
      }
      for (int h = 0; h < 4; ++h)
        hints[4 * i + h] = h == 0 ? int(rng.below(std::uint64_t(m.numTriangles()))) : -1;
      if (s % 3 == 0) hints[4 * i + 1] = brute(m, pts[i]).triangle;
    }
    ClosestHit out[TriangleBvh::kPacket];
    bvh.closestPacket(pts, count, hints, out);
    for (int i = 0; i < count; ++i) {
      const ClosestHit ref = brute(m, pts[i]);
      expectSame(out[i], ref, pts[i]);
      expectSame(bvh.closest(pts[i], hints + 4 * i, 4), ref, pts[i]);
    }
  }
}

TEST(TriangleBvh, EmptyAndSingleTriangle) {
  const TriangleMesh empty;
  const TriangleBvh e(empty);
  EXPECT_EQ(e.closest(Vec3(1, 2, 3)).triangle, -1);
  TriangleMesh one;
  one.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  one.triangles = {{0, 1, 2}};
  const TriangleBvh b(one);
  const ClosestHit h = b.closest(Vec3(0.25, 0.25, 2.0));
  EXPECT_EQ(h.triangle, 0);
  EXPECT_DOUBLE_EQ(h.distanceSquared, 4.0);
  EXPECT_TRUE(h.point.isApprox(Vec3(0.25, 0.25, 0.0)));
  const Vec3 pts[2] = {Vec3(0.25, 0.25, 2.0), Vec3(5, 5, 5)};
  const int hints[8] = {-1, -1, -1, -1, 0, -1, -1, -1};
  ClosestHit out[2];
  b.closestPacket(pts, 2, hints, out);
  expectSame(out[0], h, pts[0]);
  expectSame(out[1], b.closest(pts[1]), pts[1]);
  e.closestPacket(pts, 2, hints, out);
  EXPECT_EQ(out[0].triangle, -1);
  EXPECT_EQ(out[1].triangle, -1);
}

}  // namespace
}  // namespace ssv::approx
