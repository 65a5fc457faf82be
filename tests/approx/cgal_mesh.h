// Test helper: a CGAL demo mesh of data/meshes/ (unpacked by set-up), read and prepared as the
// CLI prepares its input.
#pragma once

#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "ssv/geometry/triangle_mesh.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/mesh_validate.h"

namespace ssv::test {

/// The folder of the CGAL demo meshes.
inline std::string cgalMeshDir() { return std::string(SSV_SOURCE_DIR) + "/data/meshes/"; }

/// The prepared mesh of cgalMeshDir()/`file`; nullopt when the file is not there (set-up did not
/// unpack it). A file that reads but does not prepare fails the calling test and gives nullopt.
inline std::optional<TriangleMesh> preparedCgalMesh(const std::string& file) {
  const std::string path = cgalMeshDir() + file;
  Result<TriangleMesh> in = io::readMesh(path);
  if (!in.ok()) return std::nullopt;
  Result<io::PreparedMesh> prep = io::prepareMesh(*in, path, {});
  if (!prep.ok()) {
    ADD_FAILURE() << prep.error();
    return std::nullopt;
  }
  return std::move(prep->mesh);
}

}  // namespace ssv::test
