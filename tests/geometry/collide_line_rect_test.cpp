// Capsule–RSS manifolds (collide_line_rect.cpp): a capsule lying on a face, clipped at the edge.
#include <gtest/gtest.h>

#include <cmath>

#include "collide_test_util.h"

namespace ssv {
namespace {

TEST(CollideLineRect, CapsuleOnFaceIsClippedToTwoPoints) {
  const LineSSV a{{-2, 0, 0}, {0.5, 0, 0}, 0.2};
  const RectSSV b{{-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, 0.3};
  Transform x;
  x.p = Vec3(0, 0, -0.45);  // the rectangle 0.45 below the segment: overlap 0.05
  const Manifold m = collide(a, b, x);
  ASSERT_EQ(m.pointCount, 2);
  EXPECT_NEAR((m.normal - Vec3(0, 0, -1)).norm(), 0.0, 1e-15);
  const double xs[2] = {-1.0, 0.5};  // clipped by the rectangle's edge s = 0, then A's end b
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(m.points[i].separation, -0.05, 1e-15);
    EXPECT_NEAR((m.points[i].pointA - Vec3(xs[i], 0, -0.2)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((m.points[i].pointB - Vec3(xs[i], 0, -0.15)).norm(), 0.0, 1e-15);
  }
  EXPECT_EQ(m.points[0].id, (2u << 16) | 7u);  // segment interior × edge s=0
  EXPECT_EQ(m.points[1].id, (1u << 16) | 8u);  // segment end b × face
  // Swapped: the RSS as A (flipped dispatch entry) gives the same points with roles swapped.
  const Manifold w = collide(b, a, x.inverse());
  ASSERT_EQ(w.pointCount, 2);
  EXPECT_NEAR((w.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-15);
  EXPECT_EQ(w.points[1].id, (8u << 16) | 1u);
}

// A capsule 6° from a face (beyond kParallelSin, inside kLineParallelSin), its low end a 1 mm
// into the RSS, the high end b over the face too: two points, end a (gap z0 − r_a + h − r_b
// = −1 mm along n = −z) and end b over the face, whose surface point is the lowest point of its
// end circle (−z leaves the segment's normal cone at b; its projection there is
// (sin θ, 0, −cos θ)): gap L·sin θ − r_a·cos θ + h − r_b. At 20° the closest pair alone.
TEST(CollideLineRect, CapsuleSixDegreesOffTheFaceGetsBothEnds) {
  const double ra = 0.1, rb = 0.05, len = 0.18, h = ra + rb - 0.001;
  const RectSSV b{{-0.5, -0.5, 0}, {1, 0, 0}, {0, 1, 0}, rb};
  Transform x;
  x.p = Vec3(0, 0, -h);
  auto capsule = [&](double theta) {
    return LineSSV{{0, 0, 0}, {len * std::cos(theta), 0, len * std::sin(theta)}, ra};
  };
  const double theta = 6.0 * M_PI / 180.0;
  const Manifold m = collide(capsule(theta), b, x, kSpeculativeDistance);
  ASSERT_EQ(m.pointCount, 2);
  EXPECT_NEAR((m.normal - Vec3(0, 0, -1)).norm(), 0.0, 1e-12);
  const double gapFar = len * std::sin(theta) - ra * std::cos(theta) + h - rb;  // 18.4 mm
  ASSERT_LT(gapFar, kSpeculativeDistance);
  int seen = 0;
  for (int i = 0; i < 2; ++i) {
    const ManifoldPoint& p = m.points[i];
    if (p.id == ((0u << 16) | 8u)) {
      EXPECT_NEAR(p.separation, -0.001, 1e-9);
      seen |= 1;
    }
    if (p.id == ((1u << 16) | 8u)) {
      EXPECT_NEAR(p.separation, gapFar, 1e-9);
      const Vec3 end = capsule(theta).b;
      EXPECT_NEAR((p.pointA - (end + ra * Vec3(std::sin(theta), 0, -std::cos(theta)))).norm(), 0.0,
                  1e-9);
      EXPECT_NEAR((p.pointB - Vec3(end.x(), 0, -h + rb)).norm(), 0.0, 1e-9);
      seen |= 2;
    }
  }
  EXPECT_EQ(seen, 3);
  const Manifold wide = collide(capsule(20.0 * M_PI / 180.0), b, x, 0.5);
  ASSERT_EQ(wide.pointCount, 1);
  EXPECT_NEAR(wide.points[0].separation, -0.001, 1e-9);
}

TEST(CollideLineRect, TiltedCapsuleTouchesWithOneEnd) {
  const LineSSV a{{0, 0, 0}, {1, 0, 0.5}, 0.1};
  const RectSSV b{{-1, -1, 0}, {3, 0, 0}, {0, 2, 0}, 0.1};
  Transform x;
  x.p = Vec3(0, 0, -0.25);
  const Manifold m = collide(a, b, x, 0.1);
  ASSERT_EQ(m.pointCount, 1);
  EXPECT_NEAR(m.points[0].separation, 0.05, 1e-15);
  EXPECT_EQ(m.points[0].id, (0u << 16) | 8u);
}

TEST(CollideLineRect, SegmentThroughFaceUsesLeastTranslation) {
  const LineSSV a{{0.2, 0.1, -1}, {0.2, 0.1, 2}, 0.1};  // through the face at (0.2, 0.1)
  const RectSSV b{{-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, 0.1};
  const Manifold m = collide(a, b, Transform{});
  ASSERT_EQ(m.pointCount, 1);
  // Translations of B that separate the cores: −x 0.8 (its edge x = 1 past x = 0.2), −y 0.9,
  // +x 1.2, +y 1.1, −z 1, +z 2: the least is −x, depth 0.8 + r_a + r_b = 1.
  EXPECT_NEAR((m.normal - Vec3(-1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(m.points[0].separation, -1.0, 1e-14);
  // The pair: a point of the segment (x = 0.2, minus r_a) against the rectangle's edge x = +1
  // (plus r_b), which B's move along −x must clear.
  EXPECT_NEAR(m.points[0].pointB.x(), 1.0 + 0.1, 1e-14);
  EXPECT_NEAR(m.points[0].pointA.x(), 0.2 - 0.1, 1e-14);
}

}  // namespace
}  // namespace ssv
