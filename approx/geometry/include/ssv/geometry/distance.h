#pragma once
/// \file
/// Closest points between SSV cores (PQP-style: segment–segment, rectangle–rectangle by edge
/// pairs with Voronoi tests then faces) and SSV distance = core distance − r_a − r_b.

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

/// Signed SSV distance: core distance − r_a − r_b (negative = penetration depth).
double ssvDistance(const SSV& a, const SSV& b, const Transform& bInA);

/// Closest points between segments [p0,p1] and [q0,q1]; robust when parallel or degenerate.
/// Returns the squared distance; *s, *t receive the parameters of the closest points.
double closestSegmentSegment(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                             double* s, double* t);

}  // namespace ssv
