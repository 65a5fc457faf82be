#include "collide_detail.h"
#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/collide.h"

namespace ssv {

using namespace detail;

/// Sphere–capsule. Centre on the segment (closer than kCoreTouch): normal = a deterministic
/// perpendicular of the segment (Eigen unitOrthogonal), +Z for a degenerate segment.
Manifold collidePointLine(const PointSSV& a, const LineSSV& b, const Transform& bInA,
                          double speculative) {
  Manifold m;
  const Vec3& cA = a.center;
  const Vec3 q0 = bInA.apply(b.a);
  const Vec3 dB = bInA.applyVector(b.b - b.a);
  double t = 0.0;
  const Vec3 cB = closestPointOnSegment(cA, q0, q0 + dB, &t);
  const Vec3 diff = cB - cA;
  const double d = diff.norm();
  if (d > kCoreTouch) {
    m.normal = diff / d;
  } else {
    m.normal = dB.squaredNorm() > 0.0 ? Vec3(dB.unitOrthogonal()) : Vec3::UnitZ();
  }
  if (d - a.radius - b.radius >= speculative) return m;
  const Candidate c = makeCandidate(cA, m.normal, a.radius, cB, surfaceDirSeg(-m.normal, dB, t),
                                    b.radius, m.normal, makeId(0, segFeature(t)));
  if (c.separation < speculative) addPoint(m, c);
  return m;
}

}  // namespace ssv
