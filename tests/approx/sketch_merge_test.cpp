// Sketch merge (Kim et al. §5.2) and ray casting on generated meshes.
#include <gtest/gtest.h>

#include <algorithm>

#include "side_camera.h"
#include "ssv/approx/sketch.h"
#include "ssv/geometry/mesh_primitives.h"

namespace ssv::approx {
namespace {

using test::sideCamera;

// Dumbbell along Z split in three regions by z: lower sphere (0), rod (1), upper sphere (2).
Segmentation threeRegions(const TriangleMesh& m) {
  Segmentation s = initialSegmentation(m, {}, {}, false);
  for (int t = 0; t < m.numTriangles(); ++t) {
    const double z = m.triangleCentroid(t).z();
    s.triangleRegion[t] = z < -1.0 ? 0 : (z > 1.0 ? 2 : 1);
  }
  s.regionCount = 3;
  for (int i = 0; i < 3; ++i) s.medial.push_back({Vec3(0, 0, -2.0 + 2.0 * i), 0.5, i});
  s.medialNeighbors.resize(3);
  return s;
}

TEST(SketchMerge, CurveAcrossThreeRegionsYieldsOne) {
  const TriangleMesh m = makeDumbbell(1.0, 0.4, 2.0, 32);
  const Segmentation s = threeRegions(m);
  // Screen x ≈ −z/(8·tan 22.5°): z ∈ [−2.9, 2.9] spans about x ∈ [−0.88, 0.88].
  const auto r =
      mergeRegions(m, s, sideCamera(), {Vec2(-0.8, 0.0), Vec2(0.0, 0.02), Vec2(0.8, 0.0)});
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_TRUE(r->applied) << r->message;
  EXPECT_EQ(r->hitRegions, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(r->segmentation.regionCount, 1);
  EXPECT_EQ(r->mergedRegion, 0);
  for (int l : r->segmentation.triangleRegion) ASSERT_EQ(l, 0);
  for (const MedialPoint& p : r->segmentation.medial) EXPECT_EQ(p.region, 0);
}

TEST(SketchMerge, CurveOverTwoRegionsCompactsLabels) {
  const TriangleMesh m = makeDumbbell(1.0, 0.4, 2.0, 32);
  const Segmentation s = threeRegions(m);
  // From the rod (x = 0 ↔ z = 0) to the upper sphere (z ≈ 2 ↔ x ≈ −0.6).
  const auto r = mergeRegions(m, s, sideCamera(), {Vec2(0.0, 0.0), Vec2(-0.6, 0.0)});
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r->applied);
  EXPECT_EQ(r->hitRegions, (std::vector<int>{1, 2}));
  EXPECT_EQ(r->segmentation.regionCount, 2);
  EXPECT_EQ(r->oldToNew, (std::vector<int>{0, 1, 1}));
  int ones = 0;
  for (int t = 0; t < m.numTriangles(); ++t) {
    ASSERT_EQ(r->segmentation.triangleRegion[t], s.triangleRegion[t] == 0 ? 0 : 1);
    ones += r->segmentation.triangleRegion[t] == 1;
  }
  EXPECT_GT(ones, 0);
  EXPECT_EQ(r->segmentation.medial[2].region, 1);
}

// Only the part of the curve inside the view counts: a segment to a far-off point (found by
// fuzz_edit_script: 1e16 NDC units asked for 2e18 samples, an int overflow) merges what its
// visible part crosses, and a curve entirely outside the view hits nothing.
TEST(SketchMerge, CurveIsClippedToTheView) {
  const TriangleMesh m = makeDumbbell(1.0, 0.4, 2.0, 32);
  const Segmentation s = threeRegions(m);
  const auto far = mergeRegions(m, s, sideCamera(), {Vec2(0.0, 0.0), Vec2(-1e16, 0.0)});
  ASSERT_TRUE(far.ok()) << far.error();
  ASSERT_TRUE(far->applied) << far->message;
  const auto clipped = mergeRegions(m, s, sideCamera(), {Vec2(0.0, 0.0), Vec2(-1.0, 0.0)});
  ASSERT_TRUE(clipped.ok());
  EXPECT_EQ(far->hitRegions, (std::vector<int>{1, 2}));
  EXPECT_EQ(far->hitRegions, clipped->hitRegions);
  EXPECT_EQ(far->segmentation.triangleRegion, clipped->segmentation.triangleRegion);
  // From far left to far right through the middle of the view: all three regions.
  const auto across = mergeRegions(m, s, sideCamera(), {Vec2(-1e300, 0.0), Vec2(1e300, 0.0)});
  ASSERT_TRUE(across.ok());
  EXPECT_EQ(across->hitRegions, (std::vector<int>{0, 1, 2}));
  // Outside the view (above it, and beyond a corner): nothing is hit.
  const auto above = mergeRegions(m, s, sideCamera(), {Vec2(-5.0, 1.5), Vec2(5.0, 1.5)});
  ASSERT_TRUE(above.ok());
  EXPECT_FALSE(above->applied);
  EXPECT_TRUE(above->hitRegions.empty());
  const auto corner = mergeRegions(m, s, sideCamera(), {Vec2(3.0, 0.0), Vec2(0.0, 3.0)});
  ASSERT_TRUE(corner.ok());
  EXPECT_TRUE(corner->hitRegions.empty());
  // Far above the view and nearly vertical (found by fuzz_edit_script): clipping rounds the far
  // end onto the view's edge while the near end stays 1.1e7 above it; unclamped, the segment
  // asked for 2.2e9 samples, an int overflow (a UBSan report in the sanitizer build).
  const auto rounded =
      mergeRegions(m, s, sideCamera(), {Vec2(-5.1, 1.13e63), Vec2(0.1, 1.1e7), Vec2(0.1, 1.5)});
  ASSERT_TRUE(rounded.ok()) << rounded.error();
  EXPECT_TRUE(rounded->hitRegions.empty());
}

TEST(SketchMerge, CurveOverOneRegionOrNothingIsANoOp) {
  const TriangleMesh m = makeDumbbell(1.0, 0.4, 2.0, 32);
  const Segmentation s = threeRegions(m);
  auto one = mergeRegions(m, s, sideCamera(), {Vec2(-0.05, 0.0), Vec2(0.05, 0.0)});
  ASSERT_TRUE(one.ok());
  EXPECT_FALSE(one->applied);
  EXPECT_EQ(one->hitRegions, (std::vector<int>{1}));
  EXPECT_EQ(one->segmentation.triangleRegion, s.triangleRegion);
  auto none = mergeRegions(m, s, sideCamera(), {Vec2(0.0, 0.9), Vec2(0.5, 0.9)});
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->applied);
  EXPECT_TRUE(none->hitRegions.empty());
  EXPECT_FALSE(mergeRegions(m, s, sideCamera(), {}).ok());
}

TEST(SketchMerge, RaycastHitsNearestFaceOfABox) {
  const TriangleMesh box = makeBox(Vec3::Zero(), Vec3(1, 2, 3));
  double t = 0.0;
  const int tri = raycastMesh(box, Ray{Vec3(5, 0.3, 0.2), Vec3(-1, 0, 0)}, &t);
  ASSERT_GE(tri, 0);
  EXPECT_NEAR(t, 4.0, 1e-12);  // the face x = +1
  EXPECT_NEAR(box.triangleCentroid(tri).x(), 1.0, 1e-12);
  EXPECT_EQ(raycastMesh(box, Ray{Vec3(5, 3, 0), Vec3(-1, 0, 0)}), -1);
  // Seeded check against the analytic slab intersection.
  std::uint64_t st = 7;
  auto rnd = [&]() {
    st = st * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(st >> 11) / double(1ULL << 53);
  };
  for (int i = 0; i < 100; ++i) {
    const Vec3 o(10 * rnd() - 5, 10 * rnd() - 5, 12);
    const Vec3 target(2 * rnd() - 1, 4 * rnd() - 2, 0);
    const Vec3 d = (target - o).normalized();
    double tt = 0;
    ASSERT_GE(raycastMesh(box, Ray{o, d}, &tt), 0);
    double tmin = -1e300, tmax = 1e300;
    const Vec3 h(1, 2, 3);
    for (int k = 0; k < 3; ++k) {
      const double t1 = (-h[k] - o[k]) / d[k], t2 = (h[k] - o[k]) / d[k];
      tmin = std::max(tmin, std::min(t1, t2));
      tmax = std::min(tmax, std::max(t1, t2));
    }
    EXPECT_NEAR(tt, tmin, 1e-9);
  }
}

}  // namespace
}  // namespace ssv::approx
