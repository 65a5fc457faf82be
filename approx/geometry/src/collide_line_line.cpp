#include "collide_detail.h"
#include "ssv/geometry/collide.h"
#include "ssv/geometry/distance.h"

namespace ssv {

using namespace detail;

/// Capsule–capsule.
/// - Closest points by closestSegmentSegment; normal = their direction.
/// - Cores intersecting (closer than kCoreTouch): normal = dA × dB oriented from A's centre to
///   B's centre; for parallel (collinear) cores the component of the centre difference
///   perpendicular to A, else a deterministic perpendicular of A.
/// - Near-parallel (|sin angle| < kParallelSin) with the normal perpendicular to A within the
///   same tolerance and an overlap longer than kLinearSlop: two points at the ends of the
///   overlap of B's projection onto A (Box2D v3 b2CollideCapsules style clipping).
Manifold collideLineLine(const LineSSV& a, const LineSSV& b, const Transform& bInA,
                         double speculative) {
  Manifold m;
  const Vec3& p0 = a.a;
  const Vec3 dA = a.b - a.a;
  const Vec3 q0 = bInA.apply(b.a);
  const Vec3 q1 = bInA.apply(b.b);
  const Vec3 dB = q1 - q0;
  const double ra = a.radius, rb = b.radius;
  double s = 0.0, t = 0.0;
  const double d = std::sqrt(closestSegmentSegment(p0, a.b, q0, q1, &s, &t));
  const Vec3 cA = p0 + s * dA;
  const Vec3 cB = q0 + t * dB;
  const double aa = dA.squaredNorm(), bb = dB.squaredNorm();
  if (d > kCoreTouch) {
    m.normal = (cB - cA) / d;
  } else {
    const Vec3 towardB = (q0 + 0.5 * dB) - (p0 + 0.5 * dA);
    const Vec3 c = dA.cross(dB);
    Vec3 n;
    if (c.squaredNorm() > 1e-20 * aa * bb && aa > 0.0 && bb > 0.0) {
      n = c.normalized();
    } else {
      const Vec3 axis = aa > 0.0 ? dA : dB;
      const Vec3 perp = aa + bb > 0.0 ? Vec3(towardB - (towardB.dot(axis) / axis.squaredNorm()) * axis)
                                      : towardB;
      if (perp.squaredNorm() > 1e-24 * (1.0 + towardB.squaredNorm()))
        n = perp.normalized();
      else
        n = axis.squaredNorm() > 0.0 ? Vec3(axis.unitOrthogonal()) : Vec3::UnitZ();
    }
    m.normal = orient(n, towardB);
  }
  const Vec3& n = m.normal;
  if (d - ra - rb >= speculative) return m;

  if (aa > 0.0 && bb > 0.0) {
    const double nA = n.dot(dA);
    if (dA.cross(dB).squaredNorm() <= kParallelSin * kParallelSin * aa * bb &&
        nA * nA <= kParallelSin * kParallelSin * aa) {
      // Overlap of B's projection onto A's parameter range.
      const double u0 = (q0 - p0).dot(dA) / aa;
      const double u1 = (q1 - p0).dot(dA) / aa;
      double sLo, tLo, sHi, tHi;
      if (u0 <= u1) {
        sLo = u0, tLo = 0.0, sHi = u1, tHi = 1.0;
      } else {
        sLo = u1, tLo = 1.0, sHi = u0, tHi = 0.0;
      }
      if (sHi >= 0.0 && sLo <= 1.0) {
        if (sLo < 0.0) sLo = 0.0, tLo = clamp01(-u0 / (u1 - u0));
        if (sHi > 1.0) sHi = 1.0, tHi = clamp01((1.0 - u0) / (u1 - u0));
        if ((sHi - sLo) * std::sqrt(aa) > kLinearSlop) {
          Candidate c[2];
          const double ss[2] = {sLo, sHi}, ts[2] = {tLo, tHi};
          for (int i = 0; i < 2; ++i) {
            const Vec3 xA = p0 + ss[i] * dA, xB = q0 + ts[i] * dB;
            c[i] = makeCandidate(xA, surfaceDirSeg(n, dA, ss[i]), ra, xB,
                                 surfaceDirSeg(-n, dB, ts[i]), rb, n,
                                 makeId(segFeature(ss[i]), segFeature(ts[i])));
          }
          if (addReduced(m, c, 2, speculative) > 0) return m;
        }
      }
    }
  }
  const Candidate c = makeCandidate(cA, surfaceDirSeg(n, dA, s), ra, cB, surfaceDirSeg(-n, dB, t),
                                    rb, n, makeId(segFeature(s), segFeature(t)));
  if (c.separation < speculative) addPoint(m, c);
  return m;
}

}  // namespace ssv
