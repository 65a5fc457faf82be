#pragma once
/// \file
/// Closest points from a point to SSV cores, and signed distance to an SSV.
/// All functions are exact (up to rounding) and total: degenerate cores (zero-length segment,
/// zero-size rectangle) reduce to the lower-dimensional case.

#include "ssv/geometry/ssv.h"

namespace ssv {

/// Closest point to `x` on the segment [a, b]; `*t` (optional) receives the parameter in [0,1].
Vec3 closestPointOnSegment(const Vec3& x, const Vec3& a, const Vec3& b, double* t = nullptr);

/// Closest point to `x` on the rectangle {origin + s*e0 + t*e1 : s,t ∈ [0,1]}, e0 ⟂ e1.
/// `*s`, `*t` (optional) receive the parameters in [0,1].
Vec3 closestPointOnRect(const Vec3& x, const Vec3& origin, const Vec3& e0, const Vec3& e1,
                        double* s = nullptr, double* t = nullptr);

/// Closest point to `x` on the core of `s`.
Vec3 closestPointOnCore(const SSV& s, const Vec3& x);

/// Distance from `x` to the core of `s` (≥ 0).
double distanceToCore(const SSV& s, const Vec3& x);

/// Signed distance from `x` to the SSV surface: distanceToCore − radius
/// (negative inside, positive outside).
double signedDistance(const SSV& s, const Vec3& x);

/// Closest point on the SSV surface to `x` (for x on the core: a point along an arbitrary but
/// deterministic direction, the core normal for rectangles).
Vec3 closestPointOnSurface(const SSV& s, const Vec3& x);

}  // namespace ssv
