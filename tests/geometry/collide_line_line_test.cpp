// Capsule–capsule manifolds (collide_line_line.cpp): hand-computed parallel and crossing cases.
#include <gtest/gtest.h>

#include "collide_test_util.h"

namespace ssv {
namespace {

Transform rotZ(double angle, const Vec3& p) {
  Transform x;
  x.R = Eigen::AngleAxisd(angle, Vec3::UnitZ()).toRotationMatrix();
  x.p = p;
  return x;
}

TEST(CollideLineLine, ParallelCapsulesSideBySideGiveTwoPoints) {
  const LineSSV a{{0, 0, 0}, {2, 0, 0}, 0.5};
  const LineSSV b{{-1, 0, 0}, {1, 0, 0}, 0.5};
  // B turned around (180° about z) and centred at (1.5, 0.9, 0): its core spans x ∈ [0.5, 2.5].
  const Manifold m = collide(a, b, rotZ(M_PI, {1.5, 0.9, 0}));
  ASSERT_EQ(m.pointCount, 2);
  EXPECT_NEAR((m.normal - Vec3(0, 1, 0)).norm(), 0.0, 1e-12);
  const double xs[2] = {0.5, 2.0};  // the overlap [0.5, 2] of the two cores along x
  for (int i = 0; i < 2; ++i) {
    const ManifoldPoint& p = m.points[i];
    EXPECT_NEAR(p.separation, -0.1, 1e-12);
    EXPECT_NEAR((p.pointA - Vec3(xs[i], 0.5, 0)).norm(), 0.0, 1e-12) << i;
    EXPECT_NEAR((p.pointB - Vec3(xs[i], 0.4, 0)).norm(), 0.0, 1e-12) << i;
  }
  // Features: A interior & B's end b (at x = 0.5), A's end b & B interior (at x = 2).
  EXPECT_EQ(m.points[0].id, (2u << 16) | 1u);
  EXPECT_EQ(m.points[1].id, (1u << 16) | 2u);
}

TEST(CollideLineLine, SlightlyTiltedStillTwoPointsWithTrueSeparations) {
  const LineSSV a{{0, 0, 0}, {2, 0, 0}, 0.1};
  const LineSSV b{{0, 0, 0}, {2, 0, 0}, 0.1};
  Transform x;
  x.R = Eigen::AngleAxisd(0.02, Vec3::UnitZ()).toRotationMatrix();  // B's far end rises in y
  x.p = Vec3(0, 0.25, 0);
  const Manifold m = collide(a, b, x, 0.5);
  ASSERT_EQ(m.pointCount, 2);
  // The closest pair is A(0) – B(0): distance 0.25, normal +y.
  EXPECT_NEAR((m.normal - Vec3(0, 1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(m.points[0].separation, 0.05, 1e-12);
  // At the far end the gap along +y is larger: B(1)'s y is 0.25 + 2 sin(0.02).
  const double yEnd = 0.25 + 2.0 * std::sin(0.02);
  EXPECT_GT(m.points[1].separation, 0.05);
  EXPECT_NEAR(m.points[1].separation, yEnd - 0.2, 1e-3);
}

TEST(CollideLineLine, CrossingCapsulesGiveOnePointAlongCommonPerpendicular) {
  const LineSSV a{{-1, 0, 0}, {1, 0, 0}, 0.2};
  const LineSSV b{{0, -1, 0}, {0, 1, 0}, 0.2};
  Transform x;
  x.p = Vec3(0, 0, 0.3);
  const Manifold m = collide(a, b, x);
  ASSERT_EQ(m.pointCount, 1);
  EXPECT_NEAR((m.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(m.points[0].separation, -0.1, 1e-15);
  EXPECT_EQ(m.points[0].id, (2u << 16) | 2u);
  // Cores intersecting: the documented rule dA × dB oriented toward B's centre.
  x.p = Vec3(0, 0.2, 0);
  const Manifold c = collide(a, b, x);
  ASSERT_EQ(c.pointCount, 1);
  EXPECT_NEAR(std::abs(c.normal.z()), 1.0, 1e-15);
  EXPECT_NEAR(c.points[0].separation, -0.4, 1e-15);
}

TEST(CollideLineLine, CollinearEndToEndIsOnePoint) {
  const LineSSV a{{0, 0, 0}, {1, 0, 0}, 0.2};
  Transform x;
  x.p = Vec3(1.35, 0, 0);
  const Manifold m = collide(a, a, x);
  ASSERT_EQ(m.pointCount, 1);
  EXPECT_NEAR((m.normal - Vec3(1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(m.points[0].separation, -0.05, 1e-15);
  EXPECT_EQ(m.points[0].id, (1u << 16) | 0u);
}

TEST(CollideLineLine, FuzzFindingNearParallelAtMicrometres) {
  // Capsules 2e-7 rad from parallel, 4.7 µm apart: the old parallel cut-off (θ < 1e-7 → s = 0)
  // and the dot-product solve gave closest pairs whose directions differed by 0.02 rad between
  // the two orders.
  const LineSSV a{{-2.9999942779541016, -3, -2.999999999999992},
                  {-5.9999942779541016, -6, -5.9999999999999893}, 0.207305908203125};
  const LineSSV b{{-2.388235294117647, -2.388235294117647, -2.38823529411669},
                  {0.61176470588235299, 0.61176470588235299, 0.61176470588331},
                  0.20392156862745098};
  const Transform x = test::fuzzPose(-0.49998857021262516, 0.50000382911854302,
                                     0.50000382911854302, 0.50000377137610119, {-6, -6, -6});
  test::checkBothOrders(a, b, x, 0.3, 1e-9, 1e-6);
}

// Capsules far from the origin, parallel to within 1e-13 … 1e-3 rad, 1 µm … 1 cm apart and
// overlapping lengthwise: both orders agree on the normal and the deepest point is the SSV
// distance, which is the exact one.
TEST(CollideLineLine, NearParallelSeeded) {
  Rng rng(0x11e11e);
  double worst = 0.0;
  int multi = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec3 u = test::randomUnit(rng);
    const Vec3 c(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
    const double la = rng.uniform(0.3, 4.0), lb = rng.uniform(0.3, 4.0);
    const LineSSV a{c, c + la * u, rng.uniform(0.05, 1.0)};
    const double theta = std::pow(10.0, rng.uniform(-13.0, -3.0));
    const Vec3 ub = Eigen::AngleAxisd(theta, test::randomUnit(rng)).toRotationMatrix() * u;
    const Vec3 g = u.cross(test::randomUnit(rng)).normalized();
    const double delta = std::pow(10.0, rng.uniform(-6.0, -2.0));
    const Vec3 b0 = c + rng.uniform(-0.5 * lb, la - 0.5 * lb) * u + delta * g;
    Transform x;
    x.R = test::randomRotation(rng);
    x.p = Vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
    const Transform toB = x.inverse();
    const LineSSV b{toB.apply(b0), toB.apply(b0 + lb * ub), rng.uniform(0.05, 1.0)};
    SCOPED_TRACE(i);
    worst = std::max(worst, test::checkBothOrders(a, b, x, 0.3, 1e-9, 1e-6));
    if (::testing::Test::HasFailure()) return;
    const test::ParamSet sa = test::paramSet(a, Transform{}), sb = test::paramSet(b, x);
    EXPECT_NEAR(coreDistance(a, b, x).distance, test::referenceDistance(sa, sb), 1e-12);
    multi += collide(a, b, x, 0.3).pointCount > 1;
  }
  EXPECT_GT(multi, 3000);  // near-parallel and overlapping: the 2-point manifold
  RecordProperty("worst_normal_gap", std::to_string(worst));
}

}  // namespace
}  // namespace ssv
