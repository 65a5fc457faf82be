#pragma once
/// \file
/// A compact 4-wide bounding volume hierarchy over the triangles of a mesh for exact
/// closest-point queries (the closest-point transform of the distance field, Kim et al. §4.1,
/// and the Hausdorff term of the error).
///
/// Why our own and not Embree's point queries or OpenVDB's meshToVolume: the distance field
/// needs the exact closest point in double precision with a deterministic tie rule, seeded by
/// a neighbour's answer; Embree (not installed here) traverses in single precision with its own
/// culling, and OpenVDB's meshToVolume computes a narrow band and propagates the closest
/// primitive, which is not exact for the deep interior cells the medial axis lives on.

#include <cstdint>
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

namespace detail {
struct BvhBuildNode;  ///< a node of TriangleBvh's binary build tree (triangle_bvh.cpp)
}  // namespace detail

/// Median-split tree collapsed to 4 children per node (leaves of ≤ 4 triangles). Each child is
/// bounded in single precision by its box (rounded outward, plus a small absolute margin), a
/// slab along its mean normal and a cylinder around that normal (radius enlarged to cover the
/// float evaluation), so the bounds only ever under-estimate distances: the culling is
/// conservative and the answer is the exact double precision minimum over all triangles.
/// Triangles are culled by their plane and in-plane bounding circle (in double) before the
/// exact test. Immutable after construction; queries are thread-safe.
class TriangleBvh {
 public:
  /// Builds the tree on `threads` workers (0 = hardware concurrency); the tree, and so every
  /// answer, does not depend on the thread count.
  explicit TriangleBvh(const TriangleMesh& mesh, int threads = 0);

  /// Exact closest point on the mesh to `p`: the triangle minimising the squared distance
  /// |closestPointOnTriangle(p, ·) − p|², ties broken by the smaller triangle index, so the
  /// answer does not depend on hints or traversal order. `hintTriangle` (≥ 0) seeds the search
  /// bound with the distance to that triangle (a neighbour's answer prunes most of the tree).
  ClosestHit closest(const Vec3& p, int hintTriangle = -1) const;
  /// Same with several hints (−1 entries ignored): the nearest hint seeds the bound.
  ClosestHit closest(const Vec3& p, const int* hints, int hintCount) const;

  /// Queries per closestPacket() call at most.
  static constexpr int kPacket = 4;
  /// closest(points[i], hints + 4·i, 4) for i < count ≤ kPacket, in one traversal of the tree
  /// for all of them (neighbouring points visit nearly the same nodes). Same results.
  void closestPacket(const Vec3* points, int count, const int* hints, ClosestHit* out) const;

  int triangleCount() const { return int(tris_.size()); }

 private:
  /// Four children (structure of arrays) and their references: ≥ 0 an inner node,
  /// < 0 a leaf ~(first << 3 | count), kEmpty an unused slot (its box is empty). Each child is
  /// bounded by its box, a slab along its mean normal and a cylinder around that normal; the
  /// query uses the largest of the three lower bounds.
  struct alignas(64) Node {
    float lo[3][4];
    float hi[3][4];
    float nx[4], ny[4], nz[4];  ///< slab normal per child (0 = no slab, no cylinder)
    float slo[4], shi[4];       ///< slab extent along the normal
    float cx[4], cy[4], cz[4];  ///< a point on the cylinder's axis (the normal through it)
    float rad[4];               ///< cylinder radius, as |(z − c) × n| (enlarged by margins)
    std::int32_t child[4];
  };
  /// What the culling of a triangle reads (one cache line).
  struct TriBound {
    Vec3 normal;    ///< unit normal (0 for a degenerate triangle)
    double offset;  ///< normal · a
    Vec3 center;    ///< bounding sphere: centroid
    double radius;  ///< bounding sphere radius (enlarged by margin_)
  };
  struct Tri {
    Vec3 a, b, c;
    int id;
  };
  static constexpr std::int32_t kEmpty = INT32_MIN;
  using BuildNode = detail::BvhBuildNode;
  struct Query;
  // The construction's steps, in order (see the constructor).
  void storeTriangles(const TriangleMesh& mesh, const std::vector<int>& order, int threads);
  void setChildBounds(Node& nd, int slot, const BuildNode& bn) const;
  void collapseToFourWide(const std::vector<BuildNode>& binary, int threads);
  void consider(Query& q, int slot) const;
  void seed(Query& q, const int* hints, int hintCount) const;
  void search(Query* qs, int count) const;

  std::vector<Node> nodes_;       ///< nodes_[0] is the root (when there are triangles)
  std::vector<TriBound> bounds_;  ///< in tree order
  std::vector<Tri> tris_;         ///< in tree order
  std::vector<int> slotOfTri_;    ///< mesh triangle → slot in tris_
  double margin_ = 0.0;           ///< absolute enlargement of the float boxes
  double scale_ = 0.0;            ///< max |coordinate| + extent of the mesh
};

}  // namespace ssv::approx
