// Sketch cut (Kim et al. §5.1, §5.3) on generated meshes with hand-checkable answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "ssv/approx/sketch.h"
#include "ssv/approx/triangle_bvh.h"
#include "ssv/geometry/mesh_primitives.h"
#include "side_camera.h"

namespace ssv::approx {
namespace {

// Dumbbell along Z, seen from +X with Y up: world Z runs along screen −x, so the rod is
// horizontal on screen and a vertical stroke at NDC x = x0 cuts across it.
TriangleMesh dumbbell() { return makeDumbbell(1.0, 0.4, 2.0, 32); }

using test::sideCamera;

Segmentation oneRegion(const TriangleMesh& m) { return initialSegmentation(m, {}, {}, false); }

int countLabel(const Segmentation& s, int l) {
  return static_cast<int>(std::count(s.triangleRegion.begin(), s.triangleRegion.end(), l));
}

TEST(SketchCut, VerticalCutThroughRodMiddleSplitsDumbbellInHalves) {
  const TriangleMesh m = dumbbell();
  const auto r = cutRegion(m, oneRegion(m), sideCamera(), Vec2(0.0, -0.8), Vec2(0.0, 0.8));
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_TRUE(r->applied) << r->message;
  EXPECT_EQ(r->segmentation.regionCount, 2);
  EXPECT_EQ(r->region, 0);
  EXPECT_EQ(r->newRegion, 1);
  EXPECT_EQ(r->curveCount, 1);  // one closed loop around the rod
  // The plane is z = 0 (through the eye and the screen's vertical centre line).
  EXPECT_NEAR(std::abs(r->planeNormal.z()), 1.0, 1e-12);
  EXPECT_NEAR(r->planeOffset, 0.0, 1e-12);
  // Symmetric mesh: exactly half the triangles on each side, and each triangle on the side of
  // its centroid (hand-checkable geometry: z > 0 vs z < 0, up to the plane's orientation).
  const int T = m.numTriangles();
  EXPECT_EQ(countLabel(r->segmentation, 0), T / 2);
  EXPECT_EQ(countLabel(r->segmentation, 1), T / 2);
  const int labelPositiveZ = r->planeNormal.z() > 0 ? 1 : 0;
  for (int t = 0; t < T; ++t) {
    const int expected = m.triangleCentroid(t).z() > 0 ? labelPositiveZ : 1 - labelPositiveZ;
    ASSERT_EQ(r->segmentation.triangleRegion[t], expected) << "triangle " << t;
  }
  // The crossed triangles are the band around z = 0 on the rod only.
  for (int t : r->curveTriangles) {
    EXPECT_LT(std::abs(m.triangleCentroid(t).z()), 0.2);
    EXPECT_NEAR(Eigen::Vector2d(m.triangleCentroid(t).x(), m.triangleCentroid(t).y()).norm(), 0.4, 0.02);
  }
  EXPECT_GE(r->curveTriangles.size(), 64u);  // at least one band of 2·32 triangles
}

TEST(SketchCut, OffCentreCutMatchesPlaneSideOfEveryTriangle) {
  const TriangleMesh m = dumbbell();
  // x0 = 0.05: a plane through the eye, slightly tilted; it still only crosses the rod.
  const auto r = cutRegion(m, oneRegion(m), sideCamera(), Vec2(0.05, -0.8), Vec2(0.05, 0.8));
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_TRUE(r->applied) << r->message;
  int positive = 0;
  for (int t = 0; t < m.numTriangles(); ++t)
    positive += r->planeNormal.dot(m.triangleCentroid(t)) > r->planeOffset;
  EXPECT_EQ(countLabel(r->segmentation, 1), positive);
  EXPECT_EQ(countLabel(r->segmentation, 0), m.numTriangles() - positive);
  EXPECT_NE(positive, m.numTriangles() / 2);  // really off-centre
}

TEST(SketchCut, StrokeMissingTheMeshDoesNothing) {
  const TriangleMesh m = dumbbell();
  const Segmentation s = oneRegion(m);
  const auto r = cutRegion(m, s, sideCamera(), Vec2(0.0, 0.7), Vec2(0.0, 0.9));
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->applied);
  EXPECT_EQ(r->segmentation.triangleRegion, s.triangleRegion);
  EXPECT_EQ(r->segmentation.regionCount, 1);
}

TEST(SketchCut, ShortStrokeInsideASphereDoesNotSeparate) {
  const TriangleMesh m = dumbbell();
  // Sphere centre at z = 1 + sqrt(1 − 0.16) ≈ 1.92 → screen x ≈ −1.92/(8·tan 22.5°) ≈ −0.58.
  const auto r = cutRegion(m, oneRegion(m), sideCamera(), Vec2(-0.58, -0.02), Vec2(-0.58, 0.02));
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->crossedTriangles.empty());
  EXPECT_FALSE(r->applied) << r->message;  // an open curve inside the region separates nothing
  EXPECT_EQ(r->segmentation.regionCount, 1);
}

TEST(SketchCut, NearestCurveIsChosen) {
  // Two capsules along Z, one near the camera (x = +2), one far (x = −2), both in region 0.
  const TriangleMesh nearCap = makeCapsule(Vec3(2, 0, -1.5), Vec3(2, 0, 1.5), 0.4, 24, 6);
  const TriangleMesh farCap = makeCapsule(Vec3(-2, 0, -1.5), Vec3(-2, 0, 1.5), 0.4, 24, 6);
  const TriangleMesh m = concatenate(nearCap, farCap);
  const auto r = cutRegion(m, oneRegion(m), sideCamera(), Vec2(0.0, -0.8), Vec2(0.0, 0.8));
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r->applied) << r->message;
  EXPECT_EQ(r->curveCount, 2);
  for (int t : r->curveTriangles) EXPECT_LT(t, nearCap.numTriangles());
  // The far capsule keeps label 0 entirely; the near one is cut in halves.
  for (int t = nearCap.numTriangles(); t < m.numTriangles(); ++t)
    ASSERT_EQ(r->segmentation.triangleRegion[t], 0);
  EXPECT_EQ(countLabel(r->segmentation, 1), nearCap.numTriangles() / 2);
}

TEST(SketchCut, OnlyTheRegionUnderTheCurveIsSplit) {
  const TriangleMesh m = dumbbell();
  Segmentation s = oneRegion(m);
  // Region 1 = upper sphere (z > 1.9), region 0 = the rest.
  for (int t = 0; t < m.numTriangles(); ++t) s.triangleRegion[t] = m.triangleCentroid(t).z() > 1.9;
  s.regionCount = 2;
  const auto r = cutRegion(m, s, sideCamera(), Vec2(0.0, -0.8), Vec2(0.0, 0.8));
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r->applied) << r->message;
  EXPECT_EQ(r->region, 0);
  EXPECT_EQ(r->newRegion, 2);
  for (int t = 0; t < m.numTriangles(); ++t) {
    if (s.triangleRegion[t] == 1) {
      ASSERT_EQ(r->segmentation.triangleRegion[t], 1);
    }
  }
}

TEST(SketchCut, MedialPointsAreSplitAndSharedOnesDuplicated) {
  const TriangleMesh m = dumbbell();
  // A medial chain along the rod axis: points at z = −1..1 step 0.1, radius = rod radius.
  std::vector<MedialPoint> med;
  std::vector<std::vector<int>> nbr;
  for (int i = 0; i <= 20; ++i) med.push_back({Vec3(0, 0, -1.0 + 0.1 * i), 0.4, 0});
  nbr.resize(med.size());
  for (int i = 0; i + 1 < static_cast<int>(med.size()); ++i) {
    nbr[i].push_back(i + 1);
    nbr[i + 1].push_back(i);
  }
  const Segmentation s = initialSegmentation(m, med, nbr, false);
  const auto r = cutRegion(m, s, sideCamera(), Vec2(0.0, -0.8), Vec2(0.0, 0.8));
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r->applied);
  const Segmentation& o = r->segmentation;
  const int plusLabel = r->planeNormal.z() > 0 ? 1 : 0;
  // Balls of radius 0.4 (+25 %) around points with |z| < 0.5 touch both sides: duplicated.
  EXPECT_GT(r->duplicatedMedialPoints, 0);
  EXPECT_EQ(o.medial.size(), med.size() + static_cast<std::size_t>(r->duplicatedMedialPoints));
  for (std::size_t i = 0; i < med.size(); ++i) {
    const double z = med[i].position.z();
    if (z > 0.6) {
      EXPECT_EQ(o.medial[i].region, plusLabel) << z;
    }
    if (z < -0.6) {
      EXPECT_EQ(o.medial[i].region, 1 - plusLabel) << z;
    }
  }
  // The point at z = 0 exists on both sides.
  std::set<int> labelsAtZero;
  for (const MedialPoint& p : o.medial)
    if (std::abs(p.position.z()) < 1e-9) labelsAtZero.insert(p.region);
  EXPECT_EQ(labelsAtZero, (std::set<int>{0, 1}));
  // No neighbour edge crosses the cut; adjacency stays symmetric; each side stays a chain.
  ASSERT_EQ(o.medialNeighbors.size(), o.medial.size());
  for (std::size_t i = 0; i < o.medial.size(); ++i)
    for (int j : o.medialNeighbors[i]) {
      EXPECT_EQ(o.medial[i].region, o.medial[j].region);
      const auto& back = o.medialNeighbors[j];
      EXPECT_TRUE(std::find(back.begin(), back.end(), static_cast<int>(i)) != back.end());
    }
  EXPECT_EQ(medialCutClasses(o).size(), o.medial.size());
}

TEST(SketchCut, RejectsBadInput) {
  const TriangleMesh m = dumbbell();
  Segmentation s = oneRegion(m);
  EXPECT_FALSE(cutRegion(m, s, sideCamera(), Vec2(0, 0), Vec2(0, 0)).ok());
  s.triangleRegion.pop_back();
  EXPECT_FALSE(cutRegion(m, s, sideCamera(), Vec2(0, -1), Vec2(0, 1)).ok());
}

}  // namespace
}  // namespace ssv::approx
