// `ssv approximate DIR -o OUTDIR [--jobs N]` (cli/approximate_batch.cpp) on a folder with good
// and bad meshes: the good ones are written, the bad ones are reported in the summary table
// with their one-line error and leave no file, the exit code is 1; outputs are byte-identical
// for --jobs 1 and --jobs 2 and to a single-mesh run; --json summary; refusals.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/ssv_json.h"

namespace ssv::clitest {
namespace {

TriangleMesh twoCapsules() {
  return concatenate(makeCapsule({0, 0, 0}, {3, 0, 0}, 0.4, 16, 4),
                     makeCapsule({0, 3, 0}, {0, 3, 2}, 0.3, 16, 4));
}

/// `mesh` as a COLLADA file (one node, metres, +Y up: the library imports it unchanged).
std::string colladaText(const TriangleMesh& mesh) {
  std::string pos, idx;
  for (const Vec3& v : mesh.vertices) {
    pos += std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + " ";
  }
  for (const auto& t : mesh.triangles) {
    idx += std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + " ";
  }
  const std::string nv = std::to_string(mesh.numVertices());
  return "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" "
         "version=\"1.4.1\"><asset><unit meter=\"1\"/><up_axis>Y_UP</up_axis></asset>"
         "<library_geometries><geometry id=\"g\"><mesh><source id=\"p\"><float_array id=\"a\" "
         "count=\"" +
         std::to_string(3 * mesh.numVertices()) + "\">" + pos +
         "</float_array><technique_common><accessor source=\"#a\" count=\"" + nv +
         "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
         "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source>"
         "<vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/></vertices>"
         "<triangles count=\"" +
         std::to_string(mesh.numTriangles()) +
         "\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><p>" + idx +
         "</p></triangles></mesh></geometry></library_geometries><library_visual_scenes>"
         "<visual_scene id=\"s\"><node name=\"body\"><instance_geometry url=\"#g\"/></node>"
         "</visual_scene></library_visual_scenes><scene><instance_visual_scene url=\"#s\"/>"
         "</scene></COLLADA>\n";
}

class BatchTest : public CliFixture {
 protected:
  // in/: caps.off, torus.stl (good), flat.off (only degenerate triangles: nothing to
  // approximate), empty.ply (bad), notes.txt (ignored).
  void writeFolder() {
    fs::create_directories(dir_ / "in");
    spit(dir_ / "in" / "caps.off", offText(twoCapsules()));
    ASSERT_TRUE(io::writeMesh(path("in/torus.stl"), makeTorus(1.0, 0.3, 24, 12)).ok());
    spit(dir_ / "in" / "flat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 0 1\n");
    spit(dir_ / "in" / "empty.ply", "");
    spit(dir_ / "in" / "notes.txt", "not a mesh\n");
  }
};

TEST_F(BatchTest, WritesGoodMeshesReportsBadOnesAndFails) {
  writeFolder();
  const CmdResult r = run("approximate " + path("in") + " -o " + path("out") + " --jobs 2");
  ASSERT_EQ(r.code, 1) << r.err;  // two meshes failed
  EXPECT_EQ(files("out"), (std::vector<std::string>{"caps.ssv.json", "torus.ssv.json"}));
  // Both outputs are valid approximation files of their meshes.
  const Result<io::ApproximationFile> caps = io::readApproximation(path("out/caps.ssv.json"));
  ASSERT_TRUE(caps.ok()) << caps.error();
  EXPECT_EQ(caps->sourceTriangles, twoCapsules().numTriangles());
  const Result<io::ApproximationFile> torus = io::readApproximation(path("out/torus.ssv.json"));
  ASSERT_TRUE(torus.ok()) << torus.error();
  EXPECT_EQ(torus->sourceTriangles, makeTorus(1.0, 0.3, 24, 12).numTriangles());

  // Summary table: header, one row per mesh in name order, a total line.
  const std::vector<std::string> rows = lines(r.out);
  ASSERT_EQ(rows.size(), 6u) << r.out;
  EXPECT_NE(rows[0].find("triangles"), std::string::npos);
  EXPECT_NE(rows[0].find("eps/diag"), std::string::npos);
  EXPECT_EQ(rows[1].rfind("caps.off", 0), 0u) << rows[1];
  EXPECT_NE(rows[1].find(std::to_string(caps->sourceTriangles)), std::string::npos) << rows[1];
  EXPECT_NE(rows[1].find(" ok"), std::string::npos) << rows[1];
  EXPECT_EQ(rows[2].rfind("empty.ply", 0), 0u) << rows[2];
  EXPECT_NE(rows[2].find("file is empty"), std::string::npos) << rows[2];
  EXPECT_EQ(rows[3].rfind("flat.off", 0), 0u) << rows[3];
  EXPECT_NE(rows[3].find("no triangles left"), std::string::npos) << rows[3];
  EXPECT_EQ(rows[4].rfind("torus.stl", 0), 0u) << rows[4];
  EXPECT_NE(rows[4].find(" ok"), std::string::npos) << rows[4];
  EXPECT_EQ(rows[5].rfind("2 of 4 meshes approximated, 2 failed", 0), 0u) << rows[5];
  // Progress bar on stderr ends at 4/4.
  EXPECT_NE(r.err.find("4/4 meshes, 2 failed"), std::string::npos) << r.err;
}

// An importer that dies on one file (the test hook of asset_import_isolated.cpp aborts the child
// importing a path containing "crash") fails that file in one line; the others are written.
TEST_F(BatchTest, ACrashingImporterFailsOnlyItsFile) {
  fs::create_directories(dir_ / "in");
  spit(dir_ / "in" / "caps.off", offText(twoCapsules()));
  spit(dir_ / "in" / "body.dae", colladaText(twoCapsules()));
  spit(dir_ / "in" / "crash.dae", colladaText(twoCapsules()));
  ::setenv("SSV_TEST_IMPORT_CRASH", "crash", 1);
  const CmdResult r = run("approximate " + path("in") + " -o " + path("out") + " --jobs 2");
  ::unsetenv("SSV_TEST_IMPORT_CRASH");
  ASSERT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(files("out"), (std::vector<std::string>{"body.ssv.json", "caps.ssv.json"})) << r.out;
  const Result<io::ApproximationFile> body = io::readApproximation(path("out/body.ssv.json"));
  ASSERT_TRUE(body.ok()) << body.error();
  EXPECT_EQ(body->sourceTriangles, twoCapsules().numTriangles());
  const std::vector<std::string> rows = lines(r.out);
  bool crashRow = false;
  for (const std::string& row : rows) {
    if (row.rfind("crash.dae", 0) == 0) {
      crashRow = true;
      EXPECT_NE(row.find("the importer crashed on this file (signal 6, SIGABRT)"),
                std::string::npos)
          << row;
    }
  }
  EXPECT_TRUE(crashRow) << r.out;
}

TEST_F(BatchTest, OutputsIndependentOfJobsAndEqualToSingleRuns) {
  writeFolder();
  fs::remove(dir_ / "in" / "flat.off");
  fs::remove(dir_ / "in" / "empty.ply");
  // --iou is a flag: forwarded without a value (it once reached the jobs as "--iou true").
  const std::string opts = " --method medial --grid 40 --iou --iou-grid 24 -q";
  const CmdResult one = run("approximate " + path("in") + " -o " + path("j1") + " --jobs 1" + opts);
  ASSERT_EQ(one.code, 0) << one.err << one.out;
  const CmdResult two = run("approximate " + path("in") + " -o " + path("j2") + " --jobs 2" + opts);
  ASSERT_EQ(two.code, 0) << two.err << two.out;
  EXPECT_TRUE(one.err.empty()) << one.err;  // -q: no progress bar
  const CmdResult single =
      run("approximate " + path("in/caps.off") + " -o " + path("caps_single.ssv.json") + opts);
  ASSERT_EQ(single.code, 0) << single.err;
  for (const char* name : {"caps.ssv.json", "torus.ssv.json"}) {
    const std::string a = slurp(dir_ / "j1" / name);
    ASSERT_FALSE(a.empty()) << name;
    EXPECT_EQ(a, slurp(dir_ / "j2" / name)) << name;
  }
  EXPECT_EQ(slurp(dir_ / "j1" / "caps.ssv.json"), slurp(dir_ / "caps_single.ssv.json"));
  // The medial options reached the jobs.
  const Result<io::ApproximationFile> f = io::readApproximation(path("j1/caps.ssv.json"));
  ASSERT_TRUE(f.ok()) << f.error();
  EXPECT_EQ(f->stats.at("method"), "medial");
  EXPECT_EQ(f->stats.at("grid"), 40);
  ASSERT_TRUE(f->error.iou.has_value());
  EXPECT_GT(*f->error.iou, 0.5);
}

TEST_F(BatchTest, JsonSummary) {
  writeFolder();
  const CmdResult r = run("approximate " + path("in") + " -o " + path("out") + " --json -q");
  ASSERT_EQ(r.code, 1) << r.err;
  ASSERT_EQ(lineCount(r.out), 1) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("approximated"), 2);
  EXPECT_EQ(j.at("failed"), 2);
  ASSERT_EQ(j.at("meshes").size(), 4u);
  const nlohmann::json& caps = j["meshes"][0];
  EXPECT_TRUE(caps.at("ok").get<bool>());
  EXPECT_GT(caps.at("ssvs").get<int>(), 0);
  EXPECT_GT(caps.at("epsilon_over_diag").get<double>(), 0.0);
  EXPECT_EQ(caps.at("output"), path("out/caps.ssv.json"));
  const nlohmann::json& flat = j["meshes"][2];
  EXPECT_FALSE(flat.at("ok").get<bool>());
  EXPECT_NE(flat.at("error").get<std::string>().find("flat.off: mesh has no triangles left"),
            std::string::npos);
}

// With --iou the jobs measure the volume IoU: the JSON summary has it per mesh and the table an
// IoU column; without it neither.
TEST_F(BatchTest, IouReportedWhenMeasured) {
  writeFolder();
  fs::remove(dir_ / "in" / "flat.off");
  fs::remove(dir_ / "in" / "empty.ply");
  const std::string opts = " --grid 40 --method medial --no-refine -q";  // the reports matter
  CmdResult r =
      run("approximate " + path("in") + " -o " + path("j") + " --json --iou --iou-grid 24" + opts);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("meshes").size(), 2u);
  for (const nlohmann::json& m : j["meshes"]) {
    ASSERT_TRUE(m.contains("iou")) << m.dump();
    EXPECT_GT(m["iou"].get<double>(), 0.5);
    EXPECT_LE(m["iou"].get<double>(), 1.0);
  }
  r = run("approximate " + path("in") + " -o " + path("t") + " --iou --iou-grid 24" + opts);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find(" IoU "), std::string::npos) << r.out;
  r = run("approximate " + path("in") + " -o " + path("u") + opts);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.find("IoU"), std::string::npos) << r.out;
  const nlohmann::json none = nlohmann::json::parse(
      run("approximate " + path("in") + " -o " + path("v") + " --json" + opts).out);
  for (const nlohmann::json& m : none.at("meshes")) EXPECT_FALSE(m.contains("iou")) << m.dump();
}

TEST_F(BatchTest, Refusals) {
  writeFolder();
  // Per-mesh single-file outputs make no sense for a folder.
  CmdResult r = run("approximate " + path("in") + " -o " + path("out") + " --gltf x.glb");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--gltf"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  // --jobs needs a folder.
  r = run("approximate " + path("in/caps.off") + " -o " + path("c.ssv.json") + " --jobs 2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--jobs needs a folder"), std::string::npos) << r.err;
  // A folder without meshes.
  fs::create_directories(dir_ / "nothing");
  r = run("approximate " + path("nothing") + " -o " + path("out"));
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("folder has no mesh files"), std::string::npos) << r.err;
  // Two meshes with the same stem: the second is refused, the first written.
  fs::create_directories(dir_ / "dup");
  fs::copy_file(dir_ / "in" / "caps.off", dir_ / "dup" / "a.off");
  ASSERT_TRUE(io::writeMesh(path("dup/a.stl"), makeTorus(1.0, 0.3, 24, 12)).ok());
  r = run("approximate " + path("dup") + " -o " + path("dupout") + " -q");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("a.stl: same output name a.ssv.json as a.off"), std::string::npos) << r.out;
  EXPECT_EQ(files("dupout"), std::vector<std::string>{"a.ssv.json"});
  const Result<io::ApproximationFile> a = io::readApproximation(path("dupout/a.ssv.json"));
  ASSERT_TRUE(a.ok());
  EXPECT_NE(a->sourcePath.find("a.off"), std::string::npos);
}

}  // namespace
}  // namespace ssv::clitest
