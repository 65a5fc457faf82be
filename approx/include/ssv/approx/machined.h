#pragma once
/// \file
/// Machined parts (issue 21): candidate decompositions scored by the union error. A box is a
/// stack of rectangle SSVs (slabs), a plate one thin rectangle, a shaft a stack of strips; each
/// slab is the SSV inscribed in the box bounding the part's cross-section over the slab, so the
/// union stays inside the part's flat faces (its radius is half the box's smallest side, not
/// eq. (1)'s mean). Section slabs (SectionVolume) split each slab's cross-section into
/// rectangles of the part's interior, so holes and gaps stay empty. approximate()'s automatic
/// method scores these, the medial result, one SSV per component and the k-means baseline with
/// UnionScorer, keeps the best, edits it with the other candidates' SSVs (editAgainstUnion),
/// refines it (refineAgainstUnion) and repairs its farthest point (repairFarthest).

#include <memory>
#include <string>
#include <vector>

#include "ssv/approx/voxelize.h"
#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

/// Area fraction of `mesh` in planar patches: edge-connected triangles whose normals agree
/// within 1° with their neighbour's, counted when a patch holds at least 0.2 % of the area.
/// The 13 CGAL machined parts of issue 21 give 0.29 (helmet) to 1 (cube-meshed); the organic
/// meshes of data/meshes at most 0.12 (hand; bunny00 0.03).
double planarPatchFraction(const TriangleMesh& mesh);

/// The SSV touching all six faces of the box center + frame·[−h, h] (frame: orthonormal
/// columns; h ≥ 0, half extents along them): radius the smallest half extent, the core in the
/// plane of the other two axes, inset by the radius (an LSS or PSS when those are as small).
SSV inscribedSSV(const Vec3& center, const Mat3& frame, const Vec3& halfExtents);

/// A part's frame (orthonormal columns, right-handed): the normal of the largest total area
/// of triangles (normals within 2° grouped, either sign), then the largest-area normal
/// perpendicular to it (within 2°), then their cross product. A missing axis is taken from
/// `fallback` (e.g. the PCA axes), made orthogonal.
Mat3 dominantFrame(const TriangleMesh& mesh, const std::vector<int>& triangles,
                   const Mat3& fallback);

/// `n` ≥ 1 slabs of equal thickness across frame column `axis` of the part `triangles`: slab i
/// is the inscribedSSV of the box bounding (in `frame`) the triangles clipped to the slab.
/// Empty slabs (gaps along the axis) give no SSV.
std::vector<SSV> slabStack(const TriangleMesh& mesh, const std::vector<int>& triangles,
                           const Mat3& frame, int axis, int n);

/// The interior of a part (`triangles`, closed) on a grid aligned with `frame`, for slab stacks
/// that follow the part's cross-sections: a slab's section is split into rectangles of inside
/// cells, so holes, gaps and notches of the section stay empty (a washer's slab becomes four
/// strips around its hole, not one plate across it).
class SectionVolume {
 public:
  /// `cells` along the part's longest extent in `frame` (plus one cell of padding).
  SectionVolume(const TriangleMesh& mesh, const std::vector<int>& triangles, const Mat3& frame,
                int cells = 64);
  /// Inside cells of the part (0: too thin for the grid; sectionSlabs then gives nothing).
  std::int64_t insideCount() const { return voxels_.insideCount; }
  /// `n` ≥ 1 slabs of equal thickness across frame column `axis` (the part's extent along it,
  /// as slabStack). A cell of slab i's section is occupied when it is inside in at least half
  /// of the slab's cell layers (the layer nearest the slab's middle when no cell centre lies in
  /// it). Greedy, up to `maxPerSlab` times: the largest rectangle of occupied cells not yet
  /// taken (ties to the lowest cell index), kept while it holds at least `minFraction` of the
  /// section's cells; each rectangle × the slab is a box, and the SSV its inscribedSSV.
  std::vector<SSV> sectionSlabs(int axis, int n, int maxPerSlab, double minFraction = 0.04) const;

 private:
  Mat3 frame_;
  double lo_[3], hi_[3];  // the part's extent along the frame axes
  VoxelGrid voxels_;      // of the part mapped to frame coordinates
};

/// Each triangle's SSV: the one whose surface is nearest its centroid (|signed distance|,
/// ties to the lower index). `ssvs` must not be empty.
std::vector<int> nearestSSVRegions(const TriangleMesh& mesh, const std::vector<SSV>& ssvs);

struct UnionScoreOptions {
  int samples = 6000;          ///< SSV surface samples in total (by area, at least 16 per SSV)
  int maxVertices = 3000;      ///< mesh vertices for the mesh → union mean (strided subset)
  int grid = 48;               ///< cells along the longest bbox axis of the coarse IoU grid
  double volumeWeight = 0.05;  ///< score = ε_union / diagonal + volumeWeight · (1 − IoU)
  /// … + hausdorffWeight · hausdorff / diagonal: the worst distance in the choice between
  /// candidates. Larger weights trade IoU for Hausdorff (on the CAD set of docs/results.md 0.15
  /// picks k-means on fandisk, IoU 0.60 → 0.51); the winner's worst point is then repaired by
  /// repairFarthest (MachinedOptions::repairWeight).
  double hausdorffWeight = 0.1;
  std::uint64_t seed = 1;  ///< sampling seed
};

struct UnionScore {
  double epsilon = 0.0;  ///< ε_union (computeError's definition, on fewer points), mesh units
  double iou = 0.0;      ///< volume IoU on the coarse grid (the mesh's box padded by grid/8 cells)
  double score = 0.0;    ///< see UnionScoreOptions::volumeWeight
  double hausdorff = 0.0;  ///< max over the same points of both halves, mesh units
  /// Where `hausdorff` is attained: a sample of SSV `farthestSSV`'s surface (it sticks out of
  /// the mesh), or with farthestSSV = −1 a mesh vertex (far from the union).
  Vec3 farthestPoint = Vec3::Zero();
  int farthestSSV = -1;
};

/// Cheap, deterministic union error of candidate SSV sets against one mesh (the BVH, vertex
/// subset and interior grid are built once). Thread-safe after construction.
class UnionScorer {
 public:
  explicit UnionScorer(const TriangleMesh& mesh, const UnionScoreOptions& options = {});
  ~UnionScorer();
  UnionScore score(const std::vector<SSV>& ssvs) const;

 private:
  struct Data;
  std::unique_ptr<Data> d_;
};

/// `s` with its radius times `radiusFactor` and its core scaled by `coreFactor` about the
/// core's centre (a PSS's core is a point: unchanged).
SSV scaledSSV(const SSV& s, double radiusFactor, double coreFactor);

/// Greedy refinement against the union error (the "joint refinement"): sweeps over the
/// SSVs in order, trying radius × (1 ± step) and core × (1 ± step) for each and keeping a move
/// that lowers scorer.score; `passes` sweeps, the step halved after each. Deterministic.
/// `score` holds the score of `ssvs` on entry and of the result on return.
std::vector<SSV> refineAgainstUnion(const UnionScorer& scorer, std::vector<SSV> ssvs,
                                    UnionScore* score, int passes = 2, double step = 0.15);

/// Greedy edit of `ssvs` against the union error: while below `budget` SSVs, adds the SSV of
/// `pool` that lowers scorer.score most (ties to the lower pool index), then drops, one at a
/// time in order, each SSV whose removal lowers the score. Stops when no move helps; at most
/// `maxMoves` additions. `score` holds the score of `ssvs` on entry and of the result on
/// return. Pool entries are scored on `threads` (0 = all) and picked in pool order, so the
/// result does not depend on the thread count. `moves` (optional) receives the number of
/// additions plus removals made.
std::vector<SSV> editAgainstUnion(const UnionScorer& scorer, std::vector<SSV> ssvs,
                                  const std::vector<SSV>& pool, int budget, UnionScore* score,
                                  int maxMoves = 8, int threads = 0, int* moves = nullptr);

/// `s`'s core shortened (`factor` < 1) or lengthened (> 1) along its core axis `axis` (0: a
/// line's segment or a rectangle's edge0, 1: edge1) at the end nearer `p`, the other end fixed;
/// a PSS (or an axis it does not have) is returned unchanged.
SSV trimmedSSV(const SSV& s, int axis, const Vec3& p, double factor);

/// Greedy repair of the union's farthest point (the Hausdorff distance of `score`), at most
/// `rounds` times: when it is on SSV j's surface, trials are j's radius × 0.9, 0.75, 0.6, its
/// core trimmed at that end (trimmedSSV × 0.9, 0.75, 0.6 per axis) and j removed; when it is a
/// mesh vertex, the SSV nearest it grown (radius × 1.1, 1.25, trimmedSSV × 1.1, 1.25) and, below
/// `budget`, the 8 SSVs of `pool` nearest it added. The trial with the lowest score +
/// extraWeight · hausdorff / diagonal is kept when that is lower than the current set's; stops
/// otherwise. Trials are scored on `threads` (0 = all) and picked in order (deterministic).
/// `score` holds the score of `ssvs` on entry and of the result on return; `moves` (optional)
/// receives the number of SSVs added plus removed.
std::vector<SSV> repairFarthest(const UnionScorer& scorer, std::vector<SSV> ssvs,
                                const std::vector<SSV>& pool, int budget, UnionScore* score,
                                double diagonal, double extraWeight, int rounds = 12,
                                int threads = 0, int* moves = nullptr);

struct MachinedOptions {
  /// The automatic method tries the candidates when planarPatchFraction ≥ this (0: always).
  double minPlanarFraction = 0.2;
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
  /// (on the CAD set of docs/results.md 0.3 would trade helmet's IoU 0.81 for 0.74).
  int repairRounds = 24;
  double repairWeight = 0.2;
  UnionScoreOptions score;
};

/// One candidate decomposition of a mesh.
struct Decomposition {
  std::string name;  ///< "medial", "components", "kmeans", "slabs", "sections"
  std::vector<SSV> ssvs;
  std::vector<int> triangleRegion;  ///< one per triangle, into ssvs
  UnionScore score;
};

/// Slab-stack candidates of a mesh for frames × axes × slab counts, at most `budget` SSVs each:
/// per connected component (`components`: one label per triangle) its dominant frame and the
/// PCA frame `pcaFrames[c]`, each component's slab count in proportion to its bounding-box
/// extent along the axis (at least 1). "slabs": slabStack; "sections": SectionVolume's
/// sectionSlabs with 1–8 rectangles per slab (a component too thin for its grid: slabStack).
std::vector<Decomposition> slabDecompositions(const TriangleMesh& mesh,
                                              const std::vector<int>& components,
                                              int componentCount,
                                              const std::vector<Mat3>& pcaFrames, int budget);

/// Index of the winner among scored candidates (MachinedOptions' rule; ties to the lower index).
int pickDecomposition(const std::vector<Decomposition>& candidates, double bboxDiagonal,
                      const MachinedOptions& options);

}  // namespace ssv::approx
