#include "ssv/viewer/tessellate.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ssv::viewer {

namespace {

constexpr double kPi = std::numbers::pi;

/// Orthonormal frame (u, v) perpendicular to unit w.
void frameFor(const Vec3& w, Vec3* u, Vec3* v) {
  const Vec3 t = std::abs(w.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  *u = w.cross(t).normalized();
  *v = w.cross(*u);
}

/// Capsule around [a,b] along unit axis w (sphere if a == b): rings of latitude from the
/// bottom pole (−w) to the top pole (+w); the lower hemisphere is centred at a, the upper at b.
ShadedMesh capsule(const Vec3& a, const Vec3& b, double r, int seg) {
  ShadedMesh m;
  Vec3 w = b - a;
  if (w.norm() < 1e-12) w = Vec3::UnitZ();
  w.normalize();
  Vec3 u, v;
  frameFor(w, &u, &v);
  const int half = std::max(2, seg / 4);
  // Latitudes: −π/2..0 around a, 0..π/2 around b (the equator is duplicated: the cylinder).
  std::vector<std::pair<double, Vec3>> lats;
  for (int i = 0; i <= half; ++i) lats.push_back({-0.5 * kPi + 0.5 * kPi * i / half, a});
  for (int i = 0; i <= half; ++i) lats.push_back({0.5 * kPi * i / half, b});
  const int rings = static_cast<int>(lats.size());
  for (int i = 0; i < rings; ++i) {
    const double phi = lats[i].first;
    for (int j = 0; j <= seg; ++j) {
      const double th = 2.0 * kPi * (j % seg) / seg;
      const Vec3 n = std::cos(phi) * (std::cos(th) * u + std::sin(th) * v) + std::sin(phi) * w;
      m.positions.push_back(lats[i].second + r * n);
      m.normals.push_back(n);
    }
  }
  const int stride = seg + 1;
  for (int i = 0; i + 1 < rings; ++i)
    for (int j = 0; j < seg; ++j) {
      const int p = i * stride + j, q = p + 1, p2 = p + stride, q2 = q + stride;
      m.triangles.push_back({p, q, q2});
      m.triangles.push_back({p, q2, p2});
    }
  return m;
}

/// Rounded slab around the rectangle {o + s e0 + t e1}: a quarter-sphere at each corner,
/// half-cylinders along the edges, two flat faces — built as a "superellipse" sweep: for a
/// direction n on the unit sphere the surface point is core(n) + r n where core(n) is the
/// rectangle corner/edge/face point selected by the signs of n·e0, n·e1. Sampling the sphere
/// with duplicated meridians/parallels at the sign changes keeps the flat parts exact.
ShadedMesh rect(const RectSSV& s, int seg) {
  ShadedMesh m;
  const Vec3 e0 = s.edge0, e1 = s.edge1;
  const double l0 = e0.norm(), l1 = e1.norm();
  const Vec3 d0 = l0 > 1e-12 ? Vec3(e0 / l0) : Vec3(Vec3::UnitX());
  Vec3 d1 = l1 > 1e-12 ? Vec3(e1 / l1) : d0.unitOrthogonal();
  const Vec3 nrm = d0.cross(d1).normalized();
  d1 = nrm.cross(d0);
  const Vec3 c = s.origin + 0.5 * (e0 + e1);
  const int q = std::max(2, seg / 4);
  // Azimuths θ around nrm: each quadrant sampled 0..π/2 inclusive, so the quadrant borders
  // appear twice (once per adjacent corner) and the straight edges are exact.
  struct Az {
    double th;
    double sx, sy;  // which corner: ±1
  };
  std::vector<Az> az;
  const double sxs[4] = {1, -1, -1, 1}, sys[4] = {1, 1, -1, -1};
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i <= q; ++i) az.push_back({0.5 * kPi * (k + double(i) / q), sxs[k], sys[k]});
  // Elevations φ from −π/2 to π/2; the φ = ±π/2 rings are the outlines of the flat faces.
  std::vector<double> el;
  for (int i = 0; i <= 2 * q; ++i) el.push_back(-0.5 * kPi + kPi * i / (2 * q));
  const int na = static_cast<int>(az.size());
  for (double phi : el)
    for (const Az& a : az) {
      const Vec3 n = std::cos(phi) * (std::cos(a.th) * d0 + std::sin(a.th) * d1) + std::sin(phi) * nrm;
      const Vec3 corner = c + a.sx * 0.5 * l0 * d0 + a.sy * 0.5 * l1 * d1;
      m.positions.push_back(corner + s.radius * n);
      m.normals.push_back(n);
    }
  const int ne = static_cast<int>(el.size());
  for (int i = 0; i + 1 < ne; ++i)
    for (int j = 0; j < na; ++j) {
      const int jn = (j + 1) % na;
      const int p = i * na + j, p1 = i * na + jn, p2 = (i + 1) * na + j, p3 = (i + 1) * na + jn;
      m.triangles.push_back({p, p1, p3});
      m.triangles.push_back({p, p3, p2});
    }
  // Flat faces: fans from the face centres to the pole rings (the rectangle outlines).
  const int bottom = static_cast<int>(m.positions.size());
  m.positions.push_back(c - s.radius * nrm);
  m.normals.push_back(-nrm);
  m.positions.push_back(c + s.radius * nrm);
  m.normals.push_back(nrm);
  const int topRing = (ne - 1) * na;
  for (int j = 0; j < na; ++j) {
    const int jn = (j + 1) % na;
    m.triangles.push_back({bottom, jn, j});
    m.triangles.push_back({bottom + 1, topRing + j, topRing + jn});
  }
  return m;
}

}  // namespace

ShadedMesh tessellateSSV(const SSV& s, int segments) {
  const int seg = std::max(8, segments);
  if (const auto* p = std::get_if<PointSSV>(&s)) return capsule(p->center, p->center, p->radius, seg);
  if (const auto* l = std::get_if<LineSSV>(&s)) return capsule(l->a, l->b, l->radius, seg);
  return rect(std::get<RectSSV>(s), seg);
}

std::vector<Vec3> vertexNormals(const TriangleMesh& mesh) {
  std::vector<Vec3> n(mesh.vertices.size(), Vec3::Zero());
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const Vec3 fn = mesh.triangleNormal(t);
    for (int k = 0; k < 3; ++k) n[static_cast<std::size_t>(mesh.triangles[t][k])] += fn;
  }
  for (Vec3& v : n) {
    const double l = v.norm();
    v = l > 0 ? Vec3(v / l) : Vec3(Vec3::UnitY());
  }
  return n;
}

}  // namespace ssv::viewer
