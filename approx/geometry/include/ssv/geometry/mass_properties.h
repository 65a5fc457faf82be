#pragma once
/// \file
/// Mass properties at unit density (multiply by density for mass / inertia).
/// Inertia convention: I = ∫ (|r|² 1 − r rᵀ) dV about the centroid, so the off-diagonal
/// entries are the negated products of inertia; expressed in the input frame's axes.

#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv {

struct MassProperties {
  double volume = 0.0;           ///< m³ (= mass at density 1)
  Vec3 centroid = Vec3::Zero();  ///< centre of mass, in the input frame
  Mat3 inertia = Mat3::Zero();   ///< inertia tensor about the centroid, unit density (m⁵)
};

/// Mass properties of a closed, outward-oriented triangle mesh by the divergence theorem
/// (Mirtich 1996, in the form of Eberly "Polyhedral Mass Properties (Revisited)" 2002).
/// Integrates about the vertex-bbox centre for accuracy far from the origin. All integrals are
/// signed: an inward-facing mesh gives negative volume and negated inertia (same centroid). An
/// open mesh gives meaningless numbers (validate first). Volume 0 (e.g. empty mesh) gives
/// centroid = bbox centre and zero inertia.
MassProperties meshMassProperties(const TriangleMesh& mesh);

/// Principal frame of a symmetric inertia tensor: I = axes · diag(moments) · axesᵀ with `axes`
/// a proper rotation (its columns are the principal axes in the input frame).
struct PrincipalInertia {
  Vec3 moments = Vec3::Zero();
  Mat3 axes = Mat3::Identity();
};

/// When I is already diagonal (|off-diagonals| ≤ 1e-12 · trace) the axes are the identity and
/// the moments its diagonal; otherwise the eigenvectors (Eigen's SelfAdjointEigenSolver,
/// ascending eigenvalues, last column flipped to make a rotation).
PrincipalInertia principalInertia(const Mat3& I);

/// Exact volume of an SSV. With core edge lengths a, b (b = 0 for a segment, a = b = 0 for a
/// point) and radius r: 2r·a·b (slab) + πr²(a + b) (four half-cylinders on the edges)
/// + 4/3 πr³ (four corner wedges = one ball).
double ssvVolume(const SSV& s);

/// Exact mass properties of one SSV (unit density): volume, centroid (the core centre),
/// inertia about the centroid in closed form (decomposition into slab, half-cylinders and corner
/// wedges plus the parallel-axis theorem; see mass_properties.cpp). Degenerate cores (zero-length
/// edges) reduce continuously to capsule / sphere.
MassProperties ssvMassProperties(const SSV& s);

/// Exact axis-aligned bounding box of the swept volume (core AABB grown by the radius).
Aabb ssvBounds(const SSV& s);

}  // namespace ssv
