// The .ssv.json file (format "ssv-approximation"): writer and validating parser.
//
// Output is deterministic: nlohmann::json keeps object keys sorted, numbers are printed by
// nlohmann's shortest round-trip formatting (Grisu2; parsing the text gives back the same
// doubles bit for bit), and the layout is fixed: objects one key per line, arrays of numbers
// and arrays of points on one line each.
#include "ssv/io/ssv_json.h"

#include <cmath>

#include "ssv/io/atomic_file.h"

namespace ssv::io {

namespace {

using json = nlohmann::json;

json vec3ToJson(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

bool isScalarArray(const json& j) {
  for (const json& e : j) {
    if (e.is_structured()) return false;
  }
  return true;
}

/// Arrays whose elements are all scalars or arrays of scalars go on one line.
bool isFlat(const json& j) {
  if (!j.is_array()) return false;
  for (const json& e : j) {
    if (e.is_object()) return false;
    if (e.is_array() && !isScalarArray(e)) return false;
  }
  return true;
}

void writeValue(const json& j, int indent, std::string& out) {
  if (j.is_object() && !j.empty()) {
    out += "{\n";
    size_t i = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++i) {
      out.append(static_cast<size_t>(indent + 2), ' ');
      out += json(it.key()).dump();
      out += ": ";
      writeValue(it.value(), indent + 2, out);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out.append(static_cast<size_t>(indent), ' ');
    out += '}';
  } else if (j.is_array() && !j.empty() && !isFlat(j)) {
    out += "[\n";
    for (size_t i = 0; i < j.size(); ++i) {
      out.append(static_cast<size_t>(indent + 2), ' ');
      writeValue(j[i], indent + 2, out);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out.append(static_cast<size_t>(indent), ' ');
    out += ']';
  } else {
    out += j.dump();  // scalars, empty containers and flat arrays
  }
}

/// First non-finite number in `j` as a JSON-pointer-like path, or "".
std::string findNonFinite(const json& j, const std::string& where) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) return where;
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      std::string r = findNonFinite(it.value(), where.empty() ? it.key() : where + "." + it.key());
      if (!r.empty()) return r;
    }
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) {
      std::string r = findNonFinite(j[i], where + "[" + std::to_string(i) + "]");
      if (!r.empty()) return r;
    }
  }
  return "";
}

/// Deepest nesting of [ and { outside strings; refuses absurd nesting before nlohmann sees it.
int maxDepth(const std::string& text) {
  int depth = 0, best = 0;
  bool inString = false, escape = false;
  for (char c : text) {
    if (inString) {
      if (escape) escape = false;
      else if (c == '\\') escape = true;
      else if (c == '"') inString = false;
      continue;
    }
    if (c == '"') inString = true;
    else if (c == '[' || c == '{') best = std::max(best, ++depth);
    else if (c == ']' || c == '}') --depth;
  }
  return best;
}

/// Field-checking helpers; each returns an error message ("" when fine).
class Checker {
 public:
  explicit Checker(const std::string& path) : path_(path) {}
  std::string err(const std::string& field, const std::string& problem) const {
    return path_ + ": " + field + " " + problem;
  }
  std::string object(const json& parent, const char* key, const std::string& field,
                     const json*& out) const {
    auto it = parent.find(key);
    if (it == parent.end()) return err(field, "is missing");
    if (!it->is_object()) return err(field, "must be an object");
    out = &*it;
    return "";
  }
  std::string array(const json& parent, const char* key, const std::string& field,
                    const json*& out) const {
    auto it = parent.find(key);
    if (it == parent.end()) return err(field, "is missing");
    if (!it->is_array()) return err(field, "must be an array");
    out = &*it;
    return "";
  }
  std::string number(const json& v, const std::string& field, double& out) const {
    if (!v.is_number()) return err(field, "must be a number");
    out = v.get<double>();
    if (!std::isfinite(out)) return err(field, "must be finite");
    return "";
  }
  std::string number(const json& parent, const char* key, const std::string& field,
                     double& out) const {
    auto it = parent.find(key);
    if (it == parent.end()) return err(field, "is missing");
    return number(*it, field, out);
  }
  std::string integer(const json& v, const std::string& field, std::int64_t& out) const {
    if (v.is_number_integer()) {
      out = v.get<std::int64_t>();
      return "";
    }
    if (v.is_number_float()) {
      const double d = v.get<double>();
      if (std::isfinite(d) && d == std::floor(d) && std::abs(d) < 9e15) {
        out = static_cast<std::int64_t>(d);
        return "";
      }
    }
    return err(field, "must be an integer");
  }
  std::string integer(const json& parent, const char* key, const std::string& field,
                      std::int64_t& out) const {
    auto it = parent.find(key);
    if (it == parent.end()) return err(field, "is missing");
    return integer(*it, field, out);
  }
  std::string point(const json& v, const std::string& field, Vec3& out) const {
    if (!v.is_array() || v.size() != 3) return err(field, "must be an array [x, y, z]");
    for (int k = 0; k < 3; ++k) {
      const std::string e = number(v[static_cast<size_t>(k)], field + "[" + std::to_string(k) + "]", out[k]);
      if (!e.empty()) return e;
    }
    return "";
  }

 private:
  const std::string& path_;
};

}  // namespace

json ssvToJson(const SSV& s) {
  json j = json::object();
  j["type"] = kindName(kindOf(s));
  j["radius"] = radiusOf(s);
  json pts = json::array();
  switch (kindOf(s)) {
    case SSVKind::kPoint: pts.push_back(vec3ToJson(std::get<PointSSV>(s).center)); break;
    case SSVKind::kLine: {
      const auto& l = std::get<LineSSV>(s);
      pts.push_back(vec3ToJson(l.a));
      pts.push_back(vec3ToJson(l.b));
      break;
    }
    case SSVKind::kRect: {
      const auto& r = std::get<RectSSV>(s);
      pts.push_back(vec3ToJson(r.origin));
      pts.push_back(vec3ToJson(r.origin + r.edge0));
      pts.push_back(vec3ToJson(r.origin + r.edge1));
      break;
    }
  }
  j["points"] = std::move(pts);
  return j;
}

Result<SSV> ssvFromJson(const json& j, const std::string& where) {
  using R = Result<SSV>;
  // `where` is "PATH: ssvs[3]" style: the path and the field prefix.
  auto fail = [&](const std::string& problem) { return R::failure(where + problem); };
  if (!j.is_object()) return fail(" must be an object {\"type\", \"radius\", \"points\"}");
  auto type = j.find("type");
  if (type == j.end()) return fail(".type is missing");
  if (!type->is_string()) return fail(".type must be a string");
  const std::string t = type->get<std::string>();
  size_t want = 0;
  if (t == "point") want = 1;
  else if (t == "line") want = 2;
  else if (t == "rectangle") want = 3;
  else return fail(".type '" + t.substr(0, 40) + "' is not one of point, line, rectangle");
  auto rad = j.find("radius");
  if (rad == j.end()) return fail(".radius is missing");
  if (!rad->is_number()) return fail(".radius must be a number");
  const double r = rad->get<double>();
  if (!std::isfinite(r) || r < 0) return fail(".radius must be finite and >= 0");
  auto pts = j.find("points");
  if (pts == j.end()) return fail(".points is missing");
  if (!pts->is_array()) return fail(".points must be an array of [x, y, z]");
  if (pts->size() != want) {
    return fail(".points must have " + std::to_string(want) + (want == 1 ? " point" : " points") +
                " for a " + t + " (has " + std::to_string(pts->size()) + ")");
  }
  Vec3 p[3];
  for (size_t i = 0; i < want; ++i) {
    const json& v = (*pts)[i];
    const std::string f = ".points[" + std::to_string(i) + "]";
    if (!v.is_array() || v.size() != 3) return fail(f + " must be an array [x, y, z]");
    for (size_t k = 0; k < 3; ++k) {
      if (!v[k].is_number() || !std::isfinite(v[k].get<double>())) {
        return fail(f + "[" + std::to_string(k) + "] must be a finite number");
      }
      p[i][static_cast<int>(k)] = v[k].get<double>();
    }
  }
  if (want == 1) return SSV(PointSSV{p[0], r});
  if (want == 2) return SSV(LineSSV{p[0], p[1], r});
  const Vec3 e0 = p[1] - p[0], e1 = p[2] - p[0];
  const double scale = e0.norm() * e1.norm();
  if (std::abs(e0.dot(e1)) > 1e-6 * scale) {
    return fail(" rectangle edges not perpendicular (cos angle " +
                std::to_string(e0.dot(e1) / scale) + "); p1-p0 and p2-p0 must be orthogonal");
  }
  return SSV(RectSSV{p[0], e0, e1, r});
}

json toJson(const ApproximationFile& file) {
  json j = json::object();
  j["format"] = "ssv-approximation";
  j["version"] = kSsvJsonFormatVersion;
  j["source"] = {
      {"path", file.sourcePath},
      {"triangles", file.sourceTriangles},
      {"vertices", file.sourceVertices},
      {"format", file.sourceFormat},
      {"up_axis", file.sourceUpAxis.empty() ? json(nullptr) : json(file.sourceUpAxis)},
      {"unit_m", file.sourceUnitMeters > 0 ? json(file.sourceUnitMeters) : json(nullptr)},
      {"scale", file.sourceScale}};
  if (file.sourceDefects) {
    const MeshDefects& d = *file.sourceDefects;
    j["source"]["defects"] = {{"boundary_edges", d.boundaryEdges},
                              {"non_manifold_edges", d.nonManifoldEdges},
                              {"non_manifold_vertices", d.nonManifoldVertices},
                              {"components", d.components},
                              {"flipped_patches", d.flippedPatches},
                              {"non_orientable", d.nonOrientable}};
  }
  json ssvs = json::array();
  for (const SSV& s : file.ssvs) ssvs.push_back(ssvToJson(s));
  j["ssvs"] = std::move(ssvs);
  j["triangle_region"] = file.triangleRegion;
  json err = {{"epsilon", file.error.epsilon},
              {"epsilon1", file.error.epsilon1},
              {"epsilon2", file.error.epsilon2},
              {"hausdorff", file.error.hausdorff},
              {"bbox_diagonal", file.error.bboxDiagonal}};
  if (file.error.iou) err["iou"] = *file.error.iou;
  if (const auto& u = file.error.unionError) {
    err["union_epsilon"] = u->epsilon;
    err["union_mesh_to_ssv"] = u->meshToSsv;
    err["union_ssv_to_mesh"] = u->ssvToMesh;
    err["union_hausdorff"] = u->hausdorff;
    err["union_samples"] = u->samples;
    err["union_exposed_area"] = u->exposedArea;
  }
  j["error"] = std::move(err);
  j["stats"] = file.stats.is_null() ? json::object() : file.stats;
  if (file.medialAxis) {
    json pts = json::array();
    for (const Vec3& p : file.medialAxis->points) pts.push_back(vec3ToJson(p));
    j["medial_axis"] = {{"points", std::move(pts)},
                        {"radius", file.medialAxis->radius},
                        {"region", file.medialAxis->region}};
  }
  return j;
}

std::string toJsonText(const ApproximationFile& file) {
  std::string out;
  writeValue(toJson(file), 0, out);
  out += '\n';
  return out;
}

namespace {

/// The "format" and "version" keys: an SSV approximation of a version this build reads.
Status checkFormatAndVersion(const json& j, const Checker& ck, const std::string& path) {
  auto failIf = [&](const std::string& e) { return !e.empty(); };
  if (!j.is_object()) return Status::failure(path + ": top level must be a JSON object");
  auto fmt = j.find("format");
  if (fmt == j.end() || !fmt->is_string() || fmt->get<std::string>() != "ssv-approximation") {
    return Status::failure(path +
                           ": not an SSV approximation (\"format\" must be \"ssv-approximation\")");
  }
  std::int64_t version = 0;
  if (std::string e = ck.integer(j, "version", "version", version); failIf(e))
    return Status::failure(e);
  if (version < 1) {
    return Status::failure(path + ": invalid version " + std::to_string(version) +
                           " (versions start at 1)");
  }
  if (version > kSsvJsonFormatVersion) {
    return Status::failure(path + ": version " + std::to_string(version) +
                           " is newer than this build reads (versions 1 to " +
                           std::to_string(kSsvJsonFormatVersion) + ")");
  }
  return {};
}

/// "source": path, triangle and vertex counts.
/// The optional keys of "source" (version 2 on): format, up_axis (string or null), unit_m
/// (positive number or null), scale (positive number). Returns the error, "" when valid.
std::string parseSourceFrame(const json& source, const Checker& ck, ApproximationFile& f) {
  if (auto it = source.find("format"); it != source.end()) {
    if (!it->is_string()) return ck.err("source.format", "must be a string");
    f.sourceFormat = it->get<std::string>();
  }
  if (auto it = source.find("up_axis"); it != source.end() && !it->is_null()) {
    if (!it->is_string()) return ck.err("source.up_axis", "must be a string or null");
    f.sourceUpAxis = it->get<std::string>();
  }
  if (auto it = source.find("unit_m"); it != source.end() && !it->is_null()) {
    if (std::string e = ck.number(*it, "source.unit_m", f.sourceUnitMeters); !e.empty()) return e;
    if (f.sourceUnitMeters <= 0) return ck.err("source.unit_m", "must be positive or null");
  }
  if (auto it = source.find("scale"); it != source.end()) {
    if (std::string e = ck.number(*it, "source.scale", f.sourceScale); !e.empty()) return e;
    if (f.sourceScale <= 0) return ck.err("source.scale", "must be positive");
  }
  return "";
}

/// "source.defects" (version 2, optional): the input's defect counts.
Status readDefects(const json& dj, const Checker& ck, ApproximationFile& f) {
  if (!dj.is_object()) return Status::failure(ck.err("source.defects", "must be an object"));
  MeshDefects d;
  const std::pair<const char*, int*> counts[] = {{"boundary_edges", &d.boundaryEdges},
                                                 {"non_manifold_edges", &d.nonManifoldEdges},
                                                 {"non_manifold_vertices", &d.nonManifoldVertices},
                                                 {"components", &d.components},
                                                 {"flipped_patches", &d.flippedPatches}};
  for (const auto& [key, out] : counts) {
    std::int64_t v = 0;
    const std::string field = std::string("source.defects.") + key;
    if (std::string e = ck.integer(dj, key, field, v); !e.empty()) return Status::failure(e);
    if (v < 0 || v > INT32_MAX) return Status::failure(ck.err(field, "must be between 0 and 2^31-1"));
    *out = static_cast<int>(v);
  }
  auto no = dj.find("non_orientable");
  if (no == dj.end() || !no->is_boolean())
    return Status::failure(ck.err("source.defects.non_orientable", "must be true or false"));
  d.nonOrientable = no->get<bool>();
  f.sourceDefects = d;
  return {};
}

Status readSource(const json& j, const Checker& ck, ApproximationFile& f) {
  auto failIf = [&](const std::string& e) { return !e.empty(); };
  const json* source = nullptr;
  if (std::string e = ck.object(j, "source", "source", source); failIf(e))
    return Status::failure(e);
  auto sp = source->find("path");
  if (sp == source->end()) return Status::failure(ck.err("source.path", "is missing"));
  if (!sp->is_string()) return Status::failure(ck.err("source.path", "must be a string"));
  f.sourcePath = sp->get<std::string>();
  std::int64_t tris = 0, verts = 0;
  if (std::string e = ck.integer(*source, "triangles", "source.triangles", tris); failIf(e))
    return Status::failure(e);
  if (std::string e = ck.integer(*source, "vertices", "source.vertices", verts); failIf(e))
    return Status::failure(e);
  if (tris < 0 || tris > INT32_MAX)
    return Status::failure(ck.err("source.triangles", "must be between 0 and 2^31-1"));
  if (verts < 0 || verts > INT32_MAX)
    return Status::failure(ck.err("source.vertices", "must be between 0 and 2^31-1"));
  f.sourceTriangles = static_cast<int>(tris);
  f.sourceVertices = static_cast<int>(verts);
  if (std::string e = parseSourceFrame(*source, ck, f); failIf(e)) return Status::failure(e);
  if (auto dj = source->find("defects"); dj != source->end()) return readDefects(*dj, ck, f);
  return {};
}

/// "ssvs" and "triangle_region" (one index into ssvs per source triangle).
Status readSsvsAndRegions(const json& j, const Checker& ck, const std::string& path,
                          ApproximationFile& f) {
  auto failIf = [&](const std::string& e) { return !e.empty(); };
  const std::int64_t tris = f.sourceTriangles;
  const json* ssvs = nullptr;
  if (std::string e = ck.array(j, "ssvs", "ssvs", ssvs); failIf(e)) return Status::failure(e);
  for (size_t i = 0; i < ssvs->size(); ++i) {
    Result<SSV> s = ssvFromJson((*ssvs)[i], path + ": ssvs[" + std::to_string(i) + "]");
    if (!s) return Status::failure(s.error());
    f.ssvs.push_back(*s);
  }
  const json* region = nullptr;
  if (std::string e = ck.array(j, "triangle_region", "triangle_region", region); failIf(e))
    return Status::failure(e);
  if (static_cast<std::int64_t>(region->size()) != tris) {
    return Status::failure(path + ": triangle_region has " + std::to_string(region->size()) +
                           " entries but source.triangles is " + std::to_string(tris));
  }
  f.triangleRegion.reserve(region->size());
  for (size_t i = 0; i < region->size(); ++i) {
    std::int64_t r = 0;
    const std::string field = "triangle_region[" + std::to_string(i) + "]";
    if (std::string e = ck.integer((*region)[i], field, r); failIf(e)) return Status::failure(e);
    if (r < 0 || r >= static_cast<std::int64_t>(f.ssvs.size())) {
      return Status::failure(path + ": " + field + " = " + std::to_string(r) + " out of range (" +
                             std::to_string(f.ssvs.size()) +
                             (f.ssvs.size() == 1 ? " ssv)" : " ssvs)"));
    }
    f.triangleRegion.push_back(static_cast<int>(r));
  }
  return {};
}

/// "error": the paper's terms, the optional IoU and the optional union keys (all four or none).
Status readError(const json& j, const Checker& ck, ApproximationFile& f) {
  auto failIf = [&](const std::string& e) { return !e.empty(); };
  const json* err = nullptr;
  if (std::string e = ck.object(j, "error", "error", err); failIf(e)) return Status::failure(e);
  if (std::string e = ck.number(*err, "epsilon", "error.epsilon", f.error.epsilon); failIf(e))
    return Status::failure(e);
  if (std::string e = ck.number(*err, "epsilon1", "error.epsilon1", f.error.epsilon1); failIf(e))
    return Status::failure(e);
  if (std::string e = ck.number(*err, "epsilon2", "error.epsilon2", f.error.epsilon2); failIf(e))
    return Status::failure(e);
  if (std::string e = ck.number(*err, "hausdorff", "error.hausdorff", f.error.hausdorff); failIf(e))
    return Status::failure(e);
  if (std::string e = ck.number(*err, "bbox_diagonal", "error.bbox_diagonal", f.error.bboxDiagonal);
      failIf(e))
    return Status::failure(e);
  if (err->contains("iou")) {
    double iou = 0;
    if (std::string e = ck.number((*err)["iou"], "error.iou", iou); failIf(e))
      return Status::failure(e);
    f.error.iou = iou;
  }
  if (err->contains("union_epsilon")) {  // then all four union keys
    approx::UnionError u;
    if (std::string e = ck.number(*err, "union_epsilon", "error.union_epsilon", u.epsilon);
        failIf(e))
      return Status::failure(e);
    if (std::string e =
            ck.number(*err, "union_mesh_to_ssv", "error.union_mesh_to_ssv", u.meshToSsv);
        failIf(e))
      return Status::failure(e);
    if (std::string e =
            ck.number(*err, "union_ssv_to_mesh", "error.union_ssv_to_mesh", u.ssvToMesh);
        failIf(e))
      return Status::failure(e);
    if (std::string e = ck.number(*err, "union_hausdorff", "error.union_hausdorff", u.hausdorff);
        failIf(e))
      return Status::failure(e);
    if (err->contains("union_samples")) {  // version 2: the area-true mean's sample count and area
      if (std::string e = ck.integer((*err)["union_samples"], "error.union_samples", u.samples);
          failIf(e))
        return Status::failure(e);
      if (std::string e =
              ck.number(*err, "union_exposed_area", "error.union_exposed_area", u.exposedArea);
          failIf(e))
        return Status::failure(e);
    }
    f.error.unionError = u;
  }
  return {};
}

/// "medial_axis": parallel arrays of points, radii and region labels (−1 or an SSV index).
Status readMedialAxis(const json& ma, const Checker& ck, const std::string& path,
                      ApproximationFile& f) {
  auto failIf = [&](const std::string& e) { return !e.empty(); };
  if (!ma.is_object()) return Status::failure(ck.err("medial_axis", "must be an object"));
  approx::MedialAxisData m;
  const json *pts = nullptr, *rad = nullptr, *reg = nullptr;
  if (std::string e = ck.array(ma, "points", "medial_axis.points", pts); failIf(e))
    return Status::failure(e);
  if (std::string e = ck.array(ma, "radius", "medial_axis.radius", rad); failIf(e))
    return Status::failure(e);
  if (std::string e = ck.array(ma, "region", "medial_axis.region", reg); failIf(e))
    return Status::failure(e);
  if (rad->size() != pts->size() || reg->size() != pts->size()) {
    return Status::failure(path +
                           ": medial_axis.points, .radius and .region must have the same length (" +
                           std::to_string(pts->size()) + ", " + std::to_string(rad->size()) + ", " +
                           std::to_string(reg->size()) + ")");
  }
  for (size_t i = 0; i < pts->size(); ++i) {
    const std::string idx = "[" + std::to_string(i) + "]";
    Vec3 p;
    double r = 0;
    std::int64_t g = 0;
    if (std::string e = ck.point((*pts)[i], "medial_axis.points" + idx, p); failIf(e))
      return Status::failure(e);
    if (std::string e = ck.number((*rad)[i], "medial_axis.radius" + idx, r); failIf(e))
      return Status::failure(e);
    if (std::string e = ck.integer((*reg)[i], "medial_axis.region" + idx, g); failIf(e))
      return Status::failure(e);
    if (g < -1 || g >= static_cast<std::int64_t>(f.ssvs.size())) {
      return Status::failure(path + ": medial_axis.region" + idx + " = " + std::to_string(g) +
                             " out of range (-1 or an index into " + std::to_string(f.ssvs.size()) +
                             " ssvs)");
    }
    m.points.push_back(p);
    m.radius.push_back(r);
    m.region.push_back(static_cast<int>(g));
  }
  f.medialAxis = std::move(m);
  return {};
}

}  // namespace

Result<ApproximationFile> parseApproximation(const std::string& text, const std::string& path) {
  using R = Result<ApproximationFile>;
  if (text.empty()) return R::failure(path + ": file is empty");
  if (maxDepth(text) > 64)
    return R::failure(path + ": malformed JSON (nesting deeper than 64 levels)");
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for numbers like 1e7777
    std::string what = e.what();
    const size_t close = what.find("] ");
    if (what.rfind("[json.exception", 0) == 0 && close != std::string::npos)
      what = what.substr(close + 2);
    return R::failure(path + ": malformed JSON (" + what + ")");
  }
  const Checker ck(path);
  ApproximationFile f;
  if (Status st = checkFormatAndVersion(j, ck, path); !st) return R::failure(st.error());
  if (Status st = readSource(j, ck, f); !st) return R::failure(st.error());
  if (Status st = readSsvsAndRegions(j, ck, path, f); !st) return R::failure(st.error());
  if (Status st = readError(j, ck, f); !st) return R::failure(st.error());
  if (auto st = j.find("stats"); st != j.end()) {
    if (!st->is_object()) return R::failure(ck.err("stats", "must be an object"));
    f.stats = *st;
  }
  if (auto ma = j.find("medial_axis"); ma != j.end())
    if (Status st = readMedialAxis(*ma, ck, path, f); !st) return R::failure(st.error());
  return f;
}

Result<ApproximationFile> readApproximation(const std::string& path) {
  Result<std::string> text = readFile(path);
  if (!text) return Result<ApproximationFile>::failure(text.error());
  return parseApproximation(*text, path);
}

Status writeApproximation(const std::string& path, const ApproximationFile& file) {
  const json j = toJson(file);
  const std::string bad = findNonFinite(j, "");
  if (!bad.empty()) {
    return Status::failure(path + ": not written: " + bad + " is not finite (JSON cannot hold it)");
  }
  if (file.triangleRegion.size() != static_cast<size_t>(file.sourceTriangles)) {
    return Status::failure(path + ": not written: triangle_region has " +
                           std::to_string(file.triangleRegion.size()) +
                           " entries but source.triangles is " + std::to_string(file.sourceTriangles));
  }
  for (size_t i = 0; i < file.triangleRegion.size(); ++i) {
    const int r = file.triangleRegion[i];
    if (r < 0 || r >= static_cast<int>(file.ssvs.size())) {
      return Status::failure(path + ": not written: triangle_region[" + std::to_string(i) + "] = " +
                             std::to_string(r) + " out of range (" + std::to_string(file.ssvs.size()) +
                             " ssvs)");
    }
  }
  std::string text;
  writeValue(j, 0, text);
  text += '\n';
  // Never write a file this parser would refuse (e.g. rectangle corners that lost their
  // perpendicularity to rounding next to a huge origin).
  if (Result<ApproximationFile> check = parseApproximation(text, path); !check) {
    const std::string& e = check.error();
    return Status::failure(path + ": not written: " + e.substr(std::min(e.size(), path.size() + 2)));
  }
  return writeFileAtomic(path, text);
}

}  // namespace ssv::io
