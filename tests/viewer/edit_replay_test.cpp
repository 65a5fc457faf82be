// `ssv approximate MESH --edits EDITS.json` replays headless exactly what `ssv edit` saved: the
// same .ssv.json bytes (issue "Viewer", edit scripts). Both run approx::approximateWithEdits.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "../approx/side_camera.h"
#include "ssv/approx/camera.h"
#include "ssv/approx/edit_script.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/io/edit_script_json.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/ssv_json.h"
#include "ssv_run.h"

namespace ssv::viewer {
namespace {

int run(const std::string& args) { return test::runSsv(args, true); }
std::string dir() { return test::scratchDir("ssv_edit_replay_test"); }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

using approx::test::sideCamera;

// Three cuts across the rod, a merge over the middle one: components base → 3 regions.
approx::EditScript script() {
  using approx::EditOp;
  const approx::Camera c = sideCamera();
  return {{EditOp::kCut, c, {Vec2(0.0, -0.8), Vec2(0.0, 0.8)}},
          {EditOp::kCut, c, {Vec2(-0.3, -0.8), Vec2(-0.31, 0.8)}},
          {EditOp::kCut, c, {Vec2(0.3, -0.8), Vec2(0.29, 0.8)}},
          {EditOp::kMerge, c, {Vec2(-0.1, 0.0), Vec2(0.0, 0.01), Vec2(0.1, 0.0)}}};
}

TEST(EditReplay, HeadlessReplayIsByteIdenticalToTheEditorSave) {
  const std::string off = dir() + "dumbbell.off";
  ASSERT_TRUE(io::writeMesh(off, makeDumbbell(1.0, 0.4, 2.0, 32)).ok());
  const std::string edits = dir() + "in.edits.json";
  ASSERT_TRUE(io::writeEditScript(edits, script()).ok());
  // The editor's save (headless: --save without --screenshot opens no window).
  const std::string saved = dir() + "session.ssv.json";
  ASSERT_EQ(run("edit " + off + " --components --edits " + edits + " --save -o " + saved), 0);
  // The edit script the editor wrote, replayed by `ssv approximate`.
  const std::string savedEdits = dir() + "session.edits.json";
  ASSERT_TRUE(std::filesystem::exists(savedEdits));
  ASSERT_TRUE(std::filesystem::exists(dir() + "session.glb"));
  const std::string replayed = dir() + "replayed.ssv.json";
  ASSERT_EQ(run("approximate " + off + " --method components --edits " + savedEdits + " -o " + replayed +
                " -q"),
            0);
  const std::string a = slurp(saved), b = slurp(replayed);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  // And the content is the edited one: 3 SSVs (three cuts, one merge), stats say so.
  auto file = io::readApproximation(replayed);
  ASSERT_TRUE(file.ok()) << file.error();
  EXPECT_EQ(file->ssvs.size(), 3u);
  EXPECT_EQ(file->stats["method"], "edit");
  EXPECT_EQ(file->stats["edits"], 4);
  EXPECT_EQ(file->stats["base"], "connected components");
}

TEST(EditReplay, MedialBaseReplaysIdenticallyToo) {
  const std::string off = dir() + "dumbbell_m.off";
  ASSERT_TRUE(io::writeMesh(off, makeDumbbell(1.0, 0.4, 2.0, 24)).ok());
  const std::string edits = dir() + "m.edits.json";
  ASSERT_TRUE(io::writeEditScript(edits, {script()[0]}).ok());
  const std::string saved = dir() + "m.ssv.json", replayed = dir() + "m_replayed.ssv.json";
  ASSERT_EQ(run("edit " + off + " --level coarse --edits " + edits + " --save -o " + saved), 0);
  ASSERT_EQ(run("approximate " + off + " --level coarse --edits " + dir() + "m.edits.json -o " + replayed + " -q"), 0);
  const std::string a = slurp(saved), b = slurp(replayed);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  // A script naming a base the editor cannot start from is a usage error.
  EXPECT_NE(run("approximate " + off + " --method kmeans --edits " + edits + " -o " + replayed + " -q"), 0);
}

}  // namespace
}  // namespace ssv::viewer
