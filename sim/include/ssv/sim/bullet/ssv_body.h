#pragma once
/// \file
/// Bullet adapter: an SSV rigid body ready for a Bullet world — its SSVBodyShape (the SSVs in
/// the body frame of body_mass.h) and the btRigidBody construction info.

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <memory>
#include <vector>

#include "ssv/geometry/manifold.h"
#include "ssv/geometry/result.h"
#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"
#include "ssv/sim/body_mass.h"
#include "ssv/sim/bullet/ssv_body_shape.h"

namespace ssv::sim {

/// An SSV body ready for Bullet: its shape (SSVs in the body frame) and mass properties.
struct SSVBodyParts {
  std::unique_ptr<SSVBodyShape> shape;
  BodyMass mass;
  /// Construction info for btRigidBody (shape pointer, mass, local inertia; no motion state;
  /// the start transform is worldFromMesh * bodyToMesh, set by the caller).
  btRigidBody::btRigidBodyConstructionInfo constructionInfo() const {
    return btRigidBody::btRigidBodyConstructionInfo(
        mass.mass, nullptr, shape.get(),
        btVector3(mass.principalInertia.x(), mass.principalInertia.y(), mass.principalInertia.z()));
  }
};

/// Builds an SSV body from its closed render `mesh` and its SSVs `ssvsInMesh` (mesh
/// coordinates) at `density` (kg/m³); `speculative` (m) is the contact margin of the shape.
/// Fails (one line) when the mesh is unusable (see computeBodyMass) or there are no SSVs.
Result<SSVBodyParts> makeSSVBody(const TriangleMesh& mesh, const std::vector<SSV>& ssvsInMesh,
                                 double density, double speculative = kSpeculativeDistance);

}  // namespace ssv::sim
