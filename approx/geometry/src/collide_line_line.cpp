#include "collide_detail.h"
#include "segment_closest.h"
#include "ssv/geometry/collide.h"
#include "ssv/geometry/distance.h"

namespace ssv {

using namespace detail;

namespace {

/// One end of the axes' overlap (segmentOverlap's parameters sOv on A, tOv on B) as a manifold
/// candidate: the axis end that bounds the overlap there (A's when sOv is 0 or 1, i.e. A's end
/// clipped B's projection, else B's end tOv) and its closest point on the other axis, with the
/// surface points along their own direction (the contact of those two end spheres) and the
/// separation measured along the manifold normal n: equal to that pair's own gap × the cosine of
/// its direction's angle to n (no deeper than the SSV distance: every surface pair is no
/// closer than that along the separating normal). The segment's own closest-point direction
/// instead of n keeps a far end that is apart sideways (capsules crossing at a few degrees) from
/// showing the closest pair's gap. Ids: (segFeature(s), segFeature(t)) of the pair.
Candidate lineLineOverlapEndCandidate(const LineSSV& a, const Vec3& dA, const Vec3& q0,
                                      const Vec3& dB, double bb, double rb, double sOv, double tOv,
                                      const Vec3& n) {
  if (sOv <= 0.0 || sOv >= 1.0) {  // A's end and its closest point on B
    const Vec3& xA = sOv <= 0.0 ? a.a : a.b;
    const double tB = clamp01((xA - q0).dot(dB) / bb);
    const Vec3 xB = q0 + tB * dB;
    const Vec3 x = xB - xA;
    const double len = x.norm();
    const Vec3 dir = len > kCoreTouch ? Vec3(x * (1.0 / len)) : n;
    // At an interior tB the pair's direction is ⟂ B, in B's normal cone already.
    const Vec3 mB = tB > 0.0 && tB < 1.0 ? Vec3(-dir) : surfaceDirSeg(-dir, dB, tB);
    return makeCandidate(xA, surfaceDirSeg(dir, dA, sOv), a.radius, xB, mB, rb, n,
                         makeId(segFeature(sOv), segFeature(tB)));
  }
  // B's end (tOv is 0 or 1) and its projection on A, which segmentOverlap computed: sOv.
  const Vec3 xB = tOv <= 0.0 ? q0 : Vec3(q0 + dB);
  const Vec3 xA = a.a + sOv * dA;
  const Vec3 x = xB - xA;
  const double len = x.norm();
  const Vec3 dir = len > kCoreTouch ? Vec3(x * (1.0 / len)) : surfaceDirSeg(n, dA, sOv);
  // dir ⟂ A (a projection at an interior sOv): in A's normal cone already.
  return makeCandidate(xA, dir, a.radius, xB, surfaceDirSeg(-dir, dB, tOv), rb, n,
                       makeId(segFeature(sOv), segFeature(tOv)));
}

}  // namespace

/// Capsule–capsule.
/// - Closest points by closestSegmentSegment; normal = their direction.
/// - Cores intersecting (closer than kCoreTouch): penetrationManifold (collide_detail.h): the
///   least-translation axis, here dA × dB (the core depth is 0) oriented from A's centre to
///   B's centre; for parallel (collinear) cores the component of the centre difference
///   perpendicular to A, else a deterministic perpendicular of A.
/// - Near-parallel (|sin angle| < kLineParallelSin, ≈ 14.5°) with the normal perpendicular to
///   both axes within the same tolerance and an overlap longer than kLinearSlop: two points at
///   the ends of the overlap of B's projection onto A (segmentOverlap, Box2D v3
///   b2CollideCapsules style), each the exact closest pair of the axis end that bounds the
///   overlap there and the other axis (lineLineOverlapEndCandidate).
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

  // Near-parallel (|dA × dB|² ≤ sin²·|dA|²|dB|²) with n within the same angle of ⟂ A and ⟂ B.
  const double aa = dA.squaredNorm(), bb = dB.squaredNorm();
  const double nA = n.dot(dA), nB = n.dot(dB);
  constexpr double k2 = kLineParallelSin * kLineParallelSin;
  double ss[2], ts[2];
  if (nA * nA <= k2 * aa && nB * nB <= k2 * bb && aa > 0.0 && bb > 0.0 &&
      dA.cross(dB).squaredNorm() <= k2 * aa * bb && segmentOverlap(p0, dA, q0, dB, ss, ts)) {
    Candidate cl[3];
    for (int i = 0; i < 2; ++i) {
      cl[i] = lineLineOverlapEndCandidate(a, dA, q0, dB, bb, rb, ss[i], ts[i], n);
    }
    // The two ids differ: an A end is feature 0 or 1 on A, a B end's projection on A interior
    // (2); two B ends (two A ends) are B's 0 and 1 (A's 0 and 1).
    if (addReducedWithClosest(m, cl, 2, c, speculative) > 0) return m;
  }
  if (c.separation < speculative) addPoint(m, c);
  return m;
}

}  // namespace ssv
