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
#include <variant>

#include "ssv/geometry/manifold.h"
#include "ssv/geometry/ssv.h"

namespace ssv::detail {

/// Near-parallel tolerance: |sin angle| below this (≈ 2.9°) between a segment and a segment /
/// face, or between two faces, switches to the multi-point (clipped) manifold.
inline constexpr double kParallelSin = 0.05;
/// cos of the same angle, for normal-vs-face-normal tests.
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
/// Removes from m the component along e unless (param at the low end and moving outward low) or
/// (param at the high end and moving outward high): the projection onto the normal cone factor.
inline void coneClip(Vec3& m, const Vec3& n, const Vec3& e, double param) {
  const double ee = e.squaredNorm();
  if (ee <= 0.0) return;
  const double a = n.dot(e);
  if ((param <= 0.0 && a < 0.0) || (param >= 1.0 && a > 0.0)) return;
  m -= (a / ee) * e;
}

/// Unit direction nearest to n in the normal cone of segment (direction d) at parameter t.
inline Vec3 surfaceDirSeg(const Vec3& n, const Vec3& d, double t) {
  Vec3 m = n;
  coneClip(m, n, d, t);
  const double mm = m.squaredNorm();
  if (mm > 1e-24) return m / std::sqrt(mm);
  return d.unitOrthogonal();  // n along the segment at an interior point
}

/// Unit direction nearest to n in the normal cone of rectangle (e0, e1) at parameters (s, t).
inline Vec3 surfaceDirRect(const Vec3& n, const Vec3& e0, const Vec3& e1, double s, double t) {
  Vec3 m = n;
  coneClip(m, n, e0, s);
  coneClip(m, n, e1, t);
  const double mm = m.squaredNorm();
  if (mm > 1e-24) return m / std::sqrt(mm);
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

/// Adds up to four of `count` candidates with separation < speculative and core gap ≥ −kGapTol
/// (Bullet's sortCachedPoints / Box2D style reduction): the deepest, the one farthest from it,
/// then the two that maximise the triangle area on either side of that line (about normal n).
/// Returns the number of points added.
inline int addReduced(Manifold& m, const Candidate* c, int count, double speculative) {
  int idx[16];
  int k = 0;
  for (int i = 0; i < count && k < 16; ++i)
    if (c[i].separation < speculative && c[i].coreGap >= -kGapTol) idx[k++] = i;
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

}  // namespace ssv::detail
