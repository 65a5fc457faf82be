#include "ssv/sim/rigid_body_info.h"

#include <string>

#include "ssv/geometry/mass_properties.h"

namespace ssv::sim {

Result<BodyMass> computeBodyMass(const TriangleMesh& mesh, double density) {
  if (!(density > 0.0)) return Result<BodyMass>::failure("density must be positive, got " + std::to_string(density));
  if (mesh.numTriangles() == 0) return Result<BodyMass>::failure("mesh has no triangles");
  const MassProperties mp = meshMassProperties(mesh);
  if (!(mp.volume > 0.0))
    return Result<BodyMass>::failure("mesh volume is " + std::to_string(mp.volume) +
                                     " (mesh is open or inward-facing)");
  BodyMass out;
  out.mass = density * mp.volume;
  const PrincipalInertia pi = principalInertia(density * mp.inertia);
  out.principalInertia = pi.moments;
  const Mat3& axes = pi.axes;
  // x_body = axesᵀ (x_mesh − centroid)
  out.meshToBody = Transform{axes.transpose(), -(axes.transpose() * mp.centroid)};
  return out;
}

Result<SSVBodyParts> makeSSVBody(const TriangleMesh& mesh, const std::vector<SSV>& ssvsInMesh,
                                 double density, double speculative) {
  if (ssvsInMesh.empty()) return Result<SSVBodyParts>::failure("body has no SSVs");
  Result<BodyMass> mass = computeBodyMass(mesh, density);
  if (!mass) return Result<SSVBodyParts>::failure(mass.error());
  std::vector<SSV> bodySsvs;
  bodySsvs.reserve(ssvsInMesh.size());
  for (const SSV& s : ssvsInMesh) bodySsvs.push_back(transformed(s, mass->meshToBody));
  SSVBodyParts parts;
  parts.mass = *mass;
  parts.shape = std::make_unique<SSVBodyShape>(std::move(bodySsvs), speculative);
  const double m = mass->mass;
  parts.shape->setInertiaPerUnitMass(mass->principalInertia / m);
  return parts;
}

}  // namespace ssv::sim
