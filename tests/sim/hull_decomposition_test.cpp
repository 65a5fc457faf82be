// Tests of the hull baseline (hull_decomposition.cpp, baseline_shapes.cpp):
// simplifyByVertexClustering (budget, output vertices are input vertices, no degenerate or
// duplicate triangles) and decomposeConvexHulls (HACD on a simplified mesh: deterministic, hull
// points are simplified-mesh vertices, the hulls cover the simplified mesh), and makeHullCompound.
#include <gtest/gtest.h>

#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "ssv/geometry/mesh_primitives.h"
#include "ssv/sim/bullet/baseline_shapes.h"
#include "ssv/sim/hull_decomposition.h"

namespace ssv::sim {
namespace {

/// Outward face planes (unit normal n, offset d: n·x ≤ d inside) of the convex hull of `pts`.
std::vector<std::pair<Vec3, double>> hullPlanes(const std::vector<Vec3>& pts) {
  std::vector<double> flat;
  for (const Vec3& p : pts) flat.insert(flat.end(), {p.x(), p.y(), p.z()});
  btConvexHullComputer hc;
  hc.compute(flat.data(), 3 * sizeof(double), static_cast<int>(pts.size()), 0.0, 0.0);
  Vec3 centroid = Vec3::Zero();
  for (int i = 0; i < hc.vertices.size(); ++i)
    centroid += Vec3(hc.vertices[i].x(), hc.vertices[i].y(), hc.vertices[i].z());
  centroid /= std::max(1, hc.vertices.size());
  std::vector<std::pair<Vec3, double>> planes;
  for (int f = 0; f < hc.faces.size(); ++f) {
    const btConvexHullComputer::Edge* e = &hc.edges[hc.faces[f]];
    const btConvexHullComputer::Edge* e2 = e->getNextEdgeOfFace();
    const btVector3& a = hc.vertices[e->getSourceVertex()];
    const btVector3& b = hc.vertices[e2->getSourceVertex()];
    const btVector3& c = hc.vertices[e2->getTargetVertex()];
    Vec3 n = Vec3(b.x() - a.x(), b.y() - a.y(), b.z() - a.z())
                 .cross(Vec3(c.x() - a.x(), c.y() - a.y(), c.z() - a.z()));
    if (n.norm() < 1e-14) continue;
    n.normalize();
    double d = n.dot(Vec3(a.x(), a.y(), a.z()));
    if (n.dot(centroid) > d) {
      n = -n;
      d = -d;
    }
    planes.emplace_back(n, d);
  }
  return planes;
}

TEST(SimplifyByVertexClustering, KeepsSmallMeshesAndMeetsTheBudget) {
  const TriangleMesh torus = makeTorus(1.0, 0.25, 50, 20);  // 2,000 triangles
  const TriangleMesh same = simplifyByVertexClustering(torus, 2000);
  EXPECT_EQ(same.vertices, torus.vertices);
  EXPECT_EQ(same.triangles, torus.triangles);
  EXPECT_EQ(simplifyByVertexClustering(torus, 0).numTriangles(), 2000);

  for (int target : {100, 400, 1000}) {
    const TriangleMesh s = simplifyByVertexClustering(torus, target);
    EXPECT_LE(s.numTriangles(), target);
    // Bisection picks the finest grid within budget: not far below it.
    EXPECT_GE(s.numTriangles(), target / 4) << target;
    // Every output vertex is an input vertex (bit for bit), used by some triangle.
    std::set<std::array<double, 3>> input;
    for (const Vec3& v : torus.vertices) input.insert({v.x(), v.y(), v.z()});
    std::vector<int> used(s.vertices.size(), 0);
    for (const Vec3& v : s.vertices) EXPECT_TRUE(input.count({v.x(), v.y(), v.z()}));
    std::set<std::array<int, 3>> seen;
    for (const auto& t : s.triangles) {
      EXPECT_TRUE(t[0] != t[1] && t[1] != t[2] && t[0] != t[2]);
      for (int k : t) {
        ASSERT_GE(k, 0);
        ASSERT_LT(k, s.numVertices());
        used[static_cast<size_t>(k)] = 1;
      }
      std::array<int, 3> key = t;
      std::sort(key.begin(), key.end());
      EXPECT_TRUE(seen.insert(key).second) << "duplicate triangle";
    }
    EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0);
  }
}

TEST(SimplifyByVertexClustering, CoarseGridKeepsTheShapeWithinACell) {
  // An icosphere of radius 1 (5,120 triangles): every output vertex is on the sphere (an input
  // vertex) and the output spans the sphere (bounding box within one grid cell of the input's).
  const TriangleMesh sphere = makeIcosphere(Vec3(0.1, -0.2, 0.3), 1.0, 4);
  const TriangleMesh s = simplifyByVertexClustering(sphere, 500);
  ASSERT_GT(s.numTriangles(), 100);
  for (const Vec3& v : s.vertices) EXPECT_NEAR((v - Vec3(0.1, -0.2, 0.3)).norm(), 1.0, 1e-9);
  // ≤ 500 triangles of a sphere: ≥ 6 cells across (n² · 12 ≈ triangles), cell ≤ 2/6 m.
  EXPECT_LT((s.bounds().extent() - sphere.bounds().extent()).cwiseAbs().maxCoeff(), 2.0 / 6.0);
}

TEST(DecomposeConvexHulls, TorusIsDeterministicAndCoveredByItsHulls) {
  const TriangleMesh torus = makeTorus(1.0, 0.25, 50, 20);
  HullOptions o;
  o.targetTriangles = 600;
  Result<HullDecompositionResult> a = decomposeConvexHulls(torus, o);
  ASSERT_TRUE(a.ok()) << a.error();
  Result<HullDecompositionResult> b = decomposeConvexHulls(torus, o);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(a->hulls, b->hulls);  // bit for bit
  const TriangleMesh simple = simplifyByVertexClustering(torus, o.targetTriangles);
  EXPECT_EQ(a->simplifiedTriangles, simple.numTriangles());
  EXPECT_EQ(a->simplifiedVertices, simple.numVertices());
  // A torus is not convex: one hull would fill the hole.
  EXPECT_GE(a->hulls.size(), 4u);
  // Every hull point is a simplified-mesh vertex (HACD's normalisation round trip aside).
  for (const auto& h : a->hulls) {
    ASSERT_GE(h.size(), 4u);
    for (const Vec3& p : h) {
      double nearest = INFINITY;
      for (const Vec3& v : simple.vertices) nearest = std::min(nearest, (p - v).norm());
      EXPECT_LT(nearest, 1e-9);
    }
  }
  // Every simplified vertex lies in (or within 1 mm, < 0.05 % of the 2.5 m diagonal, of) some
  // hull, and no hull reaches into the hole: the hole's centre axis is outside every hull.
  std::vector<std::vector<std::pair<Vec3, double>>> planes;
  for (const auto& h : a->hulls) planes.push_back(hullPlanes(h));
  double worst = 0.0;
  for (const Vec3& v : simple.vertices) {
    double best = INFINITY;
    for (const auto& ps : planes) {
      double out = -INFINITY;
      for (const auto& [n, d] : ps) out = std::max(out, n.dot(v) - d);
      best = std::min(best, out);
    }
    worst = std::max(worst, best);
  }
  RecordProperty("hulls", static_cast<int>(a->hulls.size()));
  RecordProperty("simplified_triangles", a->simplifiedTriangles);
  RecordProperty("worst_outside_um", static_cast<int>(std::lround(worst * 1e6)));
  EXPECT_LT(worst, 1e-3);
  for (const auto& ps : planes) {
    double out = -INFINITY;
    for (const auto& [n, d] : ps) out = std::max(out, n.dot(Vec3::Zero()) - d);
    EXPECT_GT(out, 0.2) << "a hull covers the torus' hole";
  }

  ShapeStore store;
  Result<btCompoundShape*> c = makeHullCompound(a->hulls, &store, 0.004);
  ASSERT_TRUE(c.ok()) << c.error();
  EXPECT_EQ((*c)->getNumChildShapes(), static_cast<int>(a->hulls.size()));
}

TEST(DecomposeConvexHulls, OptionsKeyNamesEveryDecompositionOption) {
  const HullOptions base;
  std::vector<HullOptions> changed(8, base);
  changed[0].targetTriangles = 2000;
  changed[1].minClusters = 3;
  changed[2].concavity = 50;
  changed[3].maxVerticesPerHull = 64;
  changed[4].compacityWeight = 0.2;
  changed[5].volumeWeight = 0.1;
  changed[6].connectDistance = 10;
  changed[7].addExtraDistPoints = !base.addExtraDistPoints;
  std::set<std::string> keys{hullOptionsKey(base)};
  for (const HullOptions& o : changed) EXPECT_TRUE(keys.insert(hullOptionsKey(o)).second);
  HullOptions margin = base;
  margin.margin = 0.01;  // a property of the Bullet shapes, not of the decomposition
  EXPECT_EQ(hullOptionsKey(margin), hullOptionsKey(base));
}

TEST(DecomposeConvexHulls, RejectsEmptyMesh) {
  Result<HullDecompositionResult> r = decomposeConvexHulls(TriangleMesh{});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().find('\n'), std::string::npos);
  ShapeStore store;
  EXPECT_FALSE(makeHullCompound(ConvexHullSet{{Vec3::Zero(), Vec3::UnitX()}}, &store).ok());
}

}  // namespace
}  // namespace ssv::sim
