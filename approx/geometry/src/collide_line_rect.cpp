#include "collide_detail.h"
#include "ssv/geometry/collide.h"
#include "ssv/geometry/distance.h"

namespace ssv {

using namespace detail;

/// Capsule–RSS.
/// - Closest points by closestSegmentRect; normal = their direction.
/// - Cores intersecting (segment through the rectangle, closer than kCoreTouch):
///   penetrationManifold (collide_detail.h): the least-translation axis among the rectangle
///   normal and segment × edge, i.e. the exact penetration depth, with its support points.
/// - Segment lying on the face (|sin angle(segment, face)| < kLineParallelSin, ≈ 14.5°, normal
///   within the same angle of the face normal): the segment's projection is clipped to the
///   rectangle (clipSegmentToRect, Liang–Barsky in B's parameter plane) → two points, each the
///   segment point at a clip end and its projection on the face (its exact closest point there),
///   the surface points along that pair's own direction (the face normal), the separation along
///   the manifold normal.
Manifold collideLineRect(const LineSSV& a, const RectSSV& b, const Transform& bInA,
                         double speculative) {
  const Vec3& p0 = a.a;
  const Vec3 dA = a.b - a.a;
  const Vec3 o = bInA.apply(b.origin);
  const Vec3 e0 = bInA.applyVector(b.edge0);
  const Vec3 e1 = bInA.applyVector(b.edge1);
  const double ra = a.radius, rb = b.radius;
  double t = 0.0, s = 0.0, u = 0.0;
  const double d2 = closestSegmentRect(p0, a.b, o, e0, e1, &t, &s, &u);
  const Vec3 cA = p0 + t * dA;
  const Vec3 cB = o + s * e0 + u * e1;
  // Normal and distance from the manifold's own points (see collideRectRect).
  const Vec3 diff = cB - cA;
  const double d = diff.norm();
  if (d2 <= kCoreTouch * kCoreTouch || d <= kCoreTouch)
    return penetrationManifold(coreBox(p0, dA), ra, coreBox(o, e0, e1), rb, speculative);
  Manifold m;
  m.normal = diff / d;
  const Vec3& n = m.normal;
  if (d - ra - rb >= speculative) return m;
  const Candidate c =
      makeCandidate(cA, surfaceDirSeg(n, dA, t), ra, cB, surfaceDirRect(-n, e0, e1, s, u), rb, n,
                    makeId(segFeature(t), rectFeature(s, u)));

  // Segment on the face: both the segment and the normal within kLineParallelSin of the face
  // plane / normal (squared comparisons against the unnormalised face normal).
  const Vec3 nr = e0.cross(e1);
  const double nrr = nr.squaredNorm(), aa = dA.squaredNorm();
  const double na = nr.dot(dA), nn = n.dot(nr);
  double tau[2], bp[2][2];
  if (nrr > 0.0 && na * na <= kLineParallelSin * kLineParallelSin * aa * nrr &&
      nn * nn >= kLineFaceCos * kLineFaceCos * nrr &&
      clipSegmentToRect(p0, dA, o, e0, e1, tau, bp)) {
    Candidate cl[3];
    for (int i = 0; i < 2; ++i) {
      const Vec3 xA = p0 + tau[i] * dA;
      const Vec3 xB = o + bp[i][0] * e0 + bp[i][1] * e1;
      // The pair's own direction: xB is xA's projection on the face (the clip keeps it inside),
      // so ± the face normal; n itself when the two coincide.
      const Vec3 x = xB - xA;
      const double len = x.norm();
      const Vec3 dir = len > kCoreTouch ? Vec3(x * (1.0 / len)) : n;
      cl[i] = makeCandidate(xA, surfaceDirSeg(dir, dA, tau[i]), ra, xB,
                            surfaceDirRect(-dir, e0, e1, bp[i][0], bp[i][1]), rb, n,
                            makeId(segFeature(tau[i]), rectFeature(bp[i][0], bp[i][1])));
    }
    // A clip end on the closest pair's features (e.g. both where the segment crosses the same
    // rectangle edge) but elsewhere on them: the closest pair stands for those features, so the
    // deepest point stays the SSV distance.
    for (int i = 0; i < 2; ++i)
      if (cl[i].id == c.id && c.separation < cl[i].separation) cl[i] = c;
    if (addReducedWithClosest(m, cl, 2, c, speculative) > 0) return m;
  }
  if (c.separation < speculative) addPoint(m, c);
  return m;
}

}  // namespace ssv
