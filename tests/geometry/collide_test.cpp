// The dispatch table (collide.cpp) and the point pairs: seeded fuzzing of every ordered pair of
// kinds against the independent reference (collide_test_util.h) with the manifold invariants,
// A/B swap symmetry, and hand-computed sphere cases.
#include "ssv/geometry/collide.h"

#include <gtest/gtest.h>

#include "collide_test_util.h"
#include "ssv/geometry/distance.h"

namespace ssv {
namespace {

using test::kTol;

void fuzzPair(SSVKind ka, SSVKind kb, std::uint64_t seed, int poses) {
  Rng rng(seed);
  int withPoints = 0, multi = 0, penetrating = 0;
  for (int i = 0; i < poses; ++i) {
    const bool aligned = i % 2 == 1;
    const SSV a = test::randomSSV(rng, ka, aligned);
    const SSV b = test::randomSSV(rng, kb, aligned);
    const Transform bInA =
        test::randomPose(rng, aligned, 0.5 + 0.45 * (static_cast<int>(ka) + static_cast<int>(kb)));
    const double speculative = i % 3 == 0 ? kSpeculativeDistance : 0.3;
    Vec3 pa, pb;
    const test::ParamSet setA = test::paramSet(a, Transform{}), setB = test::paramSet(b, bInA);
    const double dRef = test::referenceDistance(setA, setB, &pa, &pb);
    const Vec3 refDir = dRef > 0.0 ? Vec3((pb - pa) / dRef) : Vec3::UnitZ();
    const double ra = radiusOf(a), rb = radiusOf(b);
    const SSV bA = transformed(b, bInA);
    const Manifold m = collide(a, b, bInA, speculative);
    const std::string what = std::string(kindName(ka)) + "–" + kindName(kb) + " pose " +
                             std::to_string(i);
    test::checkManifold(
        m, dRef, refDir, ra, rb, speculative, [&](const Vec3& x) { return signedDistance(a, x); },
        [&](const Vec3& x) { return signedDistance(bA, x); }, what.c_str(), &setA, &setB);
    if (::testing::Test::HasFailure()) return;
    withPoints += m.pointCount > 0;
    multi += m.pointCount > 1;
    penetrating += dRef - ra - rb < 0.0;

    // Swapping A and B: same distance, flipped normal, same separations (as a set when the
    // pair is off-diagonal: the flipped call evaluates the very same function).
    const Transform aInB = bInA.inverse();
    const Manifold w = collide(b, a, aInB, speculative);
    const Vec3 wInA = bInA.R * w.normal;
    EXPECT_NEAR(wInA.dot(m.normal), -1.0, 1e-9) << what;
    EXPECT_NEAR(coreDistance(b, a, aInB).distance, dRef, kTol) << what;
    if (ka != kb) {
      ASSERT_EQ(w.pointCount, m.pointCount) << what;
      for (int k = 0; k < m.pointCount; ++k) {
        EXPECT_NEAR(w.points[k].separation, m.points[k].separation, 1e-12);
        EXPECT_NEAR((bInA.apply(w.points[k].pointA) - m.points[k].pointB).norm(), 0.0, 1e-9);
        EXPECT_NEAR((bInA.apply(w.points[k].pointB) - m.points[k].pointA).norm(), 0.0, 1e-9);
        EXPECT_EQ(w.points[k].id, (m.points[k].id >> 16) | (m.points[k].id << 16));
      }
    } else if (m.pointCount == 1 && w.pointCount == 1 && dRef > 1e-6) {
      EXPECT_NEAR(w.points[0].separation, m.points[0].separation, kTol) << what;
    }
  }
  // The fuzz must exercise contacts, penetrations and (for the non-point pairs) multi-point
  // manifolds, or it proves little.
  EXPECT_GT(withPoints, poses / 10);
  EXPECT_GT(penetrating, poses / 20);
  if (ka != SSVKind::kPoint && kb != SSVKind::kPoint) {
    EXPECT_GT(multi, poses / 50);
  }
}

TEST(Collide, FuzzAllPairsAgainstReference) {
  for (int ka = 0; ka < kSSVKindCount; ++ka)
    for (int kb = 0; kb < kSSVKindCount; ++kb)
      fuzzPair(static_cast<SSVKind>(ka), static_cast<SSVKind>(kb),
               0xC011 + 31 * static_cast<std::uint64_t>(ka * 3 + kb), 10000);
}

TEST(Collide, SphereSphereHandCase) {
  const PointSSV a{{0, 0, 0}, 0.5};
  const PointSSV b{{0, 0, 0}, 0.25};
  Transform x;
  x.p = Vec3(0, 0.7, 0);
  const Manifold m = collide(a, b, x);
  ASSERT_EQ(m.pointCount, 1);
  EXPECT_NEAR((m.normal - Vec3(0, 1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(m.points[0].separation, -0.05, 1e-15);
  EXPECT_NEAR((m.points[0].pointA - Vec3(0, 0.5, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((m.points[0].pointB - Vec3(0, 0.45, 0)).norm(), 0.0, 1e-15);
  // Beyond the speculative margin: no points.
  x.p = Vec3(0, 0.75 + kSpeculativeDistance + 1e-6, 0);
  EXPECT_EQ(collide(a, b, x).pointCount, 0);
  x.p = Vec3(0, 0.75 + kSpeculativeDistance - 1e-6, 0);
  EXPECT_EQ(collide(a, b, x).pointCount, 1);
}

TEST(Collide, SphereOnCapsuleAndRectHandCases) {
  // Sphere above the middle of a capsule lying along x: normal −z from sphere to capsule.
  const PointSSV s{{0, 0, 0}, 0.3};
  const LineSSV l{{-1, 0, 0}, {1, 0, 0}, 0.2};
  Transform x;
  x.p = Vec3(0.5, 0, -0.45);
  Manifold m = collide(s, l, x);
  ASSERT_EQ(m.pointCount, 1);
  EXPECT_NEAR((m.normal - Vec3(0, 0, -1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(m.points[0].separation, -0.05, 1e-15);
  EXPECT_EQ(m.points[0].id, 2u);  // segment interior
  // Sphere beyond the capsule's end b: the end-cap feature.
  x.p = Vec3(-1.4, 0, 0);  // segment end b at x = -0.4 in A's frame, sphere at 0
  m = collide(s, l, x);
  ASSERT_EQ(m.pointCount, 1);
  EXPECT_NEAR((m.normal - Vec3(-1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(m.points[0].separation, 0.4 - 0.5, 1e-15);
  EXPECT_EQ(m.points[0].id, 1u);
  // Rect (RSS) seen from the sphere: the rect's corner 2 region.
  const RectSSV r{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0.1};
  x = Transform{};
  x.p = Vec3(-1.3, -1.4, 0);  // corner 2 at (-0.3, -0.4, 0): distance 0.5
  m = collide(s, r, x, 0.2);
  ASSERT_EQ(m.pointCount, 1);
  EXPECT_NEAR(m.points[0].separation, 0.5 - 0.4, 1e-15);
  EXPECT_EQ(m.points[0].id, 2u);
  // Flipped entry: the rect as A.
  const Manifold w = collide(r, s, x.inverse(), 0.2);
  ASSERT_EQ(w.pointCount, 1);
  EXPECT_EQ(w.points[0].id, 2u << 16);
  EXPECT_NEAR((w.normal - Vec3(0.6, 0.8, 0)).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace ssv
