#pragma once
// Shared helper of the ssv::sim tests that compare with Bullet's GJK/EPA.

#include <BulletCollision/CollisionShapes/btMultiSphereShape.h>

#include <memory>
#include <vector>

#include "ssv/geometry/ssv.h"
#include "ssv/sim/bullet/convert.h"

namespace ssv::sim::test {

/// The SSV as a btMultiSphereShape: spheres of the SSV radius at the core's corners (their
/// convex hull is exactly the PSS/LSS/RSS), with collision margin `margin` (m; negative keeps
/// Bullet's default). The margin only splits the support function, not the shape.
inline std::unique_ptr<btMultiSphereShape> multiSphereOf(const SSV& s, double margin) {
  std::vector<btVector3> pos;
  if (const auto* p = std::get_if<PointSSV>(&s)) pos = {toBt(p->center)};
  if (const auto* l = std::get_if<LineSSV>(&s)) pos = {toBt(l->a), toBt(l->b)};
  if (const auto* r = std::get_if<RectSSV>(&s))
    for (const Vec3& c : r->corners()) pos.push_back(toBt(c));
  std::vector<btScalar> rad(pos.size(), radiusOf(s));
  auto shape = std::make_unique<btMultiSphereShape>(pos.data(), rad.data(), static_cast<int>(pos.size()));
  if (margin >= 0.0) shape->setMargin(margin);
  return shape;
}

}  // namespace ssv::sim::test
