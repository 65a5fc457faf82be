#include "collide_detail.h"
#include "ssv/geometry/collide.h"
#include "ssv/geometry/distance.h"

namespace ssv {

using namespace detail;

/// Capsule–RSS.
/// - Closest points by closestSegmentRect; normal = their direction.
/// - Cores intersecting (segment through the rectangle, closer than kCoreTouch): normal = the
///   rectangle normal oriented from A's centre (segment midpoint) toward B's centre; for a
///   degenerate rectangle the capsule–capsule rule.
/// - Segment lying on the face (|sin angle(segment, face)| < kParallelSin, normal within the
///   same angle of the face normal): the segment's projection is clipped to the rectangle
///   (Liang–Barsky in B's parameter plane) → two points.
Manifold collideLineRect(const LineSSV& a, const RectSSV& b, const Transform& bInA,
                         double speculative) {
  Manifold m;
  const Vec3& p0 = a.a;
  const Vec3 dA = a.b - a.a;
  const Vec3 o = bInA.apply(b.origin);
  const Vec3 e0 = bInA.applyVector(b.edge0);
  const Vec3 e1 = bInA.applyVector(b.edge1);
  const double ra = a.radius, rb = b.radius;
  double t = 0.0, s = 0.0, u = 0.0;
  const double d = std::sqrt(closestSegmentRect(p0, a.b, o, e0, e1, &t, &s, &u));
  const Vec3 cA = p0 + t * dA;
  const Vec3 cB = o + s * e0 + u * e1;
  const Vec3 nr = e0.cross(e1);
  const double nrr = nr.squaredNorm();
  const Vec3 nB = nrr > 0.0 ? Vec3(nr / std::sqrt(nrr)) : Vec3::Zero();
  if (d > kCoreTouch) {
    m.normal = (cB - cA) / d;
  } else {
    const Vec3 towardB = (o + 0.5 * (e0 + e1)) - (p0 + 0.5 * dA);
    Vec3 n = nB;
    if (nrr <= 0.0) {
      const Vec3 e = e0.squaredNorm() > 0.0 ? e0 : e1;
      const Vec3 c = dA.cross(e);
      n = c.squaredNorm() > 0.0 ? Vec3(c.normalized())
                                : (dA.squaredNorm() > 0.0 ? Vec3(dA.unitOrthogonal()) : Vec3::UnitZ());
    }
    m.normal = orient(n, towardB);
  }
  const Vec3& n = m.normal;
  if (d - ra - rb >= speculative) return m;

  const double aa = dA.squaredNorm();
  const double l0 = e0.squaredNorm(), l1 = e1.squaredNorm();
  const double na = nB.dot(dA);
  if (aa > 0.0 && l0 > 0.0 && l1 > 0.0 && na * na <= kParallelSin * kParallelSin * aa &&
      std::abs(n.dot(nB)) >= kFaceCos) {
    // Liang–Barsky: clip τ ∈ [0,1] so that B's parameters of the projection stay in [0,1]².
    const Vec3 r0 = p0 - o;
    const double P[2] = {r0.dot(e0) / l0, r0.dot(e1) / l1};
    const double D[2] = {dA.dot(e0) / l0, dA.dot(e1) / l1};
    double tau[2] = {0.0, 1.0};
    int bound[2] = {-1, -1};  // which B parameter bound fixed each end: 2*axis + (0 low, 1 high)
    bool empty = false;
    for (int ax = 0; ax < 2 && !empty; ++ax) {
      for (int hi = 0; hi < 2; ++hi) {
        // Constraint: lo: P + τD ≥ 0  ⇔ −D τ ≤ P;  hi: P + τD ≤ 1 ⇔ D τ ≤ 1 − P.
        const double pk = hi ? D[ax] : -D[ax];
        const double qk = hi ? 1.0 - P[ax] : P[ax];
        if (pk == 0.0) {
          if (qk < 0.0) empty = true;
          continue;
        }
        const double rr = qk / pk;
        if (pk < 0.0) {
          if (rr > tau[0]) tau[0] = rr, bound[0] = 2 * ax + hi;
        } else {
          if (rr < tau[1]) tau[1] = rr, bound[1] = 2 * ax + hi;
        }
      }
    }
    if (!empty && (tau[1] - tau[0]) * std::sqrt(aa) > kLinearSlop) {
      Candidate c[2];
      for (int i = 0; i < 2; ++i) {
        double bp[2] = {clamp01(P[0] + tau[i] * D[0]), clamp01(P[1] + tau[i] * D[1])};
        if (bound[i] >= 0) bp[bound[i] >> 1] = (bound[i] & 1) ? 1.0 : 0.0;
        const Vec3 xA = p0 + tau[i] * dA;
        const Vec3 xB = o + bp[0] * e0 + bp[1] * e1;
        c[i] = makeCandidate(xA, surfaceDirSeg(n, dA, tau[i]), ra, xB,
                             surfaceDirRect(-n, e0, e1, bp[0], bp[1]), rb, n,
                             makeId(segFeature(tau[i]), rectFeature(bp[0], bp[1])));
      }
      if (addReduced(m, c, 2, speculative) > 0) return m;
    }
  }
  const Candidate c =
      makeCandidate(cA, surfaceDirSeg(n, dA, t), ra, cB, surfaceDirRect(-n, e0, e1, s, u), rb, n,
                    makeId(segFeature(t), rectFeature(s, u)));
  if (c.separation < speculative) addPoint(m, c);
  return m;
}

}  // namespace ssv
