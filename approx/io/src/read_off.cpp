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

namespace {

/// The data lines as tokens, comments (from '#') and blank lines skipped.
class OffTokens {
 public:
  explicit OffTokens(std::string_view data) : lr_(data) {}
  /// The next line with tokens into `tokens`; false at the end of the data.
  bool next() {
    std::string_view line;
    while (lr_.next(line)) {
      const size_t hash = line.find('#');
      if (hash != std::string_view::npos) line = line.substr(0, hash);
      tokenize(line, tokens);
      if (!tokens.empty()) return true;
    }
    return false;
  }
  int line() const { return lr_.lineNumber(); }
  std::vector<std::string_view> tokens;

 private:
  LineReader lr_;
};

struct OffCounts {
  std::int64_t vertices = 0, faces = 0;
};

/// The header keyword ([ST][C][N][n]OFF, 4D refused; a file may also start with the counts),
/// the dimension of nOFF (3 only), and the vertex and face counts, bounded by what `dataSize`
/// bytes can hold.
Result<OffCounts> readOffHeader(OffTokens& in, std::size_t dataSize) {
  if (!in.next()) return Result<OffCounts>::failure("file has no OFF header and no data");
  size_t ti = 0;
  const std::string_view kw = in.tokens[0];
  std::int64_t probe = 0;
  if (kw.size() >= 3 && kw.substr(kw.size() - 3) == "OFF") {
    const std::string_view prefix = kw.substr(0, kw.size() - 3);
    bool dimGiven = false;
    for (char c : prefix) {
      if (c == '4')
        return Result<OffCounts>::failure("4D OFF files (" + printable(kw) + ") are not supported");
      if (c == 'n') {
        dimGiven = true;
      } else if (c != 'S' && c != 'T' && c != 'C' && c != 'N') {
        return Result<OffCounts>::failure("not an OFF file (unknown header keyword '" +
                                          printable(kw) + "')");
      }
    }
    ti = 1;
    if (dimGiven) {
      if (ti >= in.tokens.size() && !in.next())
        return Result<OffCounts>::failure("nOFF header without a dimension");
      if (ti >= in.tokens.size()) ti = 0;
      std::int64_t dim = 0;
      if (!parseInt(in.tokens[ti], dim) || dim != 3) {
        return Result<OffCounts>::failure("only 3-dimensional OFF is supported (nOFF dimension '" +
                                          printable(in.tokens[ti]) + "')");
      }
      ++ti;
    }
    if (ti < in.tokens.size() && in.tokens[ti] == "BINARY") {
      return Result<OffCounts>::failure("binary OFF is not supported; convert it to ASCII OFF");
    }
  } else if (!parseInt(kw, probe)) {
    return Result<OffCounts>::failure("not an OFF file (expected 'OFF' or vertex/face counts on " +
                                      lineTag(in.line()) + "found '" + printable(kw) + "')");
  }
  if (ti >= in.tokens.size()) {
    if (!in.next())
      return Result<OffCounts>::failure("missing vertex and face counts after the OFF header");
    ti = 0;
  }
  std::int64_t nv = 0, nf = 0;
  if (in.tokens.size() < ti + 2 || !parseInt(in.tokens[ti], nv) ||
      !parseInt(in.tokens[ti + 1], nf)) {
    return Result<OffCounts>::failure(lineTag(in.line()) +
                                      "expected vertex and face counts, found '" +
                                      printable(in.tokens[ti]) + "'");
  }
  if (nv < 0 || nf < 0)
    return Result<OffCounts>::failure("negative vertex or face count in the header");
  // Each vertex line needs at least 6 bytes ("0 0 0\n"), each face at least 8 ("3 0 1 2\n").
  if (nv > static_cast<std::int64_t>(dataSize / 6) + 1 ||
      nf > static_cast<std::int64_t>(dataSize / 8) + 1) {
    return Result<OffCounts>::failure("header declares " + std::to_string(nv) + " vertices and " +
                                      std::to_string(nf) + " faces but the file has only " +
                                      std::to_string(dataSize) + " bytes (truncated?)");
  }
  return OffCounts{nv, nf};
}

/// Vertex i from the current line: 3 finite coordinates (extra tokens, e.g. colours, ignored).
Status readOffVertex(const OffTokens& in, std::int64_t i, Vec3* out) {
  if (in.tokens.size() < 3) {
    return Status::failure(lineTag(in.line()) + "vertex " + std::to_string(i) +
                           " needs 3 coordinates, found " + std::to_string(in.tokens.size()));
  }
  Vec3 p;
  for (int k = 0; k < 3; ++k) {
    if (!parseDouble(in.tokens[k], p[k])) {
      return Status::failure(lineTag(in.line()) + "vertex " + std::to_string(i) + ": '" +
                             printable(in.tokens[k]) + "' is not a number");
    }
  }
  if (!finite3(p)) {
    return Status::failure("vertex " + std::to_string(i) + " (line " + std::to_string(in.line()) +
                           ") has a non-finite coordinate");
  }
  *out = p;
  return {};
}

/// Face f from the current line: a vertex count n ≥ 3 and n indices below nv, fanned into
/// triangles.
Status readOffFace(const OffTokens& in, std::int64_t f, std::int64_t nv, std::vector<int>& poly,
                   TriangleMesh& mesh) {
  std::int64_t n = 0;
  if (!parseInt(in.tokens[0], n)) {
    return Status::failure(lineTag(in.line()) + "face " + std::to_string(f) + ": '" +
                           printable(in.tokens[0]) + "' is not a vertex count");
  }
  if (n < 3) {
    return Status::failure(lineTag(in.line()) + "face " + std::to_string(f) + " has " +
                           std::to_string(n) + " vertices (at least 3 needed)");
  }
  if (n >= static_cast<std::int64_t>(in.tokens.size())) {  // n + 1 in.tokens needed (no overflow)
    return Status::failure(lineTag(in.line()) + "face " + std::to_string(f) + " declares " +
                           std::to_string(n) + " vertices but lists " +
                           std::to_string(in.tokens.size() - 1));
  }
  poly.clear();
  for (std::int64_t k = 1; k <= n; ++k) {
    std::int64_t idx = 0;
    if (!parseInt(in.tokens[k], idx)) {
      return Status::failure(lineTag(in.line()) + "face " + std::to_string(f) + ": '" +
                             printable(in.tokens[k]) + "' is not a vertex index");
    }
    if (idx < 0 || idx >= nv) {
      return Status::failure("face " + std::to_string(f) + " (line " + std::to_string(in.line()) +
                             ") references vertex " + std::to_string(idx) + " but the file has " +
                             std::to_string(nv));
    }
    poly.push_back(static_cast<int>(idx));
  }
  appendFan(poly, mesh.triangles);
  return {};
}

}  // namespace

Result<TriangleMesh> parseOff(std::string_view data, const std::string& name) {
  using R = Result<TriangleMesh>;
  auto fail = [&](const std::string& msg) { return R::failure(name + ": " + msg); };
  OffTokens in(data);
  const Result<OffCounts> counts = readOffHeader(in, data.size());
  if (!counts) return fail(counts.error());
  const std::int64_t nv = counts->vertices, nf = counts->faces;
  TriangleMesh mesh;
  mesh.vertices.reserve(static_cast<size_t>(nv));
  for (std::int64_t i = 0; i < nv; ++i) {
    if (!in.next()) {
      return fail("truncated: the header declares " + std::to_string(nv) +
                  " vertices but the file ends after " + std::to_string(i));
    }
    Vec3 p;
    if (Status st = readOffVertex(in, i, &p); !st) return fail(st.error());
    mesh.vertices.push_back(p);
  }
  std::vector<int> poly;
  for (std::int64_t f = 0; f < nf; ++f) {
    if (!in.next()) {
      return fail("truncated: the header declares " + std::to_string(nf) +
                  " faces but the file ends after " + std::to_string(f));
    }
    if (Status st = readOffFace(in, f, nv, poly, mesh); !st) return fail(st.error());
  }
  if (mesh.triangles.empty()) return fail("file has no faces");
  return mesh;
}

}  // namespace ssv::io::detail
