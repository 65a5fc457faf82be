#pragma once
/// \file
/// Triangle tessellation of SSV surfaces for drawing (no OpenGL here, testable headless).

#include <vector>

#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::viewer {

/// A drawable triangle soup-free mesh with per-vertex unit normals.
struct ShadedMesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise seen from outside
};

/// The surface of `s` (sphere, capsule or rounded rectangle slab) with about `segments` steps
/// around a full circle (≥ 8): meshSSVSurface's kShaded layout (ssv/geometry/ssv_mesh.h).
/// Exact: every vertex lies on the SSV surface, normals are the analytic outward normals.
ShadedMesh tessellateSSV(const SSV& s, int segments = 24);

/// Area-weighted vertex normals of a triangle mesh (zero-area fans get +Y).
std::vector<Vec3> vertexNormals(const TriangleMesh& mesh);

}  // namespace ssv::viewer
