#include "ssv/geometry/triangle_mesh.h"

namespace ssv {

Aabb TriangleMesh::bounds() const {
  Aabb b;
  for (const Vec3& v : vertices) b.extend(v);
  return b;
}

Vec3 TriangleMesh::triangleNormal(int t) const {
  const auto& f = triangles[t];
  const Vec3& a = vertices[f[0]];
  return (vertices[f[1]] - a).cross(vertices[f[2]] - a);
}

double TriangleMesh::triangleArea(int t) const { return 0.5 * triangleNormal(t).norm(); }

Vec3 TriangleMesh::triangleCentroid(int t) const {
  const auto& f = triangles[t];
  return (vertices[f[0]] + vertices[f[1]] + vertices[f[2]]) / 3.0;
}

}  // namespace ssv
