#pragma once
// The files every `ssv approximate` path writes: OUT.ssv.json and, optionally, the .glb.

#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"
#include "ssv/io/gltf_export.h"
#include "ssv/io/ssv_json.h"

namespace ssv::cli {

/// Writes `file` to outPath (atomic) and, when gltfPath is not empty, the render mesh with the
/// SSVs as colliders to gltfPath (body named after meshPath's stem). Reports "writing …"
/// through progress; on failure prints the one-line error on stderr and returns false.
inline bool writeApproximationOutputs(const std::string& outPath, const io::ApproximationFile& file,
                                      const std::string& gltfPath, const std::string& meshPath,
                                      const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                                      const std::function<void(const std::string&)>& progress) {
  progress("writing " + outPath);
  if (Status s = io::writeApproximation(outPath, file); !s.ok()) {
    std::fprintf(stderr, "%s\n", s.error().c_str());
    return false;
  }
  if (gltfPath.empty()) return true;
  progress("writing " + gltfPath);
  io::GltfBody body;
  body.name = std::filesystem::path(meshPath).stem().string();
  body.mesh = &mesh;
  body.ssvs = ssvs;
  if (Status s = io::writeGltf(gltfPath, {body}); !s.ok()) {
    std::fprintf(stderr, "%s\n", s.error().c_str());
    return false;
  }
  return true;
}

}  // namespace ssv::cli
