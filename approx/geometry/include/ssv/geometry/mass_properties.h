#pragma once
/// \file
/// Mass properties at unit density (multiply by density for mass / inertia).

#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv {

struct MassProperties {
  double volume = 0.0;                  ///< m³ (= mass at density 1)
  Vec3 centroid = Vec3::Zero();         ///< centre of mass, in the input frame
  Mat3 inertia = Mat3::Zero();          ///< inertia tensor about the centroid, unit density
};

/// Mass properties of a closed, outward-oriented triangle mesh by the divergence theorem
/// (Mirtich 1996 / Eberly "Polyhedral Mass Properties"). Negative volume means inward-facing.
MassProperties meshMassProperties(const TriangleMesh& mesh);

/// Exact volume of an SSV: sphere + cylinder (LSS) + slab, half-cylinders and quarter-spheres
/// (RSS: area*2r + perimeter*πr²/2... see implementation for the closed form).
double ssvVolume(const SSV& s);

/// Exact mass properties of one SSV (unit density): volume, centroid, inertia about centroid.
MassProperties ssvMassProperties(const SSV& s);

/// Axis-aligned bounding box of an SSV.
Aabb ssvBounds(const SSV& s);

}  // namespace ssv
