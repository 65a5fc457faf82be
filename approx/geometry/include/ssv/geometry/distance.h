#pragma once
/// \file
/// Closest points between SSV cores (PQP-style: segment–segment, rectangle–rectangle by edge
/// pairs with Voronoi tests then faces) and SSV distance = core distance − r_a − r_b.
///
/// All functions are exact up to rounding and total: degenerate cores (zero-length segments,
/// zero-size rectangles) reduce to the lower-dimensional case. Rectangles are
/// {o + s·e0 + t·e1 : s, t ∈ [0,1]} with e0 ⟂ e1. Parameters returned at a clamped boundary are
/// exactly 0 or 1, so callers can derive feature ids from them.

#include "ssv/geometry/ssv.h"

namespace ssv {

/// Closest points between the cores of `a` and `b`; everything in A's frame.
struct CoreDistance {
  Vec3 pointA = Vec3::Zero();  ///< on A's core
  Vec3 pointB = Vec3::Zero();  ///< on B's core (in A's frame)
  double distance = 0.0;       ///< |pointB − pointA| ≥ 0
};

/// Closest points of the two cores (`bInA` maps B's local frame into A's).
CoreDistance coreDistance(const SSV& a, const SSV& b, const Transform& bInA);

/// Closest points of the two cores, both given in the same frame.
CoreDistance coreDistance(const SSV& a, const SSV& b);

/// Signed SSV distance: core distance − r_a − r_b (negative = penetration depth).
double ssvDistance(const SSV& a, const SSV& b, const Transform& bInA);

/// Closest points between segments [p0,p1] and [q0,q1]; robust when parallel or degenerate.
/// Returns the squared distance; *s, *t receive the parameters of the closest points
/// (Ericson, Real-Time Collision Detection §5.1.9, with a relative parallel test).
double closestSegmentSegment(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                             double* s, double* t);

/// Closest points between segment [p0,p1] (parameter *t) and the rectangle (o, e0, e1)
/// (parameters *s, *u). Returns the squared distance. Candidates: the segment crossing the
/// rectangle's interior (distance 0), both endpoints against the rectangle, the segment against
/// the four rectangle edges — the closest pair of a segment and a convex polygon is always among
/// these (a segment-interior/face-interior minimum implies parallelism, where an endpoint or an
/// edge attains the same distance).
double closestSegmentRect(const Vec3& p0, const Vec3& p1, const Vec3& o, const Vec3& e0,
                          const Vec3& e1, double* t, double* s, double* u);

/// Closest points between rectangles A (oA, e0A, e1A) and B (oB, e0B, e1B); parameters
/// (*sA, *tA) on A and (*sB, *tB) on B. Returns the squared distance. As PQP's RectDist: edges
/// of one crossing the other's face (intersection), corners against faces, then the interior
/// critical points of the 16 edge pairs (clamped edge–edge minima are corner–face cases).
double closestRectRect(const Vec3& oA, const Vec3& e0A, const Vec3& e1A, const Vec3& oB,
                       const Vec3& e0B, const Vec3& e1B, double* sA, double* tA, double* sB,
                       double* tB);

}  // namespace ssv
