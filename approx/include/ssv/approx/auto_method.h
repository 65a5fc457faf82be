#pragma once
/// \file
/// The automatic method (RegionMethod::kAuto, kSlabs) as one stage: on a machined part the
/// candidate decompositions (the medial result, one SSV per component, the k-means baseline,
/// slab and section stacks: decomposition_candidates.h) are scored by the union error
/// (union_score.h), the best is picked (pickDecomposition), edited with the other candidates'
/// SSVs (editAgainstUnion), refined (refineAgainstUnion) and its farthest point repaired
/// (repairFarthest). On an organic mesh (AutoMethodOptions::organic) the medial result is
/// edited with the component and k-means SSVs only.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ssv/approx/decomposition_candidates.h"
#include "ssv/approx/fit.h"
#include "ssv/approx/union_score.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

struct AutoMethodOptions {
  /// The automatic method tries all the candidates when planarPatchFraction ≥ this (0:
  /// always) and refines and repairs the winner.
  double minPlanarFraction = 0.2;
  /// Below minPlanarFraction (an organic mesh): the medial, component (with several components)
  /// and k-means candidates only (the k-means one, mostly the edit's pool, fitted with fewer
  /// evaluations), scored with per-SSV samples (UnionScoreOptions::perSSVSamples, cached, at
  /// most 3000 per mesh area), and the winner edited by additions only (no removals, no
  /// refinement or repair). False (the default): the medial result as it is. Costs about a
  /// tenth more time on organic meshes; docs/results.md has its errors.
  bool organic = false;
  int maxSSVs = 20;  ///< candidates' SSV budget: max(this, the medial count) at most
  /// The fewest-SSV candidate with ε_union/diag ≤ goodEpsilon and coarse IoU ≥ goodIoU wins
  /// (fewer SSVs are cheaper to simulate); without one, the lowest score.
  double goodEpsilon = 0.008;
  double goodIoU = 0.9;
  int refinePasses = 2;  ///< refineAgainstUnion sweeps over the winner (0 = none)
  /// editAgainstUnion's additions to the winner from the medial, component and k-means SSVs
  /// (0 = no edit), before the refinement.
  int editMoves = 8;
  /// repairFarthest's rounds on the refined winner (0 = none) and its extra Hausdorff weight
  /// (a larger weight trades IoU for Hausdorff; docs/results.md).
  int repairRounds = 24;
  double repairWeight = 0.2;
  UnionScoreOptions score;
};

/// Index of the winner among scored candidates (AutoMethodOptions' rule; ties to the lower index).
int pickDecomposition(const std::vector<Decomposition>& candidates, double bboxDiagonal,
                      const AutoMethodOptions& options);

/// What the automatic stage starts from, prepared once by approximate().
struct AutoMethodInput {
  double diagonal = 0.0;        ///< the mesh's bounding-box diagonal, mesh units
  std::vector<int> components;  ///< connectedComponents of the mesh, one label per triangle
  int componentCount = 0;
  /// The medial candidate (kAuto): its fits and triangle labels; empty for kSlabs.
  std::vector<FitResult> medialFits;
  std::vector<int> medialRegions;
  /// A machined part (kAuto) or kSlabs: the slab and section stacks among the candidates,
  /// the winner refined and repaired; false (kAuto on an organic mesh): see
  /// AutoMethodOptions::organic.
  bool stacks = true;
  int budget = 0;          ///< the candidates' SSV budget (MedialSegmentationOptions::maxSSVs, else
                           ///< AutoMethodOptions::maxSSVs)
  FitOptions fit;          ///< the fits of the component and k-means candidates
  std::uint64_t seed = 1;  ///< k-means++ seeding of the k-means candidates
  int threads = 0;         ///< worker threads (0 = all); the result does not depend on it
  /// Optional, shared with other stages (null: made here; the result is the same): a
  /// TriangleBvh of the mesh and its MeshSolid (voxelize.h), which must outlive the call.
  std::shared_ptr<const TriangleBvh> bvh;
  const MeshSolid* solid = nullptr;
};

/// The decomposition the automatic stage keeps.
struct AutoMethodResult {
  /// "medial", "components", "kmeans", "slabs" or "sections", with "+edit" when the edit or
  /// the repair added or removed SSVs.
  std::string name;
  std::vector<SSV> ssvs;
  std::vector<int> triangleRegion;  ///< one per triangle, into ssvs
  /// True when the medial candidate won unedited: ssvs[j] is medial region j's SSV (refined),
  /// and the medial regions, fits and medial axis still describe the result.
  bool medialRegionsKept = false;
};

/// Runs the automatic stage on `mesh` (closed, oriented): candidates, scoring, the pick, the
/// repair. Deterministic. `input.medialFits` empty: slab and section stacks only (kSlabs).
AutoMethodResult chooseDecomposition(const TriangleMesh& mesh, const AutoMethodInput& input,
                                     const AutoMethodOptions& options);

}  // namespace ssv::approx
