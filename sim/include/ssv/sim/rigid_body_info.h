#pragma once
/// \file
/// Mass, inertia and body frame of a rigid body from its closed render mesh, and the Bullet
/// construction info of an SSV body. The body frame is the mesh's centre of mass with the
/// principal axes of its inertia tensor, so Bullet's diagonal local inertia is exact (Bullet
/// would otherwise use the AABB box approximation of calculateLocalInertia).

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <memory>
#include <vector>

#include "ssv/geometry/result.h"
#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"
#include "ssv/sim/ssv_body_shape.h"

namespace ssv::sim {

/// Mass properties of a body in its body frame.
struct BodyMass {
  double mass = 0.0;                 ///< kg (density × mesh volume)
  Vec3 principalInertia = Vec3::Zero();  ///< kg·m², diagonal of the inertia tensor in the body frame
  /// Maps mesh coordinates into the body frame (centroid → origin, principal axes → x, y, z).
  Transform meshToBody;
  Transform bodyToMesh() const { return meshToBody.inverse(); }
};

/// Mass properties from the closed, outward-oriented `mesh` (ssv::meshMassProperties) at
/// `density` (kg/m³). When the inertia tensor is already diagonal (to 1e-12 relative) the mesh
/// axes are kept; otherwise the eigenvectors (ascending eigenvalues, right-handed). Fails with a
/// one-line message for an empty or inward/open mesh (volume ≤ 0) or density ≤ 0.
Result<BodyMass> computeBodyMass(const TriangleMesh& mesh, double density);

/// An SSV body ready for Bullet: its shape (SSVs in the body frame) and mass properties.
struct SSVBodyParts {
  std::unique_ptr<SSVBodyShape> shape;
  BodyMass mass;
  /// Construction info for btRigidBody (shape pointer, mass, local inertia; no motion state;
  /// the start transform is worldFromMesh * bodyToMesh, set by the caller).
  btRigidBody::btRigidBodyConstructionInfo constructionInfo() const {
    return btRigidBody::btRigidBodyConstructionInfo(mass.mass, nullptr, shape.get(),
                                                    btVector3(mass.principalInertia.x(),
                                                              mass.principalInertia.y(),
                                                              mass.principalInertia.z()));
  }
};

/// Builds an SSV body from its closed render `mesh` and its SSVs `ssvsInMesh` (mesh
/// coordinates) at `density` (kg/m³); `speculative` (m) is the contact margin of the shape.
/// Fails (one line) when the mesh is unusable (see computeBodyMass) or there are no SSVs.
Result<SSVBodyParts> makeSSVBody(const TriangleMesh& mesh, const std::vector<SSV>& ssvsInMesh,
                                 double density, double speculative = kSpeculativeDistance);

}  // namespace ssv::sim
