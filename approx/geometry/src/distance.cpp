#include "ssv/geometry/distance.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "segment_closest.h"
#include "ssv/geometry/closest_point.h"

namespace ssv {

namespace {

inline double clampUnit(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }

/// sin² of the angle below which two lines count as parallel (θ < 1e-14 rad).
constexpr double kParallelSin2 = 1e-28;

/// Rectangle parameters of the point at parameter u along edge k (corner k → corner k+1,
/// corners in RectSSV::corners() order). Exact 0/1 at the edge ends.
inline void edgeParams(int k, double u, double* s, double* t) {
  switch (k) {
    case 0: *s = u; *t = 0.0; return;
    case 1: *s = 1.0; *t = u; return;
    case 2: *s = 1.0 - u; *t = 1.0; return;
    default: *s = 0.0; *t = 1.0 - u; return;
  }
}

/// Parameters of x's projection onto the rectangle's plane, clamped to [0,1]².
inline void rectParams(const Vec3& x, const Vec3& o, const Vec3& e0, const Vec3& e1, double l0,
                       double l1, double* s, double* t) {
  const Vec3 r = x - o;
  *s = l0 > 0.0 ? clampUnit(r.dot(e0) / l0) : 0.0;
  *t = l1 > 0.0 ? clampUnit(r.dot(e1) / l1) : 0.0;
}

/// Squared distance from x to the rectangle, with parameters.
inline double pointRect2(const Vec3& x, const Vec3& o, const Vec3& e0, const Vec3& e1, double l0,
                         double l1, double* s, double* t) {
  rectParams(x, o, e0, e1, l0, l1, s, t);
  return (o + *s * e0 + *t * e1 - x).squaredNorm();
}

}  // namespace

double closestSegmentSegment(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                             double* sOut, double* tOut) {
  double s = 0.0, t = 0.0;
  const double d2 = detail::segmentClosestPair(p0, p1, q0, q1, &s, &t);
  if (sOut) *sOut = s;
  if (tOut) *tOut = t;
  return d2;
}

double closestSegmentRect(const Vec3& p0, const Vec3& p1, const Vec3& o, const Vec3& e0,
                          const Vec3& e1, double* tOut, double* sOut, double* uOut) {
  const double l0 = e0.squaredNorm();
  const double l1 = e1.squaredNorm();
  const Vec3 n = e0.cross(e1);
  // 1. The segment crosses the rectangle's interior.
  const double z0 = (p0 - o).dot(n);
  const double z1 = (p1 - o).dot(n);
  if ((z0 < 0.0 && z1 > 0.0) || (z0 > 0.0 && z1 < 0.0)) {
    const double tc = z0 / (z0 - z1);
    const Vec3 x = p0 + tc * (p1 - p0);
    const Vec3 r = x - o;
    const double sc = r.dot(e0);
    const double uc = r.dot(e1);
    if (sc >= 0.0 && sc <= l0 && uc >= 0.0 && uc <= l1) {
      *tOut = tc;
      *sOut = sc / l0;
      *uOut = uc / l1;
      return 0.0;
    }
  }
  // 2. Endpoints against the rectangle.
  double s0, u0, s1, u1;
  const double d0 = pointRect2(p0, o, e0, e1, l0, l1, &s0, &u0);
  const double d1 = pointRect2(p1, o, e0, e1, l0, l1, &s1, &u1);
  double best;
  if (d1 < d0) {
    best = d1;
    *tOut = 1.0;
    *sOut = s1;
    *uOut = u1;
  } else {
    best = d0;
    *tOut = 0.0;
    *sOut = s0;
    *uOut = u0;
  }
  if (best <= 0.0) return 0.0;
  // 3. The segment against the four edges.
  const std::array<Vec3, 4> c = {o, o + e0, o + e0 + e1, o + e1};
  for (int k = 0; k < 4; ++k) {
    double ts, te;
    const double d = closestSegmentSegment(p0, p1, c[k], c[(k + 1) & 3], &ts, &te);
    if (d < best) {
      best = d;
      *tOut = ts;
      edgeParams(k, te, sOut, uOut);
    }
  }
  return best;
}

namespace {

/// closestRectRect's two cores: origins, edges, squared edge lengths, corners (counter-
/// clockwise from the origin) and unnormalised normals.
struct RectCores {
  Vec3 oA, e0A, e1A, oB, e0B, e1B;
  double l0A, l1A, l0B, l1B;
  std::array<Vec3, 4> cA, cB;
  Vec3 nA, nB;
};

/// One rectangle's corners in the other's frame, as 4-vectors over the corners (the four
/// computed side by side): r = c[k] − o, and its dots with the other's edges and normal. Each
/// value is the same expression as a Vec3 (c[k] − o).dot(e) (same operations, same order).
struct RectCornerDots {
  Eigen::Array4d rx, ry, rz;
  Eigen::Array4d x, y, z;  ///< r·e0, r·e1, r·n of the other rectangle
};

inline void rectCornerDots(const std::array<Vec3, 4>& c, const Vec3& o, const Vec3& e0,
                           const Vec3& e1, const Vec3& n, RectCornerDots* d) {
  d->rx = Eigen::Array4d(c[0].x(), c[1].x(), c[2].x(), c[3].x()) - o.x();
  d->ry = Eigen::Array4d(c[0].y(), c[1].y(), c[2].y(), c[3].y()) - o.y();
  d->rz = Eigen::Array4d(c[0].z(), c[1].z(), c[2].z(), c[3].z()) - o.z();
  d->x = d->rx * e0.x() + d->ry * e0.y() + d->rz * e0.z();
  d->y = d->rx * e1.x() + d->ry * e1.y() + d->rz * e1.z();
  d->z = d->rx * n.x() + d->ry * n.y() + d->rz * n.z();
}

/// Step 1, intersection: if the cores intersect and are not coplanar, an edge of one crosses the
///    other's face (coplanar overlaps are found as distance 0 by steps 2 and 3). The inside
///    test is done without dividing by the crossing denominator (scaled by |za − za1|).
bool coresCross(const RectCores& r, const RectCornerDots& dA, const RectCornerDots& dB, double* sA,
                double* tA, double* sB, double* tB) {
  const Vec3& oA = r.oA;
  const Vec3& e0A = r.e0A;
  const Vec3& e1A = r.e1A;
  const Vec3& oB = r.oB;
  const Vec3& e0B = r.e0B;
  const Vec3& e1B = r.e1B;
  const double l0A = r.l0A, l1A = r.l1A, l0B = r.l0B, l1B = r.l1B;
  const std::array<Vec3, 4>& cA = r.cA;
  const std::array<Vec3, 4>& cB = r.cB;
  const Eigen::Array4d& zA = dA.z;  // (cA[k] − oB)·nB
  const Eigen::Array4d& zB = dB.z;  // (cB[k] − oA)·nA
  // An edge crosses the other's face only where its ends are strictly on both sides of that
  // plane (cross below): a rectangle with all corners on one side skips its four tests, which
  // would all fail (the same result, without the work; in contact poses one side usually is).
  // And a crossing point lies in both planes, so A's edges are tested only if B reaches A's
  // plane (B's corners not all strictly on one side of it), and B's likewise.
  const double minA = std::min({zA[0], zA[1], zA[2], zA[3]});
  const double maxA = std::max({zA[0], zA[1], zA[2], zA[3]});
  const double minB = std::min({zB[0], zB[1], zB[2], zB[3]});
  const double maxB = std::max({zB[0], zB[1], zB[2], zB[3]});
  const bool reachA = minA <= 0.0 && maxA >= 0.0, reachB = minB <= 0.0 && maxB >= 0.0;
  const bool straddleA = minA < 0.0 && maxA > 0.0 && reachB;
  const bool straddleB = minB < 0.0 && maxB > 0.0 && reachA;
  unsigned hitA = 0, hitB = 0;
  for (int k = 0; k < 4 && straddleA; ++k) {
    const int k1 = (k + 1) & 3;
    const double den = zA[k] - zA[k1], ad = std::abs(den);
    const Vec3 r = std::copysign(1.0, den) * (den * (cA[k] - oB) + zA[k] * (cA[k1] - cA[k]));
    const double s = r.dot(e0B), t = r.dot(e1B);
    const bool cross = zA[k] * zA[k1] < 0.0;
    hitA |=
        static_cast<unsigned>(cross & (s >= 0.0) & (s <= l0B * ad) & (t >= 0.0) & (t <= l1B * ad))
        << k;
  }
  for (int k = 0; k < 4 && straddleB; ++k) {
    const int k1 = (k + 1) & 3;
    const double den = zB[k] - zB[k1], ad = std::abs(den);
    const Vec3 r = std::copysign(1.0, den) * (den * (cB[k] - oA) + zB[k] * (cB[k1] - cB[k]));
    const double s = r.dot(e0A), t = r.dot(e1A);
    const bool cross = zB[k] * zB[k1] < 0.0;
    hitB |=
        static_cast<unsigned>(cross & (s >= 0.0) & (s <= l0A * ad) & (t >= 0.0) & (t <= l1A * ad))
        << k;
  }
  if (hitA | hitB) {
    for (int k = 0; k < 4; ++k) {
      const int k1 = (k + 1) & 3;
      if ((hitA >> k) & 1u) {
        const double u = zA[k] / (zA[k] - zA[k1]);
        const Vec3 r = cA[k] + u * (cA[k1] - cA[k]) - oB;
        edgeParams(k, u, sA, tA);
        *sB = clampUnit(r.dot(e0B) / l0B);
        *tB = clampUnit(r.dot(e1B) / l1B);
        return true;
      }
      if ((hitB >> k) & 1u) {
        const double u = zB[k] / (zB[k] - zB[k1]);
        const Vec3 r = cB[k] + u * (cB[k1] - cB[k]) - oA;
        edgeParams(k, u, sB, tB);
        *sA = clampUnit(r.dot(e0A) / l0A);
        *tA = clampUnit(r.dot(e1A) / l1A);
        return true;
      }
    }
  }

  return false;
}

/// Step 2, corners against the other face (vertex–face and vertex–edge/vertex pairs). Candidate
///    2k: A's corner k on B; 2k + 1: B's corner k on A. `dA`: A's corners in B's frame, `dB`
///    B's in A's; per corner s = clamp(r·e0/|e0|²), t likewise, distance² |s·e0 + t·e1 − r|²
///    (0 for a degenerate edge's parameter), the four corners side by side.
/// Returns the best squared distance, its parameters in *sA.. *tB.
double cornerPairs(const RectCores& r, const RectCornerDots& dA, const RectCornerDots& dB,
                   double* sA, double* tA, double* sB, double* tB) {
  const double l0A = r.l0A, l1A = r.l1A, l0B = r.l0B, l1B = r.l1B;
  const double il0A = l0A > 0.0 ? 1.0 / l0A : 0.0, il1A = l1A > 0.0 ? 1.0 / l1A : 0.0;
  const double il0B = l0B > 0.0 ? 1.0 / l0B : 0.0, il1B = l1B > 0.0 ? 1.0 / l1B : 0.0;
  // A's corner k on B: parameters sOnB[k], tOnB[k], squared distance distA[k]; B's on A
  // likewise (clampUnit as max then min: the same values, NaN and −0 included).
  const Eigen::Array4d sOnB = (dA.x * il0B).max(0.0).min(1.0);
  const Eigen::Array4d tOnB = (dA.y * il1B).max(0.0).min(1.0);
  const Eigen::Array4d distA = (sOnB * r.e0B.x() + tOnB * r.e1B.x() - dA.rx).square() +
                               (sOnB * r.e0B.y() + tOnB * r.e1B.y() - dA.ry).square() +
                               (sOnB * r.e0B.z() + tOnB * r.e1B.z() - dA.rz).square();
  const Eigen::Array4d sOnA = (dB.x * il0A).max(0.0).min(1.0);
  const Eigen::Array4d tOnA = (dB.y * il1A).max(0.0).min(1.0);
  const Eigen::Array4d distB = (sOnA * r.e0A.x() + tOnA * r.e1A.x() - dB.rx).square() +
                               (sOnA * r.e0A.y() + tOnA * r.e1A.y() - dB.ry).square() +
                               (sOnA * r.e0A.z() + tOnA * r.e1A.z() - dB.rz).square();
  double best = std::numeric_limits<double>::infinity();
  int bi = 0;
  for (int k = 0; k < 4; ++k) {
    bi = distA[k] < best ? 2 * k : bi;
    best = distA[k] < best ? distA[k] : best;
    bi = distB[k] < best ? 2 * k + 1 : bi;
    best = distB[k] < best ? distB[k] : best;
  }
  static constexpr double kCornerS[4] = {0.0, 1.0, 1.0, 0.0};
  static constexpr double kCornerT[4] = {0.0, 0.0, 1.0, 1.0};
  const int ck = bi >> 1;
  if ((bi & 1) == 0) {
    *sA = kCornerS[ck], *tA = kCornerT[ck], *sB = sOnB[ck], *tB = tOnB[ck];
  } else {
    *sB = kCornerS[ck], *tB = kCornerT[ck], *sA = sOnA[ck], *tA = tOnA[ck];
  }
  return best;
}

enum class RectCornerCmp { kLe, kGe, kLt, kGt };

/// Bit k set where v[k] ≤ b (kLe), ≥ b, < b, > b; a NaN compares false. SSE2: two compares and
/// two movemasks.
template <RectCornerCmp op>
inline unsigned rectCornerMask(const Eigen::Array4d& v, double b) {
#if defined(__SSE2__)
  const __m128d bb = _mm_set1_pd(b);
  const __m128d lo = _mm_loadu_pd(v.data()), hi = _mm_loadu_pd(v.data() + 2);
  __m128d ml, mh;
  if constexpr (op == RectCornerCmp::kLe) {
    ml = _mm_cmple_pd(lo, bb), mh = _mm_cmple_pd(hi, bb);
  } else if constexpr (op == RectCornerCmp::kGe) {
    ml = _mm_cmpge_pd(lo, bb), mh = _mm_cmpge_pd(hi, bb);
  } else if constexpr (op == RectCornerCmp::kLt) {
    ml = _mm_cmplt_pd(lo, bb), mh = _mm_cmplt_pd(hi, bb);
  } else {
    ml = _mm_cmpgt_pd(lo, bb), mh = _mm_cmpgt_pd(hi, bb);
  }
  return static_cast<unsigned>(_mm_movemask_pd(ml) | (_mm_movemask_pd(mh) << 2));
#else
  unsigned m = 0;
  for (int k = 0; k < 4; ++k) {
    const bool f = op == RectCornerCmp::kLe   ? v[k] <= b
                   : op == RectCornerCmp::kGe ? v[k] >= b
                   : op == RectCornerCmp::kLt ? v[k] < b
                                              : v[k] > b;
    m |= static_cast<unsigned>(f) << k;
  }
  return m;
#endif
}

/// Corner bits → edge bits, per nibble (edge k joins corners k and k + 1): some corner of the
/// edge (any) or both (all).
inline unsigned rectEdgesAny(unsigned m) { return m | ((m >> 1) & 0x7777u) | ((m << 3) & 0x8888u); }
inline unsigned rectEdgesAll(unsigned m) {
  return m & (((m >> 1) & 0x7777u) | ((m << 3) & 0x8888u));
}

/// One side of rectEdgePairMask: nibble i, bit j set if the other rectangle's edge j can hold
/// the point nearest to this one's edge i; `d`: the other's corners in this one's frame, l0, l1
/// this one's squared edge lengths, m0, m1 the margins.
inline unsigned rectEdgeSideMask(const RectCornerDots& d, double l0, double l1, double m0,
                                 double m1) {
  using C = RectCornerCmp;
  // Nibble i: the other's corners beyond edge i's line (t ≤ 0, s ≥ 1, t ≥ 1, s ≤ 0).
  const unsigned out =
      rectCornerMask<C::kLe>(d.y, m1) | (rectCornerMask<C::kGe>(d.x, l0 - m0) << 4) |
      (rectCornerMask<C::kGe>(d.y, l1 - m1) << 8) | (rectCornerMask<C::kLe>(d.x, m0) << 12);
  // The other's edges whose s range (nibbles 0, 1) or t range (2, 3) misses [0, 1].
  const unsigned miss = rectEdgesAll(
      rectCornerMask<C::kLt>(d.x, -m0) | (rectCornerMask<C::kGt>(d.x, l0 + m0) << 4) |
      (rectCornerMask<C::kLt>(d.y, -m1) << 8) | (rectCornerMask<C::kGt>(d.y, l1 + m1) << 12));
  const unsigned missS = (miss | (miss >> 4)) & 15u, missT = (miss >> 8 | miss >> 12) & 15u;
  // Edges 0 and 2 run along s, 1 and 3 along t.
  return rectEdgesAny(out) & ~(missS | (missT << 4) | (missS << 8) | (missT << 12));
}

/// Which edge pairs can hold the closest points: bit 4i + j for A's edge i and B's edge j (edge
///    k from corner k to corner k + 1). Where an edge pair's interior critical point is the
///    closest pair, each point is the other's closest point on its rectangle, so B's point lies
///    in the region outside A's edge i (t ≤ 0 and s in [0, 1] for edge 0, s ≥ 1 and t in
///    [0, 1] for 1, t ≥ 1 for 2, s ≤ 0 for 3) and A's point outside B's edge j; the
///    coordinates being linear along an edge, one of the edge's corners is beyond the edge's
///    line and the edge's range along it meets [0, 1]. Tested on the corner dots with a margin
///    ≥ δ·|e|, δ = 1e-9·(1 + |oA|² + |oB|² + Σ|e|²), far above their rounding, so no closest
///    pair is culled (PQP RectDist's Voronoi tests as a mask; the pairs left are evaluated as
///    before).
unsigned rectEdgePairMask(const RectCores& r, const RectCornerDots& dA, const RectCornerDots& dB) {
  const double delta =
      1e-9 * (1.0 + r.oA.squaredNorm() + r.oB.squaredNorm() + r.l0A + r.l1A + r.l0B + r.l1B);
  const double m0A = 0.5 * delta * (1.0 + r.l0A), m1A = 0.5 * delta * (1.0 + r.l1A);
  const double m0B = 0.5 * delta * (1.0 + r.l0B), m1B = 0.5 * delta * (1.0 + r.l1B);
  const unsigned eA = rectEdgeSideMask(dB, r.l0A, r.l1A, m0A, m1A);
  unsigned eB = rectEdgeSideMask(dA, r.l0B, r.l1B, m0B, m1B);
  // eB transposed (bit 4j + i → 4i + j), a 4×4 bit matrix in two swap steps.
  unsigned x = (eB ^ (eB >> 3)) & 0x0A0Au;
  eB ^= x ^ (x << 3);
  x = (eB ^ (eB >> 6)) & 0x00CCu;
  eB ^= x ^ (x << 6);
  return eA & eB;
}

/// Step 3, edge pairs. A clamped edge–edge minimum has an edge end (a corner) as one closest
///    point, and corner–edge ≥ corner–face was covered in step 2; so only the interior
///    critical points of the line pairs matter (a 2×2 solve, no clamping; parallel pairs
///    attain their minimum at an edge end too). This is the Voronoi argument of PQP's
///    RectDist in its simplest form. The pairs of rectEdgePairMask are evaluated (without
///    branches); invalid ones count as +∞.
/// `best` is step 2's squared distance; returns the overall one (parameters updated when an edge
/// pair is nearer).
/// Only the pairs of `pairs` (rectEdgePairMask) are evaluated, in the same order.
double edgePairs(const RectCores& r, unsigned pairs, double best, double* sA, double* tA,
                 double* sB, double* tB) {
  const Vec3& e0A = r.e0A;
  const Vec3& e1A = r.e1A;
  const Vec3& e0B = r.e0B;
  const Vec3& e1B = r.e1B;
  const double l0A = r.l0A, l1A = r.l1A, l0B = r.l0B, l1B = r.l1B;
  const std::array<Vec3, 4>& cA = r.cA;
  const std::array<Vec3, 4>& cB = r.cB;
  const std::array<Vec3, 4> dA = {e0A, e1A, -e0A, -e1A};
  const std::array<Vec3, 4> dB = {e0B, e1B, -e0B, -e1B};
  // Solved in the Lagrange-identity form of closestSegmentSegment (accurate for near-parallel
  // pairs), w = dA×dB, r = cA − cB:
  //   s·den = (dA×dB)·(dB×r),  t·den = (dA×dB)·(dA×r),  den = |dA×dB|²,
  // with w and den from the edge directions e (i & 1) and f (j & 1) (w up to sign), computed
  // per surviving pair (fewer than the four direction pairs on average).
  int be = -1;
  double bu = 0.0;
  for (unsigned left = pairs; left != 0; left &= left - 1) {
    const int pair = std::countr_zero(left);
    const int i = pair >> 2, j = pair & 3;
    const double sg = ((i >> 1) ^ (j >> 1)) ? -1.0 : 1.0;
    const Vec3 w = dA[i & 1].cross(dB[j & 1]);
    const double denom = w.squaredNorm();
    const double a = (i & 1) ? l1A : l0A, e = (j & 1) ? l1B : l0B;
    const bool ok = denom > kParallelSin2 * a * e;  // not parallel, not degenerate
    const double iden = ok ? 1.0 / denom : 0.0;
    const Vec3 r = cA[i] - cB[j];
    const double sn = sg * w.dot(dB[j].cross(r));  // s · denom
    const double tn = sg * w.dot(dA[i].cross(r));  // t · denom
    const bool inside = ok & (sn > 0.0) & (sn < denom) & (tn > 0.0) & (tn < denom);
    const double u = sn * iden, v = tn * iden;
    const double d = (r + u * dA[i] - v * dB[j]).squaredNorm();
    const bool better = inside & (d < best);
    best = better ? d : best;
    be = better ? pair : be;
    bu = better ? u : bu;
  }
  if (be >= 0) {
    // Polish: B's parameter again as the exact foot of A's point on B's edge line, so the
    // direction between the points is orthogonal to B's edge to rounding (and to A's edge up to
    // the small error of bu times the angle between the edges).
    const int i = be >> 2, j = be & 3;
    const double e = (j & 1) ? l1B : l0B;
    const Vec3 pa = cA[i] + bu * dA[i];
    const double bv = clampUnit((pa - cB[j]).dot(dB[j]) / e);
    best = (pa - (cB[j] + bv * dB[j])).squaredNorm();
    edgeParams(i, bu, sA, tA);
    edgeParams(j, bv, sB, tB);
  }
  return best;
}

}  // namespace

double closestRectRect(const Vec3& oA, const Vec3& e0A, const Vec3& e1A, const Vec3& oB,
                       const Vec3& e0B, const Vec3& e1B, double* sA, double* tA, double* sB,
                       double* tB) {
  // Written to keep the data-dependent branches few (in random contact poses they are
  // unpredictable and their mispredictions cost more than the arithmetic): every candidate of
  // a step is evaluated and the best is selected with conditional moves.
  RectCores r;
  r.oA = oA, r.e0A = e0A, r.e1A = e1A, r.oB = oB, r.e0B = e0B, r.e1B = e1B;
  r.l0A = e0A.squaredNorm(), r.l1A = e1A.squaredNorm();
  r.l0B = e0B.squaredNorm(), r.l1B = e1B.squaredNorm();
  r.cA = {oA, oA + e0A, oA + e0A + e1A, oA + e1A};
  r.cB = {oB, oB + e0B, oB + e0B + e1B, oB + e1B};
  r.nA = e0A.cross(e1A);
  r.nB = e0B.cross(e1B);
  RectCornerDots dA, dB;  // A's corners in B's frame, B's in A's
  rectCornerDots(r.cA, oB, e0B, e1B, r.nB, &dA);
  rectCornerDots(r.cB, oA, e0A, e1A, r.nA, &dB);
  if (coresCross(r, dA, dB, sA, tA, sB, tB)) return 0.0;
  const double best = cornerPairs(r, dA, dB, sA, tA, sB, tB);
  if (best <= 0.0) return 0.0;
  return edgePairs(r, rectEdgePairMask(r, dA, dB), best, sA, tA, sB, tB);
}

CoreDistance coreDistance(const SSV& a, const SSV& b, const Transform& bInA) {
  return coreDistance(a, transformed(b, bInA));
}

CoreDistance coreDistance(const SSV& a, const SSV& bb) {
  CoreDistance r;
  const SSVKind ka = kindOf(a), kb = kindOf(bb);
  auto pt = [](const SSV& s) { return std::get<PointSSV>(s).center; };
  if (ka == SSVKind::kPoint || kb == SSVKind::kPoint) {
    if (ka == SSVKind::kPoint) {
      r.pointA = pt(a);
      r.pointB = closestPointOnCore(bb, r.pointA);
    } else {
      r.pointB = pt(bb);
      r.pointA = closestPointOnCore(a, r.pointB);
    }
  } else if (ka == SSVKind::kLine && kb == SSVKind::kLine) {
    const auto& la = std::get<LineSSV>(a);
    const auto& lb = std::get<LineSSV>(bb);
    double s, t;
    closestSegmentSegment(la.a, la.b, lb.a, lb.b, &s, &t);
    r.pointA = la.a + s * (la.b - la.a);
    r.pointB = lb.a + t * (lb.b - lb.a);
  } else if (ka == SSVKind::kLine || kb == SSVKind::kLine) {
    const bool lineIsA = ka == SSVKind::kLine;
    const auto& l = std::get<LineSSV>(lineIsA ? a : bb);
    const auto& q = std::get<RectSSV>(lineIsA ? bb : a);
    double t, s, u;
    closestSegmentRect(l.a, l.b, q.origin, q.edge0, q.edge1, &t, &s, &u);
    const Vec3 pl = l.a + t * (l.b - l.a);
    const Vec3 pq = q.origin + s * q.edge0 + u * q.edge1;
    r.pointA = lineIsA ? pl : pq;
    r.pointB = lineIsA ? pq : pl;
  } else {
    const auto& qa = std::get<RectSSV>(a);
    const auto& qb = std::get<RectSSV>(bb);
    double sA, tA, sB, tB;
    closestRectRect(qa.origin, qa.edge0, qa.edge1, qb.origin, qb.edge0, qb.edge1, &sA, &tA, &sB,
                    &tB);
    r.pointA = qa.origin + sA * qa.edge0 + tA * qa.edge1;
    r.pointB = qb.origin + sB * qb.edge0 + tB * qb.edge1;
  }
  r.distance = (r.pointB - r.pointA).norm();
  return r;
}

double ssvDistance(const SSV& a, const SSV& b, const Transform& bInA) {
  return coreDistance(a, b, bInA).distance - radiusOf(a) - radiusOf(b);
}

}  // namespace ssv
