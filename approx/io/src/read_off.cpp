// OFF reader (Geomview Object File Format): optional [ST][C][N][n]OFF keyword, counts
// "nv nf ne", one vertex per line (the first three numbers; colours, normals, texture coordinates
// after them are ignored), one polygon per line "n i0 .. in-1 [colour]". '#' starts a comment
// anywhere. Polygons are fan-triangulated. 4D OFF and binary OFF are refused with a clear message.
#include <string>

#include "mesh_readers.h"

namespace ssv::io::detail {

namespace {

std::string lineTag(int line) { return "line " + std::to_string(line) + ": "; }

}  // namespace

Result<TriangleMesh> parseOff(std::string_view data, const std::string& name) {
  using R = Result<TriangleMesh>;
  auto fail = [&](const std::string& msg) { return R::failure(name + ": " + msg); };

  LineReader lr(data);
  std::string_view line;
  std::vector<std::string_view> tokens;
  auto nextTokens = [&]() -> bool {
    while (lr.next(line)) {
      const size_t hash = line.find('#');
      if (hash != std::string_view::npos) line = line.substr(0, hash);
      tokenize(line, tokens);
      if (!tokens.empty()) return true;
    }
    return false;
  };

  if (!nextTokens()) return fail("file has no OFF header and no data");
  size_t ti = 0;
  const std::string_view kw = tokens[0];
  std::int64_t probe = 0;
  if (kw.size() >= 3 && kw.substr(kw.size() - 3) == "OFF") {
    const std::string_view prefix = kw.substr(0, kw.size() - 3);
    bool dimGiven = false;
    for (char c : prefix) {
      if (c == '4') return fail("4D OFF files (" + printable(kw) + ") are not supported");
      if (c == 'n') {
        dimGiven = true;
      } else if (c != 'S' && c != 'T' && c != 'C' && c != 'N') {
        return fail("not an OFF file (unknown header keyword '" + printable(kw) + "')");
      }
    }
    ti = 1;
    if (dimGiven) {
      if (ti >= tokens.size() && !nextTokens()) return fail("nOFF header without a dimension");
      if (ti >= tokens.size()) ti = 0;
      std::int64_t dim = 0;
      if (!parseInt(tokens[ti], dim) || dim != 3) {
        return fail("only 3-dimensional OFF is supported (nOFF dimension '" +
                    printable(tokens[ti]) + "')");
      }
      ++ti;
    }
    if (ti < tokens.size() && tokens[ti] == "BINARY") {
      return fail("binary OFF is not supported; convert it to ASCII OFF");
    }
  } else if (!parseInt(kw, probe)) {
    return fail("not an OFF file (expected 'OFF' or vertex/face counts on " +
                lineTag(lr.lineNumber()) + "found '" + printable(kw) + "')");
  }
  if (ti >= tokens.size()) {
    if (!nextTokens()) return fail("missing vertex and face counts after the OFF header");
    ti = 0;
  }
  std::int64_t nv = 0, nf = 0;
  if (tokens.size() < ti + 2 || !parseInt(tokens[ti], nv) || !parseInt(tokens[ti + 1], nf)) {
    return fail(lineTag(lr.lineNumber()) + "expected vertex and face counts, found '" +
                printable(tokens[ti]) + "'");
  }
  if (nv < 0 || nf < 0) return fail("negative vertex or face count in the header");
  // Each vertex line needs at least 6 bytes ("0 0 0\n"), each face at least 8 ("3 0 1 2\n").
  if (nv > static_cast<std::int64_t>(data.size() / 6) + 1 ||
      nf > static_cast<std::int64_t>(data.size() / 8) + 1) {
    return fail("header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                " faces but the file has only " + std::to_string(data.size()) +
                " bytes (truncated?)");
  }

  TriangleMesh mesh;
  mesh.vertices.reserve(static_cast<size_t>(nv));
  for (std::int64_t i = 0; i < nv; ++i) {
    if (!nextTokens()) {
      return fail("truncated: the header declares " + std::to_string(nv) +
                  " vertices but the file ends after " + std::to_string(i));
    }
    if (tokens.size() < 3) {
      return fail(lineTag(lr.lineNumber()) + "vertex " + std::to_string(i) +
                  " needs 3 coordinates, found " + std::to_string(tokens.size()));
    }
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      if (!parseDouble(tokens[k], p[k])) {
        return fail(lineTag(lr.lineNumber()) + "vertex " + std::to_string(i) + ": '" +
                    printable(tokens[k]) + "' is not a number");
      }
    }
    if (!finite3(p)) {
      return fail("vertex " + std::to_string(i) + " (line " + std::to_string(lr.lineNumber()) +
                  ") has a non-finite coordinate");
    }
    mesh.vertices.push_back(p);
  }
  std::vector<int> poly;
  for (std::int64_t f = 0; f < nf; ++f) {
    if (!nextTokens()) {
      return fail("truncated: the header declares " + std::to_string(nf) +
                  " faces but the file ends after " + std::to_string(f));
    }
    std::int64_t n = 0;
    if (!parseInt(tokens[0], n)) {
      return fail(lineTag(lr.lineNumber()) + "face " + std::to_string(f) + ": '" +
                  printable(tokens[0]) + "' is not a vertex count");
    }
    if (n < 3) {
      return fail(lineTag(lr.lineNumber()) + "face " + std::to_string(f) + " has " +
                  std::to_string(n) + " vertices (at least 3 needed)");
    }
    if (n >= static_cast<std::int64_t>(tokens.size())) {  // n + 1 tokens needed (no overflow)
      return fail(lineTag(lr.lineNumber()) + "face " + std::to_string(f) + " declares " +
                  std::to_string(n) + " vertices but lists " + std::to_string(tokens.size() - 1));
    }
    poly.clear();
    for (std::int64_t k = 1; k <= n; ++k) {
      std::int64_t idx = 0;
      if (!parseInt(tokens[k], idx)) {
        return fail(lineTag(lr.lineNumber()) + "face " + std::to_string(f) + ": '" +
                    printable(tokens[k]) + "' is not a vertex index");
      }
      if (idx < 0 || idx >= nv) {
        return fail("face " + std::to_string(f) + " (line " + std::to_string(lr.lineNumber()) +
                    ") references vertex " + std::to_string(idx) + " but the file has " +
                    std::to_string(nv));
      }
      poly.push_back(static_cast<int>(idx));
    }
    appendFan(poly, mesh.triangles);
  }
  if (mesh.triangles.empty()) return fail("file has no faces");
  return mesh;
}

}  // namespace ssv::io::detail
