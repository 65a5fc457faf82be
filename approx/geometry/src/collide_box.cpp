#include <algorithm>
#include <limits>

#include "collide_detail.h"
#include "ssv/geometry/collide.h"
#include "ssv/geometry/distance.h"

namespace ssv {

using namespace detail;

/// Box contacts.
/// - Core outside the solid box: the box boundary is the union of its six faces, so the
///   closest face (an RSS of radius 0, by core distance; of tied faces the one whose normal is
///   best aligned with the closest-point direction, then the first in −x,+x,−y,+y,−z,+z) gives
///   the exact distance and the manifold through the pair collide functions (face clipping
///   included). featureA = 16·(face+1) + feature on the face rectangle.
/// - Core intersecting the solid box (a core vertex inside, or touching within kCoreTouch):
///   penetrationManifold (collide_detail.h) with the box as a 3-parameter box: the least
///   translation over the box face axes, box edge × core edge and core edge × core edge
///   directions is the exact penetration depth (no approximation), and the points are the
///   support points of core and box along it (featureA = 200 + the box parameter code).
Manifold collideBoxSSV(const Box& a, const SSV& b, const Transform& bInBox, double speculative) {
  const Vec3& h = a.halfExtents;
  // Vertex inside test (core entirely inside needs it; partial overlaps give face distance 0).
  CoreVertex v[4];
  const int nv = coreVertices(b, bInBox, Vec3::UnitZ(), v);
  bool inside = false;
  for (int i = 0; i < nv; ++i)
    inside = inside || (v[i].x.array().abs() < h.array()).all();
  int bestFace = -1;
  double best = std::numeric_limits<double>::infinity();
  double bestAlign = -2.0;
  SSV faces[6];
  if (!inside) {
    for (int f = 0; f < 6; ++f) {
      const int k = f >> 1, k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      const double sg = (f & 1) ? 1.0 : -1.0;
      RectSSV r;
      r.radius = 0.0;
      r.origin = Vec3::Zero();
      r.origin[k] = sg * h[k];
      r.origin[k1] = -h[k1];
      r.origin[k2] = -h[k2];
      Vec3 u = Vec3::Zero(), w = Vec3::Zero();
      u[k1] = 2.0 * h[k1];
      w[k2] = 2.0 * h[k2];
      // edge0 × edge1 = outward normal.
      if (sg > 0.0) {
        r.edge0 = u, r.edge1 = w;
      } else {
        r.edge0 = w, r.edge1 = u;
      }
      faces[f] = r;
      const CoreDistance cd = coreDistance(faces[f], b, bInBox);
      // Ties (the closest point on an edge or corner shared by faces): prefer the face whose
      // outward normal is best aligned with the closest-point direction, so that a core resting
      // over an edge of the top face still gets the top face's clipped manifold.
      const double align =
          cd.distance > 0.0 ? sg * (cd.pointB - cd.pointA)[k] / cd.distance : 0.0;
      const double tol = 1e-12 * (1.0 + best);
      if (cd.distance < best - tol || (cd.distance <= best + tol && align > bestAlign)) {
        best = std::min(best, cd.distance);
        bestAlign = align;
        bestFace = f;
      }
    }
  }
  if (!inside && best > kCoreTouch) {
    Manifold m = collide(faces[bestFace], b, bInBox, speculative);
    for (int i = 0; i < m.pointCount; ++i)
      m.points[i].id += static_cast<std::uint32_t>(16 * (bestFace + 1)) << 16;
    return m;
  }
  // Core intersecting the solid box: exact penetration (the box is a parameter box too).
  CoreBox boxCore;
  boxCore.o = -h;
  boxCore.k = 3;
  for (int k = 0; k < 3; ++k) boxCore.e[k] = 2.0 * h[k] * Vec3::Unit(k);
  CoreBox core;
  switch (kindOf(b)) {
    case SSVKind::kPoint: core = coreBox(bInBox.apply(std::get<PointSSV>(b).center)); break;
    case SSVKind::kLine: {
      const auto& l = std::get<LineSSV>(b);
      core = coreBox(bInBox.apply(l.a), bInBox.applyVector(l.b - l.a));
      break;
    }
    case SSVKind::kRect: {
      const auto& r = std::get<RectSSV>(b);
      core = coreBox(bInBox.apply(r.origin), bInBox.applyVector(r.edge0),
                     bInBox.applyVector(r.edge1));
      break;
    }
  }
  return penetrationManifold(boxCore, 0.0, core, radiusOf(b), speculative);
}

}  // namespace ssv
