#pragma once
/// \file
/// Procedural closed meshes for tests, scenes and benchmarks.
///
/// Every generator returns a watertight 2-manifold: each edge is shared by exactly two triangles
/// that use it in opposite directions, triangles are counter-clockwise seen from outside (outward
/// normals, positive volume), there are no duplicate vertices and no degenerate triangles. All
/// vertices lie exactly (up to rounding) on the analytic surface, so each mesh is inscribed in
/// its shape: its volume is slightly below the analytic one and converges as O(h²).
/// Invalid parameters (non-positive sizes, too few segments) are programming errors and hit
/// SSV_ASSERT.

#include <vector>

#include "ssv/geometry/triangle_mesh.h"

namespace ssv {

/// Icosphere: icosahedron subdivided `subdivisions` (≥ 0) times, projected on the sphere.
/// 20·4^n triangles, 10·4^n + 2 vertices (n = 4 → 5,120 triangles).
TriangleMesh makeIcosphere(const Vec3& center, double radius, int subdivisions);

/// Capsule around segment [a,b] (the surface of LineSSV{a, b, radius}): `segments` (≥ 3)
/// around the axis, `rings` (≥ 1) latitude bands per hemisphere; the cylindrical part is cut
/// into max(1, round(|b−a| / (radius·2π/segments))) bands so its quads are roughly square.
/// a == b gives a UV sphere.
TriangleMesh makeCapsule(const Vec3& a, const Vec3& b, double radius, int segments, int rings);

/// Torus in the XY plane about the Z axis (major radius R > minor radius r > 0), genus 1.
/// 2·majorSegments·minorSegments triangles, majorSegments·minorSegments vertices; e.g.
/// makeTorus(1.0, 0.25, 50, 20) has exactly 2,000 triangles (the standard test torus).
/// Exact volume 2π²Rr².
TriangleMesh makeTorus(double majorRadius, double minorRadius, int majorSegments,
                       int minorSegments);

/// Axis-aligned box centred at `center` (8 vertices, 12 triangles).
TriangleMesh makeBox(const Vec3& center, const Vec3& halfExtents);

/// Rounded slab = the surface of RectSSV{origin = (−sx/2, −sy/2, 0), edge0 = sx·X,
/// edge1 = sy·Y, radius}: a rectangle sx × sy (> 0) centred in the XY plane swept by a sphere of
/// radius r > 0. `segments` (≥ 4) is the number of segments a full circle of the rounded edges
/// would get (each quarter arc gets max(1, segments/4)); the flat faces and the straight edges
/// are divided so that their quads are roughly square.
TriangleMesh makeRoundedSlab(double sx, double sy, double radius, int segments);

/// Surface of revolution about the Z axis of the profile curve `profile`, given as (ρ, z)
/// points (ρ = distance from the axis), with `segments` (≥ 3) copies around the axis.
/// Two kinds of profile:
///  - open: the first and last points have ρ == 0 exactly (the poles; e.g. a sphere from south
///    to north pole), every other point ρ > 0 → a genus-0 surface;
///  - closed loop: every point has ρ > 0, the last point connects back to the first (do not
///    repeat it) → a genus-1 surface (e.g. a torus).
/// The solid must lie on the LEFT of the profile (counter-clockwise in the (ρ, z) half-plane
/// with ρ to the right and z up: an open profile runs from the bottom pole to the top pole).
/// Points must be distinct. Vertex j of ring i is (ρᵢ cos φⱼ, ρᵢ sin φⱼ, zᵢ), φⱼ = 2πj/segments.
TriangleMesh makeSurfaceOfRevolution(const std::vector<Vec2>& profile, int segments);

/// Dumbbell along Z: two spheres of radius `sphereRadius` joined by a cylindrical rod of radius
/// `rodRadius` (0 < rodRadius < sphereRadius), one closed surface of revolution (no internal
/// faces; the rod meets each sphere in a circle). `rodLength` (> 0) is the length of the exposed
/// rod between the two junction circles, so the sphere centres are at
/// z = ±(rodLength/2 + sqrt(sphereRadius² − rodRadius²)) and the mesh spans
/// |z| ≤ rodLength/2 + sqrt(sphereRadius² − rodRadius²) + sphereRadius. `segments` (≥ 3) around;
/// the profile is sampled at about the same spacing (sphere arcs with angular step
/// 2π/segments, the rod with step rodRadius·2π/segments).
TriangleMesh makeDumbbell(double sphereRadius, double rodRadius, double rodLength, int segments);

/// Closed cylinder with flat caps around segment [a,b] (a ≠ b), `segments` (≥ 3) around; side
/// and caps are divided so that their quads are roughly square.
TriangleMesh makeCylinder(const Vec3& a, const Vec3& b, double radius, int segments);

/// Union-free concatenation of meshes (components stay separate; b's indices are offset).
TriangleMesh concatenate(const TriangleMesh& a, const TriangleMesh& b);

/// The mesh with every vertex mapped by `xf` (orientation is preserved: xf.R is a rotation).
TriangleMesh transformed(const TriangleMesh& mesh, const Transform& xf);

}  // namespace ssv
