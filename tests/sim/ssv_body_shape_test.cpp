// SSVBodyShape midphase: bounding spheres contain their SSVs, the tree finds exactly the pairs of
// the all-against-all test, and the AABB contains every SSV.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "sim_test_util.h"
#include "ssv/sim/bullet/convert.h"
#include "ssv/sim/bullet/ssv_body_shape.h"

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

TEST(SSVBodyShape, SpheresAndAabbContainSurfaceAndTheAabbIsTight) {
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
  // Tight: each face of the box (less the speculative margin) touches the SSVs, i.e. equals the
  // largest support value of a world SSV along that axis (a core corner plus its radius).
  const Transform pose = toEigen(t);
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      const Vec3 d = sign * Vec3::Unit(axis);
      double support = -INFINITY;
      for (const SSV& local : shape.ssvs()) {
        const SSV w = transformed(local, pose);
        std::vector<Vec3> corners;
        if (const auto* p = std::get_if<PointSSV>(&w)) corners = {p->center};
        if (const auto* l = std::get_if<LineSSV>(&w)) corners = {l->a, l->b};
        if (const auto* r = std::get_if<RectSSV>(&w)) {
          const std::array<Vec3, 4> c = r->corners();
          corners.assign(c.begin(), c.end());
        }
        for (const Vec3& c : corners) support = std::max(support, d.dot(c) + radiusOf(w));
      }
      const double face = sign > 0 ? toEigen(hi)[axis] : -toEigen(lo)[axis];
      EXPECT_NEAR(face - shape.speculative(), support, 1e-9) << "axis " << axis << " sign " << sign;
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

// The flat path (a.size()*b.size() <= kFlatPairLimit) culls each body's spheres against the
// other's enclosing sphere first: same pairs, same order as all-against-all; and minSphereGap,
// which skips spheres by the same bound, gives the all-against-all minimum bit for bit.
TEST(SSVBodyShape, CulledPairsAndGapEqualBruteForce) {
  test::SplitMix64 rng(11);
  int nonEmpty = 0, culled = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int na = 1 + trial % 9, nb = 1 + (trial * 5) % 11;
    const SSVBodyShape a(randomBody(rng, na)), b(randomBody(rng, nb));
    ASSERT_LE(na * nb, SSVBodyShape::kFlatPairLimit);
    for (int i = 0; i < na; ++i) {
      const BoundingSphere& s = a.sphere(i);
      EXPECT_LE((s.center - a.enclosingSphere().center).norm() + s.radius,
                a.enclosingSphere().radius + 1e-12);
    }
    const Transform bInA{rng.rotation(), rng.vec(-3, 3)};
    std::vector<std::pair<int, int>> flat, brute;
    SSVBodyShape::overlappingPairs(a, b, bInA, 0.02, &flat);
    SSVBodyShape::overlappingPairsBruteForce(a, b, bInA, 0.02, &brute);
    EXPECT_EQ(flat, brute) << "trial " << trial;
    nonEmpty += !brute.empty();
    culled += brute.size() < static_cast<size_t>(na * nb);
    double gap = INFINITY;
    for (int i = 0; i < na; ++i)
      for (int j = 0; j < nb; ++j)
        gap = std::min(gap, (bInA.apply(b.sphere(j).center) - a.sphere(i).center).norm() -
                                a.sphere(i).radius - b.sphere(j).radius);
    EXPECT_EQ(SSVBodyShape::minSphereGap(a, b, bInA), gap) << "trial " << trial;
  }
  EXPECT_GT(nonEmpty, 40);  // both outcomes occur
  EXPECT_GT(culled, 40);
  EXPECT_LT(nonEmpty, 200);
}

// A candidate mask made with a wider margin at one pose gives the all-against-all pairs at any
// pose that B has left by less than the difference (the narrow phase's Verlet list), and the
// mask's pairs are tested again (it holds pairs that are no longer close).
TEST(SSVBodyShape, PairsInAWiderMaskEqualBruteForceNearby) {
  test::SplitMix64 rng(13);
  int nonEmpty = 0, filtered = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int na = 1 + trial % 8, nb = 1 + (trial * 3) % 8;
    const SSVBodyShape a(randomBody(rng, na)), b(randomBody(rng, nb));
    const Transform then{rng.rotation(), rng.vec(-3, 3)};
    const std::uint64_t mask = SSVBodyShape::candidateMask(a, b, then, 0.2);
    // Every sphere centre of B moves by at most 0.1 m + 0.005 rad × its distance from A's
    // origin, less than the 0.18 m between the mask's margin and the query's.
    double farthest = 0.0;
    for (int j = 0; j < nb; ++j)
      farthest = std::max(farthest, then.apply(b.sphere(j).center).norm());
    ASSERT_LT(0.1 + 0.005 * farthest, 0.18);
    const Transform move{Eigen::AngleAxisd(0.005, rng.unit()).toRotationMatrix(), 0.1 * rng.unit()};
    const Transform now = move * then;
    std::vector<std::pair<int, int>> masked, brute;
    SSVBodyShape::pairsInMask(a, b, now, 0.02, mask, &masked);
    SSVBodyShape::overlappingPairsBruteForce(a, b, now, 0.02, &brute);
    EXPECT_EQ(masked, brute) << "trial " << trial;
    nonEmpty += !brute.empty();
    filtered += static_cast<size_t>(std::popcount(mask)) > brute.size();
  }
  EXPECT_GT(nonEmpty, 40);
  EXPECT_GT(filtered, 10);
}

}  // namespace
}  // namespace ssv::sim
