// SSVs against a static box (collideBoxSSV in collide_box.cpp).
#include <gtest/gtest.h>

#include "collide_test_util.h"

namespace ssv {
namespace {

TEST(CollideBox, CapsuleOnTopFaceGivesTwoPoints) {
  const Box box{{2, 1, 0.5}};
  Transform x;
  x.p = Vec3(0.5, 0.2, 0.5 + 0.19);
  const Manifold m = collideBoxSSV(box, LineSSV{{-1, 0, 0}, {1, 0, 0}, 0.2}, x);
  ASSERT_EQ(m.pointCount, 2);
  EXPECT_NEAR((m.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(m.points[i].separation, -0.01, 1e-12);
    EXPECT_NEAR(m.points[i].pointA.z(), 0.5, 1e-12);
  }
}

TEST(CollideBox, RectOverhangingAnEdgeIsClippedToTheFace) {
  const Box box{{1, 1, 1}};
  Transform x;
  x.p = Vec3(1.0, 0, 1.0 + 0.09);  // a 1×1 RSS centred over the +x edge of the top face
  const Manifold m =
      collideBoxSSV(box, RectSSV{{-0.5, -0.5, 0}, {1, 0, 0}, {0, 1, 0}, 0.1}, x);
  ASSERT_EQ(m.pointCount, 4);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(m.points[i].separation, -0.01, 1e-12);
    EXPECT_LE(m.points[i].pointA.x(), 1.0 + 1e-12);  // clipped at the box edge x = 1
    EXPECT_GE(m.points[i].pointA.x(), 0.5 - 1e-12);
  }
}

TEST(CollideBox, SphereInsideUsesNearestFace) {
  const Box box{{1, 1, 1}};
  Transform x;
  x.p = Vec3(0.2, 0.9, 0.0);  // inside, nearest face +y
  const Manifold m = collideBoxSSV(box, PointSSV{{0, 0, 0}, 0.05}, x);
  ASSERT_EQ(m.pointCount, 1);
  EXPECT_NEAR((m.normal - Vec3(0, 1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(m.points[0].separation, -0.15, 1e-12);
}

TEST(CollideBox, CapsuleInsideGetsExactDepthAndTwoPoints) {
  const Box box{{1, 1, 1}};
  Transform x;
  x.p = Vec3(0, 0.1, 0.8);  // core from x = −0.5 to 0.5 at z = 0.8: 0.2 below the top face
  const Manifold m = collideBoxSSV(box, LineSSV{{-0.5, 0, 0}, {0.5, 0, 0}, 0.1}, x);
  ASSERT_EQ(m.pointCount, 2);
  EXPECT_NEAR((m.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-15);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(m.points[i].separation, -0.3, 1e-12);  // 0.2 core depth + r
    EXPECT_NEAR(m.points[i].pointA.z(), 1.0, 1e-12);
    EXPECT_NEAR(m.points[i].pointB.z(), 0.7, 1e-12);
  }
}

// Fuzz: exact distance (reference over the solid box's parameter cube) and the manifold
// invariants, including cores inside / intersecting the solid box (exact penetration depth).
TEST(CollideBox, FuzzAgainstReference) {
  Rng rng(0xb0c5);
  int points = 0, inside = 0;
  for (int i = 0; i < 2400; ++i) {
    const SSVKind kind = static_cast<SSVKind>(i % 3);
    const bool aligned = i % 2 == 1;
    const SSV b = test::randomSSV(rng, kind, aligned);
    const Box box{Vec3(rng.uniform(0.2, 1.5), rng.uniform(0.2, 1.5), rng.uniform(0.2, 1.5))};
    const Transform x = test::randomPose(rng, aligned, 2.5);
    const double spec = 0.3;
    Vec3 pa, pb;
    const test::ParamSet setA = test::boxParamSet(box.halfExtents), setB = test::paramSet(b, x);
    const double dRef = test::referenceDistance(setA, setB, &pa, &pb);
    inside += dRef <= 1e-6;
    const SSV bw = transformed(b, x);
    const Manifold m = collideBoxSSV(box, b, x, spec);
    const Vec3 h = box.halfExtents;
    auto boxSdf = [&](const Vec3& p) {
      const Vec3 q = p.cwiseAbs() - h;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    };
    test::checkManifold(
        m, dRef, dRef > 0.0 ? Vec3((pb - pa) / dRef) : Vec3::UnitZ(), 0.0, radiusOf(b), spec, boxSdf,
        [&](const Vec3& p) { return signedDistance(bw, p); },
        (std::string("box–") + kindName(kind) + " pose " + std::to_string(i)).c_str(), &setA,
        &setB);
    if (::testing::Test::HasFailure()) {
      ADD_FAILURE() << "pose " << i;
      return;
    }
    points += m.pointCount;
  }
  EXPECT_GT(points, 500);
  EXPECT_GT(inside, 100);  // cores intersecting or inside the solid box are exercised too
}

}  // namespace
}  // namespace ssv
