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
    case SSVKind::kPoint:
      return std::get<PointSSV>(s).center;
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
  // d = x − c is analytically orthogonal to the core along every free (interior) parameter, but
  // rounding leaves tangential noise; for x on (or within rounding of) the core that noise would
  // give an arbitrary direction, possibly along the core, i.e. a point inside. So remove the
  // tangential components, and fall back to a fixed direction when nothing reliable is left.
  Vec3 c = Vec3::Zero(), d = Vec3::Zero(), fallback = Vec3::UnitZ();
  switch (kindOf(s)) {
    case SSVKind::kPoint:
      c = std::get<PointSSV>(s).center;
      d = x - c;
      break;
    case SSVKind::kLine: {
      const auto& l = std::get<LineSSV>(s);
      double t = 0.0;
      c = closestPointOnSegment(x, l.a, l.b, &t);
      d = x - c;
      const Vec3 axis = l.direction();
      if (t > 0.0 && t < 1.0) d -= (d.dot(axis) / axis.squaredNorm()) * axis;
      if (axis.squaredNorm() > 0.0) fallback = axis.unitOrthogonal();
      break;
    }
    case SSVKind::kRect: {
      const auto& r = std::get<RectSSV>(s);
      double u = 0.0, v = 0.0;
      c = closestPointOnRect(x, r.origin, r.edge0, r.edge1, &u, &v);
      d = x - c;
      if (u > 0.0 && u < 1.0) d -= (d.dot(r.edge0) / r.edge0.squaredNorm()) * r.edge0;
      if (v > 0.0 && v < 1.0) d -= (d.dot(r.edge1) / r.edge1.squaredNorm()) * r.edge1;
      const Vec3 n = r.edge0.cross(r.edge1);
      const Vec3 edge = r.edge0.squaredNorm() > 0.0 ? r.edge0 : r.edge1;
      if (n.squaredNorm() > 0.0) {
        fallback = n.normalized();
      } else if (edge.squaredNorm() > 0.0) {
        fallback = edge.unitOrthogonal();  // degenerate rectangle = segment
      }
      break;
    }
  }
  const double raw = (x - c).norm();
  const double n = d.norm();
  d = (n > 0.0 && n > 1e-9 * raw) ? Vec3(d / n) : fallback;
  return c + radiusOf(s) * d;
}

}  // namespace ssv
