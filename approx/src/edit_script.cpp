#include "ssv/approx/edit_script.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

#include "ssv/approx/approximate.h"
#include "ssv/approx/triangle_bvh.h"
#include "ssv/geometry/assert.h"
#include "ssv/io/atomic_file.h"
#include "ssv/io/json_int.h"
#include "point_tree.h"

namespace ssv::approx {

namespace {
// A grow edit's limits, those of `ssv approximate --max-ssvs` (0 = no limit here) and --grid.
constexpr int kMaxEditSSVs = 100000;
constexpr int kMinEditGrid = 8;
constexpr int kMaxEditGrid = 1024;
}  // namespace

nlohmann::json editToJson(const Edit& e) {
  nlohmann::json j = nlohmann::json::object();
  if (e.op == EditOp::kGrow) {
    j["op"] = "grow";
    j["level"] = e.level;
    j["max_ssvs"] = e.maxSSVs;
    j["grid"] = e.grid;
    return j;
  }
  j["op"] = e.op == EditOp::kCut ? "cut" : "merge";
  j["camera"] = cameraToJson(e.camera);
  nlohmann::json s = nlohmann::json::array();
  for (const Vec2& p : e.stroke) s.push_back({p.x(), p.y()});
  j["stroke"] = std::move(s);
  return j;
}

nlohmann::json editScriptToJson(const EditScript& script) {
  nlohmann::json j = nlohmann::json::array();
  for (const Edit& e : script) j.push_back(editToJson(e));
  return j;
}

std::string editScriptToText(const EditScript& script) { return editScriptToJson(script).dump(2) + "\n"; }

Result<Edit> editFromJson(const nlohmann::json& j, const std::string& where) {
  using R = Result<Edit>;
  if (!j.is_object()) return R::failure(where + ": edit is not an object");
  Edit e;
  if (!j.contains("op") || !j["op"].is_string()) return R::failure(where + ": missing 'op'");
  const std::string op = j["op"].get<std::string>();
  if (op == "cut")
    e.op = EditOp::kCut;
  else if (op == "merge")
    e.op = EditOp::kMerge;
  else if (op == "grow") {
    e.op = EditOp::kGrow;
    if (j.contains("level")) {
      SegmentationLevel lv;
      if (!j["level"].is_string() || !parseSegmentationLevel(j["level"].get<std::string>(), &lv))
        return R::failure(where + ": 'level' must be \"tight\", \"balanced\" or \"coarse\"");
      e.level = j["level"].get<std::string>();
    }
    if (j.contains("max_ssvs")) {
      if (!io::jsonIntInRange(j["max_ssvs"], 0, kMaxEditSSVs, &e.maxSSVs))
        return R::failure(where + ": 'max_ssvs' must be an integer from 0 to " +
                          std::to_string(kMaxEditSSVs));
    }
    if (j.contains("grid")) {
      if (!io::jsonIntInRange(j["grid"], kMinEditGrid, kMaxEditGrid, &e.grid))
        return R::failure(where + ": 'grid' must be an integer from " +
                          std::to_string(kMinEditGrid) + " to " + std::to_string(kMaxEditGrid));
    }
    return e;
  } else
    return R::failure(where + ": 'op' must be \"cut\", \"merge\" or \"grow\", not \"" + op + "\"");
  if (!j.contains("camera")) return R::failure(where + ": missing 'camera'");
  auto cam = cameraFromJson(j["camera"], where);
  if (!cam) return R::failure(cam.error());
  e.camera = *cam;
  if (!j.contains("stroke") || !j["stroke"].is_array())
    return R::failure(where + ": 'stroke' must be a list of [x,y]");
  for (const auto& p : j["stroke"]) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      return R::failure(where + ": 'stroke' point is not [x,y]");
    const Vec2 v(p[0].get<double>(), p[1].get<double>());
    if (!v.allFinite()) return R::failure(where + ": 'stroke' point not finite");
    e.stroke.push_back(v);
  }
  if (e.op == EditOp::kCut && e.stroke.size() < 2)
    return R::failure(where + ": a cut needs at least 2 stroke points");
  if (e.stroke.empty()) return R::failure(where + ": empty 'stroke'");
  return e;
}

Result<EditScript> parseEditScript(const std::string& text, const std::string& path) {
  using R = Result<EditScript>;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& ex) {
    return R::failure(path + ": not valid JSON (" + ex.what() + ")");
  }
  if (!j.is_array()) return R::failure(path + ": an edit script must be a JSON list of edits");
  EditScript script;
  for (std::size_t i = 0; i < j.size(); ++i) {
    auto e = editFromJson(j[i], path + ": edit " + std::to_string(i));
    if (!e) return R::failure(e.error());
    script.push_back(*e);
  }
  return script;
}

Result<EditScript> readEditScript(const std::string& path) {
  auto text = io::readFile(path);
  if (!text) return Result<EditScript>::failure(text.error());
  return parseEditScript(*text, path);
}

Status writeEditScript(const std::string& path, const EditScript& script) {
  return io::writeFileAtomic(path, editScriptToText(script));
}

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

std::string segmentationToJsonText(const Segmentation& s) {
  nlohmann::json j = nlohmann::json::object();
  j["region_count"] = s.regionCount;
  j["triangle_region"] = s.triangleRegion;
  nlohmann::json m = nlohmann::json::array();
  for (const MedialPoint& p : s.medial)
    m.push_back({p.position.x(), p.position.y(), p.position.z(), p.radius, p.region});
  j["medial"] = std::move(m);
  j["medial_neighbors"] = s.medialNeighbors;
  return j.dump() + "\n";
}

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
  // §5.3: points whose ball touches a triangle of another cut region are shared across the cut
  // and get a copy for that triangle's region. Only triangles on a cut boundary can be touched
  // first (the ball is empty of surface), so only those are searched.
  {
    const std::vector<std::vector<int>> adj = triangleAdjacency(mesh);
    std::vector<int> boundary;
    std::vector<Vec3> cents;
    for (int t = 0; t < nt; ++t) {
      bool onCut = false;
      for (int u : adj[static_cast<std::size_t>(t)])
        onCut = onCut || cuts.triangleRegion[static_cast<std::size_t>(u)] != cuts.triangleRegion[static_cast<std::size_t>(t)];
      if (!onCut) continue;
      boundary.push_back(t);
      cents.push_back(mesh.triangleCentroid(t));
    }
    double triRadius = 0.0;
    for (int t : boundary)
      for (int k = 0; k < 3; ++k)
        triRadius = std::max(triRadius, (mesh.vertices[mesh.triangles[t][k]] - mesh.triangleCentroid(t)).norm());
    const detail::PointTree tree(std::move(cents));
    const CutOptions co;
    const double absTol = co.touchAbsolute * mesh.bounds().diagonal();
    for (int i = 0; i < ma.size() && !tree.empty(); ++i) {
      const int own = i < static_cast<int>(ma.closestTriangle.size()) ? ma.closestTriangle[static_cast<std::size_t>(i)] : -1;
      if (own < 0) continue;
      const int ownCut = cuts.triangleRegion[static_cast<std::size_t>(own)];
      const Vec3& x = ma.points[static_cast<std::size_t>(i)];
      const double reach = ma.radius[static_cast<std::size_t>(i)] * (1.0 + co.touchTolerance) + absTol;
      for (int k : tree.within(x, reach + triRadius)) {
        const int t = boundary[static_cast<std::size_t>(k)];
        if (cuts.triangleRegion[static_cast<std::size_t>(t)] == ownCut) continue;
        const auto& tri = mesh.triangles[t];
        const Vec3 c = closestPointOnTriangle(x, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
        if ((c - x).norm() <= reach) labelsOf[static_cast<std::size_t>(i)].insert(out.triangleRegion[static_cast<std::size_t>(t)]);
      }
    }
  }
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

io::ApproximationFile editedApproximationFile(const EditedApproximation& a, const EditSource& src) {
  io::ApproximationFile f;
  f.sourcePath = src.meshPath;
  const int nt = static_cast<int>(a.segmentation.triangleRegion.size());
  const int inputTriangles = src.originalTriangle.empty() ? nt : src.inputTriangles;
  f.sourceTriangles = inputTriangles;
  f.sourceVertices = src.inputVertices;
  f.ssvs = a.ssvs;
  f.triangleRegion.assign(static_cast<std::size_t>(inputTriangles), -1);
  for (int t = 0; t < nt; ++t) {
    const int o = src.originalTriangle.empty() ? t : src.originalTriangle[static_cast<std::size_t>(t)];
    SSV_ASSERT(o >= 0 && o < inputTriangles);
    f.triangleRegion[static_cast<std::size_t>(o)] = a.segmentation.triangleRegion[static_cast<std::size_t>(t)];
  }
  int last = 0;  // dropped (degenerate) input triangles: region of the previous kept one
  for (int& l : f.triangleRegion) {
    if (l < 0) l = last;
    last = l;
  }
  f.error = a.error;
  f.stats = nlohmann::json::object();
  f.stats["method"] = "edit";
  f.stats["base"] = src.baseName;
  f.stats["level"] = src.level;
  f.stats["max_ssvs"] = src.maxSSVs;
  f.stats["edits"] = a.edits;
  f.stats["ssvs"] = a.ssvs.size();
  if (!a.segmentation.medial.empty()) {
    io::MedialAxisData m;
    for (const MedialPoint& p : a.segmentation.medial) {
      m.points.push_back(p.position);
      m.radius.push_back(p.radius);
      m.region.push_back(p.region);
    }
    f.medialAxis = std::move(m);
  }
  return f;
}

void EditHistory::push(Edit edit) {
  script_.resize(static_cast<std::size_t>(cursor_));
  script_.push_back(std::move(edit));
  cursor_ = static_cast<int>(script_.size());
}

}  // namespace ssv::approx
