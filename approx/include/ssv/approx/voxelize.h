#pragma once
/// \file
/// Regular voxel grids and inside/outside classification of any triangle soup by its winding
/// number: exact counts along axis-parallel rays (one ray per (y,z) column through the cell
/// centres) where the mesh is closed and consistent (the generalized winding number is then that
/// integer), the generalized winding number (winding_number.h) otherwise. Used by the distance
/// field (Kim et al. §4.1), the union scorer and by the volume IoU of an approximation.

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

/// A regular grid of cubic cells. Cell (i,j,k) has its centre at
/// origin + ((i+0.5)h, (j+0.5)h, (k+0.5)h); linear index i + nx·(j + ny·k).
struct GridSpec {
  Vec3 origin = Vec3::Zero();  ///< corner of cell (0,0,0), mesh units
  double cellSize = 1.0;       ///< h, mesh units
  int nx = 0, ny = 0, nz = 0;  ///< cells per axis

  std::int64_t cellCount() const { return std::int64_t(nx) * ny * nz; }
  std::int64_t index(int i, int j, int k) const {
    return std::int64_t(i) + std::int64_t(nx) * (std::int64_t(j) + std::int64_t(ny) * k);
  }
  Vec3 center(int i, int j, int k) const {
    return origin + cellSize * Vec3(i + 0.5, j + 0.5, k + 0.5);
  }
  /// Cell coordinates of linear index `c`.
  void coords(std::int64_t c, int* i, int* j, int* k) const {
    *i = int(c % nx);
    *j = int((c / nx) % ny);
    *k = int(c / (std::int64_t(nx) * ny));
  }
};

/// Grid covering `box` with `cellsAlongLongest` cells across the longest axis of the box and
/// `padCells` extra cells on every side; the box is centred in the grid. Requires a non-empty
/// box and cellsAlongLongest ≥ 1 (degenerate boxes get a cell size from the longest axis, or 1).
GridSpec makeGridSpec(const Aabb& box, int cellsAlongLongest, int padCells = 1);

/// Occupancy per cell (1 = inside), in GridSpec linear order.
struct VoxelGrid {
  GridSpec grid;
  std::vector<std::uint8_t> inside;
  std::int64_t insideCount = 0;
};

/// Classifies every cell centre of `grid` as inside/outside `mesh` by the winding number along
/// the +x ray through the column's (y,z) centre: each triangle whose YZ projection contains the
/// centre contributes ±1 (sign of its normal's x component) to the cells beyond its crossing.
/// Containment uses exact integer orientation tests on coordinates snapped to a lattice of
/// h/2^20 with a symbolic perturbation (Simulation of Simplicity) of the query point, so shared
/// edges and vertices are counted exactly once and the result is exact for the snapped mesh.
/// Inside = winding number ≠ 0 (a union for overlapping or nested components).
/// A mesh that is not closed and consistent (isClosedConsistent: open, non-manifold, internal
/// faces, inconsistent orientation) is classified instead by its generalized winding number at
/// the cell centres (FastWindingNumber): inside = |w| ≥ ½, on all cores, deterministic.
VoxelGrid voxelizeInterior(const TriangleMesh& mesh, const GridSpec& grid);

class FastWindingNumber;

/// The solid of one mesh for the inside tests of this header, for callers that test the same
/// mesh in several stages (approximate(): the sheets, the distance field, the refinement, the
/// union score): whether it is closed and consistent (isClosedConsistent, which picks the rule)
/// is decided once, and its generalized winding number (FastWindingNumber) is built on first use,
/// thread-safe. Holds a reference: the mesh must outlive it, unchanged.
class MeshSolid {
 public:
  explicit MeshSolid(const TriangleMesh& mesh);
  ~MeshSolid();
  MeshSolid(const MeshSolid&) = delete;
  MeshSolid& operator=(const MeshSolid&) = delete;

  const TriangleMesh& mesh() const { return mesh_; }
  /// isClosedConsistent(mesh()): rays decide when true, the winding number otherwise.
  bool closedConsistent() const { return closed_; }
  /// The mesh's winding-number tree (default beta), built on the first call.
  const FastWindingNumber& winding() const;
  /// voxelizeInterior(*this, grid), kept for the next call with the same grid (one grid is
  /// kept: the union scorers' coarse one, shared by the automatic stage and the refinement).
  std::shared_ptr<const VoxelGrid> sharedInterior(const GridSpec& grid) const;

 private:
  const TriangleMesh& mesh_;
  bool closed_;
  mutable std::once_flag built_;
  mutable std::unique_ptr<FastWindingNumber> winding_;
  mutable std::mutex interiorMutex_;
  mutable std::shared_ptr<const VoxelGrid> interior_;
};

/// voxelizeInterior(solid.mesh(), grid): the same cells, with the solid's shared state.
VoxelGrid voxelizeInterior(const MeshSolid& solid, const GridSpec& grid);

/// windingNumbers(solid.mesh(), grid, points): the same numbers, with the solid's shared state.
std::vector<int> windingNumbers(const MeshSolid& solid, const GridSpec& grid,
                                const std::vector<Vec3>& points);

/// Winding numbers of `mesh` at `points` by the rule of voxelizeInterior (the +x ray from
/// −∞ to the point, the point's (y,z) snapped to the lattice of `grid`, containment exact with
/// the same symbolic perturbation; each crossing before the point adds −sign(n_x)): +1 inside
/// an outward-oriented closed mesh, 0 outside, the overlap count for overlapping components.
/// The crossing abscissae are rounded, so points within rounding of the surface may go either
/// way. `grid` should cover the mesh (points beyond its (y,z) range get 0); non-finite points
/// get 0. A mesh that is not closed and consistent gets its generalized winding number rounded
/// to the nearest integer instead. Cost: one pass over the triangles, then per point the triangles
/// of its column.
std::vector<int> windingNumbers(const TriangleMesh& mesh, const GridSpec& grid,
                                const std::vector<Vec3>& points);

/// windingNumbers' rule for a mesh that is not closed and consistent: `winding` (its
/// FastWindingNumber) at each point rounded to the nearest integer, on all cores.
std::vector<int> soupWindingNumbers(const FastWindingNumber& winding,
                                    const std::vector<Vec3>& points);

/// The cells of `grid` whose centre is inside (signed distance ≤ 0) one of `ssvs`: the union's
/// occupancy, in GridSpec linear order. Deterministic; cost per SSV the cells of its bounds.
VoxelGrid voxelizeSSVs(const std::vector<SSV>& ssvs, const GridSpec& grid);

/// The union U of some SSVs against the interior M of a mesh, by volume (cell counts).
struct VolumeOverlap {
  double iou = 0.0;              ///< |U ∩ M| / |U ∪ M| (0 when both are empty)
  double outsideFraction = 0.0;  ///< |U \ M| / |U|: how much of the union sticks out (0: empty U)
};

/// volumeIoU and the outside fraction of the same grid.
VolumeOverlap volumeOverlap(const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                            int gridCells = 96);

/// Volume intersection-over-union of the union of `ssvs` and the interior of `mesh`, measured
/// on cell centres of a grid with `gridCells` cells along the longest axis of the bounding box
/// of mesh and SSVs. Deterministic. Returns 0 when both are empty.
double volumeIoU(const TriangleMesh& mesh, const std::vector<SSV>& ssvs, int gridCells = 96);

}  // namespace ssv::approx
