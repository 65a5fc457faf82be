// The bad-input matrix (docs/commands.md), one test per class, through the built `ssv` (SSV_EXE): a
// refused input gives exit 1 (input) or 2 (command line), exactly ONE stderr line naming the
// file and the problem (with --quiet), no output file and no temporary file left behind, and
// never a crash. Repaired classes (degenerate / duplicate triangles, orientation) give exit 0
// and a warning line naming the file; --strict refuses the orientation ones instead.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/ssv_json.h"

namespace ssv::clitest {
namespace {

class BadInput : public CliFixture {
 protected:
  // Runs `ssv ARGS` and checks the refusal contract.
  CmdResult expectRefused(const std::string& args, int code,
                          std::initializer_list<const char*> mustContain) {
    const std::vector<std::string> before = files();
    const CmdResult r = run(args);
    EXPECT_EQ(r.signal, 0) << "crashed: " << args;
    EXPECT_EQ(r.code, code) << args << "\n" << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << args << "\n" << r.err;
    for (const char* s : mustContain) {
      EXPECT_NE(r.err.find(s), std::string::npos) << "missing '" << s << "' in: " << r.err;
    }
    EXPECT_TRUE(r.out.empty()) << r.out;
    // No partial output and no temporary file: the folder is exactly as before.
    EXPECT_EQ(files(), before) << args;
    return r;
  }
  // `ssv approximate FILE -o out.ssv.json --gltf out.glb --bullet out.bullet -q EXTRA` refused.
  CmdResult expectMeshRefused(const std::string& file, std::initializer_list<const char*> what,
                              const std::string& extra = "") {
    return expectRefused("approximate " + path(file) + " -o " + path("out.ssv.json") + " --gltf " +
                             path("out.glb") + " --bullet " + path("out.bullet") + " -q " + extra,
                         1, what);
  }
  // Accepted with --quiet and one stderr line of defect counts, which the .ssv.json repeats
  // (one SSV per component: the report, not the fit, is the subject).
  io::MeshDefects expectDefectsReported(const std::string& file, const std::string& line,
                                        const std::string& extra = "") {
    const CmdResult r =
        run("approximate " + file + " -o " + file + ".ssv.json -q --method components " + extra);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find(file + ": warning: defects: " + line), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    const Result<io::ApproximationFile> f = io::readApproximation(file + ".ssv.json");
    if (!f.ok() || !f->sourceDefects) {
      ADD_FAILURE() << (f.ok() ? "no source.defects" : f.error());
      return {};
    }
    EXPECT_FALSE(f->ssvs.empty());
    return *f->sourceDefects;
  }
  // Accepted with a warning line naming the file (no -q: warnings are progress lines).
  void expectRepaired(const std::string& file, const char* warning) {
    const CmdResult r =
        run("approximate " + path(file) + " -o " + path("out.ssv.json") + " --method components");
    EXPECT_EQ(r.signal, 0);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("warning: " + path(file) + ": "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(warning), std::string::npos) << r.err;
    const Result<io::ApproximationFile> f = io::readApproximation(path("out.ssv.json"));
    ASSERT_TRUE(f.ok()) << f.error();
    EXPECT_EQ(static_cast<int>(f->triangleRegion.size()), f->sourceTriangles);
    fs::remove(path("out.ssv.json"));
  }
  void write(const std::string& name, const std::string& bytes) { spit(dir_ / name, bytes); }
  void writeOff(const std::string& name, const TriangleMesh& m) { write(name, offText(m)); }
};

TriangleMesh cube() { return makeBox(Vec3::Zero(), Vec3(1, 1, 1)); }
TriangleMesh capsule() { return makeCapsule({0, 0, 0}, {2, 0, 0}, 0.4, 16, 4); }

std::string binaryStlHeader(std::uint32_t triangles) {
  std::string s(80, ' ');
  s.append(reinterpret_cast<const char*>(&triangles), 4);
  return s;
}

// ---- file content -------------------------------------------------------------------------

TEST_F(BadInput, EmptyFile) {
  write("empty.off", "");
  expectMeshRefused("empty.off", {"empty.off: file is empty"});
}

TEST_F(BadInput, TruncatedBinaryStl) {
  write("t.stl", binaryStlHeader(1000) + std::string(3000, '\0'));
  expectMeshRefused("t.stl", {"t.stl: truncated binary STL"});
}

TEST_F(BadInput, TruncatedBinaryPly) {
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 2000\n"
      "property list uchar int vertex_indices\nend_header\n";
  const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  ply.append(reinterpret_cast<const char*>(v), sizeof v);
  const unsigned char n = 3;
  const std::int32_t f[3] = {0, 1, 2};
  for (int i = 0; i < 17; ++i) {
    ply.push_back(static_cast<char>(n));
    ply.append(reinterpret_cast<const char*>(f), sizeof f);
  }
  write("t.ply", ply);
  expectMeshRefused("t.ply", {"t.ply: header declares 2000 face elements", "truncated"});
}

TEST_F(BadInput, BinaryPlyHeaderEndingAtEndOfFile) {
  // Found by fuzz_ply: 'end_header' without a newline at the very end put the binary cursor one
  // byte past the data (a heap overflow under ASan); now a clean truncation error.
  write("eof.ply",
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
        "property float y\nproperty float z\nelement face 1\n"
        "property list uchar int vertex_indices\nend_header");
  expectMeshRefused("eof.ply", {"eof.ply: truncated binary PLY"});
}

TEST_F(BadInput, TextGarbage) {
  write("g.off", "this is not a mesh\n\x01\x02\x03 garbage\n");
  expectMeshRefused("g.off", {"g.off: not an OFF file"});
  write("g.obj", "hello world\n");
  expectMeshRefused("g.obj", {"g.obj: line 1:", "is not an OBJ statement"});
}

TEST_F(BadInput, NanAndInfCoordinates) {
  write("nan.off", "OFF\n4 4 0\n0 0 0\n1 0 0\nnan 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  expectMeshRefused("nan.off", {"nan.off: vertex 2", "non-finite coordinate"});
  write("inf.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 inf\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  expectMeshRefused("inf.off", {"inf.off: vertex 3", "non-finite coordinate"});
}

TEST_F(BadInput, IndexOutOfRange) {
  write("idx.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 9\n3 1 2 3\n");
  expectMeshRefused("idx.off", {"idx.off: face 2", "references vertex 9 but the file has 4"});
}

TEST_F(BadInput, PolygonWithTwoVerticesAndPointCloud) {
  write("two.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n");
  expectMeshRefused("two.off", {"two.off: line 6: face 0 has 2 vertices"});
  write("cloud.ply",
        "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
        "property float z\nend_header\n0 0 0\n1 1 1\n");
  expectMeshRefused("cloud.ply", {"cloud.ply: PLY file has no faces"});
}

TEST_F(BadInput, MalformedGltfAndGlb) {
  write("m.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [ {oops");
  expectMeshRefused("m.gltf", {"m.gltf: malformed glTF"});
  std::string glb = "glTF";
  const std::uint32_t header[2] = {2, 1000000};  // version 2, length beyond the file
  glb.append(reinterpret_cast<const char*>(header), sizeof header);
  glb.append(40, 'x');
  write("m.glb", glb);
  expectMeshRefused("m.glb", {"m.glb: malformed glTF"});
}

// ---- hostile assets ---------------------------------------------------------------------------

// A .gltf with one external buffer.
std::string gltfWithBuffer(const std::string& uri, std::uint64_t byteLength) {
  nlohmann::json j = {{"asset", {{"version", "2.0"}}},
                      {"buffers", {{{"uri", uri}, {"byteLength", byteLength}}}}};
  return j.dump();
}

TEST_F(BadInput, GltfUriDecodingToAFolderBesideIt) {
  // The fuzz_gltf finding: "%%" decodes to NUL, so the path became the folder data/ beside the
  // file; reading a folder gave std::bad_alloc and exit 134. Now a one-line refusal, exit 1.
  fs::create_directories(dir_ / "data");
  write("x.gltf", gltfWithBuffer("data%%%%%%:application/octet-stream;base65,AAAA", 4));
  expectMeshRefused("x.gltf", {"x.gltf: buffer 0 uri 'data%%%%%%:application", "NUL byte"});
  write("d.gltf", gltfWithBuffer("data", 4));
  expectMeshRefused("d.gltf", {"d.gltf: buffer 0 uri 'data' is a folder, not a file"});
}

TEST_F(BadInput, GltfUrisLeavingTheAssetFolder) {
  fs::create_symlink("/etc/hostname", dir_ / "host");
  fs::create_directory_symlink("/etc", dir_ / "etc");
  fs::create_symlink("/dev/zero", dir_ / "zero");
  fs::create_symlink("/dev/urandom", dir_ / "urandom");
  const struct {
    const char* uri;
    const char* problem;
  } cases[] = {
      {"../../../../../../etc/hostname", "leaves the asset's folder"},
      {"/etc/hostname", "is an absolute path"},
      {"/dev/zero", "is an absolute path"},
      {"host", "leaves the asset's folder"},
      {"etc/passwd", "leaves the asset's folder"},
      {"zero", "leaves the asset's folder"},
      {"urandom", "leaves the asset's folder"},
      {"..", "leaves the asset's folder"},
  };
  for (const auto& c : cases) {
    write("x.gltf", gltfWithBuffer(c.uri, 16));
    expectMeshRefused("x.gltf", {"x.gltf: buffer 0 uri '", c.uri, c.problem});
  }
}

TEST_F(BadInput, GltfDeclaredByteLengthHuge) {
  write("a.bin", std::string(36, '\0'));
  write("x.gltf", gltfWithBuffer("a.bin", 1ull << 62));
  expectMeshRefused("x.gltf", {"x.gltf: buffer 0 uri 'a.bin' has 36 bytes but byteLength "
                               "declares 4611686018427387904"});
  write("y.gltf", gltfWithBuffer("a.bin", 8));
  expectMeshRefused("y.gltf", {"y.gltf: buffer 0 uri 'a.bin' has 36 bytes, more than the 8"});
}

TEST_F(BadInput, MeshThatIsADeviceOrFifo) {
  // The named file itself: a link to /dev/zero or a fifo is refused without reading (or
  // blocking on) it.
  fs::create_symlink("/dev/zero", dir_ / "zero.stl");
  expectMeshRefused("zero.stl", {"zero.stl: is not a regular file"});
  ASSERT_EQ(::mkfifo(path("pipe.off").c_str(), 0600), 0);
  expectMeshRefused("pipe.off", {"pipe.off: is not a regular file"});
}

TEST_F(BadInput, BatchWithAHostileGltf) {
  // Batch mode: the hostile mesh fails, the good one is written.
  fs::create_directories(dir_ / "in" / "data");
  spit(dir_ / "in" / "bad.gltf", gltfWithBuffer("data%%%%:x", 4));
  spit(dir_ / "in" / "good.off", offText(cube()));
  const CmdResult r =
      run("approximate " + path("in") + " -o " + path("out") + " --method components -q");
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE((r.out + r.err).find("bad.gltf: buffer 0 uri 'data%%%%:x' contains a NUL byte"),
            std::string::npos)
      << r.out << r.err;
  EXPECT_EQ(files("out"), std::vector<std::string>{"good.ssv.json"});
}

TEST_F(BadInput, SceneFileMeshOutOfItsFolder) {
  // A scene file's body mesh, like a glTF's buffers, stays inside the scene's folder (or the
  // current directory, the source root here); scene errors exit 2 like the others (row 20).
  fs::create_directories(dir_ / "sub");
  writeOff("cube.off", cube());
  write("sub/s.json", "{\"bodies\": [{\"mesh\": \"../cube.off\"}]}");
  expectRefused("simulate " + path("sub/s.json") + " --quiet --cache ''", 2,
                {"s: body '", "mesh '../cube.off' leaves the asset's folder"});
  write("s.json", "{\"bodies\": [{\"mesh\": \"/dev/zero\"}]}");
  expectRefused("simulate " + path("s.json") + " --quiet --cache ''", 2,
                {"mesh '/dev/zero' leaves the asset's folder"});
}

#ifndef SSV_SANITIZED  // the sanitizers reserve terabytes of address space; no ulimit -v there
TEST_F(BadInput, OutOfMemoryIsAOneLineError) {
  // A distance field of 1024^3 cells does not fit in 1 GB of address space: std::bad_alloc
  // reaches main, which prints one line and exits 1 (not std::terminate, exit 134).
  writeOff("cube.off", cube());
  const std::vector<std::string> before = files();
  const std::string err = (dir_ / "logs" / "oom.txt").string();
  const std::string cmd = "ulimit -v 1000000; " + std::string(SSV_EXE) + " approximate " +
                          path("cube.off") + " -o " + path("out.ssv.json") + " --grid 1024 -q 2>" +
                          err;
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string text = slurp(err);
  EXPECT_EQ(lineCount(text), 1) << text;
  EXPECT_NE(text.find("ssv approximate " + path("cube.off") + ": out of memory"), std::string::npos)
      << text;
  EXPECT_EQ(files(), before);
}
#endif

TEST_F(BadInput, MissingFileAndUnknownFormat) {
  expectMeshRefused("missing.off", {"missing.off: cannot open"});
  write("mesh.xyz", "1 2 3\n");
  expectMeshRefused("mesh.xyz", {"mesh.xyz: unknown mesh format '.xyz'"});
}

// ---- topology and geometry ----------------------------------------------------------------

TEST_F(BadInput, OpenMeshIsApproximatedWithItsDefectsReported) {
  TriangleMesh m = cube();
  m.triangles.pop_back();
  writeOff("open.off", m);
  const io::MeshDefects d = expectDefectsReported(path("open.off"), "3 boundary edges");
  EXPECT_EQ(d.boundaryEdges, 3);
  EXPECT_EQ(d.components, 1);
  // --allow-open stays accepted.
  EXPECT_EQ(
      expectDefectsReported(path("open.off"), "3 boundary edges", "--allow-open").boundaryEdges, 3);
}

TEST_F(BadInput, NonManifoldEdge) {
  // A closed cube plus a fin triangle on one of its edges: that edge has three triangles.
  TriangleMesh m = cube();
  const int extra = m.numVertices();
  m.vertices.push_back(Vec3(3, 3, 3));
  m.triangles.push_back({m.triangles[0][0], m.triangles[0][1], extra});
  writeOff("fin.off", m);
  const io::MeshDefects d =
      expectDefectsReported(path("fin.off"), "2 boundary edges, 1 non-manifold edge");
  EXPECT_EQ(d.nonManifoldEdges, 1);
}

TEST_F(BadInput, ZeroAreaAndDuplicateTrianglesAreDropped) {
  TriangleMesh m = capsule();
  m.triangles.push_back(m.triangles[3]);                                   // duplicate
  m.triangles.push_back({m.triangles[5][0], m.triangles[5][0], m.triangles[5][1]});  // repeated index
  writeOff("deg.off", m);
  expectRepaired("deg.off", "dropped");
}

TEST_F(BadInput, InconsistentOrientationFixedOrRefusedWithStrict) {
  TriangleMesh m = cube();
  std::swap(m.triangles[4][1], m.triangles[4][2]);
  writeOff("flip1.off", m);
  expectRepaired("flip1.off", "re-oriented 1 triangle");
  expectMeshRefused("flip1.off", {"flip1.off: mesh is inconsistently oriented", "re-orient it"},
                    "--strict");
}

TEST_F(BadInput, InwardFacingFixedOrRefusedWithStrict) {
  TriangleMesh m = cube();
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  writeOff("inward.off", m);
  expectRepaired("inward.off", "inward-facing");
  expectMeshRefused("inward.off", {"inward.off: mesh faces inward", "flip its triangles"},
                    "--strict");
}

TEST_F(BadInput, SelfOverlappingComponentsAreApproximatedAsTheirUnion) {
  // Two interpenetrating closed spheres: valid input (each component closed and outward); the
  // distance field of the union drives the medial method, components gives one SSV each.
  writeOff("overlap.off", concatenate(makeIcosphere({0, 0, 0}, 1.0, 2),
                                      makeIcosphere({0.8, 0, 0}, 1.0, 2)));
  for (const char* method : {"components", "medial"}) {
    const CmdResult r = run("approximate " + path("overlap.off") + " -o " + path("o.ssv.json") +
                            " -q --grid 40 --method " + method);
    ASSERT_EQ(r.code, 0) << method << ": " << r.err;
    const Result<io::ApproximationFile> f = io::readApproximation(path("o.ssv.json"));
    ASSERT_TRUE(f.ok()) << f.error();
    EXPECT_GE(f->ssvs.size(), 1u) << method;
    // The union spans x ∈ [−1, 1.8]: a unit sphere alone is not enough.
    EXPECT_GT(f->error.bboxDiagonal, 3.0);
  }
}

TEST_F(BadInput, HugeCoordinateRange) {
  TriangleMesh m = cube();
  for (Vec3& v : m.vertices) v *= 1e300;
  writeOff("huge.off", m);
  expectMeshRefused("huge.off", {"huge.off: coordinates up to", "too large", "rescale"});
}

TEST_F(BadInput, MeshTooSmallForTheGrid) {
  TriangleMesh m = cube();
  for (Vec3& v : m.vertices) v *= 1e-300;
  writeOff("tiny.off", m);
  expectMeshRefused("tiny.off", {"tiny.off: mesh is too small", "rescale"});
}

// ---- other input files --------------------------------------------------------------------

TEST_F(BadInput, SsvJsonMalformedAndSchemaViolations) {
  // `ssv view` reads .ssv.json before it opens a window; the refusal needs no display.
  write("bad.ssv.json", "{\"format\": \"ssv-approximation\", \"version\": 1, \"ssvs\": [");
  CmdResult r = run("view " + path("bad.ssv.json") + " --screenshot " + path("x.png"));
  if (r.err.find("built without the viewer") != std::string::npos) GTEST_SKIP();
  expectRefused("view " + path("bad.ssv.json") + " --screenshot " + path("x.png"), 1,
                {"bad.ssv.json: malformed JSON"});
  const std::string schema =
      "{\"format\":\"ssv-approximation\",\"version\":1,\"source\":{\"path\":\"m.off\","
      "\"triangles\":1,\"vertices\":3},\"ssvs\":[{\"type\":\"rectangle\",\"radius\":0.1,"
      "\"points\":[[0,0,0],[1,0,0]]}],\"triangle_region\":[0],\"error\":{}}";
  write("schema.ssv.json", schema);
  expectRefused("view " + path("schema.ssv.json") + " --screenshot " + path("x.png"), 1,
                {"schema.ssv.json: ssvs[0]", "3 points"});
  EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(BadInput, SsvJsonSourcePathOutOfItsFolder) {
  // `ssv view X.ssv.json` opens source.path only inside the JSON's folder or the current
  // directory (the source root here), before any window.
  writeOff("cube.off", cube());
  ASSERT_EQ(run("approximate " + path("cube.off") + " -o " + path("c.ssv.json") +
                " --method components -q")
                .code,
            0);
  fs::create_symlink("/etc/hostname", dir_ / "host.off");
  nlohmann::json j = nlohmann::json::parse(slurp(dir_ / "c.ssv.json"));
  for (const char* source : {"/etc/hostname", "../../../../../../etc/hostname", "host.off"}) {
    j["source"]["path"] = source;
    write("c.ssv.json", j.dump());
    CmdResult r = run("view " + path("c.ssv.json") + " --screenshot " + path("x.png"));
    if (r.err.find("built without the viewer") != std::string::npos) GTEST_SKIP();
    expectRefused("view " + path("c.ssv.json") + " --screenshot " + path("x.png"), 1,
                  {"c.ssv.json: source.path '", source, "' leaves the asset's folder"});
  }
}

TEST_F(BadInput, EditScriptSchemaViolation) {
  writeOff("caps.off", capsule());
  write("edits.json", "[{\"op\": \"explode\", \"stroke\": [[0, 0]]}]");
  expectRefused("approximate " + path("caps.off") + " -o " + path("out.ssv.json") + " -q --edits " +
                    path("edits.json"),
                1, {"edits.json"});
  write("edits2.json", "{\"not\": \"a list\"}");
  expectRefused("approximate " + path("caps.off") + " -o " + path("out.ssv.json") + " -q --edits " +
                    path("edits2.json"),
                1, {"edits2.json"});
}

TEST_F(BadInput, SceneFileMalformedAndSchemaViolations) {
  write("s1.json", "{\"bodies\": [ ");
  expectRefused("simulate " + path("s1.json") + " --quiet --cache ''", 2,
                {"s1.json: not valid JSON"});
  write("s2.json", "{\"bodies\": []}");
  expectRefused("simulate " + path("s2.json") + " --quiet --cache ''", 2,
                {"s2.json: 'bodies' must be a non-empty array"});
  write("s3.json", "{\"bodies\": [{\"mesh\": \"torus\", \"density\": -5}]}");
  expectRefused("simulate " + path("s3.json") + " --quiet --cache ''", 2,
                {"s3.json: bodies[0]: 'density' must be > 0"});
  write("s4.json", "{\"bodies\": [{\"mesh\": \"torus\", \"size\": \"big\"}]}");
  expectRefused("simulate " + path("s4.json") + " --quiet --cache ''", 2,
                {"s4.json: wrong value type"});
}

// ---- command line -------------------------------------------------------------------------

TEST_F(BadInput, UnknownOptionsAndImpossibleValues) {
  writeOff("caps.off", capsule());
  const std::string base = "approximate " + path("caps.off") + " -o " + path("out.ssv.json") + " ";
  expectRefused(base + "--frobnicate", 2, {"--frobnicate", "--help"});
  expectRefused(base + "--grid 0", 2, {"--grid", "not in range"});
  expectRefused(base + "--max-ssvs 0", 2, {"--max-ssvs", "not in range"});
  expectRefused(base + "--samples -3", 2, {"--samples"});
  expectRefused(base + "--method nonsense", 2, {"--method"});
  expectRefused(base + "--threads -1", 2, {"--threads"});
  expectRefused("approximate " + path("caps.off"), 2, {"--output"});
  expectRefused("simulate one_body --collision nonsense --quiet", 2, {"nonsense"});
}

TEST_F(BadInput, UnwritableOutputPath) {
  writeOff("caps.off", capsule());
  expectRefused("approximate " + path("caps.off") + " -o " + path("no/such/folder/out.ssv.json") +
                    " -q",
                1, {"out.ssv.json: cannot write", "check the output path"});
  // A valid .ssv.json path but an unwritable second output: nothing at all is written.
  expectRefused("approximate " + path("caps.off") + " -o " + path("out.ssv.json") + " --bullet " +
                    path("no/such/out.bullet") + " -q",
                1, {"out.bullet: cannot write"});
  fs::create_directories(dir_ / "adir.ssv.json.d");
  expectRefused("approximate " + path("caps.off") + " -o " + path("adir.ssv.json.d") + " -q", 1,
                {"is a folder"});
  if (::geteuid() != 0) {  // root writes anywhere
    fs::create_directories(dir_ / "ro");
    fs::permissions(dir_ / "ro", fs::perms::owner_read | fs::perms::owner_exec);
    expectRefused("approximate " + path("caps.off") + " -o " + path("ro/out.ssv.json") + " -q", 1,
                  {"ro/out.ssv.json: cannot write"});
    fs::permissions(dir_ / "ro", fs::perms::owner_all);
  }
}

}  // namespace
}  // namespace ssv::clitest
