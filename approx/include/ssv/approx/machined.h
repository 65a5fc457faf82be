#pragma once
/// \file
/// Machined parts (issue 21): candidate decompositions scored by the union error. A box is a
/// stack of rectangle SSVs (slabs), a plate one thin rectangle, a shaft a stack of strips; each
/// slab is the SSV inscribed in the box bounding the part's cross-section over the slab, so the
/// union stays inside the part's flat faces (its radius is half the box's smallest side, not
/// eq. (1)'s mean). approximate()'s automatic method scores these, the medial result, one SSV
/// per component and the k-means baseline with UnionScorer and keeps the best.

#include <memory>
#include <string>
#include <vector>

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

/// Each triangle's SSV: the one whose surface is nearest its centroid (|signed distance|,
/// ties to the lower index). `ssvs` must not be empty.
std::vector<int> nearestSSVRegions(const TriangleMesh& mesh, const std::vector<SSV>& ssvs);

struct UnionScoreOptions {
  int samples = 6000;          ///< SSV surface samples in total (by area, at least 16 per SSV)
  int maxVertices = 3000;      ///< mesh vertices for the mesh → union mean (strided subset)
  int grid = 32;               ///< cells along the longest bbox axis of the coarse IoU grid
  double volumeWeight = 0.05;  ///< score = ε_union / diagonal + volumeWeight · (1 − IoU)
  std::uint64_t seed = 1;      ///< sampling seed
};

struct UnionScore {
  double epsilon = 0.0;  ///< ε_union (computeError's definition, on fewer points), mesh units
  double iou = 0.0;      ///< volume IoU on the coarse grid (the mesh's box padded by grid/8 cells)
  double score = 0.0;    ///< see UnionScoreOptions::volumeWeight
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

struct MachinedOptions {
  /// The automatic method tries the candidates when planarPatchFraction ≥ this (0: always).
  double minPlanarFraction = 0.2;
  int maxSSVs = 20;  ///< candidates' SSV budget: max(this, the medial count) at most
  /// The fewest-SSV candidate with ε_union/diag ≤ goodEpsilon and coarse IoU ≥ goodIoU wins
  /// (fewer SSVs are cheaper to simulate); without one, the lowest score.
  double goodEpsilon = 0.008;
  double goodIoU = 0.9;
  int refinePasses = 2;  ///< refineAgainstUnion sweeps over the winner (0 = none)
  UnionScoreOptions score;
};

/// One candidate decomposition of a mesh.
struct Decomposition {
  std::string name;  ///< "medial", "components", "kmeans", "slabs"
  std::vector<SSV> ssvs;
  std::vector<int> triangleRegion;  ///< one per triangle, into ssvs
  UnionScore score;
};

/// Slab-stack candidates of a mesh for frames × axes × slab counts, at most `budget` SSVs each:
/// per connected component (`components`: one label per triangle) its dominant frame and the
/// PCA frame `pcaFrames[c]`, each component's slab count in proportion to its bounding-box
/// extent along the axis (at least 1).
std::vector<Decomposition> slabDecompositions(const TriangleMesh& mesh,
                                              const std::vector<int>& components,
                                              int componentCount,
                                              const std::vector<Mat3>& pcaFrames, int budget);

/// Index of the winner among scored candidates (MachinedOptions' rule; ties to the lower index).
int pickDecomposition(const std::vector<Decomposition>& candidates, double bboxDiagonal,
                      const MachinedOptions& options);

}  // namespace ssv::approx
