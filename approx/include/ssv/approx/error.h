#pragma once
/// \file
/// Approximation error of a set of SSVs against a mesh (Kim et al. eqs. 2–4), two-sided
/// Hausdorff distance and (optionally) volume IoU.

#include <cstdint>
#include <optional>
#include <vector>

#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

class TriangleBvh;

/// The union error: the mesh surface M against the surface ∂U of the union U of the SSVs, in
/// mesh units. See computeError for how each term is sampled.
struct UnionError {
  double epsilon = 0.0;      ///< ½(meshToSsv + ssvToMesh)
  double meshToSsv = 0.0;    ///< mean distance of the mesh vertices to ∂U
  double ssvToMesh = 0.0;    ///< area-uniform mean distance of the points of ∂U to M
  double hausdorff = 0.0;    ///< max of both directions (two-sided Hausdorff, sampled)
  std::int64_t samples = 0;  ///< samples on ∂U the ssvToMesh mean is over (0: not stated)
  double exposedArea = 0.0;  ///< area of ∂U the samples stand for, mesh units² (0: not stated)
  /// Max distance to M over the same samples of ∂U: for an enclosing fit, how far the union
  /// sticks out of the mesh (mesh units).
  double ssvToMeshMax = 0.0;
};

/// The error of an approximation (computeError), mesh units.
struct ApproximationError {
  double epsilon = 0.0;    ///< ½(ε₁+ε₂), eq. (2)
  double epsilon1 = 0.0;   ///< eq. (3): mean |d_i − r| of vertices to their SSV
  double epsilon2 = 0.0;   ///< eq. (4): mean distance of SSV samples to nearest region vertex
  double hausdorff = 0.0;  ///< two-sided Hausdorff between mesh vertices/samples and SSVs
  double bboxDiagonal = 0.0;
  std::optional<double> iou;  ///< volume IoU of the SSV union vs the mesh interior
  /// With iou: the fraction of the union's volume outside the mesh (same grid), in [0, 1].
  std::optional<double> outsideFraction;
  std::optional<UnionError> unionError;  ///< when ErrorOptions::computeUnion is set
};

struct ErrorOptions {
  /// Surface samples per SSV for ε₂ and Hausdorff, scaled by area; at least minSamples each.
  int samplesPerSSV = 2000;
  int minSamples = 64;
  std::uint64_t seed = 1;
  bool computeIoU = false;
  int iouGrid = 128;  ///< voxels along the longest bbox axis for the IoU
  bool computeHausdorff = true;
  bool computeUnion = true;  ///< fill ApproximationError::unionError
  /// Samples of the SSVs' surfaces drawn for the union mean (split by area, at least one per
  /// SSV; drawn apart from the ε₂ samples, and those not on ∂U dropped).
  int unionSamples = 60000;
};

/// Whether sample `p` (outward normal `n`) of SSV `j` lies on the surface of the union of
/// `ssvs` (boxes[k] = ssvBounds(ssvs[k])): not inside another SSV k (signed distance < −tol),
/// and, where it lies on another's surface too (|sd| ≤ tol), not where the two touch back to
/// back (the other's outward normal there opposes `n`: the union's interior, e.g. two slabs
/// sharing a face) nor where they coincide with a lower k (duplicates count once).
bool onUnionSurface(const std::vector<SSV>& ssvs, const std::vector<Aabb>& boxes, std::size_t j,
                    const Vec3& p, const Vec3& n, double tol);

/// Whether computeError can fill `iou` (a voxeliser is linked in).
bool iouAvailable();

/// `triangleRegion[t]` = index of the SSV approximating triangle t. A vertex belongs to the
/// region(s) of its triangles (counted once per region, as O_j in eq. 3).
///
/// - ε₁ (eq. 3): mean over all (region, vertex ∈ O_j) pairs of |d(v, core_j) − r_j|.
/// - ε₂ (eq. 4): M = samplesPerSSV · m samples in total, split over the SSVs in proportion to
///   their surface area (at least minSamples each), area-uniform on each SSV (sampleSurface,
///   seed derived from `seed` and j); each sample's distance to the nearest vertex of O_j
///   (k-d tree per region), averaged over all samples. An SSV with an empty region uses all
///   mesh vertices.
/// - ε = ½(ε₁ + ε₂) (eq. 2).
/// - hausdorff: the two-sided Hausdorff distance between the mesh surface M and the surface ∂U
///   of the union U of the SSVs, approximated on point sets: max of
///     (a) max over mesh vertices and triangle centroids x of |min_j sd_j(x)| — the distance
///         to ∂U under the usual min-composition of signed distances (exact outside U, and
///         inside U wherever the SSVs covering x do not overlap), and
///     (b) max over the ε₂ samples s that lie on ∂U (not strictly inside another SSV) of the
///         exact distance from s to the mesh triangles (TriangleBvh closest point).
///   Unlike ε it compares against the union of all SSVs, not each region's own SSV.
/// - unionError (when computeUnion is set): the mesh surface against ∂U, two-sided:
///     meshToSsv = mean over the mesh vertices x of |min_j sd_j(x)| (as in (a); exact outside U
///                 and where one SSV covers x, a lower bound inside overlaps),
///     ssvToMesh = area-uniform mean over ∂U of the exact distance to the mesh triangles (as in
///                 (b)): unionSamples area-uniform samples of the SSVs' surfaces of their own
///                 (split by area, at least one per SSV, each weighted by its SSV's area over
///                 that SSV's count), dropped where not on ∂U (onUnionSurface: the parts of an
///                 SSV buried in another, or pressed against another's face, do not count);
///     samples = the samples on ∂U that mean is over, exposedArea = the sum of their weights
///                 (an estimate of the area of ∂U),
///     epsilon = ½(meshToSsv + ssvToMesh), hausdorff = the two-sided maximum (the same value as
///     `hausdorff`). The score the pipeline's candidate decompositions are ranked by.
/// - iou, outsideFraction: only when computeIoU is set: volumeOverlap (voxelize.h) on an iouGrid
///   grid.
/// - bboxDiagonal: of the mesh; divide by it for the relative numbers.
///
/// `bvh` (optional): a TriangleBvh of `mesh` for the distances to the mesh (null: built here;
/// the answers are the same either way).
ApproximationError computeError(const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                                const std::vector<int>& triangleRegion,
                                const ErrorOptions& options = {}, const TriangleBvh* bvh = nullptr);

}  // namespace ssv::approx
