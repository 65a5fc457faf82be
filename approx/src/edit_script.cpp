#include "ssv/approx/edit_script.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

#include "point_tree.h"
#include "ssv/approx/approximate.h"
#include "ssv/approx/triangle_bvh.h"
#include "ssv/geometry/assert.h"

namespace ssv::approx {

Result<EditApplyResult> applyEdit(const TriangleMesh& mesh, const Segmentation& seg, const Edit& edit,
                                  const EditOptions& options) {
  using R = Result<EditApplyResult>;
  EditApplyResult out;
  if (edit.op == EditOp::kGrow) {
    SegmentationLevel level = SegmentationLevel::kBalanced;
    if (!parseSegmentationLevel(edit.level, &level)) return R::failure("grow: unknown level '" + edit.level + "'");
    MedialSegmentationOptions mo = medialPreset(level);
    mo.maxSSVs = edit.maxSSVs;
    mo.grid = edit.grid;
    mo.threads = options.threads;
    auto g = growRespectingCuts(mesh, seg, mo);
    if (!g) return R::failure(g.error());
    out.segmentation = std::move(*g);
    out.outcome.applied = true;
    out.outcome.message = "grew " + std::to_string(out.segmentation.regionCount) + " regions";
    out.outcome.changedRegions.resize(static_cast<std::size_t>(out.segmentation.regionCount));
    std::iota(out.outcome.changedRegions.begin(), out.outcome.changedRegions.end(), 0);
    // Labels are new: no old label maps (−1 everywhere).
    out.outcome.oldToNew.assign(static_cast<std::size_t>(seg.regionCount), -1);
    return out;
  }
  if (edit.op == EditOp::kCut) {
    if (edit.stroke.size() < 2) return R::failure("cut: needs at least 2 stroke points");
    auto r = cutRegion(mesh, seg, edit.camera, edit.stroke.front(), edit.stroke.back(), options.cut);
    if (!r) return R::failure(r.error());
    out.segmentation = std::move(r->segmentation);
    out.outcome.applied = r->applied;
    out.outcome.message = r->message;
    out.outcome.oldToNew.resize(static_cast<std::size_t>(seg.regionCount));
    std::iota(out.outcome.oldToNew.begin(), out.outcome.oldToNew.end(), 0);
    if (r->applied) out.outcome.changedRegions = {r->region, r->newRegion};
  } else {
    auto r = mergeRegions(mesh, seg, edit.camera, edit.stroke, options.merge);
    if (!r) return R::failure(r.error());
    out.segmentation = std::move(r->segmentation);
    out.outcome.applied = r->applied;
    out.outcome.message = r->message;
    out.outcome.oldToNew = r->oldToNew;
    if (r->applied) out.outcome.changedRegions = {r->mergedRegion};
  }
  return out;
}

Result<EditScriptResult> applyEditScript(const TriangleMesh& mesh, const Segmentation& initial,
                                         const EditScript& script, const EditOptions& options,
                                         int count) {
  EditScriptResult out;
  out.segmentation = initial;
  const int n = count < 0 ? static_cast<int>(script.size())
                          : std::min(count, static_cast<int>(script.size()));
  for (int i = 0; i < n; ++i) {
    auto r = applyEdit(mesh, out.segmentation, script[static_cast<std::size_t>(i)], options);
    if (!r) return Result<EditScriptResult>::failure("edit " + std::to_string(i) + ": " + r.error());
    out.segmentation = std::move(r->segmentation);
    out.outcomes.push_back(std::move(r->outcome));
  }
  return out;
}

namespace {

/// §5.3: medial points whose ball touches a triangle of another cut region are shared across
/// the cut and get a label for that triangle's region (out.triangleRegion) in `labelsOf`. Only
/// triangles on a cut boundary can be touched first (the ball is empty of surface), so only
/// those are searched.
void labelsAcrossCuts(const TriangleMesh& mesh, const Segmentation& cuts, const MedialAxis& ma,
                      const Segmentation& out, std::vector<std::set<int>>& labelsOf) {
  const int nt = mesh.numTriangles();
  const std::vector<std::vector<int>> adj = triangleAdjacency(mesh);
  std::vector<int> boundary;
  std::vector<Vec3> cents;
  for (int t = 0; t < nt; ++t) {
    bool onCut = false;
    for (int u : adj[static_cast<std::size_t>(t)])
      onCut = onCut || cuts.triangleRegion[static_cast<std::size_t>(u)] !=
                           cuts.triangleRegion[static_cast<std::size_t>(t)];
    if (!onCut) continue;
    boundary.push_back(t);
    cents.push_back(mesh.triangleCentroid(t));
  }
  double triRadius = 0.0;
  for (int t : boundary)
    for (int k = 0; k < 3; ++k)
      triRadius = std::max(triRadius,
                           (mesh.vertices[mesh.triangles[t][k]] - mesh.triangleCentroid(t)).norm());
  const detail::PointTree tree(std::move(cents));
  const CutOptions co;
  const double absTol = co.touchAbsolute * mesh.bounds().diagonal();
  for (int i = 0; i < ma.size() && !tree.empty(); ++i) {
    const int own = i < static_cast<int>(ma.closestTriangle.size())
                        ? ma.closestTriangle[static_cast<std::size_t>(i)]
                        : -1;
    if (own < 0) continue;
    const int ownCut = cuts.triangleRegion[static_cast<std::size_t>(own)];
    const Vec3& x = ma.points[static_cast<std::size_t>(i)];
    const double reach =
        ma.radius[static_cast<std::size_t>(i)] * (1.0 + co.touchTolerance) + absTol;
    for (int k : tree.within(x, reach + triRadius)) {
      const int t = boundary[static_cast<std::size_t>(k)];
      if (cuts.triangleRegion[static_cast<std::size_t>(t)] == ownCut) continue;
      const auto& tri = mesh.triangles[t];
      const Vec3 c = closestPointOnTriangle(x, mesh.vertices[tri[0]], mesh.vertices[tri[1]],
                                            mesh.vertices[tri[2]]);
      if ((c - x).norm() <= reach)
        labelsOf[static_cast<std::size_t>(i)].insert(
            out.triangleRegion[static_cast<std::size_t>(t)]);
    }
  }
}

}  // namespace

Result<Segmentation> growRespectingCuts(const TriangleMesh& mesh, const Segmentation& cuts,
                                        const MedialSegmentationOptions& options) {
  const int nt = mesh.numTriangles();
  const bool haveCuts = static_cast<int>(cuts.triangleRegion.size()) == nt && cuts.regionCount > 1;
  MedialSegmentationOptions constrained = options;
  if (haveCuts) constrained.preGrowthCuts = cuts.triangleRegion;
  auto grown = segmentMedial(mesh, constrained);
  if (!grown) return Result<Segmentation>::failure(grown.error());
  const MedialSegmentationResult& g = *grown;
  if (!haveCuts) return g.segmentation;
  // Pair labels (cut, grown) compacted in order of first triangle.
  std::map<std::pair<int, int>, int> pairLabel;
  Segmentation out;
  out.triangleRegion.resize(static_cast<std::size_t>(nt));
  for (int t = 0; t < nt; ++t) {
    const std::pair<int, int> key{cuts.triangleRegion[static_cast<std::size_t>(t)],
                                  g.segmentation.triangleRegion[static_cast<std::size_t>(t)]};
    auto it = pairLabel.find(key);
    if (it == pairLabel.end()) it = pairLabel.emplace(key, static_cast<int>(pairLabel.size())).first;
    out.triangleRegion[static_cast<std::size_t>(t)] = it->second;
  }
  out.regionCount = static_cast<int>(pairLabel.size());
  // Medial points: one copy per label of the triangles mapped to them.
  const MedialAxis& ma = g.medialAxis;
  std::vector<std::set<int>> labelsOf(static_cast<std::size_t>(ma.size()));
  if (g.triangleMedial.size() == static_cast<std::size_t>(nt))
    for (int t = 0; t < nt; ++t) {
      const int m = g.triangleMedial[static_cast<std::size_t>(t)];
      if (m >= 0 && m < ma.size()) labelsOf[static_cast<std::size_t>(m)].insert(out.triangleRegion[static_cast<std::size_t>(t)]);
    }
  labelsAcrossCuts(mesh, cuts, ma, out, labelsOf);
  std::vector<std::map<int, int>> copyOf(static_cast<std::size_t>(ma.size()));
  for (int i = 0; i < ma.size(); ++i) {
    std::set<int> labels = labelsOf[static_cast<std::size_t>(i)];
    if (labels.empty()) labels.insert(-1);
    for (int l : labels) {
      copyOf[static_cast<std::size_t>(i)][l] = static_cast<int>(out.medial.size());
      out.medial.push_back({ma.points[static_cast<std::size_t>(i)], ma.radius[static_cast<std::size_t>(i)], l});
    }
  }
  out.medialNeighbors.resize(out.medial.size());
  for (int i = 0; i < ma.size() && static_cast<std::size_t>(i) < ma.neighbors.size(); ++i)
    for (int j : ma.neighbors[static_cast<std::size_t>(i)])
      for (const auto& [l, ci] : copyOf[static_cast<std::size_t>(i)]) {
        const auto& cj = copyOf[static_cast<std::size_t>(j)];
        if (auto it = cj.find(l); it != cj.end()) out.medialNeighbors[static_cast<std::size_t>(ci)].push_back(it->second);
      }
  for (auto& v : out.medialNeighbors) std::sort(v.begin(), v.end());
  return out;
}

EditBase makeEditBase(const TriangleMesh& mesh, const EditBaseOptions& options) {
  EditBase base;
  if (options.medial) {
    auto r = segmentMedial(mesh, options.medialOptions);
    if (r) {
      base.segmentation = std::move(r->segmentation);
      base.name = "medial " + options.level;
      return base;
    }
    base.warning = r.error() + "; starting from connected components";
  }
  base.segmentation = initialSegmentation(mesh, {}, {}, true);
  base.name = "connected components";
  return base;
}

Result<EditedApproximation> approximateWithEdits(const TriangleMesh& mesh, const Segmentation& base,
                                                 const EditScript& script, const EditOptions& options,
                                                 const FitOptions& fit, const ErrorOptions& error) {
  auto r = applyEditScript(mesh, base, script, options);
  if (!r) return Result<EditedApproximation>::failure(r.error());
  EditedApproximation out;
  out.segmentation = std::move(r->segmentation);
  out.outcomes = std::move(r->outcomes);
  out.edits = static_cast<int>(script.size());
  out.ssvs = refitRegions(mesh, out.segmentation, fit);
  out.error = computeError(mesh, out.ssvs, out.segmentation.triangleRegion, error);
  return out;
}

void EditHistory::push(Edit edit) {
  script_.resize(static_cast<std::size_t>(cursor_));
  script_.push_back(std::move(edit));
  cursor_ = static_cast<int>(script_.size());
}

}  // namespace ssv::approx
