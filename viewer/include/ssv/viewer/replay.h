#pragma once
/// \file
/// Replay .glb loader (the contract of `ssv simulate --replay`, docs/formats.md): every root node
/// of the default scene is a body with its render mesh; the SSV proxies are (descendant) nodes
/// carrying KHR_physics_rigid_bodies colliders whose geometry is a KHR_implicit_shapes shape
/// (sphere → PSS, capsule → LSS along the node's Y axis, the vendor extension SSV_rect_swept_sphere
/// → RSS) or a convex-hull mesh fallback; an animation moves the body nodes with translation /
/// rotation channels (sampled at 60 Hz, linear interpolation). Any glTF with meshes loads:
/// nodes without channels stay at their rest pose. glTF is Y-up, metres.

#include <string>
#include <vector>

#include "ssv/geometry/result.h"
#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::viewer {

struct ReplayBody {
  std::string name;
  TriangleMesh mesh;                     ///< render mesh in the body frame
  std::vector<SSV> ssvs;                 ///< SSV proxies in the body frame
  std::vector<TriangleMesh> hullProxies; ///< convex-hull fallback colliders, body frame
  Transform rest;                        ///< pose when no channel drives the node
  std::vector<double> translationTimes;  ///< seconds, increasing
  std::vector<Vec3> translations;
  std::vector<double> rotationTimes;
  std::vector<Quat> rotations;
  double mass = 0.0;  ///< from KHR_physics_rigid_bodies motion.mass, 0 if absent
  /// Part of the static world (a replay's ground or wall): a KHR_physics_rigid_bodies collider
  /// and no motion in the node's subtree. Its KHR_implicit_shapes box collider is the node's
  /// render mesh itself (drawn, not a proxy).
  bool isStatic = false;
  bool animated() const { return !translationTimes.empty() || !rotationTimes.empty(); }
};

struct Replay {
  std::vector<ReplayBody> bodies;
  double duration = 0.0;     ///< last keyframe time, seconds
  double frameRate = 60.0;   ///< estimated from the first animated channel
  int frameCount() const;    ///< number of sampled frames (duration·rate + 1)
};

/// Loads a .glb/.gltf replay (or any glTF scene). Errors name the file and the problem.
Result<Replay> loadReplay(const std::string& path);

/// Pose of `body` at time `t` (clamped to the keyframes): linear translation, slerp rotation.
Transform bodyPose(const ReplayBody& body, double t);

/// World-space bounding box of all moving bodies (render meshes and proxies) at time t: the
/// static world is left out (a ground box would dwarf the bodies); all bodies when none moves.
Aabb replayBounds(const Replay& replay, double t);

}  // namespace ssv::viewer
