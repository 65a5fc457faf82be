// Edit scripts (Kim et al. §5 edits as data): deterministic replay, undo/redo, hybrid
// segmentation, the editor's incremental path (the JSON format:
// tests/io/edit_script_json_test.cpp).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <set>

#include "side_camera.h"
#include "ssv/approx/edit_script.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv_bytes.h"

namespace ssv::approx {
namespace {

using test::sideCamera;
using test::ssvBytes;

EditScript sampleScript() {
  Edit cut1{EditOp::kCut, sideCamera(), {Vec2(0.0, -0.8), Vec2(0.0, 0.8)}};
  Edit cut2{EditOp::kCut, sideCamera(), {Vec2(-0.3, -0.8), Vec2(-0.31, 0.8)}};
  Edit cut3{EditOp::kCut, sideCamera(), {Vec2(0.3, -0.8), Vec2(0.29, 0.8)}};
  Edit merge{EditOp::kMerge, sideCamera(), {Vec2(-0.1, 0.0), Vec2(0.0, 0.01), Vec2(0.1, 0.0)}};
  return {cut1, cut2, cut3, merge};
}

TEST(EditScript, ReplayIsDeterministicAndByteIdentical) {
  const TriangleMesh m = makeDumbbell(1.0, 0.4, 2.0, 32);
  const Segmentation initial = initialSegmentation(m, {}, {}, false);
  const EditScript script = sampleScript();
  auto a = applyEditScript(m, initial, script);
  ASSERT_TRUE(a.ok()) << a.error();
  // Three cuts across the rod → 4 regions; the merge over the middle cut joins two → 3.
  ASSERT_EQ(a->outcomes.size(), 4u);
  for (const EditOutcome& o : a->outcomes) EXPECT_TRUE(o.applied) << o.message;
  EXPECT_EQ(a->segmentation.regionCount, 3);
  auto b = applyEditScript(m, initial, script);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(a->segmentation.triangleRegion, b->segmentation.triangleRegion);
  EXPECT_EQ(a->segmentation.regionCount, b->segmentation.regionCount);
  // Refit of the replayed segmentation is bit-identical too.
  EXPECT_EQ(ssvBytes(refitRegions(m, a->segmentation)), ssvBytes(refitRegions(m, b->segmentation)));
  // Partial replay = undo.
  auto c = applyEditScript(m, initial, script, {}, 1);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->segmentation.regionCount, 2);
}

TEST(EditScript, HistoryCursorUndoRedo) {
  const EditScript s = sampleScript();
  EditHistory h;
  EXPECT_FALSE(h.canUndo());
  h.push(s[0]);
  h.push(s[1]);
  h.push(s[2]);
  EXPECT_EQ(h.cursor(), 3);
  h.undo();
  h.undo();
  EXPECT_EQ(h.active().size(), 1u);
  EXPECT_TRUE(h.canRedo());
  h.redo();
  EXPECT_EQ(h.active().size(), 2u);
  h.push(s[3]);  // drops the redo tail (s[2])
  EXPECT_FALSE(h.canRedo());
  ASSERT_EQ(h.all().size(), 3u);
  EXPECT_EQ(h.all()[2].op, EditOp::kMerge);
}

TEST(Camera, ProjectUnprojectRoundTrip) {
  Camera c;
  c.eye = Vec3(3, 2, 5);
  c.target = Vec3(0.5, -0.2, 0.1);
  c.up = Vec3(0, 1, 0.1);
  c.aspect = 1.6;
  c.fovyDegrees = 50;
  for (double x : {-0.9, 0.0, 0.4})
    for (double y : {-0.7, 0.3}) {
      const Ray r = c.unproject(Vec2(x, y));
      double depth = 0;
      const Vec2 p = c.project(r.origin + 3.7 * r.direction, &depth);
      EXPECT_NEAR(p.x(), x, 1e-12);
      EXPECT_NEAR(p.y(), y, 1e-12);
      EXPECT_GT(depth, 0.0);
    }
  // project() agrees with projection()·view().
  const Vec3 w(0.3, 0.1, -0.4);
  const Eigen::Vector4d clip =
      c.projection() * c.view() * Eigen::Vector4d(w.x(), w.y(), w.z(), 1.0);
  const Vec2 p = c.project(w);
  EXPECT_NEAR(clip.x() / clip.w(), p.x(), 1e-12);
  EXPECT_NEAR(clip.y() / clip.w(), p.y(), 1e-12);
  // The target projects to the centre; viewport conversions are inverse.
  EXPECT_NEAR(c.project(c.target).norm(), 0.0, 1e-12);
  EXPECT_EQ(ndcFromViewport(Vec2(0, 0)), Vec2(-1, 1));
  EXPECT_EQ(viewportFromNdc(ndcFromViewport(Vec2(0.25, 0.75))), Vec2(0.25, 0.75));
}

}  // namespace
}  // namespace ssv::approx

namespace ssv::approx {
namespace {

Edit growEdit() {
  Edit g;
  g.op = EditOp::kGrow;
  g.level = "balanced";
  g.grid = 48;
  return g;
}

// §5.3: a cut made before growing is respected by the grown regions.
TEST(Hybrid, CutThenGrowNeverCrossesTheCut) {
  const TriangleMesh m = makeDumbbell(1.0, 0.4, 2.0, 32);
  const Segmentation initial = initialSegmentation(m, {}, {}, false);
  const Edit cut{EditOp::kCut, sideCamera(), {Vec2(0.0, -0.8), Vec2(0.0, 0.8)}};
  auto r = applyEditScript(m, initial, {cut, growEdit()});
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_TRUE(r->outcomes[0].applied);
  const Segmentation& s = r->segmentation;
  EXPECT_GE(s.regionCount, 2);
  // Every region lies on one side of the plane z = 0.
  std::vector<int> side(static_cast<std::size_t>(s.regionCount), 0);
  for (int t = 0; t < m.numTriangles(); ++t) {
    const int bit = m.triangleCentroid(t).z() > 0 ? 1 : 2;
    side[static_cast<std::size_t>(s.triangleRegion[t])] |= bit;
  }
  for (int l = 0; l < s.regionCount; ++l)
    EXPECT_NE(side[static_cast<std::size_t>(l)], 3) << "region " << l;
  // Medial neighbour edges only join points of the same region.
  for (std::size_t i = 0; i < s.medial.size(); ++i)
    for (int j : s.medialNeighbors[i])
      ASSERT_EQ(s.medial[i].region, s.medial[static_cast<std::size_t>(j)].region);
}

TEST(Hybrid, GrowThenCutSplitsTheRodRegion) {
  const TriangleMesh m = makeDumbbell(1.0, 0.4, 2.0, 32);
  const Segmentation initial = initialSegmentation(m, {}, {}, false);
  auto grown = applyEditScript(m, initial, {growEdit()});
  ASSERT_TRUE(grown.ok()) << grown.error();
  const int before = grown->segmentation.regionCount;
  EXPECT_GE(before, 1);
  // Cut where one grown region covers the whole rod ring and extends to both sides of it
  // (the grower may already have split the rod, e.g. at its middle).
  const Segmentation& g = grown->segmentation;
  double z0 = std::nan("");
  for (double z : {0.0, 0.3, -0.3, 0.6, -0.6}) {
    std::set<int> ring;
    for (int t = 0; t < m.numTriangles(); ++t) {
      const Vec3 c = m.triangleCentroid(t);
      if (std::abs(std::hypot(c.x(), c.y()) - 0.4) < 0.03 && std::abs(c.z() - z) < 0.08)
        ring.insert(g.triangleRegion[t]);
    }
    if (ring.size() != 1) continue;
    bool below = false, above = false;
    for (int t = 0; t < m.numTriangles(); ++t)
      if (g.triangleRegion[t] == *ring.begin()) {
        below = below || m.triangleCentroid(t).z() < z - 0.1;
        above = above || m.triangleCentroid(t).z() > z + 0.1;
      }
    if (below && above) {
      z0 = z;
      break;
    }
  }
  ASSERT_FALSE(std::isnan(z0)) << "no grown region spans a rod ring";
  const double u = sideCamera().project(Vec3(0.0, 0.0, z0)).x();
  const Edit cut{EditOp::kCut, sideCamera(), {Vec2(u, -0.8), Vec2(u, 0.8)}};
  auto r = applyEditScript(m, grown->segmentation, {cut});
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_TRUE(r->outcomes[0].applied) << r->outcomes[0].message;
  EXPECT_EQ(r->segmentation.regionCount, before + 1);
  const int L = r->outcomes[0].changedRegions[0], N = r->outcomes[0].changedRegions[1];
  for (int t = 0; t < m.numTriangles(); ++t) {
    const int l = r->segmentation.triangleRegion[t];
    if (l == N) {
      ASSERT_EQ(grown->segmentation.triangleRegion[t], L);
    }
  }
}

// Medial neighbour edges whose endpoints' closest triangles carry different cut labels.
int edgesAcrossCut(const MedialAxis& ma, const std::vector<int>& cutLabels) {
  int n = 0;
  for (int p = 0; p < ma.size(); ++p)
    for (int q : ma.neighbors[static_cast<std::size_t>(p)])
      n += cutLabels[static_cast<std::size_t>(ma.closestTriangle[static_cast<std::size_t>(p)])] !=
           cutLabels[static_cast<std::size_t>(ma.closestTriangle[static_cast<std::size_t>(q)])];
  return n;
}

// §5.3: a cut made before growing constrains the growing itself (segmentMedial's own output,
// no post-intersection): no medial edge crosses the cut, no grown surface region crosses it,
// every triangle maps to a medial point of its own side.
TEST(Hybrid, PreGrowthCutIsAConstraintOfRegionGrowing) {
  const TriangleMesh m = makeDumbbell(1.0, 0.4, 2.0, 32);
  const Edit cut{EditOp::kCut, sideCamera(), {Vec2(0.0, -0.8), Vec2(0.0, 0.8)}};
  auto c = applyEdit(m, initialSegmentation(m, {}, {}, false), cut);
  ASSERT_TRUE(c.ok()) << c.error();
  ASSERT_TRUE(c->outcome.applied);
  const std::vector<int>& cutLabels = c->segmentation.triangleRegion;
  MedialSegmentationOptions mo = medialPreset(SegmentationLevel::kCoarse);
  mo.grid = 48;
  auto unconstrained = segmentMedial(m, mo);
  ASSERT_TRUE(unconstrained.ok()) << unconstrained.error();
  // Without the constraint the medial axis of the rod is connected across z = 0 and some grown
  // region has triangles on both sides (so the assertions below can fail).
  EXPECT_GT(edgesAcrossCut(unconstrained->medialAxis, cutLabels), 0);
  auto spansBothSides = [&](const Segmentation& s) {
    std::vector<int> side(static_cast<std::size_t>(s.regionCount), 0);
    for (int t = 0; t < m.numTriangles(); ++t)
      side[static_cast<std::size_t>(s.triangleRegion[t])] |=
          1 << cutLabels[static_cast<std::size_t>(t)];
    return std::count(side.begin(), side.end(), 3);
  };
  EXPECT_GT(spansBothSides(unconstrained->segmentation), 0);
  mo.preGrowthCuts = cutLabels;
  auto held = segmentMedial(m, mo);
  ASSERT_TRUE(held.ok()) << held.error();
  EXPECT_EQ(held->medialAxis.size(), unconstrained->medialAxis.size());
  EXPECT_EQ(edgesAcrossCut(held->medialAxis, cutLabels), 0);
  EXPECT_EQ(spansBothSides(held->segmentation), 0);
  EXPECT_GE(held->segmentation.regionCount, 2);
  for (int t = 0; t < m.numTriangles(); ++t) {
    const int mp = held->triangleMedial[static_cast<std::size_t>(t)];
    ASSERT_EQ(cutLabels[static_cast<std::size_t>(
                  held->medialAxis.closestTriangle[static_cast<std::size_t>(mp)])],
              cutLabels[static_cast<std::size_t>(t)]);
  }
  // A label vector of the wrong size is an input error.
  mo.preGrowthCuts.pop_back();
  EXPECT_FALSE(segmentMedial(m, mo).ok());
}

// §5.3: after cut-then-grow, medial points whose balls touch both sides are duplicated, one
// copy per side, and the copies are not neighbours.
TEST(Hybrid, CutThenGrowDuplicatesMedialPointsSharedAcrossTheCut) {
  const TriangleMesh m = makeDumbbell(1.0, 0.4, 2.0, 32);
  const Segmentation initial = initialSegmentation(m, {}, {}, false);
  const Edit cut{EditOp::kCut, sideCamera(), {Vec2(0.0, -0.8), Vec2(0.0, 0.8)}};
  auto r = applyEditScript(m, initial, {cut, growEdit()});
  ASSERT_TRUE(r.ok()) << r.error();
  const Segmentation& s = r->segmentation;
  std::vector<int> side(static_cast<std::size_t>(s.regionCount), 0);
  for (int t = 0; t < m.numTriangles(); ++t)
    side[static_cast<std::size_t>(s.triangleRegion[t])] |= m.triangleCentroid(t).z() > 0 ? 1 : 2;
  std::map<std::array<double, 3>, int> sidesAt;
  for (const MedialPoint& p : s.medial)
    if (p.region >= 0)
      sidesAt[{p.position.x(), p.position.y(), p.position.z()}] |=
          side[static_cast<std::size_t>(p.region)];
  int shared = 0;
  for (const auto& [pos, mask] : sidesAt)
    if (mask == 3) {
      ++shared;
      EXPECT_LT(std::abs(pos[2]), 0.4 * 1.25 + 0.05) << "a duplicated point lies near the cut";
    }
  EXPECT_GT(shared, 0);
}

TEST(EditScript, ApproximateWithEditsEqualsTheIncrementalEditorStateAndIsByteIdentical) {
  const TriangleMesh m = makeDumbbell(1.0, 0.4, 2.0, 32);
  const Segmentation initial = initialSegmentation(m, {}, {}, false);
  const EditScript script = sampleScript();
  auto a = approximateWithEdits(m, initial, script);
  ASSERT_TRUE(a.ok()) << a.error();
  EXPECT_EQ(a->ssvs.size(), 3u);
  EXPECT_EQ(a->edits, 4);
  // The editor's interactive path: edit by edit, refitting only the changed regions.
  Segmentation s = initial;
  std::vector<SSV> ssvs = refitRegions(m, s);
  for (const Edit& e : script) {
    auto r = applyEdit(m, s, e);
    ASSERT_TRUE(r.ok());
    std::vector<SSV> next(static_cast<std::size_t>(r->segmentation.regionCount), SSV(PointSSV{}));
    for (std::size_t l = 0; l < r->outcome.oldToNew.size(); ++l)
      next[static_cast<std::size_t>(r->outcome.oldToNew[l])] = ssvs[l];
    refitRegions(m, r->segmentation, r->outcome.changedRegions, &next);
    s = r->segmentation;
    ssvs = next;
  }
  EXPECT_EQ(ssvBytes(ssvs), ssvBytes(a->ssvs));
}

}  // namespace
}  // namespace ssv::approx
