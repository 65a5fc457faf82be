#pragma once
/// \file
/// Exact interior distance field with closest-point (feature) transform on a regular grid
/// (Kim et al. §4.1; the basis of the distance-field medial axis of Foskey et al. 2003).

#include <cstdint>
#include <vector>

#include "ssv/approx/voxelize.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

struct DistanceFieldOptions {
  /// Cells along the longest axis of the mesh's bounding box. Default 128.
  int grid = 128;
  /// Empty cells added around the bounding box on every side. Default 1.
  int padCells = 1;
  /// Worker threads (0 = all cores, workerCount in parallel.h). The result does not depend on it.
  int threads = 0;
  /// Closest points by scan conversion of characteristic polyhedra (Mauch 2003: per face a
  /// prism, per edge a wedge, per vertex a cone, each cell evaluating only the triangles of the
  /// polyhedra that contain it) where the mesh allows it (closed, edge-manifold, consistently
  /// oriented, no degenerate and no buried faces) and a cost model expects it to pay (at least
  /// 500 triangles and fewer than 0.27 per interior cell). Elsewhere, and with false, a BVH
  /// search per cell (TriangleBvh). Both give the same answers (the exact minimum over all
  /// triangles, ties to the smaller index; cells exactly on the surface may name another of the
  /// triangles meeting there). Where chosen, the polyhedra are the faster
  /// (docs/results.md, "Implementation measurements"). Default true.
  bool scanConversion = true;
};

/// For every grid cell whose centre lies inside the closed mesh: the exact Euclidean distance
/// to the surface and the closest surface point (and its triangle).
struct DistanceField {
  GridSpec grid;
  /// Per grid cell: index into the interior arrays below, or −1 for outside cells.
  std::vector<std::int32_t> interiorIndex;
  std::vector<std::int64_t> cell;             ///< interior → linear grid cell index (increasing)
  std::vector<double> distance;               ///< interior → distance to the surface (mesh units)
  std::vector<Vec3> closestPoint;             ///< interior → closest point on the surface
  std::vector<std::int32_t> closestTriangle;  ///< interior → triangle containing it
  /// Whether the characteristic polyhedra computed it (DistanceFieldOptions::scanConversion),
  /// else the BVH search. The values are the same either way.
  bool byPolyhedra = false;

  int interiorCount() const { return int(cell.size()); }
  /// Interior index of cell (i,j,k), −1 if outside the grid or not interior.
  int at(int i, int j, int k) const {
    if (i < 0 || j < 0 || k < 0 || i >= grid.nx || j >= grid.ny || k >= grid.nz) return -1;
    return interiorIndex[std::size_t(grid.index(i, j, k))];
  }
};

/// Computes the interior (by exact winding numbers, voxelizeInterior) and, for each interior
/// cell centre, the exact closest point on the mesh: by characteristic polyhedra where the
/// mesh allows (DistanceFieldOptions::scanConversion), else using a triangle BVH
/// (TriangleBvh: ties go to the smaller triangle index, so the answer does not depend on the
/// search order). Each BVH query is seeded with the closest triangles of its already computed
/// neighbours in the same z-slice (the nearest of them bounds the search, usually exactly), and
/// runs of up to TriangleBvh::kPacket cells of a row share one traversal
/// (TriangleBvh::closestPacket); z-slices are distributed over threads, and the result is identical
/// for any thread count. Faces buried inside a union of overlapping or self-intersecting
/// components are not boundary and are skipped: a face whose 27 surrounding cells are all
/// interior is buried when the winding number (windingNumbers) 10⁻³ cells outside it along its
/// normal is neither 0 nor −1, i.e. the interior lies on both of its sides (the walls of gaps
/// and tunnels narrower than a cell stay). The mesh should be closed and consistently oriented.
/// `solid` (optional): a MeshSolid of `mesh` shared with other stages (null: made here; the
/// same field).
DistanceField computeDistanceField(const TriangleMesh& mesh,
                                   const DistanceFieldOptions& options = {},
                                   const MeshSolid* solid = nullptr);

}  // namespace ssv::approx
