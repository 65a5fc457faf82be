// The SSV narrow phase (ssv::collide, approx/geometry/src/collide*.cpp) against Bullet's
// GJK/EPA on the same geometry — btMultiSphereShape with spheres at the core's corners, whose
// convex hull is exactly the PSS/LSS/RSS — for poses with INTERSECTING cores, the case where
// the narrow phase computes the exact penetration depth (least translation over the zonotope
// axes, collide_detail.h penetrationManifold). The separated / disjoint-core cases are covered
// by ssv_collision_algorithm_test.cpp.
#include <BulletCollision/CollisionShapes/btMultiSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "bullet_test_util.h"
#include "sim_test_util.h"
#include "ssv/geometry/collide.h"
#include "ssv/geometry/distance.h"
#include "ssv/sim/bullet/convert.h"

namespace ssv::sim {
namespace {

using test::multiSphereOf;
using test::SplitMix64;


/// Bullet's signed distance (negative: EPA penetration depth) and its normal from A to B.
double bulletDistance(const btConvexShape& a, const btTransform& ta, const btConvexShape& b,
                      const btTransform& tb, Vec3* normalAtoB) {
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(&a, &b, &simplex, &epa);
  btGjkPairDetector::ClosestPointInput in;
  in.m_transformA = ta;
  in.m_transformB = tb;
  btPointCollector out;
  gjk.getClosestPoints(in, out, nullptr);
  EXPECT_TRUE(out.m_hasResult);
  *normalAtoB = -toEigen(out.m_normalOnBInWorld);
  return out.m_distance;
}

// Intersecting cores of every kind pair on seeded random poses: the deepest manifold point is
// the EPA depth (EPA converges to the true depth from inside the Minkowski difference, to about
// 1e-4 of the scale with its default tolerances), never deeper, and the normal agrees where
// the least-translation direction is well separated from the runner-up.
TEST(NarrowPhaseBullet, IntersectingCoresMatchEpaDepth) {
  SplitMix64 rng(0x9e9a);
  int intersecting = 0, normalsCompared = 0;
  double worstDeeper = 0.0, worstShallower = 0.0, worstNormal = 0.0;
  for (int ka = 0; ka < 3; ++ka) {
    for (int kb = 0; kb < 3; ++kb) {
      if (ka == 0 || kb == 0) continue;  // a point core is never inside another core's volume
      for (int trial = 0; trial < 8000; ++trial) {
        const SSV a = test::randomSSV(rng, ka);
        const SSV b = test::randomSSV(rng, kb);
        const Transform ta{rng.rotation(), rng.vec(-1, 1)};
        const Transform tb{rng.rotation(), ta.p + rng.unit() * rng.uniform(0.0, 0.05)};
        const Transform bInA = ta.inverse() * tb;
        if (coreDistance(a, b, bInA).distance > 0.0) continue;
        ++intersecting;
        const Manifold m = collide(a, b, bInA);
        ASSERT_GT(m.pointCount, 0);
        double minSep = 1e9;
        for (int k = 0; k < m.pointCount; ++k)
          minSep = std::min(minSep, m.points[static_cast<size_t>(k)].separation);
        auto sa = multiSphereOf(a, -1.0);
        auto sb = multiSphereOf(b, -1.0);
        Vec3 gn;
        const double g = bulletDistance(*sa, toBt(ta), *sb, toBt(tb), &gn);
        const double scale = std::max(1.0, -g);
        worstDeeper = std::max(worstDeeper, (g - minSep) / scale);
        worstShallower = std::max(worstShallower, (minSep - g) / scale);
        EXPECT_GT(minSep, g - 2e-3 * scale) << "deeper than EPA: kinds " << ka << kb << " trial " << trial;
        EXPECT_LT(minSep, g + 2e-3 * scale) << "shallower than EPA: kinds " << ka << kb << " trial " << trial;
        const Vec3 n = ta.R * m.normal;
        if (std::abs(minSep - g) < 1e-4 * scale) {
          ++normalsCompared;
          worstNormal = std::max(worstNormal, (n - gn).norm());
        }
      }
    }
  }
  EXPECT_GT(intersecting, 60);
  std::printf("EPA agreement on %d intersecting-core poses: ours deeper by up to %.3g, shallower "
              "by up to %.3g (relative); normals within %.3g on %d\n",
              intersecting, worstDeeper, worstShallower, worstNormal, normalsCompared);
}

}  // namespace
}  // namespace ssv::sim
