// The batched queries behind the union error, the union score and the refinement
// (approx/src/closest_hits.h, union_distance.h) against their plain loops, bit for bit:
// closest mesh points in Morton order with hints, and the min over SSVs of the signed distance
// with SSVs skipped by their core boxes.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "../../approx/src/closest_hits.h"
#include "../../approx/src/union_distance.h"
#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/mass_properties.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/geometry/random.h"

namespace ssv::approx {
namespace {

TEST(UnionQueries, CoherentClosestHitsAreTheSingleQueries) {
  const TriangleMesh mesh = makeTorus(1.0, 0.3, 32, 16);
  const TriangleBvh bvh(mesh, 1);
  Rng rng(3);
  for (int n : {0, 1, 3, 4, 5, 17, 400, 2000}) {  // 2000: several parallel runs
    std::vector<Vec3> pts;
    for (int i = 0; i < n; ++i)
      pts.emplace_back(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-0.5, 0.5));
    if (n > 3) pts[2] = pts[1];  // a duplicate
    std::vector<int> hints(pts.size());
    for (std::size_t i = 0; i < hints.size(); ++i)  // good, bad and missing hints
      hints[i] = i % 3 == 0 ? -1 : int((i * 37) % std::size_t(mesh.numTriangles()));
    const std::vector<ClosestHit> a = detail::closestHitsCoherent(bvh, pts);
    const std::vector<ClosestHit> b = detail::closestHitsCoherent(bvh, pts, &hints, 0);
    ASSERT_EQ(a.size(), pts.size());
    ASSERT_EQ(b.size(), pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const ClosestHit one = bvh.closest(pts[i]);
      EXPECT_EQ(a[i].triangle, one.triangle);
      EXPECT_EQ(a[i].distanceSquared, one.distanceSquared);
      EXPECT_EQ(b[i].triangle, one.triangle);
      EXPECT_EQ(b[i].distanceSquared, one.distanceSquared);
      EXPECT_EQ(b[i].point, one.point);
    }
  }
}

TEST(UnionQueries, MinSignedDistanceIsThePlainLoop) {
  // Overlapping, touching, nested and distant SSVs of every kind, far from the origin (the
  // slack scales with the coordinates), and duplicates (ties go to the lower index).
  const Vec3 o(1000.0, -500.0, 250.0);
  const std::vector<SSV> ssvs = {
      PointSSV{o, 0.5},
      LineSSV{Vec3(o + Vec3(0.5, 0, 0)), Vec3(o + Vec3(2, 0, 0)), 0.3},
      PointSSV{o, 0.5},
      RectSSV{Vec3(o + Vec3(-1, -1, 0.4)), Vec3(2, 0, 0), Vec3(0, 2, 0), 0.1},
      PointSSV{Vec3(o + Vec3(0, 0, 0.1)), 0.05},
      LineSSV{Vec3(o + Vec3(5, 5, 5)), Vec3(o + Vec3(5, 5, 5)), 0.2},
      RectSSV{Vec3(o + Vec3(3, -2, -1)), Vec3(0, 1, 1), Vec3(1, 0, 0), 0.0}};
  Aabb box;
  for (const SSV& s : ssvs) box.extend(ssvBounds(s));
  const double slack = detail::unionDistanceSlack(box);
  const detail::CoreBoxes cores = detail::coreBoxesOf(ssvs);
  Rng rng(11);
  for (int i = 0; i < 5000; ++i) {
    const Vec3 x = o + Vec3(rng.uniform(-2, 6), rng.uniform(-3, 6), rng.uniform(-2, 6));
    double best = std::numeric_limits<double>::infinity();
    int k = 0;
    for (std::size_t j = 0; j < ssvs.size(); ++j) {
      const double sd = signedDistance(ssvs[j], x);
      if (sd < best) {
        best = sd;
        k = int(j);
      }
    }
    int index = -1;
    EXPECT_EQ(detail::minSignedDistance(ssvs, cores, x, slack, &index), best);
    EXPECT_EQ(index, k);
  }
}

}  // namespace
}  // namespace ssv::approx
