// Mesh readers and writers (approx/io/src/mesh_io.cpp, read_*.cpp): every format on small files
// written here with known contents, every bad-input class with the message it must give, the
// CGAL demo meshes against ../shared/data/cgal-meshes.tsv, and seeded mutation fuzzing.
#include "ssv/io/mesh_io.h"

#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io_test_util.h"
#include "ssv/io/mesh_validate.h"

namespace ssv::io {
namespace {

using test::TempDir;

#define EXPECT_ERROR(result, path, fragment)                                              \
  do {                                                                                    \
    const auto& r_ = (result);                                                            \
    ASSERT_FALSE(r_.ok()) << "expected an error mentioning " << (fragment);               \
    EXPECT_EQ(r_.error().rfind(std::string(path) + ": ", 0), 0u) << r_.error();           \
    EXPECT_NE(r_.error().find(fragment), std::string::npos) << r_.error();                \
    EXPECT_EQ(r_.error().find('\n'), std::string::npos) << "one line: " << r_.error();    \
  } while (0)

/// Volume and area of a read mesh (the cube tests: 8 and 24).
void expectCube(const Result<TriangleMesh>& m, int vertices = 8) {
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->numVertices(), vertices);
  EXPECT_EQ(m->numTriangles(), 12);
  const MeshReport r = analyzeMesh(*m);
  EXPECT_TRUE(r.closed());
  EXPECT_TRUE(r.manifold());
  EXPECT_TRUE(r.oriented());
  EXPECT_NEAR(r.volume, 8.0, 1e-12);
  EXPECT_NEAR(r.area, 24.0, 1e-12);
}

const char* kCubeQuadsOff =
    "# a cube with quad faces\n"
    "OFF\n"
    "8 6 0   # counts\n"
    "-1 -1 -1\n 1 -1 -1\n-1 1 -1\n 1 1 -1\n-1 -1 1\n 1 -1 1\n-1 1 1\n 1 1 1\n"
    "\n# faces\n"
    "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";

TEST(ReadOff, QuadsCommentsAndBlankLines) {
  TempDir d;
  expectCube(readMesh(d.write("cube.off", kCubeQuadsOff)));
}

TEST(ReadOff, VariantsCoffNoffAndCountsOnHeaderLine) {
  TempDir d;
  std::string coff = "COFF 8 12 0\n";
  std::string noff = "NOFF\n8 12 0\n";
  const TriangleMesh c = test::cubeMesh();
  for (const Vec3& p : c.vertices) {
    std::ostringstream v;
    v << p.x() << " " << p.y() << " " << p.z();
    coff += v.str() + " 255 0 0 255\n";
    noff += v.str() + " 0 0 1\n";
  }
  for (const auto& t : c.triangles) {
    coff += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + " 0.5 0.5 0.5\n";
    noff += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  }
  expectCube(readMesh(d.write("c.off", coff)));
  expectCube(readMesh(d.write("n.OFF", noff)));  // extension is case-insensitive
}

TEST(ReadOff, Errors) {
  TempDir d;
  std::string p = d.write("e.off", "");
  EXPECT_ERROR(readMesh(p), p, "file is empty");
  p = d.write("nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
  EXPECT_ERROR(readMesh(p), p, "vertex 1 (line 4) has a non-finite coordinate");
  p = d.write("inf.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 inf\n3 0 1 2\n");
  EXPECT_ERROR(readMesh(p), p, "non-finite");
  p = d.write("idx.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 120\n");
  EXPECT_ERROR(readMesh(p), p, "face 0 (line 6) references vertex 120 but the file has 3");
  p = d.write("neg.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n");
  EXPECT_ERROR(readMesh(p), p, "references vertex -1");
  p = d.write("trunc.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n");
  EXPECT_ERROR(readMesh(p), p, "truncated");
  p = d.write("garbage.off", "\x89PNG\r\n\x1a\n\x01\x02garbage");
  EXPECT_ERROR(readMesh(p), p, "not an OFF file");
  p = d.write("words.off", "hello world\n");
  EXPECT_ERROR(readMesh(p), p, "not an OFF file");
  p = d.write("huge.off", "OFF\n1000000000 1 0\n0 0 0\n");
  EXPECT_ERROR(readMesh(p), p, "truncated?");
  // A vertex count at the top of int64 (found by fuzz_off: n + 1 overflowed).
  p = d.write("hugeface.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n9223372036854775807 0 1 2\n");
  EXPECT_ERROR(readMesh(p), p, "declares 9223372036854775807 vertices but lists 3");
  p = d.write("twovert.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n");
  EXPECT_ERROR(readMesh(p), p, "face 0 has 2 vertices");
  p = d.write("noface.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
  EXPECT_ERROR(readMesh(p), p, "no faces");
  p = d.write("word.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n");
  EXPECT_ERROR(readMesh(p), p, "'zero' is not a number");
  p = d.write("bin.off", "OFF BINARY\n");
  EXPECT_ERROR(readMesh(p), p, "binary OFF is not supported");
}

TEST(ReadObj, CornerFormsNegativeIndicesPolygons) {
  TempDir d;
  std::string obj = "# cube\nmtllib x.mtl\no cube\n";
  const TriangleMesh c = test::cubeMesh();
  for (const Vec3& p : c.vertices) {
    std::ostringstream v;
    v << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
    obj += v.str();
  }
  obj += "vt 0 0\nvt 1 0\nvn 0 0 1\ng side\nusemtl red\ns off\n";
  // quads in all four corner forms; the last two use negative (relative) indices
  obj += "f 1 3 4 2\n";            // 0 2 3 1
  obj += "f 5/1 6/2 8/1 7/2\n";     // 4 5 7 6
  obj += "f 1//1 2//1 6//1 5//1\n";  // 0 1 5 4
  obj += "f 3/1/1 7/2/1 8/1/1 4/2/1\n";  // 2 6 7 3
  obj += "f -8 -4 -2 -6\n";         // 0 4 6 2
  obj += "f -7/1 -5/1 -1/1 -3/1\n";   // 1 3 7 5
  obj += "l 1 2\np 3\n";
  expectCube(readMesh(d.write("cube.obj", obj)));
}

TEST(ReadObj, Errors) {
  TempDir d;
  std::string p = d.write("e.obj", "");
  EXPECT_ERROR(readMesh(p), p, "file is empty");
  p = d.write("idx.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 120\n");
  EXPECT_ERROR(readMesh(p), p, "face 2 (line 5) references vertex 120 but the file has 3");
  p = d.write("neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n");
  EXPECT_ERROR(readMesh(p), p, "references vertex -4");
  p = d.write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  EXPECT_ERROR(readMesh(p), p, "OBJ indices start at 1");
  p = d.write("nan.obj", "v 0 0 0\nv NaN 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_ERROR(readMesh(p), p, "vertex 2 (line 2) has a non-finite coordinate");
  p = d.write("garbage.obj", "\x7f" "ELF\x02\x01\x01 binary junk\n");
  EXPECT_ERROR(readMesh(p), p, "is not an OBJ statement");
  p = d.write("points.obj", "v 0 0 0\nv 1 0 0\n");
  EXPECT_ERROR(readMesh(p), p, "no faces");
  p = d.write("short.obj", "v 0 0\n");
  EXPECT_ERROR(readMesh(p), p, "vertex needs 3 coordinates");
}

std::string binaryStl(const TriangleMesh& m, const char* header80) {
  std::string s(80, ' ');
  std::memcpy(s.data(), header80, std::min<size_t>(80, std::strlen(header80)));
  auto u32 = [&](std::uint32_t u) { s.append(reinterpret_cast<const char*>(&u), 4); };
  auto f32 = [&](double d) { const float f = static_cast<float>(d); s.append(reinterpret_cast<const char*>(&f), 4); };
  u32(static_cast<std::uint32_t>(m.numTriangles()));
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) f32(0);
    for (int c : t) {
      for (int k = 0; k < 3; ++k) f32(m.vertices[static_cast<size_t>(c)][k]);
    }
    s += std::string(2, '\0');
  }
  return s;
}

TEST(ReadStl, BinaryWeldsAndSniffsSolidHeader) {
  TempDir d;
  const TriangleMesh c = test::cubeMesh();
  expectCube(readMesh(d.write("cube.stl", binaryStl(c, "plain header"))));
  // A binary STL whose header starts with "solid" is still binary (size matches 84 + 50n).
  expectCube(readMesh(d.write("solid.stl", binaryStl(c, "solid cube exported by a CAD tool"))));
}

TEST(ReadStl, Ascii) {
  TempDir d;
  const TriangleMesh c = test::cubeMesh();
  std::string s = "solid cube\n";
  for (const auto& t : c.triangles) {
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (int v : t) {
      const Vec3& p = c.vertices[static_cast<size_t>(v)];
      s += "      vertex " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + "\n";
    }
    s += "    endloop\n  endfacet\n";
  }
  s += "endsolid cube\n";
  expectCube(readMesh(d.write("cube.STL", s)));
}

TEST(ReadStl, Errors) {
  TempDir d;
  const TriangleMesh c = test::cubeMesh();
  std::string full = binaryStl(c, "x");
  std::string p = d.write("t.stl", full.substr(0, 3000 > full.size() ? full.size() - 10 : 3000));
  EXPECT_ERROR(readMesh(p), p, "truncated binary STL (expected 84+50*12 bytes, got 674)");
  // the example from the issue: 1000 triangles announced, 3000 bytes present
  std::string big = binaryStl(c, "x");
  const std::uint32_t n = 1000;
  std::memcpy(big.data() + 80, &n, 4);
  big.resize(3000, '\0');
  p = d.write("bunny.stl", big);
  EXPECT_ERROR(readMesh(p), p, "truncated binary STL (expected 84+50*1000 bytes, got 3000)");
  p = d.write("e.stl", "");
  EXPECT_ERROR(readMesh(p), p, "file is empty");
  p = d.write("short.stl", "abc");
  EXPECT_ERROR(readMesh(p), p, "not an STL file");
  TriangleMesh nanMesh = c;
  nanMesh.vertices[3].y() = std::nan("");
  p = d.write("nan.stl", binaryStl(nanMesh, "x"));
  EXPECT_ERROR(readMesh(p), p, "non-finite");
  p = d.write("garbage.stl", "solid x\n this is not stl\n");
  EXPECT_ERROR(readMesh(p), p, "unexpected 'this' in ASCII STL");
  p = d.write("nofacet.stl", "solid x\nendsolid x\n");
  EXPECT_ERROR(readMesh(p), p, "no facets");
  p = d.write("open.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n");
  EXPECT_ERROR(readMesh(p), p, "truncated ASCII STL");
}

std::string plyHeader(const std::string& format, int nv, int nf, const std::string& coordType) {
  return "ply\nformat " + format + " 1.0\ncomment test file\n" + "element vertex " + std::to_string(nv) +
         "\nproperty " + coordType + " x\nproperty " + coordType + " y\nproperty " + coordType +
         " z\nproperty float nx\nproperty uchar red\n" + "element face " + std::to_string(nf) +
         "\nproperty list uchar float texcoord\nproperty list uchar int vertex_indices\nproperty uchar flags\n"
         "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
}

template <class T>
void putBinary(std::string& s, T v, bool big) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big) std::reverse(b, b + sizeof(T));
  s.append(b, sizeof(T));
}

std::string binaryPly(const TriangleMesh& m, bool big) {
  std::string s = plyHeader(big ? "binary_big_endian" : "binary_little_endian", m.numVertices(), 6, "double");
  for (const Vec3& p : m.vertices) {
    for (int k = 0; k < 3; ++k) putBinary<double>(s, p[k], big);
    putBinary<float>(s, 0.5f, big);
    putBinary<std::uint8_t>(s, 200, big);
  }
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    putBinary<std::uint8_t>(s, 2, big);  // texcoord list to skip
    putBinary<float>(s, 0.25f, big);
    putBinary<float>(s, 0.75f, big);
    putBinary<std::uint8_t>(s, 4, big);
    for (int c : f) putBinary<std::int32_t>(s, c, big);
    putBinary<std::uint8_t>(s, 7, big);
  }
  putBinary<std::int32_t>(s, 0, big);
  putBinary<std::int32_t>(s, 1, big);
  return s;
}

TEST(ReadPly, AsciiAndBinaryBothEndiannesses) {
  TempDir d;
  const TriangleMesh c = test::cubeMesh();
  std::string a = plyHeader("ascii", 8, 6, "float");
  for (const Vec3& p : c.vertices) {
    a += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + " 0.5 200\n";
  }
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    a += "2 0.25 0.75 4 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " +
         std::to_string(f[2]) + " " + std::to_string(f[3]) + " 7\n";
  }
  a += "0 1\n";
  expectCube(readMesh(d.write("a.ply", a)));
  expectCube(readMesh(d.write("le.ply", binaryPly(c, false))));
  expectCube(readMesh(d.write("be.ply", binaryPly(c, true))));
}

TEST(ReadPly, Errors) {
  TempDir d;
  const TriangleMesh c = test::cubeMesh();
  const std::string le = binaryPly(c, false);
  std::string p = d.write("t.ply", le.substr(0, le.size() - 40));
  EXPECT_ERROR(readMesh(p), p, "truncated binary PLY");
  const size_t headerEnd = le.find("end_header\n") + 11;
  p = d.write("t2.ply", le.substr(0, headerEnd + 50));
  EXPECT_ERROR(readMesh(p), p, "truncated binary PLY (expected 8 vertices");
  p = d.write("e.ply", "");
  EXPECT_ERROR(readMesh(p), p, "file is empty");
  p = d.write("g.ply", "plx\nrandom");
  EXPECT_ERROR(readMesh(p), p, "not a PLY file");
  p = d.write("noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\n");
  EXPECT_ERROR(readMesh(p), p, "no 'end_header'");
  const std::string h = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  p = d.write("idx.ply", h + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  EXPECT_ERROR(readMesh(p), p, "face 0 references vertex 7 but the file has 3");
  // A float index far beyond any integer type (found by fuzz_ply: the cast was undefined).
  p = d.write("huge.ply", h + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2.44444e43\n");
  EXPECT_ERROR(readMesh(p), p, "face 0 references vertex 2.44444e+43 but the file has 3");
  p = d.write("nan.ply", h + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
  EXPECT_ERROR(readMesh(p), p, "vertex 1 has a non-finite coordinate");
  p = d.write("word.ply", h + "0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n");
  EXPECT_ERROR(readMesh(p), p, "'x' is not a number");
  p = d.write("cloud.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                           "property float z\nend_header\n0 0 0\n");
  EXPECT_ERROR(readMesh(p), p, "no faces");
}

// ---- glTF ----

std::string base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) | static_cast<unsigned char>(in[i + 2]);
    out += t[(v >> 18) & 63], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += t[v & 63];
  }
  if (i + 1 == in.size()) {
    const unsigned v = static_cast<unsigned char>(in[i]) << 16;
    out += t[(v >> 18) & 63], out += t[(v >> 12) & 63], out += "==";
  } else if (i + 2 == in.size()) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8);
    out += t[(v >> 18) & 63], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += '=';
  }
  return out;
}

/// A glTF document with the cube's 8 positions and its 36 indices in one buffer, and a
/// non-indexed triangle strip (a unit square). `json` gets buffers/bufferViews/accessors.
struct GltfFixture {
  nlohmann::json j;
  std::string bin;
  GltfFixture() {
    const TriangleMesh c = test::cubeMesh();
    for (const Vec3& p : c.vertices) {
      for (int k = 0; k < 3; ++k) {
        const float f = static_cast<float>(p[k]);
        bin.append(reinterpret_cast<const char*>(&f), 4);
      }
    }
    for (const auto& t : c.triangles) {
      for (int v : t) {
        const std::uint16_t u = static_cast<std::uint16_t>(v);
        bin.append(reinterpret_cast<const char*>(&u), 2);
      }
    }
    // strip: 4 vertices (0,0,0) (1,0,0) (0,1,0) (1,1,0) -> two CCW triangles facing +z
    const float strip[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
    bin.append(reinterpret_cast<const char*>(strip), sizeof strip);  // at 96 + 72 = 168
    j = {{"asset", {{"version", "2.0"}}},
         {"buffers", {{{"byteLength", bin.size()}}}},
         {"bufferViews", {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 96}},
                          {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 72}},
                          {{"buffer", 0}, {"byteOffset", 168}, {"byteLength", 48}}}},
         {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 8}, {"type", "VEC3"},
                         {"min", {-1, -1, -1}}, {"max", {1, 1, 1}}},
                        {{"bufferView", 1}, {"componentType", 5123}, {"count", 36}, {"type", "SCALAR"}},
                        {{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"},
                         {"min", {0, 0, 0}}, {"max", {1, 1, 0}}}}},
         {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}},
                     {{"primitives", {{{"attributes", {{"POSITION", 2}}}, {"mode", 5}}}}}}}};
  }
  std::string gltfText() const {
    nlohmann::json g = j;
    g["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(bin);
    return g.dump();
  }
  std::string glb() const {
    std::string js = j.dump();
    while (js.size() % 4) js += ' ';
    std::string b = bin;
    while (b.size() % 4) b += '\0';
    std::string out = "glTF";
    auto u32 = [&](std::uint32_t u) { out.append(reinterpret_cast<const char*>(&u), 4); };
    u32(2);
    u32(static_cast<std::uint32_t>(12 + 8 + js.size() + 8 + b.size()));
    u32(static_cast<std::uint32_t>(js.size()));
    out += "JSON";
    out += js;
    u32(static_cast<std::uint32_t>(b.size()));
    out += std::string("BIN\0", 4);
    out += b;
    return out;
  }
};

TEST(ReadGltf, IndexedCubeWithNodeTransformsInGltfAndGlb) {
  TempDir d;
  GltfFixture fx;
  // scene 1 is the default; its node (scale 2, translated) has a child with the cube again,
  // translated by 10 in the parent's (scaled) frame. Scene 0 must be ignored.
  fx.j["nodes"] = {{{"mesh", 0}, {"translation", {5, 0, 0}}, {"scale", {2, 2, 2}}, {"children", {1}}},
                   {{"mesh", 0}, {"translation", {10, 0, 0}}},
                   {{"mesh", 1}}};
  fx.j["scenes"] = {{{"nodes", {2}}}, {{"nodes", {0}}}};
  fx.j["scene"] = 1;
  for (const std::string& file : {d.write("c.gltf", fx.gltfText()), d.write("c.glb", fx.glb())}) {
    const Result<TriangleMesh> m = readMesh(file);
    ASSERT_TRUE(m.ok()) << m.error();
    EXPECT_EQ(m->numTriangles(), 24);
    EXPECT_EQ(m->numVertices(), 16);
    const MeshReport r = analyzeMesh(*m);
    EXPECT_EQ(r.components, 2);
    EXPECT_TRUE(r.closed() && r.oriented());
    // two cubes of edge 4 (scale 2 of edge 2): 2 * 64
    EXPECT_NEAR(r.volume, 128.0, 1e-9);
    const Aabb b = m->bounds();
    EXPECT_NEAR(b.min.x(), 3.0, 1e-12);   // 5 - 2
    EXPECT_NEAR(b.max.x(), 27.0, 1e-12);  // 5 + 2 * (10 + 1)
  }
}

TEST(ReadGltf, TriangleStripNonIndexedAndMirroredNode) {
  TempDir d;
  GltfFixture fx;
  fx.j["nodes"] = {{{"mesh", 1}}, {{"mesh", 0}, {"scale", {-1, 1, 1}}}};
  fx.j["scenes"] = {{{"nodes", {0, 1}}}};
  const Result<TriangleMesh> m = readMesh(d.write("s.glb", fx.glb()));
  ASSERT_TRUE(m.ok()) << m.error();
  ASSERT_EQ(m->numTriangles(), 2 + 12);
  for (int t = 0; t < 2; ++t) EXPECT_GT(m->triangleNormal(t).z(), 0.0) << "strip winding";
  // the mirrored cube is still outward (positive volume)
  TriangleMesh cube;
  cube.vertices = m->vertices;
  cube.triangles.assign(m->triangles.begin() + 2, m->triangles.end());
  EXPECT_NEAR(analyzeMesh(cube).volume, 8.0, 1e-12);
}

TEST(ReadGltf, Errors) {
  TempDir d;
  std::string p = d.write("bad.gltf", "{ this is not json");
  EXPECT_ERROR(readMesh(p), p, "malformed glTF");
  p = d.write("bad.glb", std::string("glTF\x02\0\0\0\x10\0\0\0garbage!", 20));
  EXPECT_ERROR(readMesh(p), p, "malformed glTF");
  p = d.write("e.glb", "");
  EXPECT_ERROR(readMesh(p), p, "file is empty");
  GltfFixture fx;
  fx.j["nodes"] = {{{"mesh", 0}}};
  fx.j["scenes"] = {{{"nodes", {0}}}};
  nlohmann::json saved = fx.j;
  fx.j["accessors"][1]["count"] = 1000;  // reads past its bufferView
  p = d.write("acc.glb", fx.glb());
  const auto r = readMesh(p);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().rfind(p + ": ", 0), 0u) << r.error();
  fx.j = saved;
  fx.j["nodes"] = {{{"mesh", 7}}};
  p = d.write("mesh.glb", fx.glb());
  EXPECT_FALSE(readMesh(p).ok());
  fx.j = saved;
  fx.j["meshes"][0]["primitives"][0]["mode"] = 1;  // lines only
  fx.j["scenes"] = {{{"nodes", {0}}}};
  p = d.write("lines.glb", fx.glb());
  EXPECT_ERROR(readMesh(p), p, "no triangle primitives");
  fx.j = saved;
  fx.j["nodes"] = {{{"mesh", 0}, {"children", {0}}}};  // a cycle
  p = d.write("cycle.glb", fx.glb());
  EXPECT_FALSE(readMesh(p).ok());
}

// External buffers are read only when they are regular files inside the .gltf's
// folder of exactly the declared byteLength; every other reference is a one-line refusal that
// names the file and the reference.
TEST(ReadGltf, ExternalBufferInsideTheFolderIsRead) {
  TempDir d;
  GltfFixture fx;
  fx.j["nodes"] = {{{"mesh", 0}}};
  fx.j["scenes"] = {{{"nodes", {0}}}};
  fx.j["images"] = {{{"uri", "zero"}}, {{"uri", "../../../../../../etc/hostname"}}};
  std::filesystem::create_symlink("/dev/zero", d.file("zero"));  // images are never opened
  d.write("cube bin.bin", fx.bin);
  for (const char* uri : {"cube%20bin.bin", "cube+bin.bin", "./cube bin.bin"}) {
    fx.j["buffers"][0]["uri"] = uri;
    const Result<TriangleMesh> m = readMesh(d.write("c.gltf", fx.j.dump()));
    ASSERT_TRUE(m.ok()) << uri << ": " << m.error();
    EXPECT_EQ(m->numTriangles(), 12);
    EXPECT_NEAR(analyzeMesh(*m).volume, 8.0, 1e-12);
  }
}

TEST(ReadGltf, ExternalReferencesOutOfTheFolderAreRefused) {
  TempDir d;
  GltfFixture fx;
  fx.j["nodes"] = {{{"mesh", 0}}};
  fx.j["scenes"] = {{{"nodes", {0}}}};
  d.write("c.bin", fx.bin);
  std::filesystem::create_directories(d.file("data"));
  std::filesystem::create_directories(d.file("sub"));
  std::filesystem::create_symlink("/etc/hostname", d.file("host"));
  std::filesystem::create_directory_symlink("/etc", d.file("etc"));
  std::filesystem::create_symlink("/dev/zero", d.file("zero"));
  std::filesystem::create_symlink("/dev/urandom", d.file("urandom"));
  const struct {
    const char* uri;
    std::uint64_t byteLength;  // 0: the real size
    const char* problem;
  } cases[] = {
      // the fuzzing finding: "%%" decodes to a NUL byte, which made the path the folder data/
      {"data%%%%%%:application/octet-stream;base65,AAAA", 0, "contains a NUL byte"},
      {"data", 0, "is a folder, not a file"},
      {"../../../../../../etc/hostname", 0, "leaves the asset's folder"},
      {"/etc/hostname", 0, "is an absolute path"},
      {"/dev/zero", 0, "is an absolute path"},
      {"host", 0, "leaves the asset's folder"},
      {"etc/hostname", 0, "leaves the asset's folder"},
      {"zero", 0, "leaves the asset's folder"},
      {"urandom", 0, "leaves the asset's folder"},
      {"sub", 0, "is a folder"},
      {"missing.bin", 0, "does not exist"},
      {"c.bin", 1ull << 62, "bytes but byteLength declares 4611686018427387904"},
      {"c.bin", 100, "more than the 100 declared"},
  };
  for (const auto& c : cases) {
    fx.j["buffers"][0] = {{"uri", c.uri},
                          {"byteLength", c.byteLength ? c.byteLength : fx.bin.size()}};
    for (const std::string& file : {d.write("x.gltf", fx.j.dump()), d.write("x.glb", fx.glb())}) {
      SCOPED_TRACE(file + " uri " + c.uri);
      EXPECT_ERROR(readMesh(file), file, c.problem);
      EXPECT_ERROR(readMesh(file), file,
                   std::string("buffer 0 uri '") + std::string(c.uri).substr(0, 20));
    }
  }
  // From a sub-folder, ../c.bin leaves the asset's folder too.
  fx.j["buffers"][0] = {{"uri", "../c.bin"}, {"byteLength", fx.bin.size()}};
  const std::string p = d.write("sub/x.gltf", fx.j.dump());
  EXPECT_ERROR(readMesh(p), p, "leaves the asset's folder");
}

TEST(ReadGltf, InstancingBeyondTheBudgetIsRefused) {
  TempDir d;
  GltfFixture fx;
  // 1000 nodes x 1000 primitives of the cube: 10^6 cubes (336 MB of mesh) from ~60 KB of JSON.
  nlohmann::json prims = nlohmann::json::array();
  for (int i = 0; i < 1000; ++i) prims.push_back(fx.j["meshes"][0]["primitives"][0]);
  fx.j["meshes"][0]["primitives"] = prims;
  fx.j["nodes"] = nlohmann::json::array();
  for (int i = 0; i < 1000; ++i) fx.j["nodes"].push_back({{"mesh", 0}});
  const std::string p = d.write("many.gltf", fx.gltfText());
  EXPECT_ERROR(readMesh(p), p, "instances its meshes beyond 64 times the file's size");
  // A few instances are fine: 3 nodes x 2 primitives = 6 coincident cubes, welded.
  fx.j["meshes"][0]["primitives"] = {prims[0], prims[1]};
  fx.j["nodes"] = {{{"mesh", 0}}, {{"mesh", 0}}, {{"mesh", 0}}};
  const Result<TriangleMesh> m = readMesh(d.write("few.gltf", fx.gltfText()));
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->numTriangles(), 6 * 12);
}

TEST(ReadMesh, PathErrors) {
  TempDir d;
  std::string p = d.write("x.xyz", "hello");
  EXPECT_ERROR(readMesh(p), p, "unknown mesh format '.xyz'");
  p = d.write("noext", "hello");
  EXPECT_ERROR(readMesh(p), p, "unknown mesh format (no extension)");
  p = d.file("missing.off");
  EXPECT_ERROR(readMesh(p), p, "cannot open");
  std::filesystem::create_directory(d.file("dir.off"));
  EXPECT_ERROR(readMesh(d.file("dir.off")), d.file("dir.off"), "is a directory");
}

TEST(WriteMesh, RoundTripsExactlyForTextAndAsFloatForStl) {
  TempDir d;
  TriangleMesh m = test::sphereMesh(1.0 / 3.0, 2);  // coordinates that need 17 digits
  for (const char* ext : {".off", ".obj"}) {
    const std::string p = d.file(std::string("m") + ext);
    ASSERT_TRUE(writeMesh(p, m).ok());
    const Result<TriangleMesh> r = readMesh(p);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r->vertices, m.vertices) << ext;
    EXPECT_EQ(r->triangles, m.triangles) << ext;
  }
  const std::string p = d.file("m.stl");
  ASSERT_TRUE(writeMesh(p, m).ok());
  const Result<TriangleMesh> r = readMesh(p);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->numVertices(), m.numVertices());  // welded back to shared vertices
  ASSERT_EQ(r->numTriangles(), m.numTriangles());
  for (int t = 0; t < m.numTriangles(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const Vec3& a = m.vertices[static_cast<size_t>(m.triangles[static_cast<size_t>(t)][static_cast<size_t>(k)])];
      const Vec3& b = r->vertices[static_cast<size_t>(r->triangles[static_cast<size_t>(t)][static_cast<size_t>(k)])];
      EXPECT_LT((a - b).norm(), 1e-7);
    }
  }
  EXPECT_FALSE(writeMesh(d.file("m.ply"), m).ok());
  EXPECT_ERROR(writeMesh(d.file("nodir/m.off"), m), d.file("nodir/m.off"), "cannot write");
  EXPECT_FALSE(std::filesystem::exists(d.file("nodir")));
}

TEST(ReadMesh, WeldingKeepsDeliberatePinches) {
  // Two tetrahedra touching at one point, with the touching vertex duplicated in the file:
  // welding would make a non-manifold vertex, so the file's indexing is kept.
  TempDir d;
  const std::string off =
      "OFF\n8 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
      "0 0 0\n-1 0 0\n0 -1 0\n0 0 -1\n"
      "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"
      "3 4 5 6\n3 4 7 5\n3 4 6 7\n3 5 7 6\n";
  const Result<TriangleMesh> m = readMesh(d.write("pinch.off", off));
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->numVertices(), 8);
  // Duplicated vertices of a single cube are welded.
  std::string split = "OFF\n36 12 0\n";
  const TriangleMesh c = test::cubeMesh();
  for (const auto& t : c.triangles) {
    for (int v : t) {
      std::ostringstream s;
      s << c.vertices[static_cast<size_t>(v)].transpose() << "\n";
      split += s.str();
    }
  }
  for (int t = 0; t < 12; ++t) split += "3 " + std::to_string(3 * t) + " " + std::to_string(3 * t + 1) + " " + std::to_string(3 * t + 2) + "\n";
  expectCube(readMesh(d.write("split.off", split)));
  ReadMeshOptions keep;
  keep.weldCoincident = false;
  const Result<TriangleMesh> k = readMesh(d.file("split.off"), keep);
  ASSERT_TRUE(k.ok());
  EXPECT_EQ(k->numVertices(), 36);
}

// ---- the CGAL demo meshes against the reference table ----

TEST(ReadMesh, CgalMeshesMatchReferenceTable) {
  if (!test::haveCgalData()) GTEST_SKIP() << "data/meshes missing (run examples/scripts/setup.sh)";
  // shared/ stands beside the checkout (developers and CI).
  std::ifstream tsv(std::string(SSV_SOURCE_DIR) + "/../shared/data/cgal-meshes.tsv");
  if (!tsv) GTEST_SKIP() << "cgal-meshes.tsv missing";
  std::string line;
  std::getline(tsv, line);
  int checked = 0;
  while (std::getline(tsv, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, '\t');) c.push_back(f);
    ASSERT_GE(c.size(), 18u);
    const std::string path = std::string(SSV_SOURCE_DIR) + "/data/meshes/" + c[0];
    if (!std::filesystem::exists(path)) continue;
    ReadMeshOptions raw;
    raw.weldCoincident = false;  // the table counts the files' own vertices
    const Result<TriangleMesh> m = readMesh(path, raw);
    if (c[3] == "0") {
      EXPECT_FALSE(m.ok()) << c[0];
      continue;
    }
    ASSERT_TRUE(m.ok()) << m.error();
    EXPECT_EQ(m->numVertices(), std::stoi(c[1])) << c[0];
    EXPECT_EQ(m->numTriangles(), std::stoi(c[3])) << c[0];
    const MeshReport r = analyzeMesh(*m);
    EXPECT_EQ(r.boundaryEdges, std::stoi(c[8])) << c[0];
    EXPECT_EQ(r.nonManifoldEdges, std::stoi(c[9])) << c[0];
    EXPECT_EQ(r.nonManifoldVertices, std::stoi(c[10])) << c[0];
    EXPECT_EQ(r.zeroAreaTriangles, std::stoi(c[6])) << c[0];
    EXPECT_EQ(r.duplicateTriangles, std::stoi(c[7])) << c[0];
    EXPECT_EQ(r.closed(), c[11] == "Y") << c[0];
    if (c[17] != "-") {
      EXPECT_EQ(r.genus, std::stoi(c[17])) << c[0];
    }
    EXPECT_NEAR(r.bboxDiagonal, std::stod(c[19]), 1e-5 * std::stod(c[19]) + 1e-9) << c[0];
    EXPECT_NEAR(r.area, std::stod(c[21]), 1e-5 * std::stod(c[21]) + 1e-9) << c[0];
    if (r.closed() && r.oriented()) {  // otherwise the "volume" depends on the origin
      EXPECT_NEAR(r.volume, std::stod(c[20]), 1e-5 * std::abs(std::stod(c[20])) + 1e-9) << c[0];
    }
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(ReadMesh, CgalHandfulByName) {
  if (!test::haveCgalData()) GTEST_SKIP() << "data/meshes missing (run examples/scripts/setup.sh)";
  const std::string dir = std::string(SSV_SOURCE_DIR) + "/data/meshes/";
  struct Expect { const char* file; int v, t; };
  for (const Expect& e : {Expect{"armadillo.off", 26002, 52000}, Expect{"bunny00.off", 37706, 75408},
                          Expect{"elephant.off", 2775, 5558}, Expect{"bones.off", 2154, 4204},
                          Expect{"sphere.stl", 162, 320}, Expect{"sphere.ply", 162, 320},
                          Expect{"colored_tetra.ply", 4, 4}}) {
    const Result<TriangleMesh> m = readMesh(dir + e.file);
    ASSERT_TRUE(m.ok()) << m.error();
    EXPECT_EQ(m->numVertices(), e.v) << e.file;
    EXPECT_EQ(m->numTriangles(), e.t) << e.file;
  }
  EXPECT_ERROR(readMesh(dir + "b9.ply"), dir + "b9.ply", "no faces");
}

// ---- seeded mutation fuzzing: never crash, always a one-line error naming the file ----

TEST(ReadMesh, MutatedInputsNeverCrash) {
  const TriangleMesh c = test::cubeMesh();
  GltfFixture fx;
  fx.j["nodes"] = {{{"mesh", 0}}, {{"mesh", 1}}};
  fx.j["scenes"] = {{{"nodes", {0, 1}}}};
  struct Seed { MeshFormat format; std::string bytes; };
  std::vector<Seed> seeds = {{MeshFormat::kOff, kCubeQuadsOff},
                             {MeshFormat::kStl, binaryStl(c, "x")},
                             {MeshFormat::kPly, binaryPly(c, false)},
                             {MeshFormat::kPly, binaryPly(c, true)},
                             {MeshFormat::kGltf, fx.glb()},
                             {MeshFormat::kGltf, fx.gltfText()},
                             {MeshFormat::kObj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"}};
  test::SplitMix64 rng(12345);
  int ok = 0, failed = 0;
  for (const Seed& s : seeds) {
    for (int it = 0; it < 300; ++it) {
      std::string b = s.bytes;
      const int mode = rng.below(3);
      if (mode == 0) {
        b.resize(static_cast<size_t>(rng.below(static_cast<int>(b.size()) + 1)));
      } else {
        const int flips = 1 + rng.below(8);
        for (int f = 0; f < flips && !b.empty(); ++f) {
          const size_t pos = static_cast<size_t>(rng.below(static_cast<int>(b.size())));
          b[pos] = mode == 1 ? static_cast<char>(rng.next() & 0xFF) : "0123456789 -.\nenaf#"[rng.below(19)];
        }
      }
      const Result<TriangleMesh> r = readMeshFromMemory(b, s.format, "fuzz.in");
      if (r.ok()) {
        ++ok;
        for (const auto& t : r->triangles) {
          for (int v : t) ASSERT_TRUE(v >= 0 && v < r->numVertices());
        }
        for (const Vec3& p : r->vertices) ASSERT_TRUE(p.allFinite());
      } else {
        ++failed;
        ASSERT_EQ(r.error().rfind("fuzz.in: ", 0), 0u) << r.error();
        ASSERT_EQ(r.error().find('\n'), std::string::npos) << r.error();
      }
    }
  }
  EXPECT_GT(ok, 0);
  EXPECT_GT(failed, 0);
}

}  // namespace
}  // namespace ssv::io
