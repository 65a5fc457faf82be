#include "ssv/io/edit_script_json.h"

#include <algorithm>
#include <cmath>

#include "ssv/geometry/assert.h"
#include "ssv/io/atomic_file.h"
#include "ssv/io/json_int.h"

namespace ssv::io {

using approx::EditOp;
using approx::MedialPoint;
using approx::parseSegmentationLevel;
using approx::SegmentationLevel;

namespace {
Result<Vec3> vec3FromJson(const nlohmann::json& j, const std::string& where, const char* key) {
  if (!j.contains(key))
    return Result<Vec3>::failure(where + ": camera field '" + key + "' missing");
  const nlohmann::json& a = j.at(key);
  if (!a.is_array() || a.size() != 3 || !a[0].is_number() || !a[1].is_number() || !a[2].is_number())
    return Result<Vec3>::failure(where + ": camera field '" + key + "' is not [x,y,z]");
  Vec3 v(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
  if (!v.allFinite())
    return Result<Vec3>::failure(where + ": camera field '" + key + "' not finite");
  return v;
}
}  // namespace

nlohmann::json cameraToJson(const Camera& c) {
  nlohmann::json j = nlohmann::json::object();
  j["eye"] = {c.eye.x(), c.eye.y(), c.eye.z()};
  j["target"] = {c.target.x(), c.target.y(), c.target.z()};
  j["up"] = {c.up.x(), c.up.y(), c.up.z()};
  j["fovy_deg"] = c.fovyDegrees;
  j["aspect"] = c.aspect;
  j["near"] = c.nearPlane;
  j["far"] = c.farPlane;
  return j;
}

Result<Camera> cameraFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) return Result<Camera>::failure(where + ": camera is not an object");
  Camera c;
  auto eye = vec3FromJson(j, where, "eye");
  if (!eye) return Result<Camera>::failure(eye.error());
  auto target = vec3FromJson(j, where, "target");
  if (!target) return Result<Camera>::failure(target.error());
  c.eye = *eye;
  c.target = *target;
  if (j.contains("up")) {
    auto up = vec3FromJson(j, where, "up");
    if (!up) return Result<Camera>::failure(up.error());
    c.up = *up;
  }
  auto num = [&](const char* key, double* out) -> bool {
    if (!j.contains(key)) return true;
    if (!j.at(key).is_number()) return false;
    *out = j.at(key).get<double>();
    return std::isfinite(*out);
  };
  if (!num("fovy_deg", &c.fovyDegrees) || !(c.fovyDegrees > 0.0 && c.fovyDegrees < 180.0))
    return Result<Camera>::failure(where + ": camera field 'fovy_deg' must be in (0,180)");
  if (!num("aspect", &c.aspect) || !(c.aspect > 0.0))
    return Result<Camera>::failure(where + ": camera field 'aspect' must be > 0");
  if (!num("near", &c.nearPlane) || !num("far", &c.farPlane) || !(c.nearPlane > 0.0) ||
      !(c.farPlane > c.nearPlane))
    return Result<Camera>::failure(where + ": camera fields 'near'/'far' need 0 < near < far");
  if ((c.target - c.eye).norm() <= 0.0)
    return Result<Camera>::failure(where + ": camera eye equals target");
  return c;
}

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

std::string editScriptToText(const EditScript& script) {
  return editScriptToJson(script).dump(2) + "\n";
}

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
      if (!jsonIntInRange(j["max_ssvs"], 0, kMaxEditSSVs, &e.maxSSVs))
        return R::failure(where + ": 'max_ssvs' must be an integer from 0 to " +
                          std::to_string(kMaxEditSSVs));
    }
    if (j.contains("grid")) {
      if (!jsonIntInRange(j["grid"], kMinEditGrid, kMaxEditGrid, &e.grid))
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
  auto text = readFile(path);
  if (!text) return Result<EditScript>::failure(text.error());
  return parseEditScript(*text, path);
}

Status writeEditScript(const std::string& path, const EditScript& script) {
  return writeFileAtomic(path, editScriptToText(script));
}

std::string segmentationToJsonText(const approx::Segmentation& s) {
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

ApproximationFile editedApproximationFile(const approx::EditedApproximation& a,
                                          const EditSource& src) {
  ApproximationFile f;
  f.sourcePath = src.meshPath;
  const int nt = static_cast<int>(a.segmentation.triangleRegion.size());
  const int inputTriangles = src.originalTriangle.empty() ? nt : src.inputTriangles;
  f.sourceTriangles = inputTriangles;
  f.sourceVertices = src.inputVertices;
  f.ssvs = a.ssvs;
  f.triangleRegion.assign(static_cast<std::size_t>(inputTriangles), -1);
  for (int t = 0; t < nt; ++t) {
    const int o =
        src.originalTriangle.empty() ? t : src.originalTriangle[static_cast<std::size_t>(t)];
    SSV_ASSERT(o >= 0 && o < inputTriangles);
    f.triangleRegion[static_cast<std::size_t>(o)] =
        a.segmentation.triangleRegion[static_cast<std::size_t>(t)];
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
    approx::MedialAxisData m;
    for (const MedialPoint& p : a.segmentation.medial) {
      m.points.push_back(p.position);
      m.radius.push_back(p.radius);
      m.region.push_back(p.region);
    }
    f.medialAxis = std::move(m);
  }
  return f;
}

}  // namespace ssv::io
