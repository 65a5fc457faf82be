#pragma once
/// \file
/// Procedural closed meshes for tests, scenes and benchmarks (outward, CCW, watertight).

#include "ssv/geometry/triangle_mesh.h"

namespace ssv {

/// Icosphere: icosahedron subdivided `subdivisions` times, projected on the sphere.
TriangleMesh makeIcosphere(const Vec3& center, double radius, int subdivisions);
/// Capsule around segment [a,b] with `segments` around and `rings` per hemisphere.
TriangleMesh makeCapsule(const Vec3& a, const Vec3& b, double radius, int segments, int rings);
/// Torus in the XY plane about the Z axis (major radius R, minor radius r).
TriangleMesh makeTorus(double majorRadius, double minorRadius, int majorSegments, int minorSegments);
/// Axis-aligned box centred at `center`.
TriangleMesh makeBox(const Vec3& center, const Vec3& halfExtents);
/// Rounded slab = an RSS surface: rectangle (sx × sy, centred, in XY) swept by radius r.
TriangleMesh makeRoundedSlab(double sx, double sy, double radius, int segments);
/// Union-free concatenation of meshes (components stay separate).
TriangleMesh concatenate(const TriangleMesh& a, const TriangleMesh& b);

}  // namespace ssv
