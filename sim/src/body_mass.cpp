#include "ssv/sim/body_mass.h"

#include <string>

#include "ssv/geometry/mass_properties.h"

namespace ssv::sim {

Result<BodyMass> computeBodyMass(const TriangleMesh& mesh, double density) {
  if (!(density > 0.0))
    return Result<BodyMass>::failure("density must be positive, got " + std::to_string(density));
  if (mesh.numTriangles() == 0) return Result<BodyMass>::failure("mesh has no triangles");
  return computeBodyMass(meshMassProperties(mesh), density);
}

Result<BodyMass> computeBodyMass(const MassProperties& mp, double density) {
  if (!(density > 0.0))
    return Result<BodyMass>::failure("density must be positive, got " + std::to_string(density));
  if (!(mp.volume > 0.0) || !mp.centroid.allFinite() || !mp.inertia.allFinite())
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

}  // namespace ssv::sim
