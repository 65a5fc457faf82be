#pragma once
/// \file
/// The approximation pipeline: mesh → regions → one SSV per region → error.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ssv/approx/auto_method.h"
#include "ssv/approx/error.h"
#include "ssv/approx/fit.h"
#include "ssv/approx/joint_refinement.h"
#include "ssv/approx/medial_segmentation.h"
#include "ssv/approx/segmentation.h"
#include "ssv/approx/sheets.h"
#include "ssv/geometry/result.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

enum class RegionMethod {
  kComponents,  ///< one region per connected component
  kGiven,       ///< regions supplied by the caller (--regions)
  kMedial,      ///< medial-axis region growing (Kim et al. §4), the default
  kKMeans,      ///< baseline: k-means of vertices
  /// The default: kMedial, and on machined parts (planarPatchFraction ≥
  /// AutoMethodOptions::minPlanarFraction) the best by the union error (auto_method.h) of the
  /// medial result, one SSV per component, k-means at the medial count and slab stacks; with
  /// AutoMethodOptions::organic, on organic meshes the medial result edited with the others.
  kAuto,
  kSlabs,  ///< the best slab stack only (auto_method.h), same scoring as kAuto
};

/// "components", "given", "medial", "kmeans", "auto", "slabs".
const char* methodName(RegionMethod m);

/// Version of the pipeline's output: bump whenever a change to segmentation, fitting or their
/// defaults changes the SSVs approximate() returns for the same input. Caches of results (e.g.
/// ssv::scenes' .cache/ssv) include it in their key, so a bump invalidates them.
inline constexpr int kApproximationVersion = 17;

struct ApproximateOptions {
  RegionMethod method = RegionMethod::kAuto;  ///< default: the paper's method, or on machined
                                              ///< parts what the union error prefers
  std::vector<int> givenRegions;  ///< for kGiven: one label per triangle (any ints ≥ 0)
  /// For kGiven (optional): medial points labelled with the given regions (labels as in
  /// givenRegions before compaction, e.g. Segmentation::medial); each region's points become
  /// the medial prior of its fit (fit.h). Points with a label outside the regions are ignored.
  std::vector<MedialPoint> givenMedial;
  int clusters = 12;       ///< for kKMeans: number of clusters (≥ 1)
  std::uint64_t seed = 1;  ///< for kKMeans: k-means++ seeding
  MedialSegmentationOptions medial = medialPreset(SegmentationLevel::kBalanced);  ///< kMedial
  FitOptions fit;
  ErrorOptions error;
  AutoMethodOptions autoMethod;  ///< kAuto and kSlabs
  /// Cover sheets (sheets.h; default on): the triangles with no solid of the minimum thickness
  /// on either side get thin SSVs (fitSheets) after the method's SSVs for the other triangles;
  /// a mesh whose other triangles have no area, or give the method no regions, is all sheets.
  /// Closed, consistently oriented meshes have none.
  bool coverSheets = true;
  SheetOptions sheets;  ///< minimum thickness and sheet budget
  /// The joint refinement after fitting (and the automatic stage), every method: its result
  /// is kept when it lowers the union score (UnionScorer: ε_union, IoU and Hausdorff).
  RefineOptions refine;
  /// Grow the SSVs until their union covers every point of the mesh surface (encloseMesh),
  /// after a refinement that leans towards covering (RefineOptions::uncoveredWeight raised to
  /// encloseUncoveredWeight). Default off.
  bool enclose = false;
  double encloseUncoveredWeight = 4.0;
  EncloseOptions enclosure;
  bool progress = false;  ///< print stage progress on stderr
  /// Called between stages (and between the medial segmentation's stages) with the stage's
  /// name and the fraction of the run done, in [0, 1]; returning false cancels the run
  /// (approximate fails with kCancelled). Empty: none.
  ProgressCallback onProgress;
};

struct ApproximateResult {
  std::vector<SSV> ssvs;
  std::vector<int> triangleRegion;  ///< index into ssvs per triangle
  std::vector<FitResult> fits;      ///< per SSV: PCA data and fit diagnostics
  ApproximationError error;
  /// kMedial: the medial points with their region labels (for the file's "medial_axis").
  std::optional<MedialAxisData> medialAxis;
  /// The decomposition kept: "medial", "components", "kmeans", "slabs", "sections" (kAuto,
  /// kSlabs; with "+edit" when editAgainstUnion or repairFarthest added or removed SSVs), or
  /// the method's name.
  std::string decomposition;
  double planarFraction = -1.0;  ///< kAuto: planarPatchFraction of the mesh (−1: not computed)
  bool refined = false;          ///< the joint refinement's result was kept
  int refineSteps = 0;           ///< its accepted steps (0 when not kept)
  bool enclosed = false;         ///< encloseMesh ran (ApproximateOptions::enclose)
  int enclosureGrown = 0;        ///< SSVs it grew
  int enclosureAdded = 0;        ///< SSVs it added (EncloseResult::added; last in `ssvs`)
  double enclosureWorst = 0.0;   ///< its check (EncloseResult::worstUncovered), mesh units
  double seconds = 0.0;          ///< wall time of the whole call (not deterministic; not for files)
};

/// Runs the pipeline on a mesh (any triangle soup; sheets as ApproximateOptions::coverSheets
/// says). The decomposition gets "+sheets" (or is "sheets") when sheet SSVs were added. Fails (one
/// line) on an empty mesh, a label count that differs from the triangle count, a negative label,
/// clusters < 1, or a method that is not available. Runs on at most `options.medial.threads`
/// worker threads when that is positive (every stage; the output is the same for any count).
Result<ApproximateResult> approximate(const TriangleMesh& mesh, const ApproximateOptions& options);

/// Connected components through shared edges: label per triangle, labels 0..n−1 ordered by
/// first triangle.
std::vector<int> connectedComponents(const TriangleMesh& mesh, int* count = nullptr);

/// Relabels to 0..n−1 in order of first appearance; returns n. Labels must be ≥ 0.
int compactLabels(std::vector<int>& labels);

/// The k-means baseline segmentation: Lloyd's k-means of the mesh vertices (those used by a
/// triangle) with k-means++ seeding from ssv::Rng(seed) (deterministic
/// on every platform), then every triangle goes to the cluster nearest its centroid. Labels
/// are compacted (empty clusters dropped), so the count can be below `clusters`.
std::vector<int> kMeansRegions(const TriangleMesh& mesh, int clusters, std::uint64_t seed,
                               int maxIterations = 100);

}  // namespace ssv::approx
