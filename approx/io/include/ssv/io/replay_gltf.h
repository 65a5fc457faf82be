#pragma once
/// \file
/// Simulation replays as glTF 2.0 binaries: the bodies of io::writeGltf (one node per body with
/// its render mesh and its SSV colliders as child nodes, KHR_implicit_shapes) plus one
/// animation "simulation" with LINEAR translation and rotation channels per body node, one
/// keyframe per sample. Opens in Blender and three.js; passes the Khronos validator.

#include <string>
#include <vector>

#include "ssv/geometry/result.h"
#include "ssv/geometry/types.h"
#include "ssv/io/gltf_export.h"

namespace ssv::io {

struct ReplayOptions {
  bool zUp = true;  ///< the simulation is Z-up (rotated to glTF's Y-up like writeGltf's zUp)
  /// The static world (ground, walls): root nodes after the bodies, not animated.
  std::vector<GltfStaticBox> statics;
};

/// Writes the replay atomically. `bodies[b].mesh`/`ssvs` are in body-mesh coordinates (metres);
/// `times` (s, strictly increasing, ≥ 1 entry) and `poses[k][b]` = worldFromMesh of body b at
/// times[k]. Byte-identical output for identical inputs. Errors name `path` in one line
/// (size mismatch, non-finite pose, non-increasing times, unwritable path).
Status writeReplayGltf(const std::string& path, const std::vector<GltfBody>& bodies,
                       const std::vector<double>& times,
                       const std::vector<std::vector<Transform>>& poses,
                       const ReplayOptions& options = {});

}  // namespace ssv::io
