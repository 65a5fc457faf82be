#pragma once
/// \file
/// Joint refinement of all SSVs of an approximation against the union error with a volume term
/// (as Sphere-Meshes, Thiery et al. 2013, and the medial skeletal diagram, Guo et al. 2024).
/// Enclosing fits (encloseMesh) are in enclose.h, included here.
///
/// The refinement is a damped Gauss–Newton (Levenberg–Marquardt) descent on a sum of squared
/// signed distances, all SSVs' parameters at once: points (centre, radius), segments (both ends,
/// radius), rectangles (centre, frame rotation, half-extents, radius). Its residuals, each
/// standing for a share of its term's mean:
/// - mesh → union: per mesh vertex x, min_j sd_j(x) (the active SSV moves);
/// - union → mesh: per area-uniform sample p of the union's exposed surface (onUnionSurface),
///   |p − closest mesh point| (the sample's SSV moves);
/// - volume: per cell centre y of a coarse grid, inside the mesh and outside the union,
///   min_j sd_j(y) (the nearest SSV grows over it); outside the mesh and inside SSV j, −sd_j(y)
///   for every such j (each shrinks off it).
/// Every residual depends on one SSV's parameters, so the normal equations are block diagonal
/// (one block of at most 9 per SSV) and each step solves them block by block; the SSVs are
/// coupled through the union (which SSV is active, which samples are exposed), re-evaluated at
/// every trial point, and the step is kept only when the joint objective falls.

#include <cstdint>
#include <vector>

#include "ssv/approx/enclose.h"
#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

class MeshSolid;

class TriangleBvh;

struct RefineOptions {
  bool enabled = true;        ///< run the stage (`ssv approximate --no-refine`: false)
  int iterations = 12;        ///< Levenberg–Marquardt iterations at most
  int maxVertices = 6000;     ///< mesh vertices for the mesh → union residuals (strided subset)
  int unionSamples = 6000;    ///< SSV surface samples per evaluation (split by area)
  int grid = 40;              ///< cells along the longest bbox axis of the volume term's grid
  double volumeWeight = 3.0;  ///< weight of the volume term's mean against each surface term's
  /// Largest move of any core point or radius in one step, as a fraction of the bbox diagonal.
  double maxStep = 0.02;
  /// Weight of the mesh → union residuals of vertices outside the union (uncovered), over those
  /// inside; > 1 leans the fit towards covering the mesh (encloseMesh then grows less).
  double uncoveredWeight = 1.0;
  /// Reach of the sliver term, as a fraction of the diagonal: an exposed SSV sample facing
  /// another SSV's face across a gap narrower than this (and than its distance to the mesh) has
  /// the gap as its residual, so touching SSVs (stacked slabs) stay closed.
  double contactTolerance = 0.02;
  std::uint64_t seed = 1;  ///< sampling seed
  int threads = 0;         ///< workers (0 = all cores); the result does not depend on it
};

struct RefineResult {
  std::vector<SSV> ssvs;         ///< the refined SSVs (same count, kinds and order as the input)
  double objectiveBefore = 0.0;  ///< the joint objective (mean squared residual, mesh units²)
  double objectiveAfter = 0.0;   ///< … of `ssvs` (≤ objectiveBefore)
  int iterations = 0;            ///< accepted steps
};

/// Refines `ssvs` jointly against `mesh` (closed or not; the volume term classifies the grid by
/// voxelizeInterior). Deterministic for any thread count: fixed sample seeds, sums reduced in a
/// fixed order. Returns the input unchanged (objectiveAfter = objectiveBefore) when no step
/// lowers the objective, or when `ssvs` or the mesh is empty. `bvh` (optional): a TriangleBvh
/// of `mesh` for the distances to the mesh (null: built here; the result is the same); `solid`
/// (optional): a MeshSolid of `mesh` for the volume term's grid (null: made here; the same).
RefineResult refineJointly(const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                           const RefineOptions& options = {}, const TriangleBvh* bvh = nullptr,
                           const MeshSolid* solid = nullptr);

}  // namespace ssv::approx
