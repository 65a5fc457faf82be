#include <algorithm>

#include "collide_detail.h"
#include "ssv/geometry/collide.h"
#include "ssv/geometry/distance.h"

namespace ssv {

using namespace detail;

namespace {

/// A vertex of the clip polygon: parameters on A (s, t) and on B (bs, bt).
struct ClipVertex {
  double s, t, bs, bt;
};

/// Sutherland–Hodgman against one side of A's parameter square: keeps f(v) ≥ 0 with
/// f = v.s (side 0), 1 − v.s (1), v.t (2), 1 − v.t (3); intersection points get the clipped
/// parameter exactly (0 or 1) so their feature ids are exact.
int clipSide(const ClipVertex* in, int n, ClipVertex* out, int side) {
  auto f = [side](const ClipVertex& v) {
    switch (side) {
      case 0: return v.s;
      case 1: return 1.0 - v.s;
      case 2: return v.t;
      default: return 1.0 - v.t;
    }
  };
  int k = 0;
  for (int i = 0; i < n; ++i) {
    const ClipVertex& p = in[i];
    const ClipVertex& q = in[(i + 1) % n];
    const double fp = f(p), fq = f(q);
    const bool pin = fp >= 0.0, qin = fq >= 0.0;
    if (pin != qin && ((pin && fp > 0.0) || (qin && fq > 0.0))) {
      const double al = fp / (fp - fq);
      ClipVertex x{p.s + al * (q.s - p.s), p.t + al * (q.t - p.t), p.bs + al * (q.bs - p.bs),
                   p.bt + al * (q.bt - p.bt)};
      if (side < 2)
        x.s = side == 0 ? 0.0 : 1.0;
      else
        x.t = side == 2 ? 0.0 : 1.0;
      out[k++] = x;
    }
    if (qin) out[k++] = q;
  }
  return k;
}

/// The support feature of a rectangle along a direction, with the near-parallel tolerance:
/// per edge parameter, fixed (0 or 1: the end extreme along the direction) or free (the edge
/// within kParallelSin of perpendicular to it). Two free = the face, one = an edge, none = a
/// corner.
struct SupportFeature {
  int fixed[2];  ///< 0, 1, or −1 = free
  int freeCount;
};

inline SupportFeature supportFeature(const Vec3& dir, const Vec3& e0, const Vec3& e1, double l0,
                                     double l1) {
  SupportFeature f;
  const double a0 = dir.dot(e0), a1 = dir.dot(e1);
  const double k2 = kParallelSin * kParallelSin;
  f.fixed[0] = a0 * a0 <= k2 * l0 ? -1 : (a0 > 0.0 ? 1 : 0);
  f.fixed[1] = a1 * a1 <= k2 * l1 ? -1 : (a1 > 0.0 ? 1 : 0);
  f.freeCount = (f.fixed[0] < 0) + (f.fixed[1] < 0);
  return f;
}

/// The support edge (one free parameter) as start + τ·dir, and the rectangle parameters of τ.
struct SupportEdge {
  Vec3 start, dir;
  int freeAxis;
  double fixedValue;
  void params(double tau, double* s, double* t) const {
    if (freeAxis == 0) {
      *s = tau;
      *t = fixedValue;
    } else {
      *s = fixedValue;
      *t = tau;
    }
  }
};

inline SupportEdge supportEdge(const SupportFeature& f, const Vec3& o, const Vec3& e0,
                               const Vec3& e1) {
  SupportEdge e;
  e.freeAxis = f.fixed[0] < 0 ? 0 : 1;
  e.fixedValue = e.freeAxis == 0 ? f.fixed[1] : f.fixed[0];
  e.start = e.freeAxis == 0 ? Vec3(o + e.fixedValue * e1) : Vec3(o + e.fixedValue * e0);
  e.dir = e.freeAxis == 0 ? e0 : e1;
  return e;
}

}  // namespace

/// RSS–RSS.
/// - Early out: bounding spheres of the cores farther apart than r_a + r_b + speculative
///   (no square root: (h_A + h_B + R)² ≤ 4(h_A² + h_B²) + 2R²).
/// - Closest points by closestRectRect (PQP RectDist style, in A's rectangle frame); normal =
///   their direction.
/// - Cores intersecting (closer than kCoreTouch): penetrationManifold (collide_detail.h): the
///   least-translation axis among the face normals and the edge × edge directions, i.e. the
///   exact penetration depth, with its support points.
/// - Otherwise the support features along the normal (A along +n, B along −n, edges within
///   kParallelSin of perpendicular to n count as free) decide the manifold:
///   face–face: B's rectangle projected onto A's plane is clipped against A
///   (Sutherland–Hodgman in A's parameter square, ≤ 8 vertices), each vertex a core pair,
///   reduced to ≤ 4 points (deepest, farthest, two largest areas); face–edge / edge–face: the
///   edge clipped to the face (clipSegmentToRect) → 2 points (an RSS resting on another's
///   edge, or tipped onto its own edge); parallel edge–edge: their overlap (segmentOverlap)
///   → 2 points; anything else (or an empty clip): the closest pair, 1 point.
namespace {

/// Both rectangles in A's frame, with their radii.
struct RectPair {
  Vec3 oA, e0A, e1A, oB, e0B, e1B;
  double ra, rb;
};

/// Face on face: B's corners in A's parameter square, clipped. Returns the candidates' count.
int faceOnFace(const RectPair& r, const Vec3& n, double l0A, double l1A, Candidate* cl) {
  const Vec3& oA = r.oA;
  const Vec3& e0A = r.e0A;
  const Vec3& e1A = r.e1A;
  const Vec3& oB = r.oB;
  const Vec3& e0B = r.e0B;
  const Vec3& e1B = r.e1B;
  const double ra = r.ra, rb = r.rb;
  int cnt = 0;
  ClipVertex buf0[8], buf1[8];
  static constexpr double kCs[4] = {0.0, 1.0, 1.0, 0.0};
  static constexpr double kCt[4] = {0.0, 0.0, 1.0, 1.0};
  const double il0 = 1.0 / l0A, il1 = 1.0 / l1A;
  for (int k = 0; k < 4; ++k) {
    const Vec3 r = oB + kCs[k] * e0B + kCt[k] * e1B - oA;
    buf0[k] = {r.dot(e0A) * il0, r.dot(e1A) * il1, kCs[k], kCt[k]};
  }
  cnt = 4;
  cnt = clipSide(buf0, cnt, buf1, 0);
  if (cnt) cnt = clipSide(buf1, cnt, buf0, 1);
  if (cnt) cnt = clipSide(buf0, cnt, buf1, 2);
  if (cnt) cnt = clipSide(buf1, cnt, buf0, 3);
  for (int i = 0; i < cnt; ++i) {
    const ClipVertex& v = buf0[i];
    const double s = clamp01(v.s), t = clamp01(v.t);
    const double bs = clamp01(v.bs), bt = clamp01(v.bt);
    cl[i] = makeCandidate(oA + s * e0A + t * e1A, surfaceDirRect(n, e0A, e1A, s, t), ra,
                          oB + bs * e0B + bt * e1B, surfaceDirRect(-n, e0B, e1B, bs, bt), rb, n,
                          makeId(rectFeature(s, t), rectFeature(bs, bt)));
  }
  return cnt;
}

/// B's support edge `fB` on A's face. Returns the candidates' count (0 or 2).
int edgeOnFace(const RectPair& r, const Vec3& n, const SupportFeature& fB, Candidate* cl) {
  const Vec3& oA = r.oA;
  const Vec3& e0A = r.e0A;
  const Vec3& e1A = r.e1A;
  const Vec3& oB = r.oB;
  const Vec3& e0B = r.e0B;
  const Vec3& e1B = r.e1B;
  const double ra = r.ra, rb = r.rb;
  int cnt = 0;
  const SupportEdge eB = supportEdge(fB, oB, e0B, e1B);
  double tau[2], ap[2][2];
  if (clipSegmentToRect(eB.start, eB.dir, oA, e0A, e1A, tau, ap)) {
    for (int i = 0; i < 2; ++i) {
      double bs, bt;
      eB.params(tau[i], &bs, &bt);
      cl[cnt++] = makeCandidate(
          oA + ap[i][0] * e0A + ap[i][1] * e1A, surfaceDirRect(n, e0A, e1A, ap[i][0], ap[i][1]), ra,
          eB.start + tau[i] * eB.dir, surfaceDirRect(-n, e0B, e1B, bs, bt), rb, n,
          makeId(rectFeature(ap[i][0], ap[i][1]), rectFeature(bs, bt)));
    }
  }
  return cnt;
}

/// A's support edge `fA` on B's face. Returns the candidates' count (0 or 2).
int faceUnderEdge(const RectPair& r, const Vec3& n, const SupportFeature& fA, Candidate* cl) {
  const Vec3& oA = r.oA;
  const Vec3& e0A = r.e0A;
  const Vec3& e1A = r.e1A;
  const Vec3& oB = r.oB;
  const Vec3& e0B = r.e0B;
  const Vec3& e1B = r.e1B;
  const double ra = r.ra, rb = r.rb;
  int cnt = 0;
  const SupportEdge eA = supportEdge(fA, oA, e0A, e1A);
  double tau[2], bp[2][2];
  if (clipSegmentToRect(eA.start, eA.dir, oB, e0B, e1B, tau, bp)) {
    for (int i = 0; i < 2; ++i) {
      double as, at;
      eA.params(tau[i], &as, &at);
      cl[cnt++] = makeCandidate(eA.start + tau[i] * eA.dir, surfaceDirRect(n, e0A, e1A, as, at), ra,
                                oB + bp[i][0] * e0B + bp[i][1] * e1B,
                                surfaceDirRect(-n, e0B, e1B, bp[i][0], bp[i][1]), rb, n,
                                makeId(rectFeature(as, at), rectFeature(bp[i][0], bp[i][1])));
    }
  }
  return cnt;
}

/// Edge along edge: only when the two support edges are parallel. Returns the candidates'
/// count (0 or 2).
int edgeAlongEdge(const RectPair& r, const Vec3& n, const SupportFeature& fA,
                  const SupportFeature& fB, Candidate* cl) {
  const Vec3& oA = r.oA;
  const Vec3& e0A = r.e0A;
  const Vec3& e1A = r.e1A;
  const Vec3& oB = r.oB;
  const Vec3& e0B = r.e0B;
  const Vec3& e1B = r.e1B;
  const double ra = r.ra, rb = r.rb;
  int cnt = 0;
  const SupportEdge eA = supportEdge(fA, oA, e0A, e1A);
  const SupportEdge eB = supportEdge(fB, oB, e0B, e1B);
  double ss[2], ts[2];
  if (eA.dir.cross(eB.dir).squaredNorm() <=
          kParallelSin * kParallelSin * eA.dir.squaredNorm() * eB.dir.squaredNorm() &&
      segmentOverlap(eA.start, eA.dir, eB.start, eB.dir, ss, ts)) {
    for (int i = 0; i < 2; ++i) {
      double as, at, bs, bt;
      eA.params(ss[i], &as, &at);
      eB.params(ts[i], &bs, &bt);
      cl[cnt++] = makeCandidate(eA.start + ss[i] * eA.dir, surfaceDirRect(n, e0A, e1A, as, at), ra,
                                eB.start + ts[i] * eB.dir, surfaceDirRect(-n, e0B, e1B, bs, bt), rb,
                                n, makeId(rectFeature(as, at), rectFeature(bs, bt)));
    }
  }
  return cnt;
}

}  // namespace

Manifold collideRectRect(const RectSSV& a, const RectSSV& b, const Transform& bInA,
                         double speculative) {
  Manifold m;
  const Vec3& oA = a.origin;
  const Vec3& e0A = a.edge0;
  const Vec3& e1A = a.edge1;
  const Vec3 oB = bInA.apply(b.origin);
  const Vec3 e0B = bInA.applyVector(b.edge0);
  const Vec3 e1B = bInA.applyVector(b.edge1);
  const double ra = a.radius, rb = b.radius;
  {
    const Vec3 c = (oB + 0.5 * (e0B + e1B)) - (oA + 0.5 * (e0A + e1A));
    const double hA2 = 0.25 * (e0A + e1A).squaredNorm(), hB2 = 0.25 * (e0B + e1B).squaredNorm();
    const double R = ra + rb + std::max(speculative, 0.0);
    const double cc = c.squaredNorm();
    if (cc > 4.0 * (hA2 + hB2) + 2.0 * R * R) {
      m.normal = c / std::sqrt(cc);
      return m;
    }
  }
  double sA = 0, tA = 0, sB = 0, tB = 0;
  const double d2 = closestRectRect(oA, e0A, e1A, oB, e0B, e1B, &sA, &tA, &sB, &tB);
  const Vec3 cA = oA + sA * e0A + tA * e1A;
  const Vec3 cB = oB + sB * e0B + tB * e1B;
  // The normal and the distance come from the very points the manifold uses (closestRectRect's
  // squared distance is evaluated along another expression and differs by rounding, which
  // would leave |n| off 1 by ~1e-16·|coordinates|/d).
  const Vec3 diff = cB - cA;
  const double d = diff.norm();
  if (d2 <= kCoreTouch * kCoreTouch || d <= kCoreTouch) {
    // Assigned, not returned directly: with every return naming m, m is built in the caller's
    // slot (a second returned object costs a Manifold copy on every call).
    m = penetrationManifold(coreBox(oA, e0A, e1A), ra, coreBox(oB, e0B, e1B), rb, speculative);
    return m;
  }
  m.normal = diff / d;
  const Vec3& n = m.normal;
  if (d - ra - rb >= speculative) return m;

  const double l0A = e0A.squaredNorm(), l1A = e1A.squaredNorm();
  const double l0B = e0B.squaredNorm(), l1B = e1B.squaredNorm();
  const Candidate c = makeCandidate(cA, surfaceDirRect(n, e0A, e1A, sA, tA), ra, cB,
                                    surfaceDirRect(-n, e0B, e1B, sB, tB), rb, n,
                                    makeId(rectFeature(sA, tA), rectFeature(sB, tB)));
  const SupportFeature fA = supportFeature(n, e0A, e1A, l0A, l1A);
  const SupportFeature fB = supportFeature(-n, e0B, e1B, l0B, l1B);
  if (fA.freeCount + fB.freeCount >= 2 && l0A > 0.0 && l1A > 0.0 && l0B > 0.0 && l1B > 0.0) {
    Candidate cl[9];
    const RectPair r{oA, e0A, e1A, oB, e0B, e1B, ra, rb};
    int cnt = 0;
    if (fA.freeCount == 2 && fB.freeCount == 2)
      cnt = faceOnFace(r, n, l0A, l1A, cl);
    else if (fA.freeCount == 2 && fB.freeCount == 1)
      cnt = edgeOnFace(r, n, fB, cl);
    else if (fA.freeCount == 1 && fB.freeCount == 2)
      cnt = faceUnderEdge(r, n, fA, cl);
    else if (fA.freeCount == 1 && fB.freeCount == 1)
      cnt = edgeAlongEdge(r, n, fA, fB, cl);
    if (cnt > 0 && addReducedWithClosest(m, cl, cnt, c, speculative) > 0) return m;
  }
  if (c.separation < speculative) addPoint(m, c);
  return m;
}

}  // namespace ssv
