// Exact distance field / closest-point transform (distance_field.cpp, triangle_bvh.cpp)
// against brute force over all triangles.
#include "ssv/approx/distance_field.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ssv/approx/triangle_bvh.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/geometry/random.h"

namespace ssv::approx {
namespace {

double bruteDistance(const TriangleMesh& m, const Vec3& p) {
  double best = 1e300;
  for (const auto& t : m.triangles) {
    const Vec3 q =
        closestPointOnTriangle(p, m.vertices[std::size_t(t[0])], m.vertices[std::size_t(t[1])],
                               m.vertices[std::size_t(t[2])]);
    best = std::min(best, (q - p).norm());
  }
  return best;
}

TEST(TriangleBvh, ClosestPointOnTriangleRegions) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(closestPointOnTriangle(Vec3(0.2, 0.2, 3), a, b, c).isApprox(Vec3(0.2, 0.2, 0)));
  EXPECT_TRUE(closestPointOnTriangle(Vec3(-1, -1, 0), a, b, c).isApprox(a));
  EXPECT_TRUE(closestPointOnTriangle(Vec3(0.5, -2, 1), a, b, c).isApprox(Vec3(0.5, 0, 0)));
  EXPECT_TRUE(closestPointOnTriangle(Vec3(1, 1, 0), a, b, c).isApprox(Vec3(0.5, 0.5, 0)));
}

TEST(TriangleBvh, MatchesBruteForceOnRandomPoints) {
  const TriangleMesh m = makeTorus(1.0, 0.3, 40, 12);
  const TriangleBvh bvh(m);
  Rng rng(3);
  for (int s = 0; s < 300; ++s) {
    const Vec3 p(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-0.6, 0.6));
    const ClosestHit h = bvh.closest(p, int(rng.below(std::uint64_t(m.numTriangles()))));
    EXPECT_NEAR(std::sqrt(h.distanceSquared), bruteDistance(m, p), 1e-12);
    ASSERT_GE(h.triangle, 0);
    EXPECT_NEAR((h.point - p).norm(), std::sqrt(h.distanceSquared), 1e-12);
  }
}

TEST(DistanceField, ExactAgainstBruteForceAndAnalytic) {
  const TriangleMesh m = makeDumbbell(0.5, 0.2, 1.0, 24);
  DistanceFieldOptions o;
  o.grid = 32;
  const DistanceField f = computeDistanceField(m, o);
  ASSERT_GT(f.interiorCount(), 100);
  for (int c = 0; c < f.interiorCount(); c += 7) {
    int i, j, k;
    f.grid.coords(f.cell[std::size_t(c)], &i, &j, &k);
    const Vec3 x = f.grid.center(i, j, k);
    EXPECT_NEAR(f.distance[std::size_t(c)], bruteDistance(m, x), 1e-12);
    EXPECT_NEAR((f.closestPoint[std::size_t(c)] - x).norm(), f.distance[std::size_t(c)], 1e-12);
  }
}

TEST(DistanceField, SphereDistanceIsRadiusMinusOffset) {
  const TriangleMesh m = makeIcosphere(Vec3::Zero(), 1.0, 5);
  DistanceFieldOptions o;
  o.grid = 24;
  const DistanceField f = computeDistanceField(m, o);
  for (int c = 0; c < f.interiorCount(); ++c) {
    int i, j, k;
    f.grid.coords(f.cell[std::size_t(c)], &i, &j, &k);
    EXPECT_NEAR(f.distance[std::size_t(c)], 1.0 - f.grid.center(i, j, k).norm(), 2e-3);
  }
}

// Two boxes with a gap narrower than a cell between them: every cell around the gap's faces
// is interior, yet the faces are boundary (the winding number in the gap is 0) and must stay in
// the closest-point search; a face inside the other box's volume (an overlap) must not.
TEST(DistanceField, KeepsTheFacesOfGapsNarrowerThanACellAndDropsBuriedOnes) {
  const double gap = 0.0375;  // 0.3 cells at grid 16 over x ∈ [−1, 1]
  const TriangleMesh m =
      concatenate(makeBox(Vec3(-0.5 - gap / 4, 0, 0), Vec3(0.5 - gap / 4, 0.5, 0.5)),
                  makeBox(Vec3(0.5 + gap / 4, 0, 0), Vec3(0.5 - gap / 4, 0.5, 0.5)));
  DistanceFieldOptions o;
  o.grid = 16;
  const DistanceField f = computeDistanceField(m, o);
  ASSERT_NEAR(f.grid.cellSize, 0.125, 1e-12);
  int nearGap = 0;
  for (int c = 0; c < f.interiorCount(); ++c) {
    int i, j, k;
    f.grid.coords(f.cell[std::size_t(c)], &i, &j, &k);
    const Vec3 x = f.grid.center(i, j, k);
    ASSERT_NEAR(f.distance[std::size_t(c)], bruteDistance(m, x), 1e-12) << x.transpose();
    nearGap +=
        std::abs(std::abs(x.x()) - 0.0625) < 1e-9 && std::abs(x.y()) < 0.3 && std::abs(x.z()) < 0.3;
  }
  EXPECT_GT(nearGap, 10);  // cells whose closest face is a gap face (0.04375 away)

  // Overlapping boxes: the faces of each inside the other are buried.
  const TriangleMesh u = concatenate(makeBox(Vec3(-0.3, 0, 0), Vec3(0.6, 0.5, 0.5)),
                                     makeBox(Vec3(0.3, 0, 0), Vec3(0.6, 0.5, 0.5)));
  const DistanceField fu = computeDistanceField(u, o);
  for (int c = 0; c < fu.interiorCount(); ++c) {
    int i, j, k;
    fu.grid.coords(fu.cell[std::size_t(c)], &i, &j, &k);
    const Vec3 x = fu.grid.center(i, j, k);
    const Vec3 d = Vec3(0.9, 0.5, 0.5) - x.cwiseAbs();  // the union [−0.9, 0.9]×[−0.5, 0.5]²
    ASSERT_NEAR(fu.distance[std::size_t(c)], d.minCoeff(), 1e-12) << x.transpose();
  }
}

TEST(DistanceField, SameResultForAnyThreadCount) {
  const TriangleMesh m = makeTorus(1.0, 0.35, 32, 12);
  DistanceFieldOptions o;
  o.grid = 40;
  o.threads = 1;
  const DistanceField a = computeDistanceField(m, o);
  o.threads = 2;
  const DistanceField b = computeDistanceField(m, o);
  o.threads = 5;
  const DistanceField c = computeDistanceField(m, o);
  EXPECT_EQ(a.distance, b.distance);
  EXPECT_EQ(a.closestTriangle, b.closestTriangle);
  EXPECT_EQ(a.distance, c.distance);
}

}  // namespace
}  // namespace ssv::approx
