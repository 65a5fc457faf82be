// SSVBodyShape midphase: bounding spheres contain their SSVs, the tree finds exactly the pairs of
// the all-against-all test, and the AABB contains every SSV.

#include <gtest/gtest.h>

#include <algorithm>

#include "sim_test_util.h"
#include "ssv/sim/bullet_convert.h"
#include "ssv/sim/ssv_body_shape.h"

namespace ssv::sim {
namespace {

// Points on the SSV surface: core sample + radius along a random direction.
Vec3 samplePoint(const SSV& s, test::SplitMix64& rng) {
  Vec3 core = Vec3::Zero();
  if (const auto* p = std::get_if<PointSSV>(&s)) core = p->center;
  if (const auto* l = std::get_if<LineSSV>(&s)) core = l->a + rng.uniform(0, 1) * l->direction();
  if (const auto* r = std::get_if<RectSSV>(&s)) core = r->origin + rng.uniform(0, 1) * r->edge0 + rng.uniform(0, 1) * r->edge1;
  return core + radiusOf(s) * rng.unit();
}

std::vector<SSV> randomBody(test::SplitMix64& rng, int n) {
  std::vector<SSV> out;
  for (int i = 0; i < n; ++i) out.push_back(transformed(test::randomSSV(rng, i % 3), Transform{rng.rotation(), rng.vec(-2, 2)}));
  return out;
}

TEST(SSVBodyShape, SpheresAndAabbContainSurface) {
  test::SplitMix64 rng(3);
  const SSVBodyShape shape(randomBody(rng, 12));
  const btTransform t(btQuaternion(btVector3(1, 2, 3).normalized(), 0.7), btVector3(1, -2, 0.5));
  btVector3 lo, hi;
  shape.getAabb(t, lo, hi);
  for (int i = 0; i < shape.size(); ++i) {
    for (int k = 0; k < 200; ++k) {
      const Vec3 p = samplePoint(shape.ssvs()[static_cast<size_t>(i)], rng);
      EXPECT_LE((p - shape.sphere(i).center).norm(), shape.sphere(i).radius + 1e-12);
      EXPECT_LE(p.norm(), shape.boundingRadius() + 1e-12);
      const Vec3 w = toEigen(t * toBt(p));
      EXPECT_TRUE((w.array() >= toEigen(lo).array()).all() && (w.array() <= toEigen(hi).array()).all());
    }
  }
  EXPECT_EQ(shape.getShapeType(), CUSTOM_CONCAVE_SHAPE_TYPE);
}

TEST(SSVBodyShape, TreePairsEqualBruteForce) {
  test::SplitMix64 rng(5);
  int nonEmpty = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const int na = 17 + trial % 20, nb = 20 + (trial * 7) % 25;  // na*nb > kFlatPairLimit
    const SSVBodyShape a(randomBody(rng, na)), b(randomBody(rng, nb));
    ASSERT_GT(na * nb, SSVBodyShape::kFlatPairLimit);
    const Transform bInA{rng.rotation(), rng.vec(-3, 3)};
    std::vector<std::pair<int, int>> tree, brute;
    SSVBodyShape::overlappingPairs(a, b, bInA, 0.02, &tree);
    SSVBodyShape::overlappingPairsBruteForce(a, b, bInA, 0.02, &brute);
    EXPECT_EQ(tree, brute);
    nonEmpty += !brute.empty();
    EXPECT_LT(brute.size(), static_cast<size_t>(na * nb));  // the test can reject pairs
  }
  EXPECT_GT(nonEmpty, 40);
}

}  // namespace
}  // namespace ssv::sim
