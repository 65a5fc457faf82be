#pragma once
/// \file
/// The generalized winding number of a triangle soup (Jacobson, Kavan, Sorkine-Hornung 2013):
/// w(q) = Σ Ω_t(q) / 4π over the triangles, Ω_t the signed solid angle triangle t subtends at q.
/// It is 1 inside and 0 outside a closed outward-oriented mesh and degrades gracefully for open
/// meshes, overlapping parts, internal faces and non-manifold edges, so `|w| ≥ ½` defines a solid
/// for any soup. Evaluated hierarchically (Barill, Dickson, Schmidt, Levin, Jacobson 2018): a
/// bounding-volume hierarchy over the triangles whose nodes far from the query (distance ≥ β times
/// the node's radius) contribute by their dipole expansion to second order, the others exactly.

#include <cstdint>
#include <vector>

#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

/// Hierarchical evaluator of the generalized winding number of one mesh (a copy of its
/// triangles is kept; the mesh may be discarded). Triangles need not be consistent, closed or
/// manifold; degenerate ones contribute nothing. Thread-safe for concurrent queries.
class FastWindingNumber {
 public:
  /// Builds the hierarchy (O(T log T)); `beta` is the far-field ratio (node centre farther than
  /// beta · node radius → dipole term), 2 as in Barill et al.; larger is more exact and slower.
  explicit FastWindingNumber(const TriangleMesh& mesh, double beta = 2.0);

  /// w(q), dimensionless: ≈ 1 inside an outward-oriented closed mesh, ≈ 0 outside, ½ on its
  /// surface. Deterministic for a given mesh and q. Non-finite q gives 0.
  double at(const Vec3& q) const;

  /// w(q) by the exact sum over all triangles (O(T), for tests and small meshes).
  double exact(const Vec3& q) const;

  int numTriangles() const { return int(tris_.size()); }

 private:
  struct Tri {
    Vec3 a, b, c;
  };
  /// What a query reads first (centre, far-field threshold, links) leads; the moments, read
  /// only for a far node, follow.
  struct Node {
    Vec3 center;        ///< area-weighted centroid of the node's triangles
    double farRadius2;  ///< (beta · radius)², radius = max distance from center to a vertex
    int begin, end;     ///< triangle range [begin, end) in tris_
    int left, right;    ///< children, -1 for a leaf
    double trace;       ///< trace of `second`, mesh units³
    Vec3 areaNormal;    ///< Σ area · unit normal (½ Σ cross products), mesh units²
    Mat3 second;        ///< Σ (area · normal)_i (centroid − center)_j, mesh units³
  };

  struct BuildState;
  void build(int id, int begin, int end, BuildState& state);

  std::vector<Tri> tris_;
  std::vector<Node> nodes_;
  double beta_;
};

/// Signed solid angle (steradians, in [−2π, 2π]) the triangle (a, b, c) subtends at q: positive
/// when q sees the triangle's vertices clockwise, i.e. q is on the side opposite its
/// counter-clockwise normal (inside an outward-oriented mesh). Van Oosterom–Strackee formula.
double triangleSolidAngle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& q);

/// True when every edge of `mesh` is used by exactly two triangles traversing it in opposite
/// directions (closed, edge-manifold, consistently oriented): there the winding number is an
/// integer off the surface and equals the count along any ray, so voxelize.h classifies by rays.
bool isClosedConsistent(const TriangleMesh& mesh);

}  // namespace ssv::approx
