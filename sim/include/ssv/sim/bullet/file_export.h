#pragma once
/// \file
/// `.bullet` export: a body's SSVs as one btCompoundShape of Bullet's own convex shapes
/// (makeBulletCompound: PointSSV → btSphereShape, LineSSV → btCapsuleShape along the segment,
/// RectSSV → btMultiSphereShape of the four corner spheres, whose convex hull is exactly the
/// RSS), serialized with btDefaultSerializer. Any Bullet application (double precision, or
/// single precision: the file loader converts) loads it with btBulletWorldImporter::loadFile and
/// finds the compound among getCollisionShapeByIndex(), named `name`. Shape only: no rigid body,
/// mass or pose. No Bullet type appears in this header (only ssv::sim sees Bullet).

#include <string>
#include <vector>

#include "ssv/geometry/result.h"
#include "ssv/geometry/ssv.h"

namespace ssv::sim {

/// The serialized bytes of the compound (Bullet's binary `.bullet` format, little-endian, header
/// "BULLETd"). Coordinates and radii are the SSVs' own (no scaling, body frame). NOTE: Bullet's
/// shape chunks store single-precision floats even in a double build, so positions and radii
/// come back rounded to float (relative error ≤ 6e-8).
/// Deterministic: Bullet's serializer replaces pointers by sequential ids. Errors (one line,
/// naming `name`): no SSVs, non-finite or negative radius / coordinates. Write the bytes with
/// io::writeFileAtomic (ssv::sim does not link ssv::io).
Result<std::string> bulletFileBytes(const std::vector<SSV>& ssvs, const std::string& name);

}  // namespace ssv::sim
