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

}  // namespace
}  // namespace ssv
