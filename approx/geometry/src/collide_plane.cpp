#include "collide_detail.h"
#include "ssv/geometry/collide.h"

namespace ssv {

using namespace detail;

/// Plane contacts: one point per core vertex (1 sphere, 2 capsule ends, 4 RSS corners) whose
/// lowest surface point along −n (the surface point in direction −n, or the nearest direction in
/// the vertex's normal cone) is within `speculative` of the plane. For the lowest vertex this is
/// exactly the SSV's deepest point, so the deepest contact equals the true penetration.
/// `a.normal` must be unit. featureA = 0 (the plane).
Manifold collidePlaneSSV(const Plane& a, const SSV& b, const Transform& bInPlane,
                         double speculative) {
  Manifold m;
  m.normal = a.normal;
  CoreVertex v[4];
  const int nv = coreVertices(b, bInPlane, a.normal, v);
  const double rb = radiusOf(b);
  for (int i = 0; i < nv; ++i) {
    const Vec3 pB = v[i].x + rb * v[i].m;
    const double gap = pB.dot(a.normal) - a.offset;
    if (gap >= speculative) continue;
    ManifoldPoint& p = m.points[m.pointCount++];
    p.pointB = pB;
    p.pointA = pB - gap * a.normal;
    p.separation = gap;
    p.id = makeId(0, v[i].feature);
  }
  return m;
}

}  // namespace ssv
