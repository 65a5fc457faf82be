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

// Two capsules 6° apart (beyond kParallelSin, inside kLineParallelSin), B resting with its
// left end on A and rising to the right: two points, the closest pair (B's end 0 over A's
// interior, gap z0 − 2r along n = +z) and the far end of the overlap (B's end 1 over A's
// interior). There B's surface point is the lowest point of its end circle, at height
// q1.z − r·cos θ (the direction −z leaves B's normal cone at that end; its projection onto
// the cone is (sin θ, 0, −cos θ)), so the gap is z0 + L·sin θ − r·cos θ − r. At 20° (outside
// kLineParallelSin) the closest pair alone.
TEST(CollideLineLine, CapsulesSixDegreesApartGetBothEndsWithTheirGaps) {
  const double r = 0.1, len = 0.18, z0 = 2.0 * r - 0.001;  // B: a pile capsule's 0.18 m axis
  const LineSSV a{{-0.2, 0, 0}, {0.2, 0, 0}, r};
  const LineSSV b{{0, 0, 0}, {len, 0, 0}, r};
  auto pose = [&](double theta) {
    Transform x;
    x.R = Eigen::AngleAxisd(-theta, Vec3::UnitY()).toRotationMatrix();  // +x end rises in z
    x.p = Vec3(-0.09, 0, z0);
    return x;
  };
  const double theta = 6.0 * M_PI / 180.0;
  const Manifold m = collide(a, b, pose(theta), kSpeculativeDistance);
  ASSERT_EQ(m.pointCount, 2);
  EXPECT_NEAR((m.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
  const double gapClose = z0 - 2.0 * r;                                        // −1 mm
  const double gapFar = z0 + len * std::sin(theta) - r * std::cos(theta) - r;  // 18.4 mm
  ASSERT_LT(gapFar, kSpeculativeDistance);
  const ManifoldPoint* close = nullptr;
  const ManifoldPoint* far = nullptr;
  for (int i = 0; i < 2; ++i) {
    if (m.points[i].id == ((2u << 16) | 0u)) close = &m.points[i];
    if (m.points[i].id == ((2u << 16) | 1u)) far = &m.points[i];
  }
  ASSERT_NE(close, nullptr);
  ASSERT_NE(far, nullptr);
  EXPECT_NEAR(close->separation, gapClose, 1e-9);
  EXPECT_NEAR(far->separation, gapFar, 1e-9);
  const Vec3 q1(-0.09 + len * std::cos(theta), 0, z0 + len * std::sin(theta));
  EXPECT_NEAR((far->pointA - Vec3(q1.x(), 0, r)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((far->pointB - (q1 + r * Vec3(std::sin(theta), 0, -std::cos(theta)))).norm(), 0.0,
              1e-9);
  // Same features, same points in the next frame (B lowered by 0.1 mm): the ids are stable.
  Transform lower = pose(theta);
  lower.p.z() -= 1e-4;
  const Manifold m2 = collide(a, b, lower, kSpeculativeDistance);
  ASSERT_EQ(m2.pointCount, 2);
  EXPECT_EQ(m2.points[0].id, m.points[0].id);
  EXPECT_EQ(m2.points[1].id, m.points[1].id);
  EXPECT_NEAR(m2.points[0].separation, m.points[0].separation - 1e-4, 1e-9);
  // 20°: outside kLineParallelSin, the closest pair alone.
  const Manifold wide = collide(a, b, pose(20.0 * M_PI / 180.0), 0.5);
  ASSERT_EQ(wide.pointCount, 1);
  EXPECT_NEAR(wide.points[0].separation, gapClose, 1e-9);
}

// Capsules crossing 8° apart in a horizontal plane, B on top (its centre over A's, 1 mm deep):
// the closest pair is the crossing (interior/interior); B's ends are apart sideways
// (L/2·sin θ) as well as up, and their points measure that, not the crossing's −1 mm along +z.
// B's end q = (L/2·cos θ, L/2·sin θ, h) over A's point (L/2·cos θ, 0, 0): x = (0, L/2·sin θ, h),
// dir = x/|x|; A's surface point +r·dir; B's the projection of −dir onto its end cone (⟂ u,
// since dir·u = L/2·sin²θ/|x| > 0), whose z is −(h/|x|)/√(1 − (dir·u)²); so the gap along +z is
// h − r·(h/|x|)·(1 + 1/√(1 − (dir·u)²)) (24.2 mm: outside the default 2 cm margin).
TEST(CollideLineLine, CrossingAtEightDegreesEndsShowTheirSidewaysGap) {
  const double r = 0.1, len = 1.6, h = 2.0 * r - 0.001, theta = 8.0 * M_PI / 180.0;
  const LineSSV a{{-1, 0, 0}, {1, 0, 0}, r};
  const LineSSV b{{-0.5 * len, 0, 0}, {0.5 * len, 0, 0}, r};
  Transform x;
  x.R = Eigen::AngleAxisd(theta, Vec3::UnitZ()).toRotationMatrix();
  x.p = Vec3(0, 0, h);
  const double side = 0.5 * len * std::sin(theta);
  const double dist = std::hypot(side, h);
  const double du = side * std::sin(theta) / dist;
  const double gapEnd = h - r * (h / dist) * (1.0 + 1.0 / std::sqrt(1.0 - du * du));
  EXPECT_GT(gapEnd, kSpeculativeDistance);
  const Manifold m = collide(a, b, x, 0.05);
  ASSERT_EQ(m.pointCount, 3);
  EXPECT_NEAR((m.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
  for (int i = 0; i < 3; ++i) {
    const ManifoldPoint& p = m.points[i];
    if (p.id == ((2u << 16) | 2u))
      EXPECT_NEAR(p.separation, h - 2.0 * r, 1e-9);
    else
      EXPECT_NEAR(p.separation, gapEnd, 1e-9) << i;
  }
  // With the default margin the ends are out: the crossing alone.
  const Manifold d = collide(a, b, x, kSpeculativeDistance);
  ASSERT_EQ(d.pointCount, 1);
  EXPECT_EQ(d.points[0].id, (2u << 16) | 2u);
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
