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

/// A static collider that is also drawn (a replay's ground or wall): a box of half extents
/// `halfExtents` at `pose` (the input frame, before the Y-up mapping). Written as a root node
/// with the box as render mesh and a KHR_implicit_shapes box collider, without motion.
struct GltfStaticBox {
  std::string name;
  Vec3 halfExtents = Vec3::Ones();
  Transform pose;
};

struct GltfExportOptions {
  double unitScale = 1.0;  ///< metres per mesh unit
  bool zUp = false;        ///< input is Z-up (rotate to glTF's Y-up)
  double mass = 0.0;       ///< 0: no mass written (the engine computes it)
  std::vector<GltfStaticBox> statics;  ///< root nodes after the bodies'
};

/// One body: its render mesh and its SSV colliders, both in the body's frame.
struct GltfBody {
  std::string name;
  const TriangleMesh* mesh = nullptr;
  std::vector<SSV> ssvs;
  /// kg/m³; > 0: the motion gets mass, centerOfMass, inertiaDiagonal and inertiaOrientation of
  /// the mesh's solid (approx::solidMassProperties: the closed surface, or the winding-number
  /// solid of an open mesh; principalInertia: the same as ssv simulate's bodies), in the node's
  /// (glTF, scaled) frame.
  double density = 0.0;
};

/// Writes `bodies` as a .glb (atomically): per body a node with the render mesh (POSITION,
/// NORMAL, indices) and KHR_physics_rigid_bodies "motion" (GltfBody::density, or
/// GltfExportOptions::mass), and one child collider node per SSV
/// (see gltf_export.cpp for the exact layout and the SSV_rect_swept_sphere vendor extension).
/// Errors name `path` (non-finite data, bad options, unwritable path).
Status writeGltf(const std::string& path, const std::vector<GltfBody>& bodies,
                 const GltfExportOptions& options = {});

}  // namespace ssv::io
