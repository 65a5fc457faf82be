// Real assets as artists ship them (Debian's assimp-testmodels, skipped when not installed)
// through the built `ssv`: one asset per imported format family (FBX, COLLADA, .blend, 3DS)
// within 3 % union ε/diag, --per-node, a sheet (one quad) and the outputs downstream of an open
// asset (--gltf / --bullet / --mjcf, a batch folder, a scene).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_test_util.h"

namespace ssv::clitest {
namespace {

const fs::path kModels = "/usr/share/assimp/models";

class RealAssets : public CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    if (!fs::exists(kModels / "FBX/spider.fbx")) GTEST_SKIP() << "assimp-testmodels not installed";
  }
  /// `ssv approximate MODEL -o OUT --json -q EXTRA`: its stats (exit 0 asserted).
  nlohmann::json approximate(const std::string& model, const std::string& extra = "") {
    const CmdResult r =
        run((kModels / model).string() + " -o " + path("a.ssv.json") + " --json -q " + extra);
    EXPECT_EQ(r.code, 0) << r.err;
    if (r.code != 0) return {};
    return nlohmann::json::parse(r.out);
  }
  CmdResult run(const std::string& args) const { return CliFixture::run("approximate " + args); }
};

// One real model per imported format family: every one yields SSVs within 3 % of the
// diagonal by the union error, and records its importer. The sanitizer run imports and
// approximates each by the medial method alone (the memory checks are its subject; the
// Release run holds the 3 %).
TEST_F(RealAssets, EachImportedFormatFamilyIsApproximatedWithinThreePercent) {
#ifdef SSV_SANITIZED
  const std::string options = "--method medial --no-refine";
#else
  const std::string options;
#endif
  for (const char* model :
       {"FBX/spider.fbx", "Collada/duck.dae", "BLEND/Suzanne_248.blend", "3DS/fels.3ds"}) {
    const nlohmann::json j = approximate(model, options);
    ASSERT_TRUE(j.is_object()) << model;
    EXPECT_GE(j["ssvs"].get<int>(), 1) << model;
    if (options.empty()) {
      EXPECT_LE(j["union_epsilon_over_diag"].get<double>(), 0.03) << model;
    }
    const nlohmann::json doc = nlohmann::json::parse(slurp(path("a.ssv.json")));
    EXPECT_FALSE(doc["source"]["format"].get<std::string>().empty()) << model;
  }
}

// --per-node: one file per node holding triangles, named after it, in the file's coordinates.
TEST_F(RealAssets, PerNodeWritesOneApproximationPerNode) {
  const CmdResult r = run((kModels / "FBX/spider.fbx").string() + " --per-node -o " +
                          path("nodes") + " --json -q --method components --samples 200");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<std::string> written = files("nodes");
  ASSERT_GE(written.size(), 2u);
  EXPECT_EQ(int(written.size()), lineCount(r.out));  // one stats line per node
  for (const std::string& f : written) {
    EXPECT_NE(f.find(".ssv.json"), std::string::npos) << f;
    for (char c : f)
      EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-')
          << f;
  }
  // Together the nodes hold the file's triangles.
  int triangles = 0;
  for (const std::string& f : written) {
    const nlohmann::json doc = nlohmann::json::parse(slurp(dir_ / "nodes" / f));
    triangles += doc["source"]["triangles"].get<int>();
  }
  const CmdResult whole = run((kModels / "FBX/spider.fbx").string() + " -o " + path("w.ssv.json") +
                              " --json -q --method components --samples 200");
  ASSERT_EQ(whole.code, 0) << whole.err;
  EXPECT_EQ(triangles, nlohmann::json::parse(whole.out)["triangles"].get<int>());
  // Other outputs are refused with --per-node.
  EXPECT_EQ(run((kModels / "FBX/spider.fbx").string() + " --per-node -o " + path("n2") +
                " --gltf " + path("x.glb"))
                .code,
            2);
}

// A single quad encloses no volume: one thin rectangle of at least the minimum thickness.
TEST_F(RealAssets, AQuadIsAThinSheet) {
  spit(path("quad.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const CmdResult r =
      run(path("quad.obj") + " -o " + path("q.ssv.json") + " --json -q --min-thickness 0.02");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ssvs"].get<int>(), 1);
  EXPECT_EQ(j["decomposition"].get<std::string>(), "sheets");
  const nlohmann::json doc = nlohmann::json::parse(slurp(path("q.ssv.json")));
  EXPECT_NEAR(doc["ssvs"][0]["radius"].get<double>(), 0.01, 1e-9);
  EXPECT_LE(j["union_epsilon_over_diag"].get<double>(), 0.02);
}

// The outputs downstream of an open asset (Spider: 72 boundary edges): glTF with a positive
// mass, .bullet, MJCF; a batch folder holding it (one SSV per component: the outputs, not the
// fit, are the subject).
TEST_F(RealAssets, OpenAssetExportsAndBatch) {
  const std::string spider = (kModels / "OBJ/spider.obj").string();
  const CmdResult r =
      run(spider + " -o " + path("s.ssv.json") + " -q --gltf " + path("s.glb") + " --bullet " +
          path("s.bullet") + " --mjcf " + path("s.xml") + " --scale 0.01 --method components");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"s.ssv.json", "s.glb", "s.bullet", "s.xml", "s.stl"})
    EXPECT_TRUE(fs::exists(path(f))) << f;
  const std::string xml = slurp(path("s.xml"));
  EXPECT_NE(xml.find("mass=\""), std::string::npos);
  fs::create_directories(path("in"));
  fs::copy_file(spider, path("in/spider.obj"));
  spit(path("in/quad.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const CmdResult b = run(path("in") + " -o " + path("out") + " --jobs 2 -q --method components");
  ASSERT_EQ(b.code, 0) << b.err << b.out;
  EXPECT_TRUE(fs::exists(path("out/spider.ssv.json")));
  EXPECT_TRUE(fs::exists(path("out/quad.ssv.json")));
}

// A scene with an open real asset as its bodies: realised (mass from the solid) and simulated.
TEST_F(RealAssets, SceneWithAnOpenAssetRuns) {
  fs::copy_file(kModels / "OBJ/spider.obj", path("spider.obj"));
  spit(
      path("scene.json"),
      R"({"name": "spiders", "bodies": [{"mesh": "spider.obj", "size": 0.5, "position": [0, 0, 0.4], "max_ssvs": 8},
                                        {"mesh": "spider.obj", "size": 0.5, "position": [0, 0, 1.0], "max_ssvs": 8}]})");
  const CmdResult r =
      CliFixture::run("simulate " + path("scene.json") + " --seconds 0.5 --json --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("body mass from the winding-number solid"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["bodies"].get<int>(), 2);
}

}  // namespace
}  // namespace ssv::clitest
