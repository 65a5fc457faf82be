#pragma once
/// \file
/// glTF 2.0 binary export of a render mesh plus SSV colliders using KHR_implicit_shapes and
/// KHR_physics_rigid_bodies: PSS → sphere, LSS → capsule along its node's Y axis, RSS → the
/// vendor extension SSV_rect_swept_sphere with a convex-hull (mesh) fallback. glTF is Y-up in
/// metres: `upAxis` and `unitScale` say how to map the mesh's coordinates.

#include <string>
#include <vector>

#include "ssv/geometry/result.h"
#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::io {

struct GltfExportOptions {
  double unitScale = 1.0;  ///< metres per mesh unit
  bool zUp = false;        ///< input is Z-up (rotate to glTF's Y-up)
  double mass = 0.0;       ///< 0: no mass written (the engine computes it)
};

/// One body: its render mesh and its SSV colliders, both in the body's frame.
struct GltfBody {
  std::string name;
  const TriangleMesh* mesh = nullptr;
  std::vector<SSV> ssvs;
};

Status writeGltf(const std::string& path, const std::vector<GltfBody>& bodies,
                 const GltfExportOptions& options = {});

}  // namespace ssv::io
