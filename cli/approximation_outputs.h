#pragma once
// The files every `ssv approximate` path writes: OUT.ssv.json and, optionally, the .glb and the
// MuJoCo model (.xml + .stl).

#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"
#include "ssv/io/gltf_export.h"
#include "ssv/io/mjcf_export.h"
#include "ssv/io/ssv_json.h"

namespace ssv::cli {

/// The optional outputs of one approximation.
struct ExtraOutputs {
  std::string gltfPath;    ///< --gltf: render mesh + colliders + mass properties ("" = none)
  std::string mjcfPath;    ///< --mjcf: MuJoCo model ("" = none)
  double density = 1000;   ///< --density (kg/m³): mass and inertia of the closed mesh
};

/// Writes `file` to outPath (atomic) and the extra outputs (body named after meshPath's stem).
/// Reports "writing …" through progress; on failure prints the one-line error on stderr and
/// returns false.
inline bool writeApproximationOutputs(const std::string& outPath, const io::ApproximationFile& file,
                                      const ExtraOutputs& extra, const std::string& meshPath,
                                      const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                                      const std::function<void(const std::string&)>& progress) {
  progress("writing " + outPath);
  if (Status s = io::writeApproximation(outPath, file); !s.ok()) {
    std::fprintf(stderr, "%s\n", s.error().c_str());
    return false;
  }
  const std::string name = std::filesystem::path(meshPath).stem().string();
  if (!extra.gltfPath.empty()) {
    progress("writing " + extra.gltfPath);
    io::GltfBody body;
    body.name = name;
    body.mesh = &mesh;
    body.ssvs = ssvs;
    body.density = extra.density;
    if (Status s = io::writeGltf(extra.gltfPath, {body}); !s.ok()) {
      std::fprintf(stderr, "%s\n", s.error().c_str());
      return false;
    }
  }
  if (!extra.mjcfPath.empty()) {
    progress("writing " + extra.mjcfPath);
    io::MjcfModel model;
    model.name = name;
    model.bodies.push_back(io::MjcfBody{name, &mesh, ssvs, Transform{}, extra.density});
    Result<io::MjcfResult> r = io::writeMjcf(extra.mjcfPath, model);
    if (!r.ok()) {
      std::fprintf(stderr, "%s\n", r.error().c_str());
      return false;
    }
    for (const std::string& w : r->warnings) progress("warning: " + extra.mjcfPath + ": " + w);
  }
  return true;
}

}  // namespace ssv::cli
