#include "ssv/geometry/mesh_primitives.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "ring_stitching.h"
#include "ssv/geometry/assert.h"
#include "ssv/geometry/ssv_mesh.h"

namespace ssv {
namespace {

using mesh_detail::addVertex;
using mesh_detail::piecesFor;
using mesh_detail::stitchRings;

/// Rigid transform taking the Z axis to the direction of b − a and the origin to a.
Transform axisFrame(const Vec3& a, const Vec3& b) {
  Transform xf;
  const Vec3 d = b - a;
  if (d.squaredNorm() > 0.0) {
    xf.R = Quat::FromTwoVectors(Vec3::UnitZ(), d).toRotationMatrix();
  }
  xf.p = a;
  return xf;
}

}  // namespace

TriangleMesh makeIcosphere(const Vec3& center, double radius, int subdivisions) {
  SSV_ASSERT(radius > 0.0 && subdivisions >= 0);
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& p : v) p.normalize();
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<int, int>, int> midpoint;  // ordered map: deterministic
    auto mid = [&](int i, int j) {
      const std::pair<int, int> key = std::minmax(i, j);
      const auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      v.push_back((v[i] + v[j]).normalized());
      const int idx = static_cast<int>(v.size()) - 1;
      midpoint.emplace(key, idx);
      return idx;
    };
    std::vector<std::array<int, 3>> next;
    next.reserve(f.size() * 4);
    for (const auto& tri : f) {
      const int a = mid(tri[0], tri[1]), b = mid(tri[1], tri[2]), c = mid(tri[2], tri[0]);
      next.push_back({tri[0], a, c});
      next.push_back({tri[1], b, a});
      next.push_back({tri[2], c, b});
      next.push_back({a, b, c});
    }
    f = std::move(next);
  }
  TriangleMesh m;
  m.vertices.reserve(v.size());
  for (const Vec3& p : v) m.vertices.push_back(center + radius * p);
  m.triangles = std::move(f);
  return m;
}

TriangleMesh makeSurfaceOfRevolution(const std::vector<Vec2>& profile, int segments) {
  SSV_ASSERT(segments >= 3);
  SSV_ASSERT(profile.size() >= 3);
  const bool open = profile.front().x() == 0.0;
  if (open) {
    SSV_ASSERT(profile.back().x() == 0.0);
    for (std::size_t i = 1; i + 1 < profile.size(); ++i) SSV_ASSERT(profile[i].x() > 0.0);
  } else {
    for (const Vec2& p : profile) SSV_ASSERT(p.x() > 0.0);
  }
  std::vector<double> cosPhi(segments), sinPhi(segments);
  for (int j = 0; j < segments; ++j) {
    const double phi = 2.0 * kPi * j / segments;
    cosPhi[j] = std::cos(phi);
    sinPhi[j] = std::sin(phi);
  }
  TriangleMesh m;
  std::vector<std::vector<int>> rings;
  rings.reserve(profile.size());
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const double rho = profile[i].x(), z = profile[i].y();
    if (rho == 0.0) {
      rings.emplace_back(segments, addVertex(m, Vec3(0.0, 0.0, z)));
    } else {
      std::vector<int> ring(segments);
      for (int j = 0; j < segments; ++j) {
        ring[j] = addVertex(m, Vec3(rho * cosPhi[j], rho * sinPhi[j], z));
      }
      rings.push_back(std::move(ring));
    }
  }
  const std::size_t bands = open ? rings.size() - 1 : rings.size();
  for (std::size_t i = 0; i < bands; ++i) stitchRings(rings[i], rings[(i + 1) % rings.size()], m);
  return m;
}

TriangleMesh makeCapsule(const Vec3& a, const Vec3& b, double radius, int segments, int rings) {
  SSV_ASSERT(radius > 0.0 && segments >= 3 && rings >= 1);
  const double length = (b - a).norm();
  std::vector<Vec2> profile;
  profile.emplace_back(0.0, -radius);
  for (int i = 1; i < rings; ++i) {
    const double alpha = -0.5 * kPi + 0.5 * kPi * i / rings;
    profile.emplace_back(radius * std::cos(alpha), radius * std::sin(alpha));
  }
  profile.emplace_back(radius, 0.0);
  if (length > 0.0) {
    const int bands = piecesFor(length, radius * 2.0 * kPi / segments);
    for (int k = 1; k <= bands; ++k) profile.emplace_back(radius, length * k / bands);
  }
  for (int i = 1; i < rings; ++i) {
    const double alpha = 0.5 * kPi * i / rings;
    profile.emplace_back(radius * std::cos(alpha), length + radius * std::sin(alpha));
  }
  profile.emplace_back(0.0, length + radius);
  return transformed(makeSurfaceOfRevolution(profile, segments), axisFrame(a, b));
}

TriangleMesh makeTorus(double majorRadius, double minorRadius, int majorSegments,
                       int minorSegments) {
  SSV_ASSERT(majorRadius > minorRadius && minorRadius > 0.0);
  SSV_ASSERT(majorSegments >= 3 && minorSegments >= 3);
  std::vector<Vec2> profile;
  profile.reserve(minorSegments);
  for (int k = 0; k < minorSegments; ++k) {
    const double theta = 2.0 * kPi * k / minorSegments;
    profile.emplace_back(majorRadius + minorRadius * std::cos(theta),
                         minorRadius * std::sin(theta));
  }
  return makeSurfaceOfRevolution(profile, majorSegments);
}

TriangleMesh makeBox(const Vec3& center, const Vec3& halfExtents) {
  SSV_ASSERT((halfExtents.array() > 0.0).all());
  TriangleMesh m;
  // Vertex index = x + 2y + 4z with x, y, z ∈ {0 (min), 1 (max)}.
  for (int i = 0; i < 8; ++i) {
    const Vec3 sign((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    m.vertices.push_back(center + sign.cwiseProduct(halfExtents));
  }
  m.triangles = {{0, 4, 6}, {0, 6, 2},   // −x
                 {1, 3, 7}, {1, 7, 5},   // +x
                 {0, 1, 5}, {0, 5, 4},   // −y
                 {2, 6, 7}, {2, 7, 3},   // +y
                 {0, 2, 3}, {0, 3, 1},   // −z
                 {4, 5, 7}, {4, 7, 6}};  // +z
  return m;
}

TriangleMesh makeRoundedSlab(double sx, double sy, double radius, int segments) {
  SSV_ASSERT(sx > 0.0 && sy > 0.0 && radius > 0.0 && segments >= 4);
  const RectSSV slab{Vec3(-0.5 * sx, -0.5 * sy, 0.0), sx * Vec3::UnitX(), sy * Vec3::UnitY(),
                     radius};
  return meshSSVSurface(slab, {SSVMeshLayout::kWatertight, segments}).mesh;
}

TriangleMesh makeDumbbell(double sphereRadius, double rodRadius, double rodLength, int segments) {
  SSV_ASSERT(sphereRadius > rodRadius && rodRadius > 0.0 && rodLength > 0.0 && segments >= 3);
  const double w = std::sqrt(sphereRadius * sphereRadius - rodRadius * rodRadius);
  const double hz = 0.5 * rodLength;  // junction circles at z = ±hz
  const double c = hz + w;            // sphere centres at z = ±c
  const double dAngle = 2.0 * kPi / segments;
  // Bottom sphere: from the south pole (α = −π/2) up to the junction α_j (cos α_j = ρ/R,
  // sin α_j = w/R), relative to its centre (0, −c).
  const double alphaJ = std::atan2(w, rodRadius);
  const int arcSteps = std::max(1, static_cast<int>(std::ceil((alphaJ + 0.5 * kPi) / dAngle)));
  std::vector<Vec2> lowerArc;  // excluding the pole, excluding the junction
  for (int i = 1; i < arcSteps; ++i) {
    const double alpha = -0.5 * kPi + (alphaJ + 0.5 * kPi) * i / arcSteps;
    lowerArc.emplace_back(sphereRadius * std::cos(alpha), -c + sphereRadius * std::sin(alpha));
  }
  std::vector<Vec2> profile;
  profile.emplace_back(0.0, -c - sphereRadius);
  profile.insert(profile.end(), lowerArc.begin(), lowerArc.end());
  const int rodSteps = piecesFor(rodLength, rodRadius * dAngle);
  for (int k = 0; k <= rodSteps; ++k) {
    profile.emplace_back(rodRadius, k == rodSteps ? hz : -hz + rodLength * k / rodSteps);
  }
  // Upper sphere: mirror image of the lower arc, traversed upwards.
  for (auto it = lowerArc.rbegin(); it != lowerArc.rend(); ++it) {
    profile.emplace_back(it->x(), -it->y());
  }
  profile.emplace_back(0.0, c + sphereRadius);
  return makeSurfaceOfRevolution(profile, segments);
}

TriangleMesh makeCylinder(const Vec3& a, const Vec3& b, double radius, int segments) {
  SSV_ASSERT(radius > 0.0 && segments >= 3);
  const double length = (b - a).norm();
  SSV_ASSERT(length > 0.0);
  const double step = radius * 2.0 * kPi / segments;
  const int capRings = piecesFor(radius, step), sideBands = piecesFor(length, step);
  std::vector<Vec2> profile;
  profile.emplace_back(0.0, 0.0);
  for (int k = 1; k <= capRings; ++k)
    profile.emplace_back(k == capRings ? radius : radius * k / capRings, 0.0);
  for (int k = 1; k <= sideBands; ++k)
    profile.emplace_back(radius, k == sideBands ? length : length * k / sideBands);
  for (int k = capRings - 1; k >= 1; --k) profile.emplace_back(radius * k / capRings, length);
  profile.emplace_back(0.0, length);
  return transformed(makeSurfaceOfRevolution(profile, segments), axisFrame(a, b));
}

TriangleMesh concatenate(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh m = a;
  const int offset = a.numVertices();
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  m.triangles.reserve(a.triangles.size() + b.triangles.size());
  for (const auto& t : b.triangles)
    m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return m;
}

TriangleMesh transformed(const TriangleMesh& mesh, const Transform& xf) {
  TriangleMesh m = mesh;
  for (Vec3& v : m.vertices) v = xf.apply(v);
  return m;
}

}  // namespace ssv
