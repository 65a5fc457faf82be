// Real assets: every model of Debian's assimp-testmodels (installed by examples/scripts/setup.sh)
// that the toolkit recognises by its extension either reads (triangles, finite coordinates, one
// part per triangle) or fails with one line naming the file whose reason is the expected one
// (kRefused: no triangles in a point cloud, a file the library itself cannot parse, ...).
// The hostile files of invalid/ fail in one line or read; none takes the test down.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "ssv/io/mesh_io.h"
#include "ssv/io/mesh_validate.h"

namespace ssv::io {
namespace {

namespace fs = std::filesystem;

const fs::path kModels = "/usr/share/assimp/models";

/// Every model file (outside invalid/), relative to kModels, sorted.
std::vector<std::string> modelFiles(bool invalid) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(kModels)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), kModels).string();
    if ((rel.rfind("invalid/", 0) == 0) != invalid) continue;
    if (meshFormatFromPath(rel)) out.push_back(rel);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expectOneLine(const std::string& path, const std::string& error) {
  EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

void expectValidMesh(const std::string& rel, const ImportedMesh& m) {
  ASSERT_GT(m.mesh.numTriangles(), 0) << rel;
  for (const Vec3& p : m.mesh.vertices) {
    ASSERT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z())) << rel;
  }
  for (const auto& t : m.mesh.triangles) {
    for (int c : t) ASSERT_TRUE(c >= 0 && c < m.mesh.numVertices()) << rel;
  }
  if (!m.source.partNames.empty()) {
    ASSERT_EQ(m.source.trianglePart.size(), m.mesh.triangles.size()) << rel;
  }
}

#include "assimp_testmodels_expected.inc"

TEST(AssimpTestModels, EveryModelReadsOrFailsForItsTrueReason) {
  ASSERT_TRUE(fs::is_directory(kModels)) << kModels << " missing: run examples/scripts/setup.sh";
  std::map<std::string, std::string> refused(std::begin(kRefused), std::end(kRefused));
  int read = 0;
  std::vector<std::string> open;
  for (const std::string& rel : modelFiles(false)) {
    const std::string path = (kModels / rel).string();
    const Result<ImportedMesh> r = readMeshWithSource(path);
    const auto expected = refused.find(rel);
    if (expected != refused.end()) {
      ASSERT_FALSE(r.ok()) << rel << " reads (" << r->mesh.numTriangles() << " triangles)";
      expectOneLine(path, r.error());
      EXPECT_NE(r.error().find(expected->second), std::string::npos) << r.error();
      continue;
    }
    ASSERT_TRUE(r.ok()) << r.error();
    expectValidMesh(rel, *r);
    ++read;
    PrepareMeshOptions prep;
    prep.allowOpen = true;
    if (!prepareMesh(r->mesh, path, prep).ok()) open.push_back(rel);
  }
  EXPECT_EQ(read, kReadCount);
  // Refused by the validation for closedness and manifoldness today (not a reader outcome).
  std::cout << open.size() << " of " << read << " read models refused by prepareMesh:\n";
  for (const std::string& rel : open) std::cout << "  " << rel << "\n";
}

TEST(AssimpTestModels, RealModelsReadWithTheirTriangles) {
  for (const auto& [rel, triangles] : kRealModels) {
    const std::string path = (kModels / rel).string();
    const Result<ImportedMesh> r = readMeshWithSource(path);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r->mesh.numTriangles(), triangles) << rel;
    EXPECT_FALSE(r->source.format.empty());
  }
}

TEST(AssimpTestModels, HostileFilesFailInOneLine) {
  for (const std::string& rel : modelFiles(true)) {
    const std::string path = (kModels / rel).string();
    const Result<TriangleMesh> r = readMesh(path);
    if (r.ok()) {
      EXPECT_GT(r->numTriangles(), 0) << rel;
    } else {
      expectOneLine(path, r.error());
    }
  }
}

}  // namespace
}  // namespace ssv::io
