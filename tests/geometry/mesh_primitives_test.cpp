// Tests approx/geometry/src/mesh_primitives.cpp: every generator yields a closed, consistently
// outward-oriented 2-manifold without duplicate vertices, with the right Euler characteristic,
// vertices on the analytic surface and volume converging to the analytic one.

#include "ssv/geometry/mesh_primitives.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <utility>
#include <vector>

#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/mass_properties.h"

namespace ssv {
namespace {

constexpr double kPi = std::numbers::pi;

struct Topology {
  int vertices = 0, edges = 0, faces = 0;
  int badEdges = 0;        // undirected edges not used exactly once in each direction
  int unusedVertices = 0;  // vertices referenced by no triangle
  int duplicateVertices = 0;
  int degenerateTriangles = 0;  // repeated index or zero area
  int components = 0;
  int euler() const { return vertices - edges + faces; }
};

Topology analyse(const TriangleMesh& m) {
  Topology t;
  t.vertices = m.numVertices();
  t.faces = m.numTriangles();
  std::map<std::pair<int, int>, int> directed;
  std::vector<int> parent(m.numVertices());
  for (int i = 0; i < m.numVertices(); ++i) parent[i] = i;
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<bool> used(m.numVertices(), false);
  for (int f = 0; f < m.numTriangles(); ++f) {
    const auto& tri = m.triangles[f];
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(tri[k], 0);
      EXPECT_LT(tri[k], m.numVertices());
      used[tri[k]] = true;
      ++directed[{tri[k], tri[(k + 1) % 3]}];
      parent[find(tri[k])] = find(tri[(k + 1) % 3]);
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] || !(m.triangleArea(f) > 0.0)) {
      ++t.degenerateTriangles;
    }
  }
  std::set<std::pair<int, int>> undirected;
  for (const auto& [e, n] : directed) {
    undirected.insert(std::minmax(e.first, e.second));
    const auto rev = directed.find({e.second, e.first});
    if (n != 1 || rev == directed.end() || rev->second != 1) ++t.badEdges;
  }
  t.edges = static_cast<int>(undirected.size());
  std::set<int> roots;
  for (int i = 0; i < m.numVertices(); ++i) {
    if (!used[i]) ++t.unusedVertices;
    roots.insert(find(i));
  }
  t.components = static_cast<int>(roots.size());
  std::vector<std::array<double, 3>> sorted;
  for (const Vec3& v : m.vertices) sorted.push_back({v.x(), v.y(), v.z()});
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    if (sorted[i] == sorted[i - 1]) ++t.duplicateVertices;
  }
  return t;
}

/// Closed, oriented, clean, with Euler characteristic 2·components − 2·genus.
void expectClosedManifold(const TriangleMesh& m, int components, int totalGenus) {
  const Topology t = analyse(m);
  EXPECT_EQ(t.badEdges, 0);
  EXPECT_EQ(t.unusedVertices, 0);
  EXPECT_EQ(t.duplicateVertices, 0);
  EXPECT_EQ(t.degenerateTriangles, 0);
  EXPECT_EQ(t.components, components);
  EXPECT_EQ(t.euler(), 2 * components - 2 * totalGenus);
  EXPECT_EQ(2 * t.edges, 3 * t.faces);  // closed triangle mesh
}

/// Largest |signedDistance| of the mesh vertices to `s`.
double maxVertexDeviation(const TriangleMesh& m, const SSV& s) {
  double worst = 0.0;
  for (const Vec3& v : m.vertices) worst = std::max(worst, std::abs(signedDistance(s, v)));
  return worst;
}

/// Every triangle normal points away from the reference interior point `inside` (star-shaped
/// shapes only).
int countInwardTriangles(const TriangleMesh& m, const Vec3& inside) {
  int bad = 0;
  for (int f = 0; f < m.numTriangles(); ++f) {
    if (m.triangleNormal(f).dot(m.triangleCentroid(f) - inside) <= 0.0) ++bad;
  }
  return bad;
}

TEST(MeshPrimitives, BoxIsClosedWithExactVolume) {
  const TriangleMesh box = makeBox(Vec3(1, 2, 3), Vec3(0.5, 1.0, 1.5));
  EXPECT_EQ(box.numVertices(), 8);
  EXPECT_EQ(box.numTriangles(), 12);
  expectClosedManifold(box, 1, 0);
  EXPECT_EQ(countInwardTriangles(box, Vec3(1, 2, 3)), 0);
  EXPECT_NEAR(meshMassProperties(box).volume, 1.0 * 2.0 * 3.0, 1e-12);
  const Aabb b = box.bounds();
  EXPECT_EQ(b.min, Vec3(0.5, 1.0, 1.5));
  EXPECT_EQ(b.max, Vec3(1.5, 3.0, 4.5));
}

TEST(MeshPrimitives, IcosphereCountsAndSurface) {
  for (int n = 0; n <= 4; ++n) {
    const TriangleMesh s = makeIcosphere(Vec3(0.1, -0.2, 0.3), 2.0, n);
    const int pow4 = 1 << (2 * n);
    EXPECT_EQ(s.numTriangles(), 20 * pow4);
    EXPECT_EQ(s.numVertices(), 10 * pow4 + 2);
    expectClosedManifold(s, 1, 0);
    EXPECT_EQ(countInwardTriangles(s, Vec3(0.1, -0.2, 0.3)), 0);
    EXPECT_LT(maxVertexDeviation(s, PointSSV{Vec3(0.1, -0.2, 0.3), 2.0}), 1e-14);
  }
  // Inscribed: volume below 4/3 π r³, error shrinking ~4× per level (O(h²)).
  const double exact = 4.0 / 3.0 * kPi * 8.0;
  double prevErr = 0.0;
  for (int n = 1; n <= 5; ++n) {
    const double err = exact - meshMassProperties(makeIcosphere(Vec3::Zero(), 2.0, n)).volume;
    EXPECT_GT(err, 0.0);
    if (n > 1) {
      EXPECT_GT(prevErr / err, 3.5);
      EXPECT_LT(prevErr / err, 4.5);
    }
    prevErr = err;
  }
  EXPECT_LT(prevErr / exact, 1e-3);  // level 5
}

TEST(MeshPrimitives, TorusIsGenusOneWithStandardCount) {
  const TriangleMesh t = makeTorus(1.0, 0.25, 50, 20);
  EXPECT_EQ(t.numTriangles(), 2000);
  EXPECT_EQ(t.numVertices(), 1000);
  expectClosedManifold(t, 1, 1);
  // Every vertex at distance r from the core circle.
  double worst = 0.0;
  for (const Vec3& v : t.vertices) {
    const double ring = std::hypot(v.x(), v.y());
    worst = std::max(worst, std::abs(std::hypot(ring - 1.0, v.z()) - 0.25));
  }
  EXPECT_LT(worst, 1e-15);
  // Volume approaches 2π²Rr² from below.
  const double exact = 2.0 * kPi * kPi * 1.0 * 0.25 * 0.25;
  const double coarse = meshMassProperties(t).volume;
  const double fine = meshMassProperties(makeTorus(1.0, 0.25, 400, 160)).volume;
  EXPECT_LT(coarse, exact);
  EXPECT_NEAR(coarse, exact, 0.03 * exact);
  EXPECT_NEAR(fine, exact, 5e-4 * exact);
}

TEST(MeshPrimitives, CapsuleMatchesLineSSV) {
  const Vec3 a(0.3, -1.0, 2.0), b(1.3, 0.5, 1.0);
  const double r = 0.4;
  const TriangleMesh c = makeCapsule(a, b, r, 32, 8);
  expectClosedManifold(c, 1, 0);
  EXPECT_EQ(countInwardTriangles(c, 0.5 * (a + b)), 0);
  const LineSSV lss{a, b, r};
  EXPECT_LT(maxVertexDeviation(c, lss), 1e-14);
  // Poles lie on the axis beyond the endpoints.
  const Vec3 axis = (b - a).normalized();
  double lo = 1e9, hi = -1e9;
  for (const Vec3& v : c.vertices) {
    lo = std::min(lo, (v - a).dot(axis));
    hi = std::max(hi, (v - a).dot(axis));
  }
  EXPECT_NEAR(lo, -r, 1e-14);
  EXPECT_NEAR(hi, (b - a).norm() + r, 1e-14);
  const double fine = meshMassProperties(makeCapsule(a, b, r, 256, 64)).volume;
  EXPECT_LT(fine, ssvVolume(lss));
  EXPECT_NEAR(fine, ssvVolume(lss), 3e-4 * ssvVolume(lss));
}

TEST(MeshPrimitives, DegenerateCapsuleIsUVSphere) {
  const TriangleMesh s = makeCapsule(Vec3(1, 1, 1), Vec3(1, 1, 1), 0.5, 12, 6);
  expectClosedManifold(s, 1, 0);
  EXPECT_EQ(s.numVertices(), 12 * 11 + 2);  // 11 latitude rings, 2 poles
  EXPECT_LT(maxVertexDeviation(s, PointSSV{Vec3(1, 1, 1), 0.5}), 1e-15);
}

TEST(MeshPrimitives, RoundedSlabMatchesRectSSV) {
  for (int segments : {4, 5, 16, 33}) {
    const double sx = 1.5, sy = 0.6, r = 0.2;
    const TriangleMesh m = makeRoundedSlab(sx, sy, r, segments);
    SCOPED_TRACE(segments);
    expectClosedManifold(m, 1, 0);
    EXPECT_EQ(countInwardTriangles(m, Vec3::Zero()), 0);
    const RectSSV rss{Vec3(-sx / 2, -sy / 2, 0), Vec3(sx, 0, 0), Vec3(0, sy, 0), r};
    EXPECT_LT(maxVertexDeviation(m, rss), 1e-15);
    const Aabb box = m.bounds();
    EXPECT_NEAR(box.max.x(), sx / 2 + r, 1e-15);
    EXPECT_NEAR(box.max.y(), sy / 2 + r, 1e-15);
    EXPECT_NEAR(box.max.z(), r, 1e-15);
    EXPECT_NEAR(box.min.z(), -r, 1e-15);
  }
  const RectSSV rss{Vec3(-0.75, -0.3, 0), Vec3(1.5, 0, 0), Vec3(0, 0.6, 0), 0.2};
  const double exact = ssvVolume(rss);
  const double v16 = meshMassProperties(makeRoundedSlab(1.5, 0.6, 0.2, 16)).volume;
  const double v64 = meshMassProperties(makeRoundedSlab(1.5, 0.6, 0.2, 64)).volume;
  EXPECT_LT(v16, v64);
  EXPECT_LT(v64, exact);
  EXPECT_NEAR(v64, exact, 1.5e-3 * exact);  // 64-gon cross-sections: ~1.6e-3 on the rounded part
  EXPECT_GT((exact - v16) / (exact - v64), 12.0);  // O(h²): ~16× for 4× finer
}

TEST(MeshPrimitives, DumbbellIsOneClosedSurface) {
  const double R = 0.5, rho = 0.15, L = 2.0;
  const TriangleMesh m = makeDumbbell(R, rho, L, 32);
  expectClosedManifold(m, 1, 0);
  const double w = std::sqrt(R * R - rho * rho), c = L / 2 + w;
  const Aabb box = m.bounds();
  EXPECT_NEAR(box.max.z(), c + R, 1e-15);
  EXPECT_NEAR(box.min.z(), -c - R, 1e-15);
  EXPECT_NEAR(box.max.x(), R, 1e-3);  // equator ring samples the sphere's widest circle
  // Each vertex lies on one of the three pieces: sphere, sphere, or the rod's cylinder.
  int onRod = 0;
  for (const Vec3& v : m.vertices) {
    const double dTop = std::abs((v - Vec3(0, 0, c)).norm() - R);
    const double dBot = std::abs((v - Vec3(0, 0, -c)).norm() - R);
    const bool rod =
        std::abs(v.z()) <= L / 2 + 1e-12 && std::abs(std::hypot(v.x(), v.y()) - rho) < 1e-14;
    if (rod) ++onRod;
    EXPECT_TRUE(rod || dTop < 1e-14 || dBot < 1e-14) << v.transpose();
  }
  EXPECT_GT(onRod, 32 * 10);
  // Volume: two spheres minus the caps cut off by the rod, plus the rod; inscribed mesh → below.
  const double h = R - w;  // height of each cap removed where the rod enters
  const double cap = kPi * h * h * (3 * R - h) / 3.0;
  const double exact = 2.0 * (4.0 / 3.0 * kPi * R * R * R - cap) + kPi * rho * rho * L;
  const double fine = meshMassProperties(makeDumbbell(R, rho, L, 256)).volume;
  EXPECT_LT(fine, exact);
  EXPECT_NEAR(fine, exact, 5e-4 * exact);
}

TEST(MeshPrimitives, CylinderIsClosed) {
  const Vec3 a(0, 0, -1), b(0.5, 0.5, 1.0);
  const TriangleMesh m = makeCylinder(a, b, 0.3, 24);
  expectClosedManifold(m, 1, 0);
  EXPECT_EQ(countInwardTriangles(m, 0.5 * (a + b)), 0);
  const double len = (b - a).norm();
  const double exact = kPi * 0.09 * len;
  const double fine = meshMassProperties(makeCylinder(a, b, 0.3, 512)).volume;
  EXPECT_LT(fine, exact);
  EXPECT_NEAR(fine, exact, 1e-4 * exact);
}

TEST(MeshPrimitives, SurfaceOfRevolutionOpenAndClosedProfiles) {
  // Open profile: a cone-like spindle (3 rings + 2 poles).
  const std::vector<Vec2> spindle = {{0, -1}, {0.5, -0.5}, {0.7, 0}, {0.5, 0.5}, {0, 1}};
  const TriangleMesh s = makeSurfaceOfRevolution(spindle, 7);
  EXPECT_EQ(s.numVertices(), 3 * 7 + 2);
  EXPECT_EQ(s.numTriangles(), 2 * 7 + 2 * 7 * 2);
  expectClosedManifold(s, 1, 0);
  EXPECT_GT(meshMassProperties(s).volume, 0.0);
  // Closed profile: a square cross-section ring (genus 1), counter-clockwise.
  const std::vector<Vec2> square = {{1, -0.2}, {1.4, -0.2}, {1.4, 0.2}, {1, 0.2}};
  const TriangleMesh ring = makeSurfaceOfRevolution(square, 64);
  expectClosedManifold(ring, 1, 1);
  const double exact = kPi * (1.4 * 1.4 - 1.0) * 0.4;  // annulus × height
  const double v = meshMassProperties(ring).volume;
  EXPECT_GT(v, 0.0);
  EXPECT_NEAR(v, exact, 2e-3 * exact);  // inscribed 64-gon
  // Clockwise profile → inside-out surface.
  const std::vector<Vec2> cw(square.rbegin(), square.rend());
  EXPECT_NEAR(meshMassProperties(makeSurfaceOfRevolution(cw, 64)).volume, -v, 1e-12);
}

TEST(MeshPrimitives, ConcatenateAndTransform) {
  const TriangleMesh a = makeIcosphere(Vec3(-3, 0, 0), 1.0, 2);
  const TriangleMesh b = makeTorus(1.0, 0.25, 50, 20);
  const TriangleMesh c = concatenate(a, b);
  EXPECT_EQ(c.numVertices(), a.numVertices() + b.numVertices());
  EXPECT_EQ(c.numTriangles(), a.numTriangles() + b.numTriangles());
  expectClosedManifold(c, 2, 1);
  EXPECT_NEAR(meshMassProperties(c).volume,
              meshMassProperties(a).volume + meshMassProperties(b).volume, 1e-12);

  Transform xf;
  xf.R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  xf.p = Vec3(5, -6, 7);
  const TriangleMesh moved = transformed(c, xf);
  expectClosedManifold(moved, 2, 1);
  EXPECT_NEAR(meshMassProperties(moved).volume, meshMassProperties(c).volume, 1e-10);
  EXPECT_TRUE(moved.vertices[17].isApprox(xf.apply(c.vertices[17]), 1e-15));
}

TEST(MeshPrimitives, GeneratorsAreDeterministic) {
  const TriangleMesh a = makeRoundedSlab(1.0, 0.5, 0.1, 20);
  const TriangleMesh b = makeRoundedSlab(1.0, 0.5, 0.1, 20);
  ASSERT_EQ(a.numVertices(), b.numVertices());
  EXPECT_EQ(a.triangles, b.triangles);
  for (int i = 0; i < a.numVertices(); ++i) EXPECT_EQ(a.vertices[i], b.vertices[i]);
}

}  // namespace
}  // namespace ssv
