#pragma once
/// \file
/// A compact bounding volume hierarchy over the triangles of a mesh for exact closest-point
/// queries (the closest-point transform of the distance field, Kim et al. §4.1).

#include <vector>

#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

/// Closest point to `p` on triangle (a,b,c) (Ericson, Real-Time Collision Detection §5.1.5).
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Result of a closest-point query.
struct ClosestHit {
  int triangle = -1;           ///< index into mesh.triangles, −1 if nothing within the bound
  Vec3 point = Vec3::Zero();   ///< closest surface point
  double distanceSquared = 0;  ///< |point − p|²
};

/// Median-split AABB tree (leaves of ≤ 4 triangles) with the triangle corners stored in tree
/// order. Immutable after construction; queries are thread-safe.
class TriangleBvh {
 public:
  explicit TriangleBvh(const TriangleMesh& mesh);

  /// Exact closest point on the mesh to `p`. `hintTriangle` (≥ 0) seeds the search bound with
  /// the distance to that triangle (a neighbour's answer prunes most of the tree). Ties are
  /// broken by traversal order, which depends only on `p` and the hint.
  ClosestHit closest(const Vec3& p, int hintTriangle = -1) const;
  /// Same with several hints (−1 entries ignored): the nearest hint seeds the bound.
  ClosestHit closest(const Vec3& p, const int* hints, int hintCount) const;

  int triangleCount() const { return int(tris_.size()); }

 private:
  struct Node {
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    int first = 0;  ///< leaf: first triangle slot; inner: index of the left child
    int count = 0;  ///< leaf: triangle count (> 0); inner: −(index of the right child)
  };
  struct Tri {
    Vec3 a, b, c;
    int id;
  };
  int build(std::vector<int>& order, std::vector<Vec3>& centroids, int begin, int end);

  std::vector<Node> nodes_;
  std::vector<Tri> tris_;       ///< in tree order
  std::vector<int> slotOfTri_;  ///< mesh triangle → slot in tris_
};

}  // namespace ssv::approx
