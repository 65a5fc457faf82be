#include "collide_detail.h"
#include "ssv/geometry/collide.h"

namespace ssv {

using namespace detail;

/// Sphere–sphere. Coincident centres (closer than kCoreTouch): normal +Z of A's frame.
Manifold collidePointPoint(const PointSSV& a, const PointSSV& b, const Transform& bInA,
                           double speculative) {
  Manifold m;
  const Vec3& cA = a.center;
  const Vec3 cB = bInA.apply(b.center);
  const Vec3 diff = cB - cA;
  const double d = diff.norm();
  m.normal = d > kCoreTouch ? Vec3(diff / d) : Vec3::UnitZ();
  if (d - a.radius - b.radius >= speculative) return m;
  const Candidate c =
      makeCandidate(cA, m.normal, a.radius, cB, -m.normal, b.radius, m.normal, makeId(0, 0));
  if (c.separation < speculative) addPoint(m, c);
  return m;
}

}  // namespace ssv
