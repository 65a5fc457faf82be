// Medial-axis segmentation on analytic shapes (Kim et al. §4): the segmentation plus one SSV per
// region (approx::approximate with the given regions) must recover the shapes' SSVs.
#include "ssv/approx/medial_segmentation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ssv/approx/approximate.h"
#include "ssv/approx/voxelize.h"
#include "ssv/geometry/mesh_primitives.h"

namespace ssv::approx {
namespace {

struct Outcome {
  MedialSegmentationResult seg;
  ApproximateResult fit;
};

Outcome run(const TriangleMesh& mesh, MedialSegmentationOptions o) {
  auto seg = segmentMedial(mesh, o);
  EXPECT_TRUE(seg.ok()) << seg.error();
  ApproximateOptions ao;
  ao.method = RegionMethod::kGiven;
  ao.givenRegions = seg->segmentation.triangleRegion;
  ao.givenMedial = seg->segmentation.medial;  // the medial prior of the fits, as kMedial does
  auto fit = approximate(mesh, ao);
  EXPECT_TRUE(fit.ok()) << fit.error();
  return {*seg, *fit};
}

MedialSegmentationOptions unitOptions(int grid = 56) {
  MedialSegmentationOptions o = medialPreset(SegmentationLevel::kBalanced);
  o.grid = grid;
  o.threads = 2;
  return o;
}

int countKind(const std::vector<SSV>& s, SSVKind k) {
  int n = 0;
  for (const SSV& x : s) n += kindOf(x) == k;
  return n;
}

TEST(MedialSegmentation, CapsuleIsOneLineSSV) {
  const TriangleMesh mesh = makeCapsule(Vec3(-1, 0, 0), Vec3(1, 0, 0), 0.4, 32, 8);
  const Outcome r = run(mesh, unitOptions());
  ASSERT_EQ(r.fit.ssvs.size(), 1u);
  EXPECT_EQ(kindOf(r.fit.ssvs[0]), SSVKind::kLine);
  EXPECT_NEAR(radiusOf(r.fit.ssvs[0]), 0.4, 0.02);
  EXPECT_LT(r.fit.error.epsilon / r.fit.error.bboxDiagonal, 0.01);
  // The medial axis of a capsule is its segment: every medial ball is near the axis with r ≈ 0.4.
  const MedialAxis& ma = r.seg.medialAxis;
  ASSERT_GT(ma.size(), 20);
  for (int m = 0; m < ma.size(); ++m) {
    const Vec3& p = ma.points[std::size_t(m)];
    EXPECT_LT(std::hypot(p.y(), p.z()), 0.1);
    EXPECT_LE(std::abs(p.x()), 1.1);  // segment end + 2 cells
  }
}

// The planar cross-shaped medial axis grows into arms and junction pieces; the merging by
// error joins arms with the junction (one capsule fits the union better than two), and the two
// remaining pieces of the X capsule merge within the capsule tolerance
// (MedialSegmentationOptions::mergeIncrease: the union fits as well up to the fits' noise, a
// zero bound left them apart and gave 3 SSVs).
TEST(MedialSegmentation, TwoCrossingCapsulesAreTwoLineSSVs) {
  const TriangleMesh mesh =
      concatenate(makeCapsule(Vec3(-1.2, 0, 0), Vec3(1.2, 0, 0), 0.25, 32, 8),
                  makeCapsule(Vec3(0, -1.2, 0), Vec3(0, 1.2, 0), 0.25, 32, 8));
  const Outcome r = run(mesh, unitOptions());
  ASSERT_EQ(r.fit.ssvs.size(), 2u);
  EXPECT_EQ(countKind(r.fit.ssvs, SSVKind::kLine), 2);
  // One capsule along X, one along Y.
  int alongX = 0, alongY = 0;
  for (const SSV& s : r.fit.ssvs) {
    const Vec3 d = std::get<LineSSV>(s).direction().normalized();
    alongX += std::abs(d.x()) > 0.95;
    alongY += std::abs(d.y()) > 0.95;
  }
  EXPECT_EQ(alongX, 1);
  EXPECT_EQ(alongY, 1);
}

TEST(MedialSegmentation, ThickPlateIsOneRectSSV) {
  const TriangleMesh mesh = makeRoundedSlab(2.0, 1.4, 0.2, 24);
  const Outcome r = run(mesh, unitOptions());
  ASSERT_EQ(r.fit.ssvs.size(), 1u);
  EXPECT_EQ(kindOf(r.fit.ssvs[0]), SSVKind::kRect);
  EXPECT_NEAR(radiusOf(r.fit.ssvs[0]), 0.2, 0.02);
}

TEST(MedialSegmentation, DumbbellIsTwoSpheresAndARod) {
  const TriangleMesh mesh = makeDumbbell(0.5, 0.18, 1.4, 40);
  const Outcome r = run(mesh, unitOptions(64));
  ASSERT_EQ(r.fit.ssvs.size(), 3u);
  EXPECT_EQ(countKind(r.fit.ssvs, SSVKind::kPoint), 2);
  EXPECT_EQ(countKind(r.fit.ssvs, SSVKind::kLine), 1);
  for (const SSV& s : r.fit.ssvs) {
    if (kindOf(s) == SSVKind::kPoint) {
      EXPECT_NEAR(radiusOf(s), 0.5, 0.03);
    }
    if (kindOf(s) == SSVKind::kLine) {
      EXPECT_NEAR(radiusOf(s), 0.18, 0.03);
    }
  }
}

// The scenes' torus exactly (R = 1, r = 0.25, makeTorus(1, 0.25, 50, 20) =
// 2,000 triangles), default grid 128, balanced, max-ssvs 8 → 8 LSS forming a ring (each arc
// typed LSS by fit.h's rectOverLineMargin, the arcs evened out by reduceRegions' balancing).
TEST(MedialSegmentation, TorusAtEightIsARingOfEightCapsules) {
  const TriangleMesh mesh = makeTorus(1.0, 0.25, 50, 20);
  ASSERT_EQ(mesh.numTriangles(), 2000);
  MedialSegmentationOptions o = medialPreset(SegmentationLevel::kBalanced);
  ASSERT_EQ(o.grid, 128);
  o.threads = 2;
  o.maxSSVs = 8;
  const Outcome r = run(mesh, o);
  ASSERT_EQ(r.fit.ssvs.size(), 8u);
  ASSERT_EQ(countKind(r.fit.ssvs, SSVKind::kLine), 8);
  EXPECT_LT(r.fit.error.epsilon / r.fit.error.bboxDiagonal, 0.02);
  std::vector<double> angles;
  for (const SSV& s : r.fit.ssvs) {
    const LineSSV& l = std::get<LineSSV>(s);
    const Vec3 mid = 0.5 * (l.a + l.b);
    // Centre near the core circle (radius 1, z = 0), radius near the tube's.
    EXPECT_NEAR(std::hypot(mid.x(), mid.y()), 1.0, 0.1);
    EXPECT_NEAR(mid.z(), 0.0, 0.05);
    EXPECT_NEAR(l.radius, 0.25, 0.03);
    // Axis tangent to the ring circle at the centre: ⟂ to the radial direction and to z.
    const Vec3 d = l.direction().normalized();
    const Vec3 radial = Vec3(mid.x(), mid.y(), 0.0).normalized();
    EXPECT_LT(std::abs(d.dot(radial)), 0.15);
    EXPECT_LT(std::abs(d.z()), 0.1);
    // A 45° arc has a chord of 0.77: the core spans a good part of its arc.
    EXPECT_GT(l.length(), 0.3);
    EXPECT_LT(l.length(), 1.0);
    angles.push_back(std::atan2(mid.y(), mid.x()));
  }
  // An even ring: consecutive centres 45° apart (± 15°), so none is missing or doubled.
  std::sort(angles.begin(), angles.end());
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double next = i + 1 < angles.size() ? angles[i + 1] : angles[0] + 2.0 * std::numbers::pi;
    EXPECT_NEAR(next - angles[i], std::numbers::pi / 4.0, std::numbers::pi / 12.0) << i;
  }
}

TEST(MedialSegmentation, EveryTriangleLabelledAndRegionsConnected) {
  const TriangleMesh mesh = makeDumbbell(0.5, 0.18, 1.4, 40);
  const Outcome r = run(mesh, unitOptions(48));
  const Segmentation& s = r.seg.segmentation;
  ASSERT_EQ(int(s.triangleRegion.size()), mesh.numTriangles());
  for (int l : s.triangleRegion) {
    EXPECT_GE(l, 0);
    EXPECT_LT(l, s.regionCount);
  }
  // Each region is one edge-connected piece of the surface.
  const auto nb = triangleNeighbors(mesh);
  for (int reg = 0; reg < s.regionCount; ++reg) {
    std::vector<char> seen(mesh.triangles.size(), 0);
    int first = -1, total = 0;
    for (int t = 0; t < mesh.numTriangles(); ++t)
      if (s.triangleRegion[std::size_t(t)] == reg) {
        ++total;
        if (first < 0) first = t;
      }
    ASSERT_GE(first, 0);
    std::vector<int> stack{first};
    seen[std::size_t(first)] = 1;
    int reached = 0;
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      ++reached;
      for (int u : nb[std::size_t(t)])
        if (u >= 0 && !seen[std::size_t(u)] && s.triangleRegion[std::size_t(u)] == reg) {
          seen[std::size_t(u)] = 1;
          stack.push_back(u);
        }
    }
    EXPECT_EQ(reached, total) << "region " << reg;
  }
  // Medial points: labels in range; duplicates (§5.3) are exact copies of a medial cell.
  EXPECT_GE(s.medial.size(), std::size_t(r.seg.medialAxis.size()));
  for (const MedialPoint& m : s.medial) EXPECT_LT(m.region, s.regionCount);
}

TEST(MedialSegmentation, IdenticalForOneAndTwoThreads) {
  const TriangleMesh mesh = makeTorus(1.0, 0.3, 48, 12);
  MedialSegmentationOptions o = unitOptions(48);
  o.maxSSVs = 6;
  o.threads = 1;
  const auto a = segmentMedial(mesh, o);
  o.threads = 2;
  const auto b = segmentMedial(mesh, o);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->segmentation.triangleRegion, b->segmentation.triangleRegion);
  ASSERT_EQ(a->medialAxis.size(), b->medialAxis.size());
  for (int m = 0; m < a->medialAxis.size(); ++m) {
    EXPECT_EQ(a->medialAxis.radius[std::size_t(m)], b->medialAxis.radius[std::size_t(m)]);
    EXPECT_EQ(a->medialRegion[std::size_t(m)], b->medialRegion[std::size_t(m)]);
  }
}

TEST(MedialSegmentation, StageMedialStopsAfterTheAxis) {
  const TriangleMesh mesh = makeCapsule(Vec3(-1, 0, 0), Vec3(1, 0, 0), 0.4, 24, 6);
  MedialSegmentationOptions o = unitOptions(40);
  o.stage = MedialStage::kMedialAxis;
  const auto r = segmentMedial(mesh, o);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->segmentation.triangleRegion.empty());
  EXPECT_EQ(int(r->segmentation.medial.size()), r->medialAxis.size());
  EXPECT_GT(r->medialAxis.size(), 0);
}

TEST(MedialSegmentation, RejectsBadInput) {
  EXPECT_FALSE(segmentMedial(TriangleMesh{}, unitOptions()).ok());
  MedialSegmentationOptions o = unitOptions();
  o.grid = 4;
  EXPECT_FALSE(segmentMedial(makeIcosphere(Vec3::Zero(), 1, 2), o).ok());
}

TEST(MedialSegmentation, LevelNames) {
  SegmentationLevel l;
  EXPECT_TRUE(parseSegmentationLevel("tight", &l));
  EXPECT_EQ(l, SegmentationLevel::kTight);
  EXPECT_TRUE(parseSegmentationLevel("coarse", &l));
  EXPECT_STREQ(segmentationLevelName(l), "coarse");
  EXPECT_FALSE(parseSegmentationLevel("medium", &l));
  // Presets order the thresholds: tight < balanced < coarse.
  const auto t = medialPreset(SegmentationLevel::kTight).growing;
  const auto b = medialPreset(SegmentationLevel::kBalanced).growing;
  const auto c = medialPreset(SegmentationLevel::kCoarse).growing;
  EXPECT_LT(t.beta, b.beta);
  EXPECT_LT(b.beta, c.beta);
  EXPECT_LT(t.alpha, c.alpha);
}

}  // namespace
}  // namespace ssv::approx
