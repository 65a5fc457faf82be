// Edit scripts (Kim et al. §5 edits as data): JSON round trip, deterministic replay, undo/redo.
#include <gtest/gtest.h>

#include <cstring>

#include "ssv/approx/edit_script.h"
#include "ssv/geometry/mesh_primitives.h"

namespace ssv::approx {
namespace {

Camera sideCamera() {
  Camera c;
  c.eye = Vec3(8.0, 0.0, 0.0);
  c.target = Vec3::Zero();
  c.up = Vec3::UnitY();
  c.nearPlane = 0.1;
  c.farPlane = 50.0;
  return c;
}

EditScript sampleScript() {
  Edit cut1{EditOp::kCut, sideCamera(), {Vec2(0.0, -0.8), Vec2(0.0, 0.8)}};
  Edit cut2{EditOp::kCut, sideCamera(), {Vec2(-0.3, -0.8), Vec2(-0.31, 0.8)}};
  Edit cut3{EditOp::kCut, sideCamera(), {Vec2(0.3, -0.8), Vec2(0.29, 0.8)}};
  Edit merge{EditOp::kMerge, sideCamera(), {Vec2(-0.1, 0.0), Vec2(0.0, 0.01), Vec2(0.1, 0.0)}};
  return {cut1, cut2, cut3, merge};
}

std::string ssvBytes(const std::vector<SSV>& v) {
  std::string out;
  for (const SSV& s : v)
    std::visit(
        [&](const auto& x) {
          out.push_back(static_cast<char>(kindOf(SSV(x))));
          out.append(reinterpret_cast<const char*>(&x), sizeof(x));
        },
        s);
  return out;
}

TEST(EditScript, JsonRoundTripIsExact) {
  const EditScript s = sampleScript();
  const std::string text = editScriptToText(s);
  auto parsed = parseEditScript(text, "edits.json");
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  EXPECT_EQ(editScriptToText(*parsed), text);
  ASSERT_EQ(parsed->size(), s.size());
  EXPECT_EQ((*parsed)[3].op, EditOp::kMerge);
  EXPECT_EQ((*parsed)[1].stroke[1], Vec2(-0.31, 0.8));
  EXPECT_EQ((*parsed)[0].camera.eye, Vec3(8, 0, 0));
}

TEST(EditScript, RejectsMalformedScripts) {
  EXPECT_FALSE(parseEditScript("{}", "e.json").ok());
  EXPECT_FALSE(parseEditScript("[{\"op\":\"slice\"}]", "e.json").ok());
  const auto r = parseEditScript(
      "[{\"op\":\"cut\",\"camera\":{\"eye\":[1,0,0],\"target\":[0,0,0]},\"stroke\":[[0,0]]}]",
      "e.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("e.json: edit 0"), std::string::npos) << r.error();
  EXPECT_FALSE(parseEditScript("[{\"op\":\"merge\",\"camera\":{\"eye\":[1,0,0]},\"stroke\":[[0,0]]}]",
                               "e.json")
                   .ok());
  EXPECT_FALSE(parseEditScript("not json", "e.json").ok());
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
  auto parsed = parseEditScript(editScriptToText(script), "edits.json");
  ASSERT_TRUE(parsed.ok());
  auto b = applyEditScript(m, initial, *parsed);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(segmentationToJsonText(a->segmentation), segmentationToJsonText(b->segmentation));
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

TEST(Camera, ProjectUnprojectRoundTripAndJson) {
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
  const Eigen::Vector4d clip = c.projection() * c.view() * Eigen::Vector4d(w.x(), w.y(), w.z(), 1.0);
  const Vec2 p = c.project(w);
  EXPECT_NEAR(clip.x() / clip.w(), p.x(), 1e-12);
  EXPECT_NEAR(clip.y() / clip.w(), p.y(), 1e-12);
  // The target projects to the centre; viewport conversions are inverse.
  EXPECT_NEAR(c.project(c.target).norm(), 0.0, 1e-12);
  EXPECT_EQ(ndcFromViewport(Vec2(0, 0)), Vec2(-1, 1));
  EXPECT_EQ(viewportFromNdc(ndcFromViewport(Vec2(0.25, 0.75))), Vec2(0.25, 0.75));
  auto back = cameraFromJson(cameraToJson(c), "cam");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->eye, c.eye);
  EXPECT_EQ(back->aspect, c.aspect);
  EXPECT_FALSE(cameraFromJson(nlohmann::json::parse("{\"eye\":[0,0,0],\"target\":[0,0,0]}"), "c").ok());
}

}  // namespace
}  // namespace ssv::approx

namespace ssv::approx {
namespace {

Camera hybridCamera() {
  Camera c;
  c.eye = Vec3(8.0, 0.0, 0.0);
  c.target = Vec3::Zero();
  c.up = Vec3::UnitY();
  c.nearPlane = 0.1;
  c.farPlane = 50.0;
  return c;
}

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
  const Edit cut{EditOp::kCut, hybridCamera(), {Vec2(0.0, -0.8), Vec2(0.0, 0.8)}};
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
  for (int l = 0; l < s.regionCount; ++l) EXPECT_NE(side[static_cast<std::size_t>(l)], 3) << "region " << l;
  // Medial neighbour edges only join points of the same region.
  for (std::size_t i = 0; i < s.medial.size(); ++i)
    for (int j : s.medialNeighbors[i]) ASSERT_EQ(s.medial[i].region, s.medial[static_cast<std::size_t>(j)].region);
  // The grow edit round-trips through JSON.
  auto parsed = parseEditScript(editScriptToText({cut, growEdit()}), "e.json");
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  EXPECT_EQ((*parsed)[1].op, EditOp::kGrow);
  EXPECT_EQ((*parsed)[1].grid, 48);
}

TEST(Hybrid, GrowThenCutSplitsTheRodRegion) {
  const TriangleMesh m = makeDumbbell(1.0, 0.4, 2.0, 32);
  const Segmentation initial = initialSegmentation(m, {}, {}, false);
  auto grown = applyEditScript(m, initial, {growEdit()});
  ASSERT_TRUE(grown.ok()) << grown.error();
  const int before = grown->segmentation.regionCount;
  EXPECT_GE(before, 1);
  const Edit cut{EditOp::kCut, hybridCamera(), {Vec2(0.0, -0.8), Vec2(0.0, 0.8)}};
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

}  // namespace
}  // namespace ssv::approx
