#pragma once
/// \file
/// Triangle meshes of SSV surfaces: the one mesher behind the primitives' capsules and rounded
/// slabs, the glTF writer's convex-hull fallback of a rectangle SSV and the viewer's drawing.
///
/// Every layout puts every vertex on the SSV surface (the mesh is inscribed) and winds triangles
/// counter-clockwise seen from outside. The layouts differ in what their users need:
///  - kWatertight: a closed 2-manifold without duplicate vertices (mass properties, scenes'
///    render meshes, hull decomposition): the layout of makeCapsule and makeRoundedSlab;
///  - kConvexHull: a coarse closed mesh of a rectangle SSV whose convex hull is the collider
///    fallback of glTF files (four quarter-sphere grids joined by strips and two flat
///    rectangles); points and lines get the kWatertight capsule;
///  - kShaded: for drawing, with the analytic outward unit normal per vertex; seam vertices are
///    duplicated (so it is not a manifold), the flat faces are exact.
/// Each layout's vertex and triangle order is fixed: files and hashes are built from them.

#include <vector>

#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv {

/// Which triangulation meshSSVSurface builds (see the file comment).
enum class SSVMeshLayout { kWatertight, kConvexHull, kShaded };

/// How finely meshSSVSurface divides the surface.
struct SSVMeshDetail {
  SSVMeshLayout layout = SSVMeshLayout::kWatertight;
  /// Steps around a full circle of the rounded parts: kWatertight ≥ 4 for rectangles (each
  /// quarter arc gets max(1, segments/4)) and ≥ 3 for points and lines; kConvexHull ≥ 4
  /// (segments/4 per quarter); kShaded uses max(8, segments) (max(2, ·/4) per quarter).
  int segments = 24;
  /// Latitude bands per hemisphere (≥ 1): kWatertight points and lines, kConvexHull
  /// rectangles (2·rings from pole to pole, ≥ 1). Rectangles in kWatertight and every kShaded
  /// mesh derive their latitudes from `segments`.
  int rings = 6;
};

/// A mesh of an SSV surface; `normals` (one per vertex, unit, outward) only for kShaded.
struct SSVSurfaceMesh {
  TriangleMesh mesh;
  std::vector<Vec3> normals;
};

/// The surface of `ssv` in its own (world) frame, triangulated as `detail` says.
/// A rectangle's frame: d0 = edge0/|edge0| (X when edge0 vanishes), the normal
/// n = d0 × edge1-direction (an orthogonal of d0 when edge1 vanishes), d1 = n × d0; the mesh is
/// that of the rectangle |edge0| × |edge1| centred at the origin of the XY plane, placed by
/// p ↦ center + R·p with R = [d0 d1 n] (skipped when that map is the identity, so
/// makeRoundedSlab's mesh is meshSSVSurface of its RectSSV bit for bit).
SSVSurfaceMesh meshSSVSurface(const SSV& ssv, const SSVMeshDetail& detail);

}  // namespace ssv
