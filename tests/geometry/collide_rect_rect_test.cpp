// RSS–RSS manifolds (collide_rect_rect.cpp): box on box faces → 4 points; clipped overlaps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "collide_test_util.h"

namespace ssv {
namespace {

TEST(CollideRectRect, SmallBoxOnLargeBoxGivesFourCorners) {
  const RectSSV a{{-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, 0.1};
  const RectSSV b{{-0.5, -0.5, 0}, {1, 0, 0}, {0, 1, 0}, 0.1};
  Transform x;
  x.R = Eigen::AngleAxisd(M_PI / 6, Vec3::UnitZ()).toRotationMatrix();
  x.p = Vec3(0.2, 0.1, 0.19);
  const Manifold m = collide(a, b, x);
  ASSERT_EQ(m.pointCount, 4);
  EXPECT_NEAR((m.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-15);
  const auto corners = std::get<RectSSV>(transformed(b, x)).corners();
  for (int i = 0; i < 4; ++i) {
    const ManifoldPoint& p = m.points[i];
    EXPECT_NEAR(p.separation, -0.01, 1e-15);
    EXPECT_EQ(p.id >> 16, 8u);  // A's face interior
    const int k = static_cast<int>(p.id & 0xffff);  // B's corner k
    ASSERT_LT(k, 4);
    EXPECT_NEAR((p.pointB - (corners[k] - Vec3(0, 0, 0.1))).norm(), 0.0, 1e-15);
    EXPECT_NEAR((p.pointA - Vec3(corners[k].x(), corners[k].y(), 0.1)).norm(), 0.0, 1e-15);
  }
}

TEST(CollideRectRect, OffsetSquaresClipToTheOverlap) {
  // Two unit squares, B shifted by (0.5, 0.5): the overlap [0.5,1]² has corners from A's
  // corner 2, B's corner 0 and two edge–edge intersections.
  const RectSSV a{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0.05};
  Transform x;
  x.p = Vec3(0.5, 0.5, 0.09);
  const Manifold m = collide(a, a, x);
  ASSERT_EQ(m.pointCount, 4);
  double xs = 0, ys = 0;
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(m.points[i].separation, -0.01, 1e-15);
    xs += m.points[i].pointA.x();
    ys += m.points[i].pointA.y();
    const double px = m.points[i].pointA.x(), py = m.points[i].pointA.y();
    EXPECT_TRUE((std::abs(px - 0.5) < 1e-15 || std::abs(px - 1) < 1e-15) &&
                (std::abs(py - 0.5) < 1e-15 || std::abs(py - 1) < 1e-15));
  }
  EXPECT_NEAR(xs, 3.0, 1e-14);
  EXPECT_NEAR(ys, 3.0, 1e-14);
}

TEST(CollideRectRect, RotatedSquareReducesEightClipVerticesToFour) {
  // B rotated by 45° over A (same size): the clip polygon is an octagon (8 vertices).
  const RectSSV a{{-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, 0.05};
  Transform x;
  x.R = Eigen::AngleAxisd(M_PI / 4, Vec3::UnitZ()).toRotationMatrix();
  x.p = Vec3(0, 0, 0.095);
  const Manifold m = collide(a, a, x);
  ASSERT_EQ(m.pointCount, 4);
  // The four kept points span the octagon: pairwise spread at least the octagon's short extent.
  double minPair = 1e9;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < i; ++j)
      minPair = std::min(minPair, (m.points[i].pointA - m.points[j].pointA).norm());
  EXPECT_GT(minPair, 0.5);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(m.points[i].separation, -0.005, 1e-15);
}

TEST(CollideRectRect, EdgeOnEdgeIsOnePoint) {
  const RectSSV a{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0.1};
  const RectSSV b{{0, 0, 0}, {0, 1, 0}, {0, 0, 1}, 0.1};  // a vertical square
  Transform x;
  x.p = Vec3(0.5, 1.1, 0.1);  // B's corner (0.5, 1.1, 0.1) nearest A's edge y = 1
  const Manifold m = collide(a, b, x, 0.5);
  ASSERT_EQ(m.pointCount, 1);
  EXPECT_NEAR(m.points[0].separation, std::sqrt(0.02) - 0.2, 1e-15);
}

TEST(CollideRectRect, TippedRectOnItsEdgeGivesTwoPoints) {
  // B: a unit square tipped 45° about x, its lower edge (along x) resting on A's face.
  const RectSSV a{{-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, 0.1};
  const double c = std::sqrt(0.5);
  const RectSSV b{{-0.5, 0, 0}, {1, 0, 0}, {0, c, c}, 0.1};
  Transform x;
  x.p = Vec3(0.2, 0, 0.19);  // core gap 0.19: 0.01 overlap
  const Manifold m = collide(a, b, x);
  ASSERT_EQ(m.pointCount, 2);
  EXPECT_NEAR((m.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(m.points[i].separation, -0.01, 1e-12);
    EXPECT_NEAR(m.points[i].pointA.z(), 0.1, 1e-12);
  }
  EXPECT_NEAR(std::abs(m.points[0].pointA.x() - m.points[1].pointA.x()), 1.0, 1e-12);
  // The same with A and B swapped (A's edge on B's face): the flipped manifold.
  const Manifold w = collide(b, a, x.inverse());
  ASSERT_EQ(w.pointCount, 2);
  EXPECT_NEAR((x.R * w.normal + m.normal).norm(), 0.0, 1e-12);
}

TEST(CollideRectRect, FlatRectAcrossAnEdgeGivesTwoPoints) {
  // A: a vertical square (x–z plane), its top edge z = 1 along x; B lies flat across it.
  const RectSSV a{{0, 0, 0}, {1, 0, 0}, {0, 0, 1}, 0.1};
  const RectSSV b{{-1, -0.5, 0}, {3, 0, 0}, {0, 1, 0}, 0.1};
  Transform x;
  x.p = Vec3(0, 0, 1.18);  // core gap 0.18: 0.02 overlap
  const Manifold m = collide(a, b, x);
  ASSERT_EQ(m.pointCount, 2);
  EXPECT_NEAR((m.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(m.points[i].separation, -0.02, 1e-12);
  // The whole edge x ∈ [0, 1] is in contact: the points are its ends.
  EXPECT_NEAR(std::min(m.points[0].pointA.x(), m.points[1].pointA.x()), 0.0, 1e-12);
  EXPECT_NEAR(std::max(m.points[0].pointA.x(), m.points[1].pointA.x()), 1.0, 1e-12);
}

TEST(CollideRectRect, ParallelEdgesGiveTheirOverlap) {
  // Two vertical squares edge to edge: A's top edge z = 1 (x ∈ [0,1]) under B's bottom edge,
  // B shifted by 0.4 along x and turned about x so the faces are not parallel.
  const RectSSV a{{0, 0, 0}, {1, 0, 0}, {0, 0, 1}, 0.1};
  const double c = std::sqrt(0.5);
  const RectSSV b{{0, 0, 0}, {1, 0, 0}, {0, c, c}, 0.1};
  Transform x;
  x.p = Vec3(0.4, 0, 1.19);
  const Manifold m = collide(a, b, x);
  ASSERT_EQ(m.pointCount, 2);
  EXPECT_NEAR((m.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(m.points[i].separation, -0.01, 1e-12);
  EXPECT_NEAR(std::min(m.points[0].pointA.x(), m.points[1].pointA.x()), 0.4, 1e-12);
  EXPECT_NEAR(std::max(m.points[0].pointA.x(), m.points[1].pointA.x()), 1.0, 1e-12);
}

TEST(CollideRectRect, CrossingCoresUseLeastTranslation) {
  // A flat 2×2 square; B a vertical 2×2 square (x–z) through it, its bottom edge at z = −0.3.
  // Separating moves of B: +z 0.3 (the least), −z 1.7, ±x 2, ±y 1 (A's half width).
  const RectSSV a{{-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, 0.05};
  const RectSSV b{{-1, 0, 0}, {2, 0, 0}, {0, 0, 2}, 0.05};
  Transform x;
  x.p = Vec3(0, 0.2, -0.3);
  const Manifold m = collide(a, b, x);
  ASSERT_GE(m.pointCount, 1);
  EXPECT_NEAR((m.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
  for (int i = 0; i < m.pointCount; ++i) EXPECT_NEAR(m.points[i].separation, -0.4, 1e-12);
}

// ---- Regressions of fuzz_collide findings (inputs as it prints them) and their families ----

TEST(CollideRectRect, FuzzFindingNormalFromTheManifoldPoints) {
  // |normal| was 1 + 2.3e-9: normal = (cB − cA)/d with d from closestRectRect's own (other)
  // expression of the same distance.
  const RectSSV a{{-2.388235294117647, -2.388235294117647, -2.3882352452232118},
                  {-2.388235294117647, -2.388235294117647, -2.388235294117647},
                  {-0.83215876054997995, -0.83215875944025386, 1.6643175199902338},
                  0.20392156862745098};
  const RectSSV b{{2.9999999999999991, 3, 3},
                  {2.988704066353213, 1.5019052608225802, -3},
                  {-2.3379768576284961, -2.6673153252247932, -3.6645252868872675},
                  1.6210577558383932};
  const Transform x = test::fuzzPose(0.5, 0.5, 0.5, 0.5, {-6, -6, -6});
  test::checkBothOrders(a, b, x, 0.3, 1e-9, 1e-6);
}

TEST(CollideRectRect, FuzzFindingRectWithAnUnresolvableEdge) {
  // B's edge1 is 5e-15 long: its closest-point parameter along it is arbitrary, and clipping
  // the normal cone at that arbitrary end bent A's surface direction by 0.057 (deepest point
  // 3e-3 above the SSV distance in the B–A order).
  const RectSSV a{{-0.30051071748350378, -1.7020896211930439, -3},
                  {-3, -2.98846435546875, -2.9999999999966045},
                  {1.0423061067455168, -3.4681095245221383, 2.4124677915559087},
                  1.4125307456430125};
  const RectSSV b{{-1.0903072772696363, -0.97140116437197488, 2.1782209898567064},
                  {-2.9999999999999933, -3, -3},
                  {-4.4408920985006301e-15, 2.2204460492503103e-15, 2.2204460492503103e-15},
                  1.9030888093683325};
  const Transform x = test::fuzzPose(0.5, 0.5, 0.5, 0.5, {-6, -6, -6});
  test::checkBothOrders(a, b, x, 0.3, 1e-9, 1e-6);
}

TEST(CollideRectRect, FuzzFindingNearParallelEdgesAtMicrometres) {
  // Edges 1e-5 rad from parallel, 39 µm apart: the dot-product edge–edge solve (ε/θ² error)
  // put the closest points 1.6e-6 apart along the edges, i.e. a normal 0.04 rad off, and the
  // two orders disagreed (deepest 1.6e-3 above the distance).
  const RectSSV a{{-2.388235294117647, -2.3882352941176452, -2.388235294117647},
                  {-2.388197027931485, -2.388235294117647, -2.388235294117647},
                  {-0.83217982699362547, -0.83215489313861635, 1.6643213862918711},
                  0.20392156862745098};
  const RectSSV b{{3, 2.9999134540557861, 3},
                  {-2.9999084479389011, -3, -3},
                  {-6.1035949150803175e-05, 3.0517043247577275e-05, 3.0517043247577275e-05},
                  1.6210577558383874};
  const Transform x = test::fuzzPose(0.5, 0.5, 0.5, 0.5, {-6, -6, -6});
  test::checkBothOrders(a, b, x, 0.3, 1e-9, 1e-6);
  // And the distance is the exact one.
  const test::ParamSet sa = test::paramSet(a, Transform{}), sb = test::paramSet(b, x);
  EXPECT_NEAR(coreDistance(a, b, x).distance, test::referenceDistance(sa, sb), 1e-12);
}

// Edge–edge contacts of rectangles far from the origin whose edges are parallel to within
// 1e-13 … 1e-3 rad, 1 µm … 1 cm apart: both orders agree on the normal, which is the exact
// closest-point direction, and the deepest point is the SSV distance.
TEST(CollideRectRect, NearParallelEdgesSeeded) {
  Rng rng(0x9a7a11e1);
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const Mat3 fa = test::randomRotation(rng);
    const Vec3 u = fa.col(0), v = fa.col(1), n = fa.col(2);
    const Vec3 c(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
    const double l0 = rng.uniform(0.5, 4.0), l1 = rng.uniform(0.5, 4.0);
    const RectSSV a{c, l0 * u, l1 * v, rng.uniform(0.05, 1.5)};
    // B's edge0 along u tilted by θ; its origin outside A's edge t = 0 (direction g ⟂ u with
    // g·v < 0), its edge1 leaving away from A (h ⟂ u, h·g > 0).
    const double theta = std::pow(10.0, rng.uniform(-13.0, -3.0));
    const Mat3 tilt = Eigen::AngleAxisd(theta, test::randomUnit(rng)).toRotationMatrix();
    const double pg = rng.uniform(0.3, M_PI - 0.3), ph = pg + rng.uniform(-1.0, 1.0);
    const Vec3 g = -std::sin(pg) * v + std::cos(pg) * n;
    const Vec3 h = -std::sin(ph) * v + std::cos(ph) * n;
    const double delta = std::pow(10.0, rng.uniform(-6.0, -2.0));
    const double m0 = rng.uniform(0.5, 4.0);
    const RectSSV b{c + rng.uniform(-0.5 * m0, l0 - 0.5 * m0) * u + delta * g,
                    tilt * (m0 * u), tilt * (rng.uniform(0.5, 4.0) * h), rng.uniform(0.05, 1.5)};
    // Give B its own frame: B's data in a random frame, posed back into A's.
    Transform x;
    x.R = test::randomRotation(rng);
    x.p = Vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
    const Transform toB = x.inverse();
    const RectSSV bLocal{toB.apply(b.origin), toB.applyVector(b.edge0), toB.applyVector(b.edge1),
                         b.radius};
    SCOPED_TRACE(i);
    worst = std::max(worst, test::checkBothOrders(a, bLocal, x, 0.3, 1e-9, 1e-6));
    if (::testing::Test::HasFailure()) return;
  }
  RecordProperty("worst_normal_gap", std::to_string(worst));
}

// Rectangles with one edge too short to resolve (1e-16 … 1e-8 m), near other rectangles.
TEST(CollideRectRect, TinyEdgesSeeded) {
  Rng rng(0x7171e);
  int contacts = 0;
  for (int i = 0; i < 4000; ++i) {
    const RectSSV a = std::get<RectSSV>(test::randomSSV(rng, SSVKind::kRect, false));
    RectSSV b = std::get<RectSSV>(test::randomSSV(rng, SSVKind::kRect, i % 2 == 1));
    b.edge1 *= std::pow(10.0, rng.uniform(-16.0, -8.0)) / b.edge1.norm();
    if (i % 3 == 0) b.radius = rng.uniform(0.5, 1.5);
    const Transform x = test::randomPose(rng, i % 2 == 1, 1.2);
    SCOPED_TRACE(i);
    test::checkBothOrders(a, b, x, 0.3, 1e-9, 1e-6);
    if (::testing::Test::HasFailure()) return;
    const test::ParamSet sa = test::paramSet(a, Transform{}), sb = test::paramSet(b, x);
    const double ref = test::referenceDistance(sa, sb);
    EXPECT_NEAR(coreDistance(a, b, x).distance, ref, 1e-9);
    contacts += ref - a.radius - b.radius < 0.3;
  }
  EXPECT_GT(contacts, 400);
}

}  // namespace
}  // namespace ssv
