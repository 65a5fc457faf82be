// SSVs against a static plane (collidePlaneSSV in collide_plane.cpp).
#include <gtest/gtest.h>

#include "collide_test_util.h"

namespace ssv {
namespace {

TEST(CollidePlane, SphereCapsuleRectPointCounts) {
  const Plane floor{Vec3::UnitZ(), 0.0};
  Transform x;
  x.p = Vec3(0.3, -0.2, 0.09);
  // Sphere: 1 point.
  Manifold m = collidePlaneSSV(floor, PointSSV{{0, 0, 0}, 0.1}, x);
  ASSERT_EQ(m.pointCount, 1);
  EXPECT_NEAR(m.points[0].separation, -0.01, 1e-15);
  EXPECT_NEAR((m.points[0].pointA - Vec3(0.3, -0.2, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((m.points[0].pointB - Vec3(0.3, -0.2, -0.01)).norm(), 0.0, 1e-15);
  // Capsule lying flat: 2 points (both ends).
  m = collidePlaneSSV(floor, LineSSV{{-1, 0, 0}, {1, 0, 0}, 0.1}, x);
  ASSERT_EQ(m.pointCount, 2);
  EXPECT_NEAR(m.points[0].separation, -0.01, 1e-15);
  EXPECT_NEAR(m.points[1].separation, -0.01, 1e-15);
  EXPECT_NE(m.points[0].id, m.points[1].id);
  // RSS lying flat: 4 corners.
  m = collidePlaneSSV(floor, RectSSV{{-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, 0.1}, x);
  ASSERT_EQ(m.pointCount, 4);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(m.points[i].separation, -0.01, 1e-15);
  // Tilted capsule: end b touches; end a's point is its surface point nearest the floor
  // (perpendicular to the axis), gap 2 sin θ + r − r cos θ.
  x.R = Eigen::AngleAxisd(0.3, Vec3::UnitY()).toRotationMatrix();
  x.p = Vec3(0, 0, std::sin(0.3) + 0.1);  // end b at height r = 0.1
  m = collidePlaneSSV(floor, LineSSV{{-1, 0, 0}, {1, 0, 0}, 0.1}, x, 1.0);
  ASSERT_EQ(m.pointCount, 2);
  EXPECT_NEAR(std::min(m.points[0].separation, m.points[1].separation), 0.0, 1e-15);
  EXPECT_NEAR(std::max(m.points[0].separation, m.points[1].separation),
              2 * std::sin(0.3) + 0.1 - 0.1 * std::cos(0.3), 1e-12);
}

// Fuzz: the deepest point equals the true signed distance; points on both surfaces.
TEST(CollidePlane, FuzzAgainstReference) {
  Rng rng(0x91a7e);
  for (int i = 0; i < 3000; ++i) {
    const SSVKind kind = static_cast<SSVKind>(i % 3);
    const SSV b = test::randomSSV(rng, kind, i % 2 == 0);
    const Plane pl{test::randomUnit(rng), rng.uniform(-0.5, 0.5)};
    Transform x = test::randomPose(rng, false, 1.0);
    const double spec = 0.3;
    const Manifold m = collidePlaneSSV(pl, b, x, spec);
    const SSV bw = transformed(b, x);
    // Reference: lowest core vertex height (a linear function is minimised at a vertex).
    double low = std::numeric_limits<double>::infinity();
    const test::ParamSet ps = test::paramSet(b, x);
    for (int c = 0; c < (1 << ps.k); ++c) {
      Vec3 v = ps.o;
      for (int j = 0; j < ps.k; ++j)
        if (c & (1 << j)) v += ps.e[j];
      low = std::min(low, v.dot(pl.normal) - pl.offset);
    }
    const double ref = low - radiusOf(b);
    EXPECT_NEAR((m.normal - pl.normal).norm(), 0.0, 1e-15);
    if (ref < spec) {
      ASSERT_GE(m.pointCount, 1) << i;
    } else {
      EXPECT_EQ(m.pointCount, 0) << i;
    }
    double minSep = std::numeric_limits<double>::infinity();
    for (int k = 0; k < m.pointCount; ++k) {
      const ManifoldPoint& p = m.points[k];
      EXPECT_NEAR(p.pointA.dot(pl.normal) - pl.offset, 0.0, 1e-12);
      EXPECT_NEAR(signedDistance(bw, p.pointB), 0.0, 1e-12);
      EXPECT_NEAR(p.separation, (p.pointB - p.pointA).dot(m.normal), 1e-12);
      EXPECT_GE(p.separation, ref - 1e-12);
      minSep = std::min(minSep, p.separation);
    }
    if (m.pointCount) {
      EXPECT_NEAR(minSep, ref, 1e-12) << i;
    }
  }
}

}  // namespace
}  // namespace ssv
