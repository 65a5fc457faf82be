#pragma once
/// \file
/// Indexed triangle mesh, the common currency of the toolkit (render meshes, regions).

#include <array>
#include <vector>

#include "ssv/geometry/types.h"

namespace ssv {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise seen from outside

  int numVertices() const { return static_cast<int>(vertices.size()); }
  int numTriangles() const { return static_cast<int>(triangles.size()); }
  Aabb bounds() const;
  /// Unnormalised normal (b−a)×(c−a) of triangle t (length = twice the area).
  Vec3 triangleNormal(int t) const;
  double triangleArea(int t) const;
  Vec3 triangleCentroid(int t) const;
};

}  // namespace ssv
