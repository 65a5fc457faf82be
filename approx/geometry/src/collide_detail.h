#pragma once
/// \file
/// Private helper of the collide*.cpp files: feature ids, surface directions (normal cones of
/// the cores), manifold point construction, reduction to four points and the A/B flip used by
/// the dispatch table.
///
/// Manifold point convention (all pair functions): given core points cA (on A's core) and cB
/// (on B's core) and the manifold normal n (A → B),
///   pointA = cA + r_a·mA,  mA = the unit vector nearest to  n in A's normal cone at cA,
///   pointB = cB + r_b·mB,  mB = the unit vector nearest to −n in B's normal cone at cB,
///   separation = dot(pointB − pointA, n).
/// So pointA/pointB lie exactly on the SSV surfaces, and since dot(mA, n) ≤ 1 the separation is
/// never below dot(cB − cA, n) − r_a − r_b. When the cores are disjoint, n is the direction of
/// their closest points, hence dot(cB − cA, n) ≥ core distance for every pair of core points
/// (separating plane) and no point is deeper than the true SSV distance.

#include <cmath>
#include <cstdint>
#include <limits>
#include <variant>

#include "ssv/geometry/distance.h"
#include "ssv/geometry/manifold.h"
#include "ssv/geometry/ssv.h"

namespace ssv::detail {

/// Near-parallel tolerance: |sin angle| below this (≈ 2.9°) between a segment and a segment /
/// face, or between two faces, switches to the multi-point (clipped) manifold.
inline constexpr double kParallelSin = 0.05;
/// Near-parallel tolerance of the segment pairs: capsule–capsule (collide_line_line.cpp) and
/// capsule–rectangle (collide_line_rect.cpp). |sin angle| below this (≈ 14.5°) between the two
/// segments (the segment and the face), with the normal within the same angle of perpendicular
/// to both (of the face normal), gives two points (the ends of the overlap / of the segment's
/// clip to the face, each the exact closest pair of that point and the other core) instead of the
/// closest pair alone. Wider than kParallelSin (kept for rectangle–rectangle): a capsule 6–8°
/// from its partner held at its one point rocks about it and the far end closes unseen; each
/// point's own pair and direction keep the far end from looking deeper than it is, so the wider
/// window adds no fake support.
inline constexpr double kLineParallelSin = 0.25;
/// cos of kLineParallelSin's angle, for the capsule-on-face normal test.
inline constexpr double kLineFaceCos = 0.96824583655185426;  // cos(asin(0.25)) = √0.9375
/// cos of kParallelSin's angle, for normal-vs-face-normal tests.
inline constexpr double kFaceCos = 0.99875026039496628;  // cos(asin(0.05))
/// Cores closer than this (length units) count as intersecting: the normal then comes from the
/// documented penetration rule instead of the (noisy) closest-point direction.
inline constexpr double kCoreTouch = 1e-10;
/// Extra (clipped) manifold points whose core gap along n is below −kGapTol are dropped (only
/// possible when the cores intersect), so no point is deeper than the true penetration.
inline constexpr double kGapTol = 1e-10;

// ---- Feature ids ----------------------------------------------------------------------------
// Point core: 0. Segment: 0 = end a, 1 = end b, 2 = interior. Rectangle (corners in
// RectSSV::corners() order): 0..3 corners, 4 = edge t=0, 5 = edge s=1, 6 = edge t=1,
// 7 = edge s=0, 8 = face interior. Manifold id = (featureA << 16) | featureB.
inline std::uint32_t segFeature(double t) { return t <= 0.0 ? 0u : (t >= 1.0 ? 1u : 2u); }
inline std::uint32_t rectFeature(double s, double t) {
  const int bs = s <= 0.0 ? 0 : (s >= 1.0 ? 1 : 2);
  const int bt = t <= 0.0 ? 0 : (t >= 1.0 ? 1 : 2);
  if (bs != 2 && bt != 2) {
    static constexpr std::uint32_t kCorner[2][2] = {{0u, 3u}, {1u, 2u}};  // [bs][bt]
    return kCorner[bs][bt];
  }
  if (bs == 2 && bt == 2) return 8u;
  if (bs == 2) return bt == 0 ? 4u : 6u;
  return bs == 1 ? 5u : 7u;
}
inline std::uint32_t makeId(std::uint32_t fa, std::uint32_t fb) { return (fa << 16) | fb; }
inline std::uint32_t swapId(std::uint32_t id) { return (id >> 16) | (id << 16); }

inline double clamp01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }

/// Orients n so that dot(n, towardB) ≥ 0.
inline Vec3 orient(const Vec3& n, const Vec3& towardB) { return n.dot(towardB) < 0.0 ? -n : n; }

// ---- Surface directions -----------------------------------------------------------------------
/// |dot(n, e)| (m) below which coneClip leaves m alone: the point c + r·n is then within
/// |dot(n, e)| of the surface anyway (stepping back along e shortens its distance to the core by
/// at most that). Without it an edge too short to resolve (a "rectangle" of width 1e-15, whose
/// closest-point parameter along that edge is arbitrary) would bend the direction by whatever
/// angle the arbitrary parameter implies, and the point would leave the true distance.
inline constexpr double kConeClipTol = 1e-12;

/// Removes from m the component along e unless (param at the low end and moving outward low) or
/// (param at the high end and moving outward high): the projection onto the normal cone factor.
/// No-op when |dot(n, e)| ≤ kConeClipTol.
inline void coneClip(Vec3& m, const Vec3& n, const Vec3& e, double param) {
  const double ee = e.squaredNorm();
  if (ee <= 0.0) return;
  const double a = n.dot(e);
  if ((param <= 0.0 && a < 0.0) || (param >= 1.0 && a > 0.0) || std::abs(a) <= kConeClipTol)
    return;
  m -= (a / ee) * e;
}

/// Unit direction nearest to n in the normal cone of segment (direction d) at parameter t.
inline Vec3 surfaceDirSeg(const Vec3& n, const Vec3& d, double t) {
  Vec3 m = n;
  coneClip(m, n, d, t);
  const double mm = m.squaredNorm();
  if (mm > 1e-24) return m * (1.0 / std::sqrt(mm));
  return d.unitOrthogonal();  // n along the segment at an interior point
}

/// Unit direction nearest to n in the normal cone of rectangle (e0, e1) at parameters (s, t).
inline Vec3 surfaceDirRect(const Vec3& n, const Vec3& e0, const Vec3& e1, double s, double t) {
  Vec3 m = n;
  coneClip(m, n, e0, s);
  coneClip(m, n, e1, t);
  const double mm = m.squaredNorm();
  if (mm > 1e-24) return m * (1.0 / std::sqrt(mm));
  const Vec3 nr = e0.cross(e1);
  if (nr.squaredNorm() > 0.0) return nr.normalized();  // n in the face plane at an interior point
  return n;
}

// ---- Manifold points ----------------------------------------------------------------------------
struct Candidate {
  Vec3 pointA;
  Vec3 pointB;
  double separation;
  double coreGap;  ///< dot(cB − cA, n)
  std::uint32_t id;
};

inline Candidate makeCandidate(const Vec3& cA, const Vec3& mA, double ra, const Vec3& cB,
                               const Vec3& mB, double rb, const Vec3& n, std::uint32_t id) {
  Candidate c;
  c.pointA = cA + ra * mA;
  c.pointB = cB + rb * mB;
  c.separation = (c.pointB - c.pointA).dot(n);
  c.coreGap = (cB - cA).dot(n);
  c.id = id;
  return c;
}

inline void addPoint(Manifold& m, const Candidate& c) {
  ManifoldPoint& p = m.points[m.pointCount++];
  p.pointA = c.pointA;
  p.pointB = c.pointB;
  p.separation = c.separation;
  p.id = c.id;
}

/// Adds up to four of `count` candidates with separation < speculative and core gap ≥ minCoreGap
/// (Bullet's sortCachedPoints / Box2D style reduction): the deepest, the one farthest from it,
/// then the two that maximise the triangle area on either side of that line (about normal n).
/// Returns the number of points added.
inline int addReduced(Manifold& m, const Candidate* c, int count, double speculative,
                      double minCoreGap = -kGapTol) {
  int idx[16];
  int k = 0;
  for (int i = 0; i < count && k < 16; ++i)
    if (c[i].separation < speculative && c[i].coreGap >= minCoreGap) idx[k++] = i;
  if (k <= kMaxManifoldPoints) {
    for (int i = 0; i < k; ++i) addPoint(m, c[idx[i]]);
    return k;
  }
  int i0 = idx[0];
  for (int i = 1; i < k; ++i)
    if (c[idx[i]].separation < c[i0].separation) i0 = idx[i];
  int i1 = -1;
  double far = -1.0;
  for (int i = 0; i < k; ++i) {
    const double dd = (c[idx[i]].pointA - c[i0].pointA).squaredNorm();
    if (dd > far) {
      far = dd;
      i1 = idx[i];
    }
  }
  const Vec3 base = c[i1].pointA - c[i0].pointA;
  int i2 = -1, i3 = -1;
  double amax = 0.0, amin = 0.0;
  for (int i = 0; i < k; ++i) {
    const int j = idx[i];
    if (j == i0 || j == i1) continue;
    const double area = base.cross(c[j].pointA - c[i0].pointA).dot(m.normal);
    if (i2 < 0 || area > amax) {
      amax = area;
      i2 = j;
    }
    if (i3 < 0 || area < amin) {
      amin = area;
      i3 = j;
    }
  }
  addPoint(m, c[i0]);
  if (i1 != i0) addPoint(m, c[i1]);
  if (i2 >= 0) addPoint(m, c[i2]);
  if (i3 >= 0 && i3 != i2) addPoint(m, c[i3]);
  return m.pointCount;
}

/// addReduced over the clipped candidates plus the closest pair `closest` (unless a candidate
/// already has its feature id): the deepest point is then always the true distance, even when
/// the clip region misses the closest pair. Returns the number of points added.
inline int addReducedWithClosest(Manifold& m, Candidate* c, int count, const Candidate& closest,
                                 double speculative) {
  bool present = false;
  for (int i = 0; i < count; ++i) present = present || c[i].id == closest.id;
  if (count + !present <= kMaxManifoldPoints) {
    // Nothing to reduce: addReduced's own first case, without copying `closest` into c.
    int k = 0;
    for (int i = 0; i <= count; ++i) {
      const Candidate& ci = i < count ? c[i] : closest;
      if ((i < count || !present) && ci.separation < speculative && ci.coreGap >= -kGapTol) {
        addPoint(m, ci);
        ++k;
      }
    }
    return k;
  }
  if (!present) c[count++] = closest;
  return addReduced(m, c, count, speculative);
}

/// Converts a manifold computed with the roles swapped (its A is our B, expressed in B's frame)
/// into A's frame: flips the normal, swaps pointA/pointB and the halves of the ids.
inline Manifold flipManifold(const Manifold& mb, const Transform& bInA) {
  Manifold m;
  m.normal = -(bInA.R * mb.normal);
  m.pointCount = mb.pointCount;
  for (int i = 0; i < mb.pointCount; ++i) {
    const ManifoldPoint& q = mb.points[i];
    ManifoldPoint& p = m.points[i];
    p.pointA = bInA.apply(q.pointB);
    p.pointB = bInA.apply(q.pointA);
    p.separation = q.separation;
    p.id = swapId(q.id);
  }
  return m;
}

// ---- Core vertices (plane / box contacts) -------------------------------------------------
/// Core vertices of `b` in the plane/box frame with the manifold features and surface
/// directions (toward −n) needed for the contact points. Returns the count (1, 2 or 4).
struct CoreVertex {
  Vec3 x;
  Vec3 m;  ///< unit surface direction nearest to −n at x
  std::uint32_t feature;
};

inline int coreVertices(const SSV& b, const Transform& xf, const Vec3& n, CoreVertex* out) {
  switch (kindOf(b)) {
    case SSVKind::kPoint:
      out[0] = {xf.apply(std::get<PointSSV>(b).center), -n, 0u};
      return 1;
    case SSVKind::kLine: {
      const auto& l = std::get<LineSSV>(b);
      const Vec3 p0 = xf.apply(l.a), p1 = xf.apply(l.b);
      const Vec3 d = p1 - p0;
      out[0] = {p0, surfaceDirSeg(-n, d, 0.0), 0u};
      out[1] = {p1, surfaceDirSeg(-n, d, 1.0), 1u};
      return 2;
    }
    case SSVKind::kRect: {
      const auto& r = std::get<RectSSV>(b);
      const Vec3 o = xf.apply(r.origin);
      const Vec3 e0 = xf.applyVector(r.edge0), e1 = xf.applyVector(r.edge1);
      static constexpr double kCs[4] = {0.0, 1.0, 1.0, 0.0};
      static constexpr double kCt[4] = {0.0, 0.0, 1.0, 1.0};
      for (int k = 0; k < 4; ++k)
        out[k] = {o + kCs[k] * e0 + kCt[k] * e1, surfaceDirRect(-n, e0, e1, kCs[k], kCt[k]),
                  static_cast<std::uint32_t>(k)};
      return 4;
    }
  }
  return 0;
}

// ---- Shared clipping (segment on a face, segment along a segment) ----------------------------
/// Liang–Barsky: the range [tau[0], tau[1]] of τ ∈ [0,1] for which the projection of
/// p0 + τ·d onto the plane of rectangle (o, e0, e1) lies inside it, with the rectangle
/// parameters bp[i][0..1] of each end (exact 0/1 where a rectangle bound fixed the end).
/// False when empty or not longer than kLinearSlop (then one closest point is enough).
inline bool clipSegmentToRect(const Vec3& p0, const Vec3& d, const Vec3& o, const Vec3& e0,
                              const Vec3& e1, double tau[2], double bp[2][2]) {
  const double l0 = e0.squaredNorm(), l1 = e1.squaredNorm();
  if (!(l0 > 0.0 && l1 > 0.0)) return false;
  const Vec3 r0 = p0 - o;
  const double P[2] = {r0.dot(e0) / l0, r0.dot(e1) / l1};
  const double D[2] = {d.dot(e0) / l0, d.dot(e1) / l1};
  tau[0] = 0.0;
  tau[1] = 1.0;
  int bound[2] = {-1, -1};  // which parameter bound fixed each end: 2*axis + (0 low, 1 high)
  for (int ax = 0; ax < 2; ++ax) {
    for (int hi = 0; hi < 2; ++hi) {
      // lo: P + τD ≥ 0  ⇔ −D τ ≤ P;  hi: P + τD ≤ 1 ⇔ D τ ≤ 1 − P.
      const double pk = hi ? D[ax] : -D[ax];
      const double qk = hi ? 1.0 - P[ax] : P[ax];
      if (pk == 0.0) {
        if (qk < 0.0) return false;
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
  if (!((tau[1] - tau[0]) * d.norm() > kLinearSlop)) return false;
  for (int i = 0; i < 2; ++i) {
    bp[i][0] = clamp01(P[0] + tau[i] * D[0]);
    bp[i][1] = clamp01(P[1] + tau[i] * D[1]);
    if (bound[i] >= 0) bp[i][bound[i] >> 1] = (bound[i] & 1) ? 1.0 : 0.0;
  }
  return true;
}

/// Overlap of segment B (q0 + t·dB) projected onto segment A (p0 + s·dA): the two ends as
/// parameter pairs (s[i], t[i]) (Box2D v3 b2CollideCapsules style). False when they do not
/// overlap over more than kLinearSlop.
inline bool segmentOverlap(const Vec3& p0, const Vec3& dA, const Vec3& q0, const Vec3& dB,
                           double s[2], double t[2]) {
  const double aa = dA.squaredNorm();
  if (!(aa > 0.0) || !(dB.squaredNorm() > 0.0)) return false;
  const double iaa = 1.0 / aa;
  const double u0 = (q0 - p0).dot(dA) * iaa;
  const double u1 = u0 + dB.dot(dA) * iaa;
  if (u0 <= u1) {
    s[0] = u0, t[0] = 0.0, s[1] = u1, t[1] = 1.0;
  } else {
    s[0] = u1, t[0] = 1.0, s[1] = u0, t[1] = 0.0;
  }
  if (s[1] < 0.0 || s[0] > 1.0) return false;
  if (s[0] < 0.0 || s[1] > 1.0) {
    const double iw = 1.0 / (u1 - u0);  // u1 ≠ u0 here: the range pokes out of [0, 1]
    if (s[0] < 0.0) s[0] = 0.0, t[0] = clamp01(-u0 * iw);
    if (s[1] > 1.0) s[1] = 1.0, t[1] = clamp01((1.0 - u0) * iw);
  }
  const double w = s[1] - s[0];
  return w > 0.0 && w * w * aa > kLinearSlop * kLinearSlop;
}

// ---- Intersecting cores: exact penetration depth -------------------------------------------
/// A core (or a solid box) as an affine parameter box {o + Σ p_i·e_i : p ∈ [0,1]^k}, k ≤ 3, in
/// A's frame: a point (k = 0), a segment (1), a rectangle (2, e0 ⟂ e1), a box (3, orthogonal).
struct CoreBox {
  Vec3 o = Vec3::Zero();
  Vec3 e[3] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  int k = 0;
  Vec3 at(const double* p) const {
    Vec3 x = o;
    for (int i = 0; i < k; ++i) x += p[i] * e[i];
    return x;
  }
  Vec3 center() const {
    Vec3 x = o;
    for (int i = 0; i < k; ++i) x += 0.5 * e[i];
    return x;
  }
};

inline CoreBox coreBox(const Vec3& o) { return CoreBox{o, {}, 0}; }
inline CoreBox coreBox(const Vec3& o, const Vec3& d) {
  CoreBox c{o, {}, 1};
  c.e[0] = d;
  return c;
}
inline CoreBox coreBox(const Vec3& o, const Vec3& e0, const Vec3& e1) {
  CoreBox c{o, {}, 2};
  c.e[0] = e0;
  c.e[1] = e1;
  return c;
}

/// Feature id of the parameters on a core box: the segment / rectangle ids above; for a box
/// (k = 3) 200 + the base-3 code of (0 = low, 1 = high, 2 = interior) per axis.
inline std::uint32_t coreFeature(const CoreBox& c, const double* p) {
  switch (c.k) {
    case 0: return 0u;
    case 1: return segFeature(p[0]);
    case 2: return rectFeature(p[0], p[1]);
    default: {
      std::uint32_t code = 0;
      for (int i = 2; i >= 0; --i) code = 3 * code + (p[i] <= 0.0 ? 0u : (p[i] >= 1.0 ? 1u : 2u));
      return 200u + code;
    }
  }
}

/// Unit direction nearest to n in the core's normal cone at parameters p.
inline Vec3 coreSurfaceDir(const CoreBox& c, const Vec3& n, const double* p) {
  switch (c.k) {
    case 0: return n;
    case 1: return surfaceDirSeg(n, c.e[0], p[0]);
    case 2: return surfaceDirRect(n, c.e[0], c.e[1], p[0], p[1]);
    default: return n;  // boxes have radius 0
  }
}

/// max over the core of x·u (toward = +1) or min (toward = −1).
inline double coreSupport(const CoreBox& c, const Vec3& u, double toward) {
  double h = c.o.dot(u);
  for (int i = 0; i < c.k; ++i) {
    const double a = c.e[i].dot(u);
    if (toward * a > 0.0) h += a;
  }
  return h;
}

/// Parameters of the support set of `c` along `u` (maximising x·u): fixed 0/1 or free (−1)
/// when |e_i·u| is within rounding (1e-9 relative) of zero.
inline void supportParams(const CoreBox& c, const Vec3& u, int* fixedOrFree) {
  for (int i = 0; i < c.k; ++i) {
    const double a = c.e[i].dot(u);
    const double tol = 1e-9 * c.e[i].norm();
    fixedOrFree[i] = a > tol ? 1 : (a < -tol ? 0 : -1);
  }
}

/// The point of the support set `sp` of `c` nearest to x (the free generators are orthogonal,
/// so clamping each projection is exact).
inline void nearestInSupport(const CoreBox& c, const int* sp, const Vec3& x, double* p) {
  Vec3 base = c.o;
  for (int i = 0; i < c.k; ++i)
    if (sp[i] >= 0) base += sp[i] * c.e[i];
  for (int i = 0; i < c.k; ++i) {
    if (sp[i] >= 0) {
      p[i] = sp[i];
    } else {
      const double ee = c.e[i].squaredNorm();
      p[i] = ee > 0.0 ? clamp01((x - base).dot(c.e[i]) / ee) : 0.0;
    }
  }
}

/// Contact of two INTERSECTING cores (A, radius ra; B, radius rb; both in A's frame).
///
/// Choice of the penetration normal: the direction of least translation, i.e. the exact
/// (EPA-equivalent) penetration depth. The Minkowski difference A ⊖ B of two parameter boxes is
/// a zonotope generated by the edges of both, and every facet normal of a zonotope is the cross
/// product of two generators; so the least directional depth
///   D(u) = max_{x∈A} x·u − min_{y∈B} y·u     (translation of B along +u that separates)
/// over those axes and both orientations is the core penetration depth, and the SSV depth is
/// D + r_a + r_b (the spheres add r_a + r_b in every direction). Ties (1e-12 relative) go to the
/// axis more aligned with the centre difference, then toward B's centre — rules that are
/// symmetric under swapping A and B. Generators all parallel (collinear segments, a point on
/// a segment): D = 0 along the perpendicular of the centre difference.
///
/// Points: every corner of A's support set along u paired with the nearest point of B's
/// support set along −u, and vice versa, plus the closest pair of two support segments; of
/// these the pairs that face each other along u (no lateral offset: corners over the other
/// support face, a segment crossing) are kept, else the one with the least offset; reduced to
/// ≤ 4. Each has separation −(D + r_a + r_b) (up to rounding) when the support sets are exact:
/// no point is deeper than the true depth, and the deepest is that depth.
/// Not inlined: the rare intersecting-cores path would otherwise put its ~1 KB of candidates
/// into the stack frame (and prologue) of every pair function's common path.
/// penetrationManifold's normal: among the cross products of the cores' edge generators, the
/// axis of least overlap D (support of A along u minus support of B), ties (within 1e-12 ·
/// scale) to the one most aligned with the centre offset `towardB`; all generators parallel
/// (or none): the offset's part perpendicular to them. `scale` = 1 + Σ|generators|.
inline Vec3 leastOverlapAxis(const CoreBox& A, const CoreBox& B, const Vec3& towardB,
                             double* scaleOut) {
  Vec3 gen[6];
  int ng = 0;
  for (int i = 0; i < A.k; ++i)
    if (A.e[i].squaredNorm() > 0.0) gen[ng++] = A.e[i];
  for (int i = 0; i < B.k; ++i)
    if (B.e[i].squaredNorm() > 0.0) gen[ng++] = B.e[i];
  double scale = 1.0;
  for (int i = 0; i < ng; ++i) scale += gen[i].norm();
  const double tol = 1e-12 * scale;
  Vec3 best = Vec3::Zero();
  double bestD = std::numeric_limits<double>::infinity(), bestAlign = -1.0;
  auto consider = [&](const Vec3& axis) {
    for (int sg = 0; sg < 2; ++sg) {
      const Vec3 u = sg ? Vec3(-axis) : axis;
      const double D = coreSupport(A, u, 1.0) - coreSupport(B, u, -1.0);
      const double al = u.dot(towardB);
      if (D < bestD - tol || (D <= bestD + tol && al > bestAlign + tol)) {
        bestD = std::min(D, bestD);
        bestAlign = al;
        best = u;
      }
    }
  };
  for (int i = 0; i < ng; ++i) {
    for (int j = i + 1; j < ng; ++j) {
      const Vec3 c = gen[i].cross(gen[j]);
      const double cc = c.squaredNorm();
      if (cc > 1e-20 * gen[i].squaredNorm() * gen[j].squaredNorm()) consider(c / std::sqrt(cc));
    }
  }
  if (!std::isfinite(bestD)) {  // all generators parallel (or none)
    Vec3 perp = towardB;
    if (ng > 0) perp -= (towardB.dot(gen[0]) / gen[0].squaredNorm()) * gen[0];
    if (perp.squaredNorm() > 1e-24 * (1.0 + towardB.squaredNorm()))
      best = perp.normalized();
    else
      best = ng > 0 ? Vec3(gen[0].unitOrthogonal()) : Vec3(Vec3::UnitZ());
    best = orient(best, towardB);
  }
  *scaleOut = scale;
  return best;
}

/// The candidate core pairs on the two support sets of a penetration (normal n), with their
/// lateral offsets (perpendicular to n); duplicates (same feature pair) once, at most 17.
struct PenetrationCandidates {
  PenetrationCandidates(const CoreBox& a, const CoreBox& b, double rA, double rB,
                        const Vec3& normal)
      : A(a), B(b), ra(rA), rb(rB), n(normal) {}
  const CoreBox& A;
  const CoreBox& B;
  double ra, rb;
  Vec3 n;
  Candidate c[17];
  double lateral[17];
  int count = 0;

  void add(const double* pa, const double* pb) {
    const std::uint32_t id = makeId(coreFeature(A, pa), coreFeature(B, pb));
    for (int q = 0; q < count; ++q)
      if (c[q].id == id) return;
    if (count >= 17) return;
    const Vec3 cA = A.at(pa), cB = B.at(pb);
    const Vec3 g = cB - cA;
    lateral[count] = (g - g.dot(n) * n).norm();
    c[count++] =
        makeCandidate(cA, coreSurfaceDir(A, n, pa), ra, cB, coreSurfaceDir(B, -n, pb), rb, n, id);
  }

  /// Every corner of X's support set (spX: fixed parameter per generator, −1 free) with its
  /// nearest point in Y's.
  void addCorners(const CoreBox& X, const int* spX, const CoreBox& Y, const int* spY, bool xIsA) {
    int freeIdx[3], nf = 0;
    for (int i = 0; i < X.k; ++i)
      if (spX[i] < 0) freeIdx[nf++] = i;
    for (int corner = 0; corner < (1 << nf); ++corner) {
      double px[3] = {0, 0, 0}, py[3] = {0, 0, 0};
      for (int i = 0; i < X.k; ++i) px[i] = spX[i];
      for (int f = 0; f < nf; ++f) px[freeIdx[f]] = (corner >> f) & 1;
      nearestInSupport(Y, spY, X.at(px), py);
      if (xIsA)
        add(px, py);
      else
        add(py, px);
    }
  }

  /// Two support segments (e.g. crossing capsules): their closest pair (the crossing).
  void addSegmentCrossing(const int* spA, const int* spB) {
    int fa = -1, fb = -1, nfa = 0, nfb = 0;
    for (int i = 0; i < A.k; ++i)
      if (spA[i] < 0) fa = i, ++nfa;
    for (int i = 0; i < B.k; ++i)
      if (spB[i] < 0) fb = i, ++nfb;
    if (nfa == 1 && nfb == 1) {
      double pa[3], pb[3];
      for (int i = 0; i < A.k; ++i) pa[i] = spA[i] < 0 ? 0.0 : spA[i];
      for (int i = 0; i < B.k; ++i) pb[i] = spB[i] < 0 ? 0.0 : spB[i];
      const Vec3 a0 = A.at(pa), b0 = B.at(pb);
      double u = 0.0, v = 0.0;
      closestSegmentSegment(a0, a0 + A.e[fa], b0, b0 + B.e[fb], &u, &v);
      pa[fa] = u;
      pb[fb] = v;
      add(pa, pb);
    }
  }
};

[[gnu::noinline]] inline Manifold penetrationManifold(const CoreBox& A, double ra, const CoreBox& B,
                                                      double rb, double speculative) {
  Manifold m;
  const Vec3 towardB = B.center() - A.center();
  double scale = 1.0;
  m.normal = leastOverlapAxis(A, B, towardB, &scale);
  const Vec3& n = m.normal;
  int spA[3], spB[3];
  supportParams(A, n, spA);
  supportParams(B, -n, spB);
  PenetrationCandidates pc(A, B, ra, rb, n);
  pc.addCorners(A, spA, B, spB, true);
  pc.addCorners(B, spB, A, spA, false);
  pc.addSegmentCrossing(spA, spB);
  Candidate* c = pc.c;
  const double* lateral = pc.lateral;
  const int count = pc.count;
  // Keep the pairs that face each other along n (lateral offset within rounding); if none
  // does, the one with the least offset.
  int kept = 0, bestLat = 0;
  for (int i = 0; i < count; ++i) {
    if (lateral[i] < lateral[bestLat]) bestLat = i;
    if (lateral[i] <= 1e-9 * scale) c[kept++] = c[i];
  }
  if (kept == 0 && count > 0) c[kept++] = c[bestLat];
  addReduced(m, c, kept, speculative, -std::numeric_limits<double>::infinity());
  return m;
}

}  // namespace ssv::detail
