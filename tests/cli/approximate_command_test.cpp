// Runs the built `ssv` executable (SSV_EXE) on files written into a temporary folder:
// `ssv approximate` success path (schema-valid output), refusals (open mesh, missing file, bad
// option, impossible value, bad labels) with one-line stderr and no output file, --json, and
// `ssv info`.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "ssv/geometry/mesh_primitives.h"
#include "ssv/io/ssv_json.h"

namespace fs = std::filesystem;

namespace {

struct CmdResult {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int lineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           (std::string("ssv_cli_") + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  CmdResult run(const std::string& args) const {
    const fs::path out = dir_ / "stdout.txt";
    const fs::path err = dir_ / "stderr.txt";
    const std::string cmd =
        std::string(SSV_EXE) + " " + args + " >" + out.string() + " 2>" + err.string();
    const int status = std::system(cmd.c_str());
    CmdResult r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }

  static void writeOff(const std::string& file, const ssv::TriangleMesh& m) {
    std::ofstream o(file);
    o.precision(17);
    o << "OFF\n" << m.numVertices() << " " << m.numTriangles() << " 0\n";
    for (const auto& v : m.vertices) o << v.x() << " " << v.y() << " " << v.z() << "\n";
    for (const auto& f : m.triangles) o << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  }

  fs::path dir_;
};

ssv::TriangleMesh twoCapsules() {
  return ssv::concatenate(ssv::makeCapsule({0, 0, 0}, {3, 0, 0}, 0.4, 24, 6),
                          ssv::makeCapsule({0, 3, 0}, {0, 3, 2}, 0.3, 24, 6));
}

TEST_F(CliTest, ApproximateWritesSchemaValidFile) {
  const ssv::TriangleMesh mesh = twoCapsules();
  writeOff(path("caps.off"), mesh);
  const CmdResult r = run("approximate " + path("caps.off") + " -o " + path("caps.ssv.json") + " -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(lineCount(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("2 SSVs"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 line"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;  // --quiet
  const ssv::Result<ssv::io::ApproximationFile> f =
      ssv::io::readApproximation(path("caps.ssv.json"));
  ASSERT_TRUE(f.ok()) << f.error();
  EXPECT_EQ(f->sourceTriangles, mesh.numTriangles());
  EXPECT_EQ(f->sourceVertices, mesh.numVertices());
  ASSERT_EQ(f->ssvs.size(), 2u);
  EXPECT_EQ(f->triangleRegion.size(), mesh.triangles.size());
  EXPECT_GT(f->error.epsilon, 0.0);
  EXPECT_LT(f->error.epsilon / f->error.bboxDiagonal, 0.005);
  EXPECT_EQ(f->stats.at("method"), "auto");      // the default
  ASSERT_TRUE(f->error.unionError.has_value());  // the union error is always written
  EXPECT_LT(f->error.unionError->epsilon / f->error.bboxDiagonal, 0.005);
  // No temporary files left behind by the atomic write.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) files += e.path().string().find(".tmp") != std::string::npos;
  EXPECT_EQ(files, 0);

  // Deterministic: a second run writes the same bytes.
  const CmdResult r2 = run("approximate " + path("caps.off") + " -o " + path("again.ssv.json") + " -q");
  ASSERT_EQ(r2.code, 0) << r2.err;
  EXPECT_EQ(slurp(path("caps.ssv.json")), slurp(path("again.ssv.json")));
}

TEST_F(CliTest, DroppedDegenerateTriangleTakesNeighbourRegion) {
  ssv::TriangleMesh mesh = twoCapsules();
  const int firstOfSecond = ssv::makeCapsule({0, 0, 0}, {3, 0, 0}, 0.4, 24, 6).numTriangles();
  const int v = mesh.triangles[static_cast<std::size_t>(firstOfSecond)][0];
  mesh.triangles.insert(mesh.triangles.begin() + 5, {v, v, v + 1});  // repeated index
  writeOff(path("deg.off"), mesh);
  const CmdResult r = run("approximate " + path("deg.off") + " -o " + path("deg.ssv.json") + " -q");
  ASSERT_EQ(r.code, 0) << r.err;
  const ssv::Result<ssv::io::ApproximationFile> f = ssv::io::readApproximation(path("deg.ssv.json"));
  ASSERT_TRUE(f.ok()) << f.error();
  ASSERT_EQ(f->triangleRegion.size(), mesh.triangles.size());
  EXPECT_EQ(f->sourceTriangles, mesh.numTriangles());
  EXPECT_EQ(f->triangleRegion[5], 1);  // vertex v belongs to the second capsule
  EXPECT_EQ(f->triangleRegion[4], 0);
  EXPECT_EQ(f->triangleRegion.back(), 1);
}

TEST_F(CliTest, GltfOutputIsValidGlb) {
  writeOff(path("caps.off"), twoCapsules());
  const CmdResult r = run("approximate " + path("caps.off") + " -o " + path("c.ssv.json") +
                          " -q --gltf " + path("c.glb"));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string glb = slurp(path("c.glb"));
  ASSERT_GT(glb.size(), 20u);
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  // The Khronos validator (npm gltf-validator, installed by examples/scripts/setup.sh under
  // tests/tools/).
  const fs::path validator = fs::path(SSV_SOURCE_DIR) / "tests" / "tools" / "validate_gltf.js";
  if (!fs::exists(fs::path(SSV_SOURCE_DIR) / "tests" / "tools" / "node_modules" / "gltf-validator")) {
    GTEST_SKIP() << "gltf-validator not installed";
  }
  const std::string cmd = "node " + validator.string() + " " + path("c.glb") + " >" +
                          path("v.txt") + " 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(path("v.txt"));
  EXPECT_NE(slurp(path("v.txt")).find("\"numErrors\":0"), std::string::npos) << slurp(path("v.txt"));
}

TEST_F(CliTest, JsonStatsParse) {
  writeOff(path("caps.off"), twoCapsules());
  const CmdResult r = run("approximate " + path("caps.off") + " -o " + path("o.ssv.json") + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(lineCount(r.out), 1);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("ssvs"), 2);
  EXPECT_EQ(j.at("ssv_types").at("line"), 2);
  EXPECT_GT(j.at("epsilon").get<double>(), 0.0);
  EXPECT_NEAR(j.at("epsilon_over_diag").get<double>(),
              j.at("epsilon").get<double>() / j.at("bbox_diagonal").get<double>(), 1e-12);
  EXPECT_GE(j.at("seconds").get<double>(), 0.0);
  EXPECT_FALSE(r.err.empty());  // progress goes to stderr without --quiet
}

TEST_F(CliTest, OrganicEditFlagEditsAnOrganicMesh) {
  // femur (organic, planar fraction under 0.2): the medial result by default; --organic-edit
  // (AutoMethodOptions::organic) adds k-means SSVs, 5 -> 7.
  const std::string mesh = std::string(SSV_SOURCE_DIR) + "/data/meshes/femur.off";
  if (!fs::exists(mesh)) GTEST_SKIP() << mesh << " missing (run examples/scripts/setup.sh)";
  CmdResult r = run("approximate " + mesh + " -o " + path("m.ssv.json") + " -q");
  ASSERT_EQ(r.code, 0) << r.err;
  r = run("approximate " + mesh + " -o " + path("e.ssv.json") + " -q --organic-edit");
  ASSERT_EQ(r.code, 0) << r.err;
  const ssv::Result<ssv::io::ApproximationFile> m = ssv::io::readApproximation(path("m.ssv.json"));
  const ssv::Result<ssv::io::ApproximationFile> e = ssv::io::readApproximation(path("e.ssv.json"));
  ASSERT_TRUE(m.ok() && e.ok());
  EXPECT_EQ(m->stats.at("decomposition"), "medial");
  EXPECT_NE(e->stats.at("decomposition").get<std::string>().find("+edit"), std::string::npos);
  EXPECT_GT(e->ssvs.size(), m->ssvs.size());
}

TEST_F(CliTest, RegionsFileAndKMeans) {
  const ssv::TriangleMesh mesh = ssv::makeCapsule({0, 0, 0}, {0, 0, 4}, 0.5, 24, 6);
  writeOff(path("cap.off"), mesh);
  {
    std::ofstream o(path("labels.txt"));
    for (int t = 0; t < mesh.numTriangles(); ++t) o << (mesh.triangleCentroid(t).z() > 2 ? 7 : 3) << "\n";
  }
  CmdResult r = run("approximate " + path("cap.off") + " -o " + path("g.ssv.json") + " -q --regions " +
              path("labels.txt"));
  ASSERT_EQ(r.code, 0) << r.err;
  ssv::Result<ssv::io::ApproximationFile> f = ssv::io::readApproximation(path("g.ssv.json"));
  ASSERT_TRUE(f.ok()) << f.error();
  EXPECT_EQ(f->ssvs.size(), 2u);
  EXPECT_EQ(f->stats.at("method"), "given");

  r = run("approximate " + path("cap.off") + " -o " + path("k.ssv.json") +
          " -q --method kmeans --clusters 3");
  ASSERT_EQ(r.code, 0) << r.err;
  f = ssv::io::readApproximation(path("k.ssv.json"));
  ASSERT_TRUE(f.ok()) << f.error();
  EXPECT_EQ(f->ssvs.size(), 3u);

  // A label file with the wrong count: names the labels file, no output.
  {
    std::ofstream o(path("short.txt"));
    o << "0\n1\n";
  }
  r = run("approximate " + path("cap.off") + " -o " + path("s.ssv.json") + " -q --regions " +
          path("short.txt"));
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("short.txt"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("s.ssv.json")));
}

TEST_F(CliTest, OpenMeshIsApproximatedWithOneDefectsLine) {
  ssv::TriangleMesh mesh = ssv::makeIcosphere({0, 0, 0}, 1.0, 2);
  mesh.triangles.pop_back();
  writeOff(path("open.off"), mesh);
  const CmdResult r =
      run("approximate " + path("open.off") + " -o " + path("open.ssv.json") + " -q");
  EXPECT_EQ(r.code, 0) << r.err;
  // Even with -q: exactly one stderr line, the defects warning, naming the file.
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  const std::string warningLine = r.err;
  EXPECT_NE(warningLine.find(path("open.off") + ": warning: defects:"), std::string::npos)
      << warningLine;
  EXPECT_NE(warningLine.find("3 boundary edges"), std::string::npos) << warningLine;
  ASSERT_TRUE(fs::exists(path("open.ssv.json")));
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(path("open.ssv.json")));
  EXPECT_EQ(j.at("source").at("defects").at("boundary_edges"), 3);
  EXPECT_FALSE(j.at("ssvs").empty());
}

TEST_F(CliTest, MissingFileIsRefused) {
  const CmdResult r = run("approximate " + path("nope.off") + " -o " + path("x.ssv.json") + " -q");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(path("nope.off")), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("x.ssv.json")));
}

TEST_F(CliTest, BadOptionsExitTwo) {
  writeOff(path("caps.off"), twoCapsules());
  for (const std::string& extra :
       {std::string("--bogus"), std::string("--samples 0"), std::string("--method magic"),
        std::string("--similarity 2"), std::string("--clusters -3"), std::string("--samples x")}) {
    const CmdResult r = run("approximate " + path("caps.off") + " -o " + path("b.ssv.json") + " " + extra);
    EXPECT_EQ(r.code, 2) << extra << ": " << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << extra << ": " << r.err;
    EXPECT_FALSE(fs::exists(path("b.ssv.json"))) << extra;
  }
  const CmdResult noOut = run("approximate " + path("caps.off"));
  EXPECT_EQ(noOut.code, 2);
  EXPECT_EQ(lineCount(noOut.err), 1) << noOut.err;
  const CmdResult help = run("approximate --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--method"), std::string::npos);
  const CmdResult unknown = run("frobnicate");
  EXPECT_EQ(unknown.code, 2);
}

TEST_F(CliTest, MedialMethodFailsCleanlyOrWorks) {
  writeOff(path("caps.off"), twoCapsules());
  const CmdResult r = run("approximate " + path("caps.off") + " -o " + path("m.ssv.json") +
                    " -q --method medial");
  if (r.code == 0) {
    EXPECT_TRUE(ssv::io::readApproximation(path("m.ssv.json")).ok());
  } else {
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_FALSE(fs::exists(path("m.ssv.json")));
  }
}

TEST_F(CliTest, InfoReportsTopology) {
  writeOff(path("caps.off"), twoCapsules());
  CmdResult r = run("info " + path("caps.off") + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("components"), 2);
  EXPECT_EQ(j.at("closed"), true);
  EXPECT_EQ(j.at("ready"), true);
  EXPECT_EQ(j.at("boundary_edges"), 0);

  ssv::TriangleMesh open = ssv::makeIcosphere({0, 0, 0}, 1.0, 1);
  open.triangles.pop_back();
  writeOff(path("open.off"), open);
  r = run("info " + path("open.off") + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json k = nlohmann::json::parse(r.out);
  EXPECT_EQ(k.at("closed"), false);
  EXPECT_EQ(k.at("boundary_edges"), 3);
  EXPECT_EQ(k.at("ready"), true);  // open meshes are approximated; the defects are reported

  r = run("info " + path("missing.off"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("missing.off"), std::string::npos);
}

}  // namespace
