#pragma once
// Internal (not installed): exact closest-point transform of a closed, outward-oriented,
// edge-manifold triangle mesh on the interior cells of a grid by scan conversion of
// characteristic polyhedra (Mauch 2003, "Efficient algorithms for solving static
// Hamilton-Jacobi equations", ch. 5; Mauch & Breen), used by computeDistanceField.
//
// An interior point's closest surface point lies in the interior of a face, on an open edge or
// on a vertex, and the point then lies in that feature's characteristic polyhedron:
//  - face T (unit normal n): the prism {x : x projects into T, −Din ≤ (x − a)·n ≤ Dout}, on
//    both sides (with self-intersections an interior point can face a triangle's outer side);
//  - edge e of faces T1, T2 (not flat): the wedge of the points whose closest points on T1 and
//    on T2 both lie on e (Ericson's edge regions): inside the solid at a reflex edge, outside
//    at a convex one;
//  - vertex v: the cone {x : (x − v)·(w − v) ≤ 0 for every neighbour w} (v is the closest
//    point of every incident triangle), when it has an interior.
// Each polyhedron reaches as deep as a point could still have its closest point on the
// feature: a point y at depth t from the feature has d(y) ≥ t, while d(y) ≤ U(c) + |y − c| for
// any cell centre c, with U(c) the distance to the nearest exterior cell centre along the axes
// (the segment to it crosses the surface), so a depth where U + |y − c| < t for every point of
// the cross-section ends it (the segment from a point to its closest point stays in the
// region). Every polyhedron is convex and enlarged by a margin far above rounding, so every
// interior cell centre lies in the polyhedron of its closest feature. Each cell takes, over
// the triangles of the polyhedra containing it (a face: itself; an edge: both faces; a vertex:
// all incident faces), the minimum of the same squared distance TriangleBvh::closest
// minimises (closestPointOnTriangle in double), ties to the smaller triangle index, so the
// answer is TriangleBvh's. Edges and vertices farther than the best face so far are skipped.
//
// Cost: proportional to the features and to the volume their polyhedra sweep (a few times the
// interior on organic meshes), against a tree search per cell; no hints. OpenVDB's
// meshToVolume uses such polyhedra only in a narrow band around the surface and propagates the
// rest, which is not exact in the deep interior where the medial axis lies.
#include <cstdint>
#include <vector>

#include "ssv/approx/voxelize.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx::detail {

/// Where scanConvertClosestPoints writes, per interior cell (arrays of interiorCount entries).
struct ClosestPointOutput {
  double* distanceSquared;  ///< +∞ where no polyhedron reached
  Vec3* point;              ///< closest point (unset where no polyhedron reached)
  std::int32_t* triangle;   ///< triangle index, −1 where no polyhedron reached
};

/// Closest-point transform of `mesh` for the interior cells of `grid` (interiorIndex: per grid
/// cell the interior index or −1; `interiorCount` interior cells) into `out`. Returns false,
/// writing nothing, when the mesh is outside the method's preconditions: an edge not shared by
/// exactly two triangles in opposite directions, a degenerate or sliver triangle (twice its area
/// below 1e-10 × its longest edge², or non-finite), or two faces folded onto each other at an edge.
/// Otherwise cells no polyhedron reached (none are expected) are left with triangle −1 for the
/// caller to query otherwise. Threads: z-bands of the grid; the result does not depend on their
/// number.
bool scanConvertClosestPoints(const TriangleMesh& mesh, const GridSpec& grid,
                              const std::vector<std::int32_t>& interiorIndex, int interiorCount,
                              int threads, const ClosestPointOutput& out);

}  // namespace ssv::approx::detail
