// Window tests (run under xvfb-run): `ssv view` / `ssv edit` screenshots are non-empty, show
// SSV blue where the proxies are, and differ between two replay times.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <stb_image.h>

#include "../approx/side_camera.h"
#include "replay_fixture.h"
#include "ssv/approx/camera.h"
#include "ssv/approx/edit_script.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/io/edit_script_json.h"
#include "ssv/io/mesh_io.h"
#include "ssv_run.h"

namespace ssv::viewer {
namespace {

struct Image {
  int w = 0, h = 0;
  std::vector<unsigned char> px;  // RGB
  std::array<int, 3> at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * w + x) * 3;
    return {px[i], px[i + 1], px[i + 2]};
  }
};

Image load(const std::string& path) {
  Image im;
  int n = 0;
  unsigned char* d = stbi_load(path.c_str(), &im.w, &im.h, &n, 3);
  if (!d) return im;
  im.px.assign(d, d + static_cast<std::size_t>(im.w) * im.h * 3);
  stbi_image_free(d);
  return im;
}

int run(const std::string& args) { return test::runSsv(args); }
std::string dir() { return test::scratchDir("ssv_viewer_test"); }

// Blue dominance in a small window around (x, y): the SSV colour is (0.08, 0.30, 1.0).
bool blueAround(const Image& im, int x, int y) {
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const auto c = im.at(std::clamp(x + dx, 0, im.w - 1), std::clamp(y + dy, 0, im.h - 1));
      if (c[2] < c[0] + 20 || c[2] < c[1] + 10) return false;
    }
  return true;
}

Vec2 pixelOf(const approx::Camera& cam, const Vec3& p, int w, int h) {
  const Vec2 v = approx::viewportFromNdc(cam.project(p));
  return Vec2(v.x() * w, v.y() * h);
}

const char* kCamera = R"('{"eye":[0,3,6],"target":[0,0.5,0],"up":[0,1,0],"fovy_deg":45}')";

approx::Camera fixtureCamera(double aspect) {
  approx::Camera c;
  c.eye = Vec3(0, 3, 6);
  c.target = Vec3(0, 0.5, 0);
  c.aspect = aspect;
  return c;
}

TEST(Screenshot, ReplayFramesShowProxiesAndDifferOverTime) {
  const std::string glb = dir() + "fixture.glb";
  ASSERT_TRUE(test::writeReplayFixture(glb));
  const std::string a = dir() + "t0.png", b = dir() + "t1.png", m = dir() + "mesh.png";
  ASSERT_EQ(run("view " + glb + " --screenshot " + a + " --time 0 --size 400x300 --no-ui --camera " + kCamera), 0);
  ASSERT_EQ(run("view " + glb + " --screenshot " + b + " --time 1 --size 400x300 --no-ui --camera " + kCamera), 0);
  ASSERT_EQ(run("view " + glb + " --screenshot " + m + " --time 0 --size 400x300 --no-ui --show mesh --camera " + kCamera), 0);
  const Image ia = load(a), ib = load(b), im = load(m);
  ASSERT_EQ(ia.w, 400);
  ASSERT_EQ(ia.h, 300);
  ASSERT_EQ(ib.px.size(), ia.px.size());
  // Non-empty: many pixels differ from the background colour of the corner.
  const auto bg = ia.at(2, 2);
  int fg = 0;
  for (int y = 0; y < ia.h; ++y)
    for (int x = 0; x < ia.w; ++x) fg += ia.at(x, y) != bg;
  EXPECT_GT(fg, 2000);
  // The box body's sphere proxy is blue at its position at t = 0 (x = −1) and t = 1 (x = +1).
  const approx::Camera cam = fixtureCamera(400.0 / 300.0);
  const Vec2 p0 = pixelOf(cam, Vec3(-1, 0.5, 0), 400, 300), p1 = pixelOf(cam, Vec3(1, 0.5, 0), 400, 300);
  EXPECT_TRUE(blueAround(ia, int(p0.x()), int(p0.y())));
  EXPECT_FALSE(blueAround(ia, int(p1.x()), int(p1.y())));
  EXPECT_TRUE(blueAround(ib, int(p1.x()), int(p1.y())));
  EXPECT_FALSE(blueAround(ib, int(p0.x()), int(p0.y())));
  // With only the render mesh the same spot is grey, not blue.
  EXPECT_FALSE(blueAround(im, int(p0.x()), int(p0.y())));
  int changed = 0;
  for (std::size_t i = 0; i < ia.px.size(); ++i) changed += ia.px[i] != ib.px[i];
  EXPECT_GT(changed, 1000);
}

TEST(Screenshot, MeshAndUiRender) {
  const std::string off = dir() + "capsule.off";
  ASSERT_TRUE(io::writeMesh(off, makeCapsule(Vec3(0, 0, -1), Vec3(0, 0, 1), 0.5, 24, 6)).ok());
  const std::string png = dir() + "capsule.png";
  ASSERT_EQ(run("view " + off + " --screenshot " + png + " --size 320x240"), 0);
  const Image im = load(png);
  ASSERT_EQ(im.w, 320);
  // The (grey, unproxied) mesh covers the centre of the fitted view: not background, not blue.
  const auto c = im.at(200, 150), bg = im.at(315, 5);
  EXPECT_NE(c, bg);
  EXPECT_LT(std::abs(c[0] - c[2]), 40);
}

TEST(Screenshot, EditorShowsProxiesLeftAndCutRegionsRight) {
  // Dumbbell along Z seen from +X: a vertical cut through the rod gives two regions.
  const std::string off = dir() + "dumbbell.off";
  ASSERT_TRUE(io::writeMesh(off, makeDumbbell(1.0, 0.4, 2.0, 32)).ok());
  const approx::Camera cam = approx::test::sideCamera();
  const approx::EditScript script{{approx::EditOp::kCut, cam, {Vec2(0, -0.8), Vec2(0, 0.8)}}};
  const std::string edits = dir() + "cut.edits.json";
  ASSERT_TRUE(io::writeEditScript(edits, script).ok());
  const std::string camArg = "'" + io::cameraToJson(cam).dump() + "'";
  const std::string png = dir() + "edit.png", out = dir() + "edited.ssv.json";
  ASSERT_EQ(run("edit " + off + " --components --edits " + edits + " --screenshot " + png +
                " --size 800x400 --no-ui --save -o " + out + " --camera " + camArg),
            0);
  const Image im = load(png);
  ASSERT_EQ(im.w, 800);
  // Left pane (400×400): the sphere centres (z = ±1.92) are covered by blue SSVs.
  const Vec2 s0 = pixelOf(cam, Vec3(0, 0, 1.92), 400, 400), s1 = pixelOf(cam, Vec3(0, 0, -1.92), 400, 400);
  EXPECT_TRUE(blueAround(im, int(s0.x()), int(s0.y())));
  EXPECT_TRUE(blueAround(im, int(s1.x()), int(s1.y())));
  // Right pane: the two halves have different region colours, neither is the SSV blue.
  const auto c0 = im.at(400 + int(s0.x()), int(s0.y())), c1 = im.at(400 + int(s1.x()), int(s1.y()));
  EXPECT_NE(c0, c1);
  EXPECT_FALSE(blueAround(im, 400 + int(s0.x()), int(s0.y())) && blueAround(im, 400 + int(s1.x()), int(s1.y())));
  // --save wrote the approximation, the glb and the edit script (identical to the input).
  EXPECT_TRUE(std::filesystem::exists(out));
  EXPECT_TRUE(std::filesystem::exists(dir() + "edited.glb"));
  std::ifstream a(edits), b(dir() + "edited.edits.json");
  const std::string ta((std::istreambuf_iterator<char>(a)), {}), tb((std::istreambuf_iterator<char>(b)), {});
  EXPECT_EQ(ta, tb);
}

}  // namespace
}  // namespace ssv::viewer
