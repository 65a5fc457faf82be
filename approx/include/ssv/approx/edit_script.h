#pragma once
/// \file
/// Sketch edits as data (Kim et al. §5): a cut or a merge is a camera and a stroke in the
/// camera's NDC (see camera.h). Extension for hybrid segmentation (§5.3): a grow edit runs the
/// automatic medial-axis segmentation at that point of the script, respecting earlier cuts
/// (growRespectingCuts), so "cut, then grow" is replayable data as well. An edit script is a
/// list of edits (its file format: ssv/io/edit_script_json.h);
/// applying a script to a segmentation is deterministic, so `ssv approximate MESH --edits F` and
/// the interactive editor give the same result. Undo/redo is a cursor into the list
/// (EditHistory).

#include <string>
#include <vector>

#include "ssv/approx/camera.h"
#include "ssv/approx/error.h"
#include "ssv/approx/fit.h"
#include "ssv/approx/medial_segmentation.h"
#include "ssv/approx/segmentation.h"
#include "ssv/approx/sketch.h"
#include "ssv/geometry/result.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

enum class EditOp { kCut, kMerge, kGrow };

struct Edit {
  EditOp op = EditOp::kCut;
  Camera camera;
  /// NDC points; a cut uses the first and last point (the drawn line), a merge the polyline.
  std::vector<Vec2> stroke;
  /// kGrow only: preset name, region limit (0 = none) and distance-field grid.
  std::string level = "balanced";
  int maxSSVs = 0;
  int grid = 128;
};

using EditScript = std::vector<Edit>;

struct EditOptions {
  CutOptions cut;
  MergeOptions merge;
  int threads = 0;  ///< for grow edits (result independent of it)
};

/// Hybrid segmentation (§5.3), cuts BEFORE automatic growing: runs segmentMedial with
/// `cuts.triangleRegion` as MedialSegmentationOptions::preGrowthCuts, so the cut is a constraint
/// of the growing itself (medial neighbours on opposite sides are not adjacent, triangles map
/// to medial points of their own side). Surface labels are then the pairs (cut region, grown
/// region), compacted in order of first triangle — a no-op unless the surface clean-up or the
/// maxSSVs reduction joined pieces across a cut (then the region count may exceed maxSSVs).
/// Medial points take the labels of the triangles mapped to them, one copy per label; a point
/// whose ball (radius·1.25 + 1e-3·diagonal, CutOptions defaults) touches a triangle of another
/// cut region is shared across the cut and DUPLICATED with that triangle's label. Neighbour
/// edges only join copies with the same label. Without cuts (fewer than two cut regions) the
/// result is segmentMedial's. Errors: those of segmentMedial.
Result<Segmentation> growRespectingCuts(const TriangleMesh& mesh, const Segmentation& cuts,
                                        const MedialSegmentationOptions& options);

/// What one edit did.
struct EditOutcome {
  bool applied = false;
  std::string message;
  /// Regions (new labels) whose triangles changed and need a refit: cut → {L, N}, merge →
  /// {merged}. Empty when not applied.
  std::vector<int> changedRegions;
  /// Old label → new label (identity for cuts; merges compact labels).
  std::vector<int> oldToNew;
};

struct EditApplyResult {
  Segmentation segmentation;
  EditOutcome outcome;
};

/// Applies one edit. An edit that does nothing (stroke misses, curve does not separate) is not
/// an error: outcome.applied = false and the segmentation is returned unchanged.
Result<EditApplyResult> applyEdit(const TriangleMesh& mesh, const Segmentation& segmentation,
                                  const Edit& edit, const EditOptions& options = {});

struct EditScriptResult {
  Segmentation segmentation;
  std::vector<EditOutcome> outcomes;  ///< one per applied edit, in order
};

/// Applies the first `count` edits of `script` (−1 = all) in order.
Result<EditScriptResult> applyEditScript(const TriangleMesh& mesh, const Segmentation& initial,
                                         const EditScript& script, const EditOptions& options = {},
                                         int count = -1);

/// Where an edit session starts — the common base of `ssv edit` and `ssv approximate --edits`.
struct EditBaseOptions {
  /// true: the medial-axis segmentation (§4) with `medialOptions`; false (or when it fails):
  /// one region per connected component. Default true.
  bool medial = true;
  MedialSegmentationOptions medialOptions = medialPreset(SegmentationLevel::kBalanced);
  /// Preset name recorded in the saved stats ("tight" | "balanced" | "coarse").
  std::string level = "balanced";
};

struct EditBase {
  Segmentation segmentation;
  std::string name;  ///< "medial balanced", "connected components", ... (saved in the stats)
  std::string warning;  ///< non-empty when the medial segmentation failed (components used)
};

/// The base segmentation of an edit session (deterministic).
EditBase makeEditBase(const TriangleMesh& mesh, const EditBaseOptions& options);

/// What a saved edit session contains.
struct EditedApproximation {
  Segmentation segmentation;
  std::vector<SSV> ssvs;             ///< fitSSV per region, label order
  ApproximationError error;          ///< computeError with the given ErrorOptions
  std::vector<EditOutcome> outcomes; ///< one per edit
  int edits = 0;                     ///< edits replayed
};

/// THE save path of the editor and of `ssv approximate MESH --edits EDITS.json`: replays
/// `script` on `base` (applyEditScript), refits every region (refitRegions) and measures the
/// error. Deterministic, so the headless replay equals the interactive save bit for bit.
/// Errors: those of applyEditScript.
Result<EditedApproximation> approximateWithEdits(const TriangleMesh& mesh, const Segmentation& base,
                                                 const EditScript& script,
                                                 const EditOptions& options = {},
                                                 const FitOptions& fit = {},
                                                 const ErrorOptions& error = {});

/// Undo/redo as a cursor into an edit list: edits [0, cursor) are active.
class EditHistory {
 public:
  EditHistory() = default;
  explicit EditHistory(EditScript script) : script_(std::move(script)), cursor_(static_cast<int>(script_.size())) {}
  /// Appends `edit` after the cursor, dropping any redo tail.
  void push(Edit edit);
  bool canUndo() const { return cursor_ > 0; }
  bool canRedo() const { return cursor_ < static_cast<int>(script_.size()); }
  void undo() {
    if (canUndo()) --cursor_;
  }
  void redo() {
    if (canRedo()) ++cursor_;
  }
  int cursor() const { return cursor_; }
  const EditScript& all() const { return script_; }
  /// The active edits [0, cursor).
  EditScript active() const { return EditScript(script_.begin(), script_.begin() + cursor_); }

 private:
  EditScript script_;
  int cursor_ = 0;
};

}  // namespace ssv::approx
