#pragma once
/// \file
/// Sketch-based segmentation (Kim et al. §5): cut a region with a 2D line, merge regions with a
/// 2D curve. Strokes are in normalized device coordinates of `camera` (x, y ∈ [−1,1], y up; see
/// camera.h). The operations edit a Segmentation only; refitting the changed regions is
/// `refitRegions` (one fitSSV per region), so the sketch logic is testable without fitting.
///
/// Hybrid segmentation (§5.3) — the contract between a cut and automatic region growing:
///  - A cut relabels the triangles of one region L into L and a new label N = regionCount, and
///    relabels the medial points of L by the side their medial ball touches: a point whose ball
///    touches triangles of both sides is DUPLICATED (one copy labelled L, one labelled N,
///    appended at the end of `medial`).
///  - `medialNeighbors` is rewritten so that NO edge joins a point labelled L to one labelled N
///    (copies only keep neighbours of their own side; edges to other regions are kept).
///  - So a cut made BEFORE growing is honoured by any grower that (a) only grows along
///    `medialNeighbors` edges and (b) never puts medial points with different input labels into
///    one region (the input labels act as "cut classes"), and (c) maps each triangle only to
///    medial points of the triangle's own input label. `medialCutClasses` returns these labels.
///  - A cut made AFTER growing simply splits the grown region; its medial points are split the
///    same way so a later re-grow of either part stays on its side.

#include <string>
#include <vector>

#include "ssv/approx/camera.h"
#include "ssv/approx/fit.h"
#include "ssv/approx/medial_axis.h"
#include "ssv/approx/segmentation.h"
#include "ssv/geometry/result.h"
#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

struct CutOptions {
  /// Triangles crossed by the cutting plane count only where their crossing, seen through the
  /// camera, lies within the drawn segment extended by this margin on each end (NDC units).
  /// Default 0.02 (1 % of the viewport width).
  double strokeMargin = 0.02;
  /// A medial point's ball "touches" a triangle when the triangle is within
  /// radius·(1 + touchTolerance) + touchAbsolute·bboxDiagonal of the point. Default 0.25, 1e-3.
  double touchTolerance = 0.25;
  double touchAbsolute = 1e-3;
};

/// What a cut did. When `applied` is false the segmentation is unchanged and `message` says why
/// (the stroke missed the mesh, the curve does not separate its region, ...).
struct CutResult {
  Segmentation segmentation;
  bool applied = false;
  std::string message;
  int region = -1;     ///< the region that was split (keeps its label for one side)
  int newRegion = -1;  ///< label of the other side (= old regionCount)
  std::vector<int> crossedTriangles;  ///< all triangles crossed by the plane in the stroke extent
  std::vector<int> curveTriangles;    ///< the chosen boundary curve (nearest to the camera)
  int curveCount = 0;                 ///< number of boundary curves (connected chains) found
  Vec3 planeNormal = Vec3::UnitX();   ///< cutting plane {x : n·x = offset}, unit n
  double planeOffset = 0.0;
  int duplicatedMedialPoints = 0;     ///< §5.3 duplicates created
};

/// Region cutting (§5.1). The line a→b (NDC) is unprojected into the plane through the eye and
/// both rays; the triangles it crosses (within the stroke extent) form boundary curves
/// (edge-connected chains); the curve nearest the camera is chosen; the region owning most of
/// that curve is split by flood fill over its triangles with the curve as a barrier; curve
/// triangles go to the side of the plane their centroid lies on. Errors: a/b not finite or
/// equal, segmentation size ≠ mesh triangle count.
Result<CutResult> cutRegion(const TriangleMesh& mesh, const Segmentation& segmentation,
                            const Camera& camera, const Vec2& a, const Vec2& b,
                            const CutOptions& options = {});

struct MergeOptions {
  /// The stroke is resampled with this spacing (NDC units) before ray casting; values below
  /// 1e-5 are raised to 1e-5. Default 0.005.
  double sampleSpacing = 0.005;
};

struct MergeResult {
  Segmentation segmentation;
  bool applied = false;     ///< false when fewer than two regions were hit
  std::string message;
  std::vector<int> hitRegions;  ///< distinct regions hit (old labels, ascending)
  int mergedRegion = -1;        ///< label of the merged region in the NEW labelling
  std::vector<int> oldToNew;    ///< old label → new label (labels stay in order, compacted)
};

/// Region merging (§5.2). Each stroke sample is ray-cast into the mesh (nearest hit); all hit
/// regions merge into the lowest hit label; labels above are compacted (order preserved);
/// medial points follow their region. Only the part of the stroke inside the view (the NDC
/// square |x|, |y| ≤ 1) is sampled. Errors: empty stroke, non-finite points, size mismatch.
Result<MergeResult> mergeRegions(const TriangleMesh& mesh, const Segmentation& segmentation,
                                 const Camera& camera, const std::vector<Vec2>& stroke,
                                 const MergeOptions& options = {});

/// Nearest intersection of `ray` with the mesh (Möller–Trumbore, both faces); −1 when missed.
/// `*t` receives the ray parameter.
int raycastMesh(const TriangleMesh& mesh, const Ray& ray, double* t = nullptr);

/// One fitSSV per region 0..regionCount−1 (in label order). Regions with no triangles get a
/// zero-radius point SSV at the origin.
std::vector<SSV> refitRegions(const TriangleMesh& mesh, const Segmentation& segmentation,
                              const FitOptions& options = {});

/// Refits only `regions` of `ssvs` (resized to regionCount first), for interactive edits.
void refitRegions(const TriangleMesh& mesh, const Segmentation& segmentation,
                  const std::vector<int>& regions, std::vector<SSV>* ssvs,
                  const FitOptions& options = {});

/// §5.3, cuts BEFORE automatic growing — the growth constraint behind
/// MedialSegmentationOptions::preGrowthCuts (called by segmentMedial right after the medial axis
/// is computed). `cutLabels` holds one label per triangle (the regions made by the cuts); every
/// medial point gets the cut class of its closest surface triangle (MedialAxis::closestTriangle),
/// and every neighbour edge joining points of different classes is removed from `ma`, so the
/// region growing and merging of §4 (which only move along `neighbors`) never join medial points
/// on opposite sides of a cut surface. Returns the class per medial point. Asserts
/// cutLabels.size() ≥ the largest closestTriangle + 1.
std::vector<int> separateMedialByCuts(const std::vector<int>& cutLabels, MedialAxis* ma);

/// The surface half of the same constraint (called by segmentMedial after
/// mapTrianglesToMedial): a triangle t whose medial point has a class other than cutLabels[t]
/// is re-mapped to the medial point of its own class nearest to that point (k-d tree; ties →
/// lower index). Triangles of a class without medial points keep their mapping. Returns the
/// number of re-mapped triangles.
int remapTrianglesByCuts(const std::vector<int>& cutLabels, const MedialAxis& ma,
                         const std::vector<int>& medialClass, std::vector<int>* triangleMedial);

/// Labels of the medial points used as cut classes by a grower (see file comment): the current
/// `medial[i].region`, −1 stays −1.
std::vector<int> medialCutClasses(const Segmentation& segmentation);

/// A one-region segmentation (all triangles label 0, medial points labelled 0) or, when
/// `byComponents`, one region per connected component with medial points labelled by their
/// nearest triangle.
Segmentation initialSegmentation(const TriangleMesh& mesh, std::vector<MedialPoint> medial,
                                 std::vector<std::vector<int>> medialNeighbors, bool byComponents);

/// Gives every medial point with region −1 the label of its nearest triangle (brute-force
/// k-d tree over centroids; deterministic).
void labelMedialByNearestTriangle(const TriangleMesh& mesh, Segmentation* segmentation);

/// Edge adjacency: for each triangle the (up to 3, more on non-manifold edges) triangles sharing
/// an edge with it, ascending.
std::vector<std::vector<int>> triangleAdjacency(const TriangleMesh& mesh);

}  // namespace ssv::approx
