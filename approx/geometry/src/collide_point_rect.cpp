#include "collide_detail.h"
#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/collide.h"

namespace ssv {

using namespace detail;

/// Sphere–RSS. Centre on the rectangle (closer than kCoreTouch): normal = −(rectangle normal
/// e0×e1), i.e. the sphere is pushed out to the rectangle's +normal side.
Manifold collidePointRect(const PointSSV& a, const RectSSV& b, const Transform& bInA,
                          double speculative) {
  Manifold m;
  const Vec3& cA = a.center;
  const Vec3 o = bInA.apply(b.origin);
  const Vec3 e0 = bInA.applyVector(b.edge0);
  const Vec3 e1 = bInA.applyVector(b.edge1);
  double s = 0.0, t = 0.0;
  const Vec3 cB = closestPointOnRect(cA, o, e0, e1, &s, &t);
  const Vec3 diff = cB - cA;
  const double d = diff.norm();
  if (d > kCoreTouch) {
    m.normal = diff / d;
  } else {
    const Vec3 nr = e0.cross(e1);
    if (nr.squaredNorm() > 0.0) {
      m.normal = -nr.normalized();
    } else {
      const Vec3 e = e0.squaredNorm() > 0.0 ? e0 : e1;
      m.normal = e.squaredNorm() > 0.0 ? Vec3(e.unitOrthogonal()) : Vec3::UnitZ();
    }
  }
  if (d - a.radius - b.radius >= speculative) return m;
  const Candidate c =
      makeCandidate(cA, m.normal, a.radius, cB, surfaceDirRect(-m.normal, e0, e1, s, t),
                    b.radius, m.normal, makeId(0, rectFeature(s, t)));
  if (c.separation < speculative) addPoint(m, c);
  return m;
}

}  // namespace ssv
