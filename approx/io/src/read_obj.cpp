// Wavefront OBJ reader: "v x y z [w | r g b]" and "f" with v, v/vt, v//vn, v/vt/vn corners;
// negative indices count back from the last vertex defined so far; polygons are
// fan-triangulated. Texture coordinates, normals, groups, materials, lines and points are
// ignored; a statement that is not OBJ at all is an error (so a wrong file is not read as empty).
#include <string>

#include "mesh_readers.h"

namespace ssv::io::detail {

namespace {

bool isKnownIgnoredStatement(std::string_view k) {
  static constexpr std::string_view kKnown[] = {
      "vt",        "vn",    "vp",    "g",      "o",     "s",        "usemtl",   "mtllib",
      "l",         "p",     "mg",    "lod",    "bevel", "c_interp", "d_interp", "shadow_obj",
      "trace_obj", "ctech", "stech", "call",   "csh",   "maplib",   "usemap",   "con",
      "sp",        "end",   "trim",  "hole",   "scrv",  "bmat",     "step",     "curv",
      "curv2",     "surf",  "parm",  "cstype", "deg",   "bsp",      "bzp",      "cdc",
      "cdp",       "res",   "vc",    "usemap"};
  for (std::string_view s : kKnown) {
    if (k == s) return true;
  }
  return false;
}

}  // namespace

Result<TriangleMesh> parseObj(std::string_view data, const std::string& name) {
  using R = Result<TriangleMesh>;
  auto fail = [&](const std::string& msg) { return R::failure(name + ": " + msg); };
  auto at = [](int line) { return "line " + std::to_string(line) + ": "; };

  TriangleMesh mesh;
  // Faces are resolved after the whole file is read (positive indices may point forward in
  // some exporters' output); remember the line of each polygon for messages.
  struct RawIndex {
    std::int64_t index;
    int line;
  };
  std::vector<RawIndex> corners;
  std::vector<std::pair<size_t, size_t>> polys;  // [begin, end) into corners
  LineReader lr(data);
  std::string_view line;
  std::vector<std::string_view> tokens;
  int faceCount = 0;
  while (lr.next(line)) {
    const size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    tokenize(line, tokens);
    if (tokens.empty()) continue;
    const std::string_view k = tokens[0];
    if (k == "v") {
      if (tokens.size() < 4) {
        return fail(at(lr.lineNumber()) + "vertex needs 3 coordinates, found " +
                    std::to_string(tokens.size() - 1));
      }
      Vec3 p;
      for (int c = 0; c < 3; ++c) {
        if (!parseDouble(tokens[1 + c], p[c])) {
          return fail(at(lr.lineNumber()) + quoted(tokens[1 + c]) + " is not a number");
        }
      }
      if (!finite3(p)) {
        return fail("vertex " + std::to_string(mesh.vertices.size() + 1) + " (line " +
                    std::to_string(lr.lineNumber()) + ") has a non-finite coordinate");
      }
      mesh.vertices.push_back(p);
    } else if (k == "f" || k == "fo") {
      ++faceCount;
      if (tokens.size() < 4) {
        return fail(at(lr.lineNumber()) + "face " + std::to_string(faceCount) + " has " +
                    std::to_string(tokens.size() - 1) + " vertices (at least 3 needed)");
      }
      const size_t begin = corners.size();
      for (size_t c = 1; c < tokens.size(); ++c) {
        std::string_view t = tokens[c];
        const size_t slash = t.find('/');
        if (slash != std::string_view::npos) t = t.substr(0, slash);
        std::int64_t idx = 0;
        if (!parseInt(t, idx)) {
          return fail(at(lr.lineNumber()) + "'" + printable(tokens[c]) +
                      "' is not a face corner (v, v/vt, v//vn or v/vt/vn)");
        }
        if (idx == 0) return fail(at(lr.lineNumber()) + "vertex index 0 (OBJ indices start at 1)");
        if (idx < 0) {
          const std::int64_t resolved = static_cast<std::int64_t>(mesh.vertices.size()) + idx + 1;
          if (resolved < 1) {
            return fail("face " + std::to_string(faceCount) + " (line " +
                        std::to_string(lr.lineNumber()) + ") references vertex " +
                        std::to_string(idx) + " but only " + std::to_string(mesh.vertices.size()) +
                        " vertices are defined before it");
          }
          idx = resolved;
        }
        corners.push_back({idx, lr.lineNumber()});
      }
      polys.emplace_back(begin, corners.size());
    } else if (!isKnownIgnoredStatement(k)) {
      return fail(at(lr.lineNumber()) + quoted(k) + " is not an OBJ statement");
    }
  }
  const std::int64_t nv = static_cast<std::int64_t>(mesh.vertices.size());
  std::vector<int> poly;
  for (size_t f = 0; f < polys.size(); ++f) {
    poly.clear();
    for (size_t c = polys[f].first; c < polys[f].second; ++c) {
      if (corners[c].index > nv) {
        return fail("face " + std::to_string(f + 1) + " (line " + std::to_string(corners[c].line) +
                    ") references vertex " + std::to_string(corners[c].index) +
                    " but the file has " + std::to_string(nv));
      }
      poly.push_back(static_cast<int>(corners[c].index - 1));
    }
    appendFan(poly, mesh.triangles);
  }
  if (mesh.triangles.empty()) {
    return fail(mesh.vertices.empty() ? "file has no vertices and no faces" : "file has no faces");
  }
  return mesh;
}

}  // namespace ssv::io::detail
