// The edit-script file format (ssv/io/edit_script_json.h): exact JSON round trips, malformed
// scripts refused in one line naming the edit, parsed scripts replayed byte-identically, the
// camera object, the edited approximation file.
#include "ssv/io/edit_script_json.h"

#include <gtest/gtest.h>

#include "../approx/side_camera.h"
#include "../approx/ssv_bytes.h"
#include "ssv/approx/edit_script.h"
#include "ssv/geometry/mesh_primitives.h"

namespace ssv::io {
namespace {

using approx::applyEditScript;
using approx::approximateWithEdits;
using approx::Camera;
using approx::Edit;
using approx::EditOp;
using approx::EditScript;
using approx::initialSegmentation;
using approx::refitRegions;
using approx::Segmentation;
using approx::test::sideCamera;
using approx::test::ssvBytes;

EditScript sampleScript() {
  Edit cut1{EditOp::kCut, sideCamera(), {Vec2(0.0, -0.8), Vec2(0.0, 0.8)}};
  Edit cut2{EditOp::kCut, sideCamera(), {Vec2(-0.3, -0.8), Vec2(-0.31, 0.8)}};
  Edit cut3{EditOp::kCut, sideCamera(), {Vec2(0.3, -0.8), Vec2(0.29, 0.8)}};
  Edit merge{EditOp::kMerge, sideCamera(), {Vec2(-0.1, 0.0), Vec2(0.0, 0.01), Vec2(0.1, 0.0)}};
  return {cut1, cut2, cut3, merge};
}

TEST(EditScriptJson, RoundTripIsExact) {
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

TEST(EditScriptJson, GrowEditRoundTrips) {
  Edit grow;
  grow.op = EditOp::kGrow;
  grow.level = "balanced";
  grow.grid = 48;
  const Edit cut{EditOp::kCut, sideCamera(), {Vec2(0.0, -0.8), Vec2(0.0, 0.8)}};
  auto parsed = parseEditScript(editScriptToText({cut, grow}), "e.json");
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  EXPECT_EQ((*parsed)[1].op, EditOp::kGrow);
  EXPECT_EQ((*parsed)[1].grid, 48);
  EXPECT_EQ((*parsed)[1].level, "balanced");
}

TEST(EditScriptJson, RejectsMalformedScripts) {
  EXPECT_FALSE(parseEditScript("{}", "e.json").ok());
  EXPECT_FALSE(parseEditScript("[{\"op\":\"slice\"}]", "e.json").ok());
  const auto r = parseEditScript(
      "[{\"op\":\"cut\",\"camera\":{\"eye\":[1,0,0],\"target\":[0,0,0]},\"stroke\":[[0,0]]}]",
      "e.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("e.json: edit 0"), std::string::npos) << r.error();
  EXPECT_FALSE(parseEditScript(
                   "[{\"op\":\"merge\",\"camera\":{\"eye\":[1,0,0]},\"stroke\":[[0,0]]}]", "e.json")
                   .ok());
  EXPECT_FALSE(parseEditScript("not json", "e.json").ok());
  // Counts must be integers in the CLI's ranges: 2^32 + 8 must not wrap to a valid grid of 8.
  for (const char* grow : {R"([{"op":"grow","grid":4294967304}])", R"([{"op":"grow","grid":2048}])",
                           R"([{"op":"grow","grid":64.5}])", R"([{"op":"grow","max_ssvs":1e30}])",
                           R"([{"op":"grow","max_ssvs":-1}])"}) {
    const auto g = parseEditScript(grow, "e.json");
    ASSERT_FALSE(g.ok()) << grow;
    EXPECT_NE(g.error().find("e.json: edit 0"), std::string::npos) << g.error();
  }
  EXPECT_TRUE(parseEditScript(R"([{"op":"grow","grid":1024,"max_ssvs":0}])", "e.json").ok());
}

TEST(EditScriptJson, ParsedScriptReplaysByteIdentically) {
  const TriangleMesh m = makeDumbbell(1.0, 0.4, 2.0, 32);
  const Segmentation initial = initialSegmentation(m, {}, {}, false);
  const EditScript script = sampleScript();
  auto a = applyEditScript(m, initial, script);
  ASSERT_TRUE(a.ok()) << a.error();
  auto parsed = parseEditScript(editScriptToText(script), "edits.json");
  ASSERT_TRUE(parsed.ok());
  auto b = applyEditScript(m, initial, *parsed);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(a->segmentation.regionCount, 3);
  EXPECT_EQ(segmentationToJsonText(a->segmentation), segmentationToJsonText(b->segmentation));
  EXPECT_EQ(ssvBytes(refitRegions(m, a->segmentation)), ssvBytes(refitRegions(m, b->segmentation)));
}

TEST(EditScriptJson, CameraRoundTripsAndADegenerateOneIsRefused) {
  Camera c;
  c.eye = Vec3(3, 2, 5);
  c.target = Vec3(0.5, -0.2, 0.1);
  c.up = Vec3(0, 1, 0.1);
  c.aspect = 1.6;
  c.fovyDegrees = 50;
  auto back = cameraFromJson(cameraToJson(c), "cam");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->eye, c.eye);
  EXPECT_EQ(back->aspect, c.aspect);
  EXPECT_FALSE(
      cameraFromJson(nlohmann::json::parse("{\"eye\":[0,0,0],\"target\":[0,0,0]}"), "c").ok());
}

TEST(EditScriptJson, EditedApproximationFileIsByteIdenticalFromAParsedScript) {
  const TriangleMesh m = makeDumbbell(1.0, 0.4, 2.0, 32);
  const Segmentation initial = initialSegmentation(m, {}, {}, false);
  const EditScript script = sampleScript();
  auto a = approximateWithEdits(m, initial, script);
  ASSERT_TRUE(a.ok()) << a.error();
  // The saved file: same bytes from a script that went through JSON.
  EditSource src;
  src.meshPath = "dumbbell.off";
  src.inputTriangles = m.numTriangles();
  src.inputVertices = m.numVertices();
  src.baseName = "one region";
  const std::string text = toJsonText(editedApproximationFile(*a, src));
  auto parsed = parseEditScript(editScriptToText(script), "e.json");
  ASSERT_TRUE(parsed.ok());
  auto b = approximateWithEdits(m, initial, *parsed);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(toJsonText(editedApproximationFile(*b, src)), text);
  const ApproximationFile f = editedApproximationFile(*a, src);
  EXPECT_EQ(f.triangleRegion, a->segmentation.triangleRegion);
  EXPECT_EQ(f.stats["method"], "edit");
  EXPECT_GT(f.error.epsilon, 0.0);
}

}  // namespace
}  // namespace ssv::io
