#pragma once
/// \file
/// Convex decomposition of a render mesh for the `hull` baseline (world.h's CollisionMode::kHull):
/// vertex-clustering simplification, then HACD. Plain data in and out; no Bullet type appears
/// here (bullet/baseline_shapes.h turns the hulls into Bullet shapes).

#include <string>
#include <vector>

#include "ssv/geometry/result.h"
#include "ssv/geometry/triangle_mesh.h"
#include "ssv/geometry/types.h"

namespace ssv::sim {

/// Vertex-clustering simplification (Rossignac & Borrel 1993, "Multi-resolution 3D
/// approximations for rendering complex scenes") to at most `targetTriangles` triangles: the
/// bounding box is cut into cubic cells (n along the longest edge; the largest n whose result
/// has ≤ targetTriangles triangles, found by bisection over n ∈ [1, 1024]), the vertices of a
/// cell merge into the cell's input vertex nearest to their mean (so every output vertex is an
/// input vertex, on the surface), triangles with two corners in one cell are dropped and
/// duplicates (same three cells, either orientation) are kept once. The result may be
/// non-manifold; it is meant as the input of a convex decomposition, not for rendering.
/// Returns `mesh` unchanged when it already has ≤ targetTriangles triangles or targetTriangles
/// ≤ 0. Deterministic (sorting only; ties broken by the lowest index).
TriangleMesh simplifyByVertexClustering(const TriangleMesh& mesh, int targetTriangles);

/// Options of the convex decomposition: vertex-clustering simplification, then HACD (Bullet
/// extras; Mamou & Ghorbel 2009, "A simple and efficient approach for 3D mesh approximate
/// convex decomposition"). HACD normalises the mesh so that its bounding-box diagonal is
/// 2 · 1000 units; `concavity` and `connectDistance` are in those units (100 = 5 % of the
/// diagonal). The defaults are the ones of Bullet's ConvexDecompositionDemo / HACD's test
/// application, plus the simplification HACD 2 does before decomposing.
struct HullOptions {
  /// Triangle budget of simplifyByVertexClustering before HACD (≤ 0: none). HACD's cost grows
  /// faster than quadratically with the triangle count, so the budget bounds its time.
  int targetTriangles = 3000;
  int minClusters = 2;            ///< HACD's lower bound on the number of hulls
  double concavity = 100.0;       ///< HACD's maximum concavity (normalised units, see above)
  int maxVerticesPerHull = 100;   ///< vertices kept per convex hull
  double compacityWeight = 0.1;   ///< HACD's alpha
  double volumeWeight = 0.0;      ///< HACD's beta
  double connectDistance = 30.0;  ///< HACD's ccConnectDist: joins components closer than this
  /// HACD's "extra distance points": for each triangle, the triangle hit by a ray inward along
  /// its normal counts for its cluster's concavity (catches thin parts; O(n²) ray casts).
  bool addExtraDistPoints = true;
  /// Collision margin of each btConvexHullShape (m); not an input of the decomposition.
  double margin = 0.004;
};

/// Bump when decomposeConvexHulls' output changes for the same input and options (cache keys).
constexpr int kHullDecompositionVersion = 1;

/// Every HullOptions field that affects decomposeConvexHulls (not `margin`), with
/// kHullDecompositionVersion, as a stable string for cache keys.
std::string hullOptionsKey(const HullOptions& options);

/// The vertices of each convex hull of a decomposition (the input mesh's frame).
using ConvexHullSet = std::vector<std::vector<Vec3>>;

struct HullDecompositionResult {
  ConvexHullSet hulls;
  int simplifiedTriangles = 0;  ///< triangles given to HACD
  int simplifiedVertices = 0;
  double seconds = 0;  ///< wall time of simplification + HACD (diagnostic only)
};

/// Convex decomposition of `mesh` (any frame; the hulls are in the same frame): simplification
/// to options.targetTriangles, then HACD. Fails (one line) for an empty mesh or when HACD
/// produces no hull. Deterministic.
Result<HullDecompositionResult> decomposeConvexHulls(const TriangleMesh& mesh,
                                                     const HullOptions& options = {});

}  // namespace ssv::sim
