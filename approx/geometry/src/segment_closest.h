#pragma once
/// \file
/// Private helper of distance.cpp and collide_line_line.cpp: closestSegmentSegment's body,
/// inline so that the capsule–capsule kernel gets it without a call (the same arithmetic, so
/// the same results bit for bit).

#include "ssv/geometry/types.h"

namespace ssv::detail {

/// See closestSegmentSegment (distance.h); sOut / tOut must not be null.
inline double segmentClosestPair(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                                 double* sOut, double* tOut) {
  auto unit = [](double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); };
  // Parallel below sin θ = 1e-14 (squared 1e-28).
  constexpr double kParallelSin2 = 1e-28;
  const Vec3 d1 = p1 - p0;
  const Vec3 d2 = q1 - q0;
  const Vec3 r = p0 - q0;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  double s = 0.0;
  double t = 0.0;
  if (a <= 0.0 && e <= 0.0) {
    // Both degenerate.
  } else if (a <= 0.0) {
    t = unit(f / e);
  } else {
    const double c = d1.dot(r);
    if (e <= 0.0) {
      s = unit(-c / a);
    } else {
      const double b = d1.dot(d2);
      // The lines' closest point s = (b f − c e)/(a e − b²), evaluated in the Lagrange-identity
      // form (d1×d2)·(d2×r) / |d1×d2|²: for lines at angle θ whose closest points are close
      // (the case where their direction matters), its rounding error is ~ε/θ instead of ε/θ²
      // of the dot-product form, which put near-parallel closest points ~1e-6 off along the
      // lines and bent the normal by up to ~0.1 rad at micrometre distances.
      const Vec3 nrm = d1.cross(d2);
      const double denom = nrm.squaredNorm();
      // Parallel within rounding (relative test): any s works for the lines; take s = 0 and let
      // the clamps below pick an endpoint of the overlap (for θ < 1e-14 that costs at most
      // θ·length in distance).
      if (denom > kParallelSin2 * a * e) s = unit(nrm.dot(d2.cross(r)) / denom);
      const double tn = b * s + f;
      if (tn < 0.0) {
        t = 0.0;
        s = unit(-c / a);
      } else if (tn > e) {
        t = 1.0;
        s = unit((b - c) / a);
      } else {
        t = tn / e;
      }
    }
  }
  *sOut = s;
  *tOut = t;
  return (p0 + s * d1 - (q0 + t * d2)).squaredNorm();
}

}  // namespace ssv::detail
