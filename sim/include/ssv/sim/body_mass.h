#pragma once
/// \file
/// Mass, inertia and body frame of a rigid body from its closed render mesh. The body frame is
/// the mesh's centre of mass with the principal axes of its inertia tensor, so a physics
/// engine's diagonal local inertia is exact (Bullet would otherwise use the AABB box
/// approximation of calculateLocalInertia).

#include "ssv/geometry/mass_properties.h"
#include "ssv/geometry/result.h"
#include "ssv/geometry/triangle_mesh.h"
#include "ssv/geometry/types.h"

namespace ssv::sim {

/// Mass properties of a body in its body frame.
struct BodyMass {
  double mass = 0.0;  ///< kg (density × mesh volume)
  Vec3 principalInertia =
      Vec3::Zero();  ///< kg·m², diagonal of the inertia tensor in the body frame
  /// Maps mesh coordinates into the body frame (centroid → origin, principal axes → x, y, z).
  Transform meshToBody;
  Transform bodyToMesh() const { return meshToBody.inverse(); }
};

/// Mass properties from the closed, outward-oriented `mesh` (ssv::meshMassProperties) at
/// `density` (kg/m³). When the inertia tensor is already diagonal (to 1e-12 relative) the mesh
/// axes are kept; otherwise the eigenvectors (ascending eigenvalues, right-handed). Fails with a
/// one-line message for an empty or inward/open mesh (volume ≤ 0) or density ≤ 0.
Result<BodyMass> computeBodyMass(const TriangleMesh& mesh, double density);

/// The same from given unit-density mass properties (mesh frame; e.g. of an open mesh's
/// winding-number solid): fails for volume ≤ 0, non-finite values or density ≤ 0.
Result<BodyMass> computeBodyMass(const MassProperties& unitDensity, double density);

}  // namespace ssv::sim
