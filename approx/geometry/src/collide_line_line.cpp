#include "collide_detail.h"
#include "segment_closest.h"
#include "ssv/geometry/collide.h"
#include "ssv/geometry/distance.h"

namespace ssv {

using namespace detail;

/// Capsule–capsule.
/// - Closest points by closestSegmentSegment; normal = their direction.
/// - Cores intersecting (closer than kCoreTouch): penetrationManifold (collide_detail.h): the
///   least-translation axis, here dA × dB (the core depth is 0) oriented from A's centre to
///   B's centre; for parallel (collinear) cores the component of the centre difference
///   perpendicular to A, else a deterministic perpendicular of A.
/// - Near-parallel (|sin angle| < kParallelSin) with the normal perpendicular to A within the
///   same tolerance and an overlap longer than kLinearSlop: two points at the ends of the
///   overlap of B's projection onto A (segmentOverlap, Box2D v3 b2CollideCapsules style).
Manifold collideLineLine(const LineSSV& a, const LineSSV& b, const Transform& bInA,
                         double speculative) {
  const Vec3& p0 = a.a;
  const Vec3 dA = a.b - a.a;
  const Vec3 q0 = bInA.apply(b.a);
  const Vec3 dB = bInA.applyVector(b.b - b.a);
  const double ra = a.radius, rb = b.radius;
  double s = 0.0, t = 0.0;
  const double d2 = segmentClosestPair(p0, a.b, q0, q0 + dB, &s, &t);
  const Vec3 cA = p0 + s * dA;
  const Vec3 cB = q0 + t * dB;
  // Normal and distance from the manifold's own points (see collideRectRect).
  const Vec3 diff = cB - cA;
  const double d = diff.norm();
  if (d2 <= kCoreTouch * kCoreTouch || d <= kCoreTouch)
    return penetrationManifold(coreBox(p0, dA), ra, coreBox(q0, dB), rb, speculative);
  Manifold m;
  m.normal = diff * (1.0 / d);
  const Vec3& n = m.normal;
  if (d - ra - rb >= speculative) return m;
  // The closest pair of disjoint cores: n lies in both normal cones (optimality; the closest
  // points are accurate to rounding, see closestSegmentSegment), so the surface directions
  // are n and −n themselves.
  const Candidate c = makeCandidate(cA, n, ra, cB, -n, rb, n, makeId(segFeature(s), segFeature(t)));

  // Near-parallel (|dA × dB|² ≤ sin²·|dA|²|dB|²) with n within the same angle of ⟂ A.
  const double aa = dA.squaredNorm(), bb = dB.squaredNorm();
  const double nA = n.dot(dA);
  constexpr double k2 = kParallelSin * kParallelSin;
  double ss[2], ts[2];
  if (nA * nA <= k2 * aa && aa > 0.0 && bb > 0.0 &&
      dA.cross(dB).squaredNorm() <= k2 * aa * bb && segmentOverlap(p0, dA, q0, dB, ss, ts)) {
    Candidate cl[3];
    for (int i = 0; i < 2; ++i) {
      const Vec3 xA = p0 + ss[i] * dA, xB = q0 + ts[i] * dB;
      cl[i] = makeCandidate(xA, surfaceDirSeg(n, dA, ss[i]), ra, xB, surfaceDirSeg(-n, dB, ts[i]),
                           rb, n, makeId(segFeature(ss[i]), segFeature(ts[i])));
    }
    if (addReducedWithClosest(m, cl, 2, c, speculative) > 0) return m;
  }
  if (c.separation < speculative) addPoint(m, c);
  return m;
}

}  // namespace ssv
