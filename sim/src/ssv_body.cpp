#include "ssv/sim/bullet/ssv_body.h"

#include <utility>

namespace ssv::sim {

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
