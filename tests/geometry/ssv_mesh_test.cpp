// meshSSVSurface: each layout closed where it promises, outward, on the SSV surface; the
// rectangle frame places the local mesh; kShaded normals are the analytic ones.
#include "ssv/geometry/ssv_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/mass_properties.h"
#include "ssv/geometry/mesh_primitives.h"

namespace ssv {
namespace {

/// Directed edges that are not matched by exactly one reverse edge (0 for a closed,
/// consistently oriented 2-manifold).
int unmatchedEdges(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  int bad = 0;
  for (const auto& [e, n] : directed) {
    const auto rev = directed.find({e.second, e.first});
    if (n != 1 || rev == directed.end() || rev->second != 1) ++bad;
  }
  return bad;
}

double maxSurfaceDeviation(const TriangleMesh& m, const SSV& s) {
  double worst = 0.0;
  for (const Vec3& v : m.vertices) worst = std::max(worst, std::abs(signedDistance(s, v)));
  return worst;
}

double rssVolume(double sx, double sy, double r) {
  return sx * sy * 2 * r + kPi * r * r * (sx + sy) + 4.0 / 3.0 * kPi * r * r * r;
}

TEST(MeshSSVSurface, ConvexHullLayoutIsClosedOutwardOnTheSurfaceAndCloseInVolume) {
  for (const auto& [sx, sy, r] :
       {std::tuple{2.0, 1.0, 0.2}, std::tuple{0.5, 3.0, 1.0}, std::tuple{1.0, 1.0, 0.01}}) {
    const RectSSV rss{Vec3(-sx / 2, -sy / 2, 0), Vec3(sx, 0, 0), Vec3(0, sy, 0), r};
    for (int rings : {1, 2, 4}) {
      for (int steps : {1, 2, 6}) {
        SCOPED_TRACE(testing::Message() << sx << " " << rings << " " << steps);
        const TriangleMesh h =
            meshSSVSurface(rss, {SSVMeshLayout::kConvexHull, 4 * steps, rings}).mesh;
        EXPECT_EQ(h.numVertices(), 8 + 4 * (2 * rings - 1) * (steps + 1));
        EXPECT_EQ(unmatchedEdges(h), 0);
        EXPECT_LT(maxSurfaceDeviation(h, rss), 1e-12);
        const double volume = meshMassProperties(h).volume, exact = rssVolume(sx, sy, r);
        EXPECT_LT(volume, exact);
        EXPECT_GT(volume, (rings >= 4 && steps >= 6   ? 0.97
                           : rings >= 2 && steps >= 2 ? 0.85
                                                      : 0.5) *
                              exact);
      }
    }
  }
}

TEST(MeshSSVSurface, WatertightRectangleIsTheRoundedSlabPlacedInTheRectanglesFrame) {
  const double sx = 1.5, sy = 0.6, r = 0.2;
  const RectSSV canonical{Vec3(-sx / 2, -sy / 2, 0), Vec3(sx, 0, 0), Vec3(0, sy, 0), r};
  const TriangleMesh slab = makeRoundedSlab(sx, sy, r, 16);
  const TriangleMesh same = meshSSVSurface(canonical, {SSVMeshLayout::kWatertight, 16}).mesh;
  EXPECT_EQ(same.vertices, slab.vertices);  // the identity placement is skipped: bit for bit
  EXPECT_EQ(same.triangles, slab.triangles);
  // A tilted, moved rectangle: the same triangles, every vertex on its surface, same volume.
  const Vec3 e0 = sx * Vec3(0.6, 0.8, 0.0), e1 = sy * Vec3(0.0, 0.0, 1.0);
  const RectSSV tilted{Vec3(1, -2, 3), e0, e1, r};
  const TriangleMesh placed = meshSSVSurface(tilted, {SSVMeshLayout::kWatertight, 16}).mesh;
  EXPECT_EQ(placed.triangles, slab.triangles);
  EXPECT_LT(maxSurfaceDeviation(placed, tilted), 1e-12);
  EXPECT_NEAR(meshMassProperties(placed).volume, meshMassProperties(slab).volume, 1e-12);
  EXPECT_LT((meshMassProperties(placed).centroid - tilted.center()).norm(), 1e-12);
}

TEST(MeshSSVSurface, WatertightPointsAndLinesAreTheCapsulePrimitive) {
  const LineSSV line{Vec3(0, 0, 0), Vec3(1, 2, 3), 0.2};
  const TriangleMesh m = meshSSVSurface(line, {SSVMeshLayout::kWatertight, 12, 3}).mesh;
  const TriangleMesh c = makeCapsule(line.a, line.b, line.radius, 12, 3);
  EXPECT_EQ(m.vertices, c.vertices);
  EXPECT_EQ(m.triangles, c.triangles);
  const PointSSV ball{Vec3(1, 1, 1), 0.5};
  const TriangleMesh s = meshSSVSurface(ball, {SSVMeshLayout::kConvexHull, 12, 3}).mesh;
  EXPECT_EQ(unmatchedEdges(s), 0);
  EXPECT_LT(maxSurfaceDeviation(s, ball), 1e-12);
}

TEST(MeshSSVSurface, ShadedNormalsAreTheAnalyticOutwardNormals) {
  const std::vector<SSV> ssvs = {
      PointSSV{Vec3(0.1, 0.2, 0.3), 0.5}, LineSSV{Vec3(0, 0, 0), Vec3(1, 2, 3), 0.2},
      RectSSV{Vec3(1, 2, 3), 2.0 * Vec3(0.6, 0.8, 0), Vec3(0, 0, 1.5), 0.25}};
  for (const SSV& s : ssvs) {
    for (int segments : {4, 24, 33}) {
      const SSVSurfaceMesh m = meshSSVSurface(s, {SSVMeshLayout::kShaded, segments});
      ASSERT_EQ(m.normals.size(), m.mesh.vertices.size());
      EXPECT_GT(m.mesh.numTriangles(), 0);
      for (std::size_t i = 0; i < m.normals.size(); ++i) {
        const Vec3& v = m.mesh.vertices[i];
        EXPECT_NEAR(std::abs(signedDistance(s, v)), 0.0, 1e-12);
        EXPECT_NEAR(m.normals[i].norm(), 1.0, 1e-12);
        // outward: the point minus its closest core point is r times the normal
        EXPECT_LT((v - closestPointOnCore(s, v) - radiusOf(s) * m.normals[i]).norm(), 1e-9);
      }
    }
  }
}

}  // namespace
}  // namespace ssv
