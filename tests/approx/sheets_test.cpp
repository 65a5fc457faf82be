// Sheets (sheets.cpp and approximate()'s sheet path): what encloses no volume is found by the
// winding number and covered by thin SSVs of at least the minimum thickness.
#include "ssv/approx/sheets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ssv/approx/approximate.h"
#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/geometry/random.h"

namespace ssv::approx {
namespace {

// A flat grid of n × n quads (two triangles each) spanning [0, size]² at z = 0, facing +z.
TriangleMesh planeGrid(int n, double size) {
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.vertices.emplace_back(size * i / n, size * j / n, 0.0);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  }
  return m;
}

// The unit box at the origin without its top (+z) face: five walls, ten triangles.
TriangleMesh openBox() {
  const TriangleMesh box = makeBox(Vec3::Zero(), Vec3::Ones());
  TriangleMesh m;
  m.vertices = box.vertices;
  for (int t = 0; t < box.numTriangles(); ++t)
    if (box.triangleNormal(t).normalized().z() < 0.9)
      m.triangles.push_back(box.triangles[std::size_t(t)]);
  return m;
}

// `b`'s triangles appended to `a`'s.
TriangleMesh joined(TriangleMesh a, const TriangleMesh& b) {
  const int offset = a.numVertices();
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto f : b.triangles) {
    for (int& v : f) v += offset;
    a.triangles.push_back(f);
  }
  return a;
}

// The largest over random points of `tris` of min_j signedDistance(ssvs[j], p): ≤ 0 when
// every point is inside the union.
double worstCoverage(const TriangleMesh& m, const std::vector<int>& tris,
                     const std::vector<SSV>& ssvs) {
  Rng rng(3);
  double worst = -std::numeric_limits<double>::infinity();
  for (int t : tris) {
    const auto& f = m.triangles[std::size_t(t)];
    for (int k = 0; k < 20; ++k) {
      double u = rng.uniform(0, 1), v = rng.uniform(0, 1);
      if (u + v > 1) {
        u = 1 - u;
        v = 1 - v;
      }
      const Vec3 p = m.vertices[std::size_t(f[0])] +
                     u * (m.vertices[std::size_t(f[1])] - m.vertices[std::size_t(f[0])]) +
                     v * (m.vertices[std::size_t(f[2])] - m.vertices[std::size_t(f[0])]);
      double best = std::numeric_limits<double>::infinity();
      for (const SSV& s : ssvs) best = std::min(best, signedDistance(s, p));
      worst = std::max(worst, best);
    }
  }
  return worst;
}

std::vector<int> allTriangles(const TriangleMesh& m) {
  std::vector<int> t(m.triangles.size());
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = int(i);
  return t;
}

double minRadius(const std::vector<SSV>& ssvs) {
  double r = std::numeric_limits<double>::infinity();
  for (const SSV& s : ssvs) r = std::min(r, radiusOf(s));
  return r;
}

TEST(Sheets, ASingleQuadIsOneThinRectangle) {
  const TriangleMesh quad = planeGrid(1, 2.0);
  const std::vector<char> sheet = sheetTriangles(quad, {});
  EXPECT_EQ(std::count(sheet.begin(), sheet.end(), char(1)), 2);
  Result<ApproximateResult> r = approximate(quad, {});
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(r->ssvs.size(), 1u);
  EXPECT_EQ(kindOf(r->ssvs[0]), SSVKind::kRect);
  EXPECT_EQ(r->decomposition, "sheets");
  const double t = kDefaultMinThicknessFraction * quad.bounds().diagonal();
  EXPECT_GE(radiusOf(r->ssvs[0]), 0.5 * t - 1e-12);
  EXPECT_LE(radiusOf(r->ssvs[0]), 0.5 * t + 1e-9);
  EXPECT_LE(worstCoverage(quad, allTriangles(quad), r->ssvs), 1e-9);
  // The rectangle is the quad: the union error is about the radius.
  ASSERT_TRUE(r->error.unionError.has_value());
  EXPECT_LT(r->error.unionError->epsilon, 2.0 * t);
}

TEST(Sheets, APlaneGridIsCoveredWithinTheMinimumThickness) {
  const TriangleMesh grid = planeGrid(20, 10.0);
  ApproximateOptions o;
  o.sheets.minThickness = 0.1;
  Result<ApproximateResult> r = approximate(grid, o);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->ssvs.size(), 1u);
  EXPECT_GE(minRadius(r->ssvs), 0.05 - 1e-12);
  EXPECT_LE(worstCoverage(grid, allTriangles(grid), r->ssvs), 1e-9);
  EXPECT_LT(r->error.unionError->epsilon, 0.1);
}

TEST(Sheets, ABentSheetIsSplitUntilEachPieceIsFlat) {
  // An L of two perpendicular 4 × 1 walls sharing an edge: one rectangle over both would be
  // 4 units thick, so the fit splits it.
  TriangleMesh l = planeGrid(4, 4.0);
  const int n = l.numVertices();
  for (int k = 0; k < n; ++k) {
    Vec3 p = l.vertices[std::size_t(k)];
    l.vertices.emplace_back(p.x(), 0.0, p.y());
  }
  const int base = l.numTriangles();
  for (int t = 0; t < base; ++t) {
    auto f = l.triangles[std::size_t(t)];
    for (int& v : f) v += n;
    l.triangles.push_back(f);
  }
  SheetOptions so;
  so.minThickness = 0.05;
  std::vector<int> labels;
  const std::vector<SSV> ssvs = fitSheets(l, allTriangles(l), so, &labels);
  ASSERT_GE(ssvs.size(), 2u);
  EXPECT_LE(worstCoverage(l, allTriangles(l), ssvs), 1e-9);
  for (const SSV& s : ssvs) EXPECT_LE(radiusOf(s), 0.1 + 1e-9);
  ASSERT_EQ(labels.size(), l.triangles.size());
  for (int lab : labels) EXPECT_LT(lab, int(ssvs.size()));
}

TEST(Sheets, AnOpenBoxIsCoveredWithinTheMinimumThickness) {
  const TriangleMesh box = openBox();
  ASSERT_EQ(box.numTriangles(), 10);
  const double t = kDefaultMinThicknessFraction * box.bounds().diagonal();
  Result<ApproximateResult> r = approximate(box, {});
  ASSERT_TRUE(r.ok()) << r.error();
  // Wide open (the lid's area is a fifth of the walls'): walls of thin SSVs, not a filled box.
  EXPECT_EQ(r->decomposition, "sheets");
  EXPECT_LE(worstCoverage(box, allTriangles(box), r->ssvs), 1e-9);
  EXPECT_LE(r->ssvs.size(), 10u);
  for (const SSV& s : r->ssvs) EXPECT_LE(radiusOf(s), 2.0 * t + 1e-9);
  EXPECT_LT(r->error.unionError->epsilon / r->error.bboxDiagonal, 0.03);
}

TEST(Sheets, AClosedBodyWithASheetGetsBoth) {
  // A closed sphere of radius 1 and, apart from it, a 2 × 2 flag at x = 3.
  TriangleMesh flag = planeGrid(4, 2.0);
  for (Vec3& v : flag.vertices) v = Vec3(3.0, v.x() - 1.0, v.y() - 1.0);
  const TriangleMesh sphere = makeIcosphere(Vec3::Zero(), 1.0, 3);
  const TriangleMesh m = joined(sphere, flag);
  const std::vector<char> sheet = sheetTriangles(m, {});
  std::vector<int> flagTris, sphereTris;
  for (int t = 0; t < m.numTriangles(); ++t)
    (t < sphere.numTriangles() ? sphereTris : flagTris).push_back(t);
  for (int t : sphereTris) EXPECT_EQ(sheet[std::size_t(t)], 0) << t;
  for (int t : flagTris) EXPECT_EQ(sheet[std::size_t(t)], 1) << t;
  Result<ApproximateResult> r = approximate(m, {});
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_NE(r->decomposition.find("+sheets"), std::string::npos) << r->decomposition;
  const double t = kDefaultMinThicknessFraction * m.bounds().diagonal();
  EXPECT_LE(worstCoverage(m, flagTris, r->ssvs), 1e-9);
  EXPECT_LE(worstCoverage(m, sphereTris, r->ssvs), 0.05);
  // The flag's SSVs are thin; the sphere's is not.
  int thin = 0;
  for (const SSV& s : r->ssvs) thin += radiusOf(s) <= 0.5 * t + 1e-9 ? 1 : 0;
  EXPECT_GE(thin, 1);
  EXPECT_LT(thin, int(r->ssvs.size()));
  // Every flag triangle's region is a thin SSV.
  for (int f : flagTris)
    EXPECT_LE(radiusOf(r->ssvs[std::size_t(r->triangleRegion[std::size_t(f)])]), 0.5 * t + 1e-9);
}

TEST(Sheets, AClosedMeshHasNoSheets) {
  const TriangleMesh s = makeIcosphere(Vec3::Zero(), 1.0, 2);
  const std::vector<char> sheet = sheetTriangles(s, {});
  EXPECT_EQ(std::count(sheet.begin(), sheet.end(), char(1)), 0);
}

TEST(Sheets, ManyPiecesAreGroupedWithinTheBudget) {
  // 40 separate small quads in a row: with a budget of 8, at most 8 SSVs, still covering all.
  TriangleMesh m;
  for (int k = 0; k < 40; ++k) {
    TriangleMesh q = planeGrid(1, 0.5);
    for (Vec3& v : q.vertices) v.x() += 1.0 * k;
    m = joined(m, q);
  }
  SheetOptions so;
  so.maxSSVs = 8;
  std::vector<int> labels;
  const std::vector<SSV> ssvs = fitSheets(m, allTriangles(m), so, &labels);
  EXPECT_LE(ssvs.size(), 8u);
  EXPECT_GE(ssvs.size(), 1u);
  EXPECT_LE(worstCoverage(m, allTriangles(m), ssvs), 1e-9);
}

TEST(Sheets, DegenerateOnlyMeshesStayAnError) {
  TriangleMesh m;
  m.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)};
  EXPECT_FALSE(approximate(m, {}).ok());  // no triangles
}

}  // namespace
}  // namespace ssv::approx
