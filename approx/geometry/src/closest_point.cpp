#include "ssv/geometry/closest_point.h"

#include <algorithm>
#include <cmath>

namespace ssv {

Vec3 closestPointOnSegment(const Vec3& x, const Vec3& a, const Vec3& b, double* tOut) {
  const Vec3 d = b - a;
  const double dd = d.squaredNorm();
  double t = 0.0;
  if (dd > 0.0) t = std::clamp((x - a).dot(d) / dd, 0.0, 1.0);
  if (tOut) *tOut = t;
  return a + t * d;
}

Vec3 closestPointOnRect(const Vec3& x, const Vec3& origin, const Vec3& e0, const Vec3& e1,
                        double* sOut, double* tOut) {
  // Edges are orthogonal, so the two clamped projections are independent.
  const Vec3 r = x - origin;
  const double l0 = e0.squaredNorm();
  const double l1 = e1.squaredNorm();
  const double s = l0 > 0.0 ? std::clamp(r.dot(e0) / l0, 0.0, 1.0) : 0.0;
  const double t = l1 > 0.0 ? std::clamp(r.dot(e1) / l1, 0.0, 1.0) : 0.0;
  if (sOut) *sOut = s;
  if (tOut) *tOut = t;
  return origin + s * e0 + t * e1;
}

Vec3 closestPointOnCore(const SSV& s, const Vec3& x) {
  switch (kindOf(s)) {
    case SSVKind::kPoint: return std::get<PointSSV>(s).center;
    case SSVKind::kLine: {
      const auto& l = std::get<LineSSV>(s);
      return closestPointOnSegment(x, l.a, l.b);
    }
    case SSVKind::kRect: {
      const auto& r = std::get<RectSSV>(s);
      return closestPointOnRect(x, r.origin, r.edge0, r.edge1);
    }
  }
  return x;
}

double distanceToCore(const SSV& s, const Vec3& x) { return (x - closestPointOnCore(s, x)).norm(); }

double signedDistance(const SSV& s, const Vec3& x) { return distanceToCore(s, x) - radiusOf(s); }

Vec3 closestPointOnSurface(const SSV& s, const Vec3& x) {
  const Vec3 c = closestPointOnCore(s, x);
  Vec3 d = x - c;
  const double n = d.norm();
  if (n > 0.0) {
    d /= n;
  } else if (kindOf(s) == SSVKind::kRect) {
    d = std::get<RectSSV>(s).normal();
  } else if (kindOf(s) == SSVKind::kLine) {
    const Vec3 axis = std::get<LineSSV>(s).direction();
    d = axis.unitOrthogonal();
    if (!d.allFinite()) d = Vec3::UnitZ();
  } else {
    d = Vec3::UnitZ();
  }
  return c + radiusOf(s) * d;
}

}  // namespace ssv
