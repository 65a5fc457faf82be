#pragma once
/// \file
/// Medial-axis segmentation (Kim et al. §4): exact interior distance field → simplified medial
/// axis (separation angle) → region growing and merging on the medial axis → mapping of the
/// surface triangles to the regions (connected on the surface, tiny islands cleaned, shared
/// medial points duplicated as §5.3 asks) → optional reduction to at most N regions.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "ssv/approx/distance_field.h"
#include "ssv/approx/fit.h"
#include "ssv/approx/medial_axis.h"
#include "ssv/approx/region_growing.h"
#include "ssv/approx/segmentation.h"
#include "ssv/geometry/result.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

/// Progress of a long call: (stage, fraction of the call done in [0, 1]) → false to cancel it.
using ProgressCallback = std::function<bool(const std::string& stage, double fraction)>;

/// The one-line error of a call its ProgressCallback cancelled.
inline constexpr const char* kCancelled = "cancelled";

/// Parameter presets (Fig. 10 shows three levels of tightness).
enum class SegmentationLevel { kTight, kBalanced, kCoarse };

/// "tight", "balanced", "coarse"; parseSegmentationLevel returns false on anything else.
const char* segmentationLevelName(SegmentationLevel level);
bool parseSegmentationLevel(const std::string& text, SegmentationLevel* level);

/// Where segmentMedial stops.
enum class MedialStage {
  kMedialAxis,  ///< after the medial axis (`ssv approximate --stage medial`)
  kFull,        ///< full segmentation
};

struct MedialSegmentationOptions {
  /// Distance-field cells along the longest bounding-box axis. Default 128.
  int grid = 128;
  /// θ of the simplified medial axis, degrees. Default 60.
  double separationAngleDeg = 60.0;
  /// Region growing / merging thresholds (relative to the bbox diagonal). Default = balanced.
  RegionGrowingOptions growing;
  /// Surface regions (and islands) smaller than this fraction of the total surface area are
  /// absorbed by the neighbouring region sharing the longest boundary. Default 0.01.
  double minRegionArea = 0.01;
  /// Majority-filter passes over triangle labels before the connectivity clean-up. Default 2.
  int smoothingPasses = 2;
  /// If > 0: merge surface-adjacent regions, cheapest increase of ε first (reduceRegions),
  /// until at most maxSSVs regions remain. Default 0 (no limit).
  int maxSSVs = 0;
  /// The level's own limit, used when maxSSVs is 0 (balanced: 20). Default 0 (none).
  int levelMaxSSVs = 0;
  /// Surface-level region merging after the clean-up (§4.2 "region merging", measured by the
  /// fits: reduceRegions with an error bound): two adjacent regions merge, cheapest first,
  /// when one SSV fits their union no worse (Σ J·|O| does not increase), with balancing. The
  /// presets turn it on. Default false.
  bool mergeByError = false;
  /// ... and two pieces of one capsule (both regions and their union fit by LSS with axes
  /// within 10°) also merge when Σ J·|O| rises by at most mergeIncrease·D·|O_a ∪ O_b| (D = bbox
  /// diagonal): a capsule cut at a junction (two crossing capsules) fits as well in one piece up
  /// to the noise of the fits, which a zero bound leaves to chance. Neighbouring arcs of a bent
  /// tube (a torus ring) fail the angle. Default 0; the presets use 0.002.
  double mergeIncrease = 0.0;
  /// Fitting options used for the maxSSVs merge costs.
  FitOptions fit;
  MedialStage stage = MedialStage::kFull;
  /// Worker threads (0 = hardware concurrency). Output is identical for any value.
  int threads = 0;
  /// Print stage progress on stderr.
  bool progress = false;
  /// Called between stages with the stage's name and the fraction of segmentMedial done, in
  /// [0, 1]; returning false cancels (segmentMedial fails with kCancelled). Empty: none.
  ProgressCallback onProgress;
  /// Hybrid segmentation (§5.3), cuts made BEFORE growing: empty, or one label per triangle
  /// (the regions of the cuts). Medial neighbours on different sides are not adjacent while
  /// growing and triangles map only to medial points of their side (separateMedialByCuts,
  /// remapTrianglesByCuts in sketch.h). Default empty.
  std::vector<int> preGrowthCuts;
};

/// The options of a level preset (grid 128, θ 60°, the level's thresholds, and the merging
/// by error with mergeIncrease 0.002):
///   tight:    ε 0.008, γ 0.016, α 0.35, β 0.012, minRegionArea 0.01
///   balanced: ε 0.012, γ 0.025, α 0.45, β 0.020, minRegionArea 0.005, at most 20 SSVs
///   coarse:   ε 0.020, γ 0.040, α 0.55, β 0.035, minRegionArea 0.05
MedialSegmentationOptions medialPreset(SegmentationLevel level);

struct MedialSegmentationResult {
  /// triangleRegion/regionCount (empty/0 for stage kMedialAxis) and the medial points with
  /// their final region labels (points touched by triangles of k regions appear k times).
  Segmentation segmentation;
  /// The simplified medial axis itself (one entry per medial cell).
  MedialAxis medialAxis;
  /// Per entry of medialAxis: final region label (−1 when unassigned or stage kMedialAxis).
  std::vector<int> medialRegion;
  /// Per triangle: the medial point (index into medialAxis) whose ball touches it best.
  std::vector<int> triangleMedial;
  int interiorCells = 0;
  int grownRegions = 0;   ///< after region growing
  int mergedRegions = 0;  ///< after region merging (medial regions)
  int mappedRegions = 0;  ///< on the surface after clean-up, before maxSSVs
};

/// Segments a closed, outward-oriented mesh. Fails (one line) on an empty mesh or grid < 8.
/// A mesh too thin for the grid (no medial points) falls back to one region per component.
/// `solid` (optional): a MeshSolid of `mesh` shared with other stages (null: made here; the
/// same result).
Result<MedialSegmentationResult> segmentMedial(const TriangleMesh& mesh,
                                               const MedialSegmentationOptions& options,
                                               const MeshSolid* solid = nullptr);

// ---- Stages (exposed for tests and tools) ------------------------------------------------

/// For each triangle, the medial point whose ball touches it: march from the centroid p
/// inward along the normal through the distance field while the ball centred on the ray
/// still touches p (distance ≥ s − h); among the 16 medial points nearest the end of the
/// march, the one minimising |p − c| − r (ties: lower index). −1 when there are no medial
/// points.
std::vector<int> mapTrianglesToMedial(const TriangleMesh& mesh, const DistanceField& field,
                                      const MedialAxis& ma);

/// Triangle adjacency through shared edges (3 entries per triangle, −1 on boundary edges).
std::vector<std::array<int, 3>> triangleNeighbors(const TriangleMesh& mesh);

/// Surface clean-up of triangle labels (in place): `smoothingPasses` majority passes, then
/// every label keeps only its largest connected piece (by area), other pieces and labels
/// smaller than minAreaFraction of the area go to the neighbouring label with the longest
/// shared boundary (a piece with no neighbouring label gets a label of its own). One pass
/// over the pieces with a union-find and a priority queue: islands smallest first, then small
/// labels smallest first (ties: lower piece index / label; equal boundaries: lower label).
/// O(T log T). Labels are compacted to 0..n−1 in order of first triangle; returns n.
int cleanSurfaceRegions(const TriangleMesh& mesh, std::vector<int>& labels,
                        double minAreaFraction, int smoothingPasses);

/// Merges surface-adjacent regions, the pair with the smallest increase of Σ J_j·|O_j| first
/// (J = ½(ε₁+ε₂) of the region's own SSV, fitSSV's objective, i.e. the cheapest increase of
/// ε), until at most maxRegions remain. With `triangleMedial` (per triangle, index into `ma`)
/// each region's fit uses the medial balls its triangles map to as prior. When it merged, it
/// then balances the boundaries by a few rounds of variational partitioning with the regions'
/// SSVs as proxies (Cohen-Steiner et al. 2004; see the source), keeping the labelling of least
/// Σ J·|O_j|, so that e.g. a ring ends as even arcs; regions stay edge-connected. Labels
/// compacted; returns the count.
int reduceRegions(const TriangleMesh& mesh, std::vector<int>& labels, int maxRegions,
                  const FitOptions& fit);
int reduceRegions(const TriangleMesh& mesh, std::vector<int>& labels, int maxRegions,
                  const FitOptions& fit, const MedialAxis& ma,
                  const std::vector<int>& triangleMedial);
/// As above, and with maxMeanIncrease ≥ 0, after the count is reached (or with maxRegions ≤ 0)
/// pairs keep merging, cheapest first, while Σ J·|O_j| does not increase; after such merges the
/// balancing runs and merging resumes (a piece at a junction absorbed by one arm goes back to
/// the other arms, which then become adjacent), at most 4 passes. Two pieces of one capsule
/// (both and their union LSS, axes within 10°) also merge when the increase is at most
/// maxMeanIncrease (mesh units) times the union's vertex count (see
/// MedialSegmentationOptions::mergeIncrease). Negative = off. `threads`: workers for the
/// fits (0 = hardware concurrency); the result is the same for any value.
int reduceRegions(const TriangleMesh& mesh, std::vector<int>& labels, int maxRegions,
                  double maxMeanIncrease, const FitOptions& fit, const MedialAxis& ma,
                  const std::vector<int>& triangleMedial, int threads = 0);

}  // namespace ssv::approx
