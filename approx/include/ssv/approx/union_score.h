#pragma once
/// \file
/// The union score: a cheap, deterministic union error (computeError's ε_union on fewer points,
/// with a coarse volume IoU and the farthest point) of candidate SSV sets against one mesh, and
/// the greedy moves of the automatic method that lower it (refine, edit, repair the farthest
/// point).

#include <cstdint>
#include <memory>
#include <vector>

#include "ssv/geometry/sampling.h"
#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

class MeshSolid;

class TriangleBvh;

struct UnionScoreOptions {
  /// SSV surface samples: per set, `samples` split by area (at least 16 per SSV; SSV j's
  /// from the j-th draw of the seed's splitmix64 sequence); with perSSVSamples, an SSV of
  /// area A gets round(samples · A / mesh area) of its own (16..max(16, samples)), whatever set
  /// it is scored in.
  int samples = 6000;
  /// Each SSV's samples and their distances to the mesh cached with it (UnionScorer): a set's
  /// score then costs no closest-point query for the SSVs already scored, and the union → mesh
  /// mean is area-true. Off: per-set samples, as the machined choices were tuned on.
  bool perSSVSamples = false;
  int maxVertices = 3000;      ///< mesh vertices for the mesh → union mean (strided subset)
  int grid = 48;               ///< cells along the longest bbox axis of the coarse IoU grid
  double volumeWeight = 0.05;  ///< score = ε_union / diagonal + volumeWeight · (1 − IoU)
  /// … + hausdorffWeight · hausdorff / diagonal: the worst distance in the choice between
  /// candidates (a larger weight trades IoU for Hausdorff; docs/results.md); the winner's worst
  /// point is then repaired by repairFarthest (AutoMethodOptions::repairWeight).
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
///
/// Each SSV's own terms are computed once and cached by the SSV's exact bits (kind and
/// doubles): its signed distance to every vertex of the subset, the grid cells it covers and
/// (UnionScoreOptions::perSSVSamples) its surface samples, seeded by a hash of the bits, with
/// their distances to the mesh. They depend on nothing else, so a score is the same for any
/// call order and thread count; which samples lie on the union's surface (onUnionSurface) is
/// per set. The cache is cleared when it would exceed 256 MiB (entries in use stay alive).
class UnionScorer {
 public:
  explicit UnionScorer(const TriangleMesh& mesh, const UnionScoreOptions& options = {});
  /// Same with `bvh`, a TriangleBvh of `mesh`, shared instead of built (the same scores; null:
  /// built), and `solid`, a MeshSolid of `mesh` for the interior grid (null: made here).
  UnionScorer(const TriangleMesh& mesh, const UnionScoreOptions& options,
              std::shared_ptr<const TriangleBvh> bvh, const MeshSolid* solid = nullptr);
  ~UnionScorer();
  UnionScore score(const std::vector<SSV>& ssvs) const;
  /// SSV `s`'s own surface samples, as every score() of a set holding `s` draws them
  /// (UnionScoreOptions::perSSVSamples; empty without).
  std::vector<SurfaceSample> samplesOf(const SSV& s) const;

 private:
  struct Data;
  std::unique_ptr<Data> d_;
};

/// `s` with its radius times `radiusFactor` and its core scaled by `coreFactor` about the
/// core's centre (a PSS's core is a point: unchanged).
SSV scaledSSV(const SSV& s, double radiusFactor, double coreFactor);

/// Greedy joint refinement against the union error: sweeps over the
/// SSVs in order, trying radius × (1 ± step) and core × (1 ± step) for each and keeping a move
/// that lowers scorer.score; `passes` sweeps, the step halved after each. Deterministic.
/// `score` holds the score of `ssvs` on entry and of the result on return.
std::vector<SSV> refineAgainstUnion(const UnionScorer& scorer, std::vector<SSV> ssvs,
                                    UnionScore* score, int passes = 2, double step = 0.15);

/// Greedy edit of `ssvs` against the union error: while below `budget` SSVs, adds the SSV of
/// `pool` that lowers scorer.score most (ties to the lower pool index), then (with `drop`)
/// drops, one at a time in order, each SSV whose removal lowers the score. Stops when no move
/// helps; at most `maxMoves` additions. `score` holds the score of `ssvs` on entry and of the
/// result on return. Pool entries are scored on `threads` (0 = all) and picked in pool order, so
/// the result does not depend on the thread count. `moves` (optional) receives the number of
/// additions plus removals made.
std::vector<SSV> editAgainstUnion(const UnionScorer& scorer, std::vector<SSV> ssvs,
                                  const std::vector<SSV>& pool, int budget, UnionScore* score,
                                  int maxMoves = 8, int threads = 0, int* moves = nullptr,
                                  bool drop = true);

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

}  // namespace ssv::approx
