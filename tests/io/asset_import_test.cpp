// Imported formats (approx/io/src/asset_import*.cpp): node transforms and parts on a COLLADA
// file written here, the folder-confined file access of the library, the child process that
// contains a crashing importer, and the parent's parser of the child's bytes.
#include "ssv/io/asset_import.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "asset_import_detail.h"
#include "io_test_util.h"
#include "ssv/io/mesh_io.h"

namespace ssv::io {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

/// A tetrahedron instanced by two nodes ("left" at x+10, "right" at y+20), in centimetres (the
/// library's COLLADA importer converts to metres).
std::string twoNodeCollada(const std::string& rightName = "right") {
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="centimeter" meter="0.01"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries><geometry id="tet" name="tet"><mesh>
    <source id="p"><float_array id="pa" count="12">0 0 0 1 0 0 0 1 0 0 0 1</float_array>
      <technique_common><accessor source="#pa" count="4" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="4"><input semantic="VERTEX" source="#v" offset="0"/>
      <p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s">
    <node id="left" name="left"><translate>10 0 0</translate><instance_geometry url="#tet"/></node>
    <node id=")" +
         rightName + R"(" name=")" + rightName +
         R"("><translate>0 20 0</translate><instance_geometry url="#tet"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
}

TEST(ImportAsset, ColladaNodesArePartsWithTheirTransforms) {
  TempDir d;
  const std::string path = d.write("two.dae", twoNodeCollada());
  ASSERT_TRUE(isImportedFormat(path));
  ASSERT_EQ(meshFormatFromPath(path), MeshFormat::kImported);
  for (const bool isolate : {true, false}) {
    ImportOptions o;
    o.isolate = isolate;
    const Result<ImportedMesh> r = importAsset(path, o);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r->mesh.numTriangles(), 8);
    ASSERT_EQ(r->source.partNames.size(), 2u);
    EXPECT_EQ(r->source.partNames[0], "left");
    EXPECT_EQ(r->source.partNames[1], "right");
    ASSERT_EQ(r->source.trianglePart.size(), 8u);
    Aabb left, right;
    for (int t = 0; t < 8; ++t) {
      for (int c : r->mesh.triangles[static_cast<size_t>(t)]) {
        (r->source.trianglePart[static_cast<size_t>(t)] == 0 ? left : right)
            .extend(r->mesh.vertices[static_cast<size_t>(c)]);
      }
    }
    EXPECT_NEAR(left.min.x(), 0.10, 1e-6);
    EXPECT_NEAR(left.max.x(), 0.11, 1e-6);
    EXPECT_NEAR(right.min.y(), 0.20, 1e-6);
    EXPECT_NEAR(right.max.y(), 0.21, 1e-6);
    EXPECT_GE(r->source.nodes, 3);  // the root and the two
    EXPECT_EQ(r->source.meshes, 1);
    EXPECT_NE(r->source.format.find("Collada"), std::string::npos) << r->source.format;
    EXPECT_EQ(r->source.upAxis, "+Y");
    EXPECT_EQ(r->source.unitMeters, 1.0);
  }
  // readMesh welds the two instances' vertices within each and keeps the triangles.
  const Result<TriangleMesh> m = readMesh(path);
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->numTriangles(), 8);
  EXPECT_EQ(m->numVertices(), 8);
}

TEST(ImportAsset, OnlyRegularFilesInsideTheAssetFolder) {
  TempDir d;
  const fs::path folder = fs::canonical(d.path());
  fs::create_directories(folder / "sub");
  d.write("a.bin", "x");
  d.write("sub/b.bin", "y");
  std::error_code ec;
  fs::create_symlink("/etc/hostname", folder / "host", ec);
  fs::create_symlink("/dev/zero", folder / "zero", ec);
  fs::create_directory_symlink("/etc", folder / "etc", ec);
  EXPECT_EQ(detail::resolveImportedFile(folder, "a.bin"), folder / "a.bin");
  EXPECT_EQ(detail::resolveImportedFile(folder, "sub/../sub/b.bin"), folder / "sub" / "b.bin");
  EXPECT_EQ(detail::resolveImportedFile(folder, (folder / "a.bin").string()), folder / "a.bin");
  for (const std::string& bad :
       std::vector<std::string>{"../a.bin", "/etc/hostname", "host", "zero", "etc/hostname", "sub",
                                "missing.bin", "", (folder / ".." / "x").string()}) {
    EXPECT_FALSE(detail::resolveImportedFile(folder, bad).has_value()) << bad;
  }
}

TEST(ImportAsset, ACrashingImporterFailsThatFileOnly) {
  TempDir d;
  const std::string bad = d.write("crash.dae", twoNodeCollada());
  const std::string good = d.write("good.dae", twoNodeCollada());
  ::setenv("SSV_TEST_IMPORT_CRASH", "crash.dae", 1);
  const Result<TriangleMesh> crashed = readMesh(bad);
  const Result<TriangleMesh> fine = readMesh(good);
  ::unsetenv("SSV_TEST_IMPORT_CRASH");
  ASSERT_FALSE(crashed.ok());
  EXPECT_EQ(crashed.error(), bad + ": the importer crashed on this file (signal 6, SIGABRT)");
  ASSERT_TRUE(fine.ok()) << fine.error();
  EXPECT_EQ(fine->numTriangles(), 8);
}

// A 3MF file found by fuzz_assimp on which the library (5.2.5) aborts in its zip reader: the
// child dies, the caller gets one line and goes on.
TEST(ImportAsset, ARealLibraryCrashIsContained) {
  const std::string path = std::string(SSV_SOURCE_DIR) + "/tests/io/data/assimp_3mf_abort.3mf";
  const Result<TriangleMesh> r = readMesh(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().rfind(path + ": ", 0), 0u) << r.error();
  EXPECT_EQ(r.error().find('\n'), std::string::npos) << r.error();
  std::cout << r.error() << "\n";  // "the importer crashed on this file (signal 6, SIGABRT)"
}

TEST(ImportAsset, ErrorsAreOneLineAndTrue) {
  TempDir d;
  const std::string empty = d.write("empty.fbx", "");
  const std::string junk = d.write("junk.3ds", std::string(100, '\x07'));
  for (const std::string& p : {empty, junk, d.file("missing.dae")}) {
    const Result<TriangleMesh> r = readMesh(p);
    ASSERT_FALSE(r.ok()) << p;
    EXPECT_EQ(r.error().rfind(p + ": ", 0), 0u) << r.error();
    EXPECT_EQ(r.error().find('\n'), std::string::npos) << r.error();
  }
  EXPECT_EQ(readMesh(empty).error(), empty + ": file is empty");
  const std::string unknown = d.write("x.nosuchformat", "x");
  EXPECT_NE(readMesh(unknown).error().find("*.fbx"), std::string::npos)
      << readMesh(unknown).error();
}

TEST(ImportAsset, TheParentRefusesMalformedChildBytes) {
  TempDir d;
  const std::string path = d.write("two.dae", twoNodeCollada());
  ImportOptions o;
  o.isolate = false;
  const Result<ImportedMesh> r = importAsset(path, o);
  ASSERT_TRUE(r.ok()) << r.error();
  const std::string bytes = detail::encodeImported(r);
  const Result<ImportedMesh> back = detail::decodeImported(bytes, path);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->mesh.vertices, r->mesh.vertices);
  EXPECT_EQ(back->mesh.triangles, r->mesh.triangles);
  EXPECT_EQ(back->source.partNames, r->source.partNames);
  EXPECT_EQ(back->source.trianglePart, r->source.trianglePart);
  // Every truncation, and every single corrupted byte, is refused or decodes to a valid mesh.
  for (size_t n = 0; n < bytes.size(); ++n) {
    EXPECT_FALSE(detail::decodeImported(bytes.substr(0, n), path).ok()) << n;
    std::string c = bytes;
    c[n] = static_cast<char>(c[n] ^ 0xA5);
    const Result<ImportedMesh> x = detail::decodeImported(c, path);
    if (!x.ok()) continue;
    for (const auto& t : x->mesh.triangles) {
      for (int v : t) ASSERT_TRUE(v >= 0 && v < x->mesh.numVertices());
    }
  }
  const Result<ImportedMesh> failed = detail::decodeImported(
      detail::encodeImported(Result<ImportedMesh>::failure("x.dae: no triangles")), path);
  EXPECT_EQ(failed.error(), "x.dae: no triangles");
}

}  // namespace
}  // namespace ssv::io
