#pragma once
/// \file
/// Private helper of mass_properties.cpp and sampling.cpp: a local orthonormal frame of an SSV
/// core, in which every SSV is the Minkowski sum of the centred rectangle
/// [−A, A] × [−B, B] × {0} (A, B ≥ 0; B = 0 for a segment, A = B = 0 for a point) and a ball.

#include "ssv/geometry/ssv.h"

namespace ssv::detail {

struct CoreFrame {
  Vec3 center = Vec3::Zero();
  Vec3 u = Vec3::UnitX();  ///< along edge0 / the segment
  Vec3 v = Vec3::UnitY();  ///< along edge1
  Vec3 w = Vec3::UnitZ();  ///< core normal (u × v)
  double halfA = 0.0;      ///< half-length along u
  double halfB = 0.0;      ///< half-length along v
  double radius = 0.0;
};

/// Completes unit vector `a` to a right-handed orthonormal frame (a, b, a × b).
inline void completeFrame(const Vec3& a, Vec3* b, Vec3* c) {
  *b = a.unitOrthogonal();
  *c = a.cross(*b);
}

inline CoreFrame coreFrame(const SSV& s) {
  CoreFrame f;
  f.radius = radiusOf(s);
  switch (kindOf(s)) {
    case SSVKind::kPoint:
      f.center = std::get<PointSSV>(s).center;
      break;
    case SSVKind::kLine: {
      const auto& l = std::get<LineSSV>(s);
      f.center = 0.5 * (l.a + l.b);
      const double len = l.length();
      if (len > 0.0) {
        f.u = l.direction() / len;
        completeFrame(f.u, &f.v, &f.w);
        f.halfA = 0.5 * len;
      }
      break;
    }
    case SSVKind::kRect: {
      const auto& r = std::get<RectSSV>(s);
      f.center = r.center();
      const double a = r.edge0.norm(), b = r.edge1.norm();
      if (a > 0.0 && b > 0.0) {
        f.u = r.edge0 / a;
        // Edges are orthogonal by contract; re-orthogonalise against rounding.
        f.v = (r.edge1 - r.edge1.dot(f.u) * f.u).normalized();
        f.w = f.u.cross(f.v);
        f.halfA = 0.5 * a;
        f.halfB = 0.5 * b;
      } else if (a > 0.0) {
        f.u = r.edge0 / a;
        completeFrame(f.u, &f.v, &f.w);
        f.halfA = 0.5 * a;
      } else if (b > 0.0) {
        f.v = r.edge1 / b;
        completeFrame(f.v, &f.w, &f.u);  // (v, w, u) right-handed ⇔ (u, v, w) right-handed
        f.halfB = 0.5 * b;
      }
      break;
    }
  }
  return f;
}

}  // namespace ssv::detail
