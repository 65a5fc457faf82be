// STL reader, ASCII and binary. Sniffing: a file whose size is exactly 84 + 50*n (n = the
// triangle count at byte 80) is binary, even when its header starts with "solid" (many binary
// exporters write that); otherwise a file starting with "solid" is ASCII; otherwise it is a
// (possibly truncated) binary file. Facet normals are ignored (the vertex order defines the
// orientation). The caller welds exactly coincident vertices (STL has no shared vertices).
#include <bit>
#include <cstring>
#include <string>

#include "mesh_readers.h"

namespace ssv::io::detail {

namespace {

std::uint32_t readU32le(const char* p) {
  unsigned char b[4];
  std::memcpy(b, p, 4);
  return static_cast<std::uint32_t>(b[0]) | (static_cast<std::uint32_t>(b[1]) << 8) |
         (static_cast<std::uint32_t>(b[2]) << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
}

float readF32le(const char* p) {
  const std::uint32_t u = readU32le(p);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

bool startsWithSolid(std::string_view data) {
  size_t i = 0;
  while (i < data.size() && (isSpace(data[i]) || data[i] == '\n')) ++i;
  return data.substr(i, 5) == "solid";
}

Result<TriangleMesh> parseBinaryStl(std::string_view data, const std::string& name,
                                    std::uint64_t n) {
  TriangleMesh mesh;
  mesh.vertices.reserve(static_cast<size_t>(3 * n));
  mesh.triangles.reserve(static_cast<size_t>(n));
  for (std::uint64_t t = 0; t < n; ++t) {
    const char* rec = data.data() + 84 + 50 * t;
    std::array<int, 3> tri;
    for (int k = 0; k < 3; ++k) {
      const char* v = rec + 12 + 12 * k;
      const Vec3 p(readF32le(v), readF32le(v + 4), readF32le(v + 8));
      if (!finite3(p)) {
        return Result<TriangleMesh>::failure(name + ": triangle " + std::to_string(t) +
                                             " has a non-finite vertex coordinate");
      }
      tri[k] = static_cast<int>(mesh.vertices.size());
      mesh.vertices.push_back(p);
    }
    mesh.triangles.push_back(tri);
  }
  if (mesh.triangles.empty()) {
    return Result<TriangleMesh>::failure(name + ": binary STL has no triangles");
  }
  return mesh;
}

Result<TriangleMesh> parseAsciiStl(std::string_view data, const std::string& name) {
  using R = Result<TriangleMesh>;
  auto fail = [&](int line, const std::string& msg) {
    return R::failure(name + ": line " + std::to_string(line) + ": " + msg);
  };
  TriangleMesh mesh;
  LineReader lr(data);
  std::string_view line;
  std::vector<std::string_view> tokens;
  std::vector<int> poly;
  bool inFacet = false;
  while (lr.next(line)) {
    tokenize(line, tokens);
    if (tokens.empty()) continue;
    const std::string_view k = tokens[0];
    if (k == "vertex") {
      if (!inFacet) return fail(lr.lineNumber(), "'vertex' outside a facet");
      if (tokens.size() < 4) return fail(lr.lineNumber(), "vertex needs 3 coordinates");
      Vec3 p;
      for (int c = 0; c < 3; ++c) {
        if (!parseDouble(tokens[1 + c], p[c])) {
          return fail(lr.lineNumber(), quoted(tokens[1 + c]) + " is not a number");
        }
      }
      if (!finite3(p)) {
        return R::failure(name + ": vertex on line " + std::to_string(lr.lineNumber()) +
                          " has a non-finite coordinate");
      }
      poly.push_back(static_cast<int>(mesh.vertices.size()));
      mesh.vertices.push_back(p);
    } else if (k == "facet") {
      if (inFacet) return fail(lr.lineNumber(), "'facet' without 'endfacet' before it");
      inFacet = true;
      poly.clear();
    } else if (k == "endfacet") {
      if (!inFacet) return fail(lr.lineNumber(), "'endfacet' without 'facet'");
      if (poly.size() < 3) {
        return fail(lr.lineNumber(),
                    "facet has " + std::to_string(poly.size()) + " vertices (at least 3 needed)");
      }
      appendFan(poly, mesh.triangles);
      inFacet = false;
    } else if (k == "solid" || k == "endsolid" || k == "outer" || k == "endloop") {
      // structure only
    } else {
      return fail(lr.lineNumber(), "unexpected '" + printable(k) + "' in ASCII STL");
    }
  }
  if (inFacet) return R::failure(name + ": truncated ASCII STL (last facet has no 'endfacet')");
  if (mesh.triangles.empty()) return R::failure(name + ": ASCII STL has no facets");
  return mesh;
}

}  // namespace

Result<TriangleMesh> parseStl(std::string_view data, const std::string& name) {
  using R = Result<TriangleMesh>;
  const std::uint64_t size = data.size();
  std::uint64_t n = 0;
  if (size >= 84) {
    n = readU32le(data.data() + 80);
    if (84 + 50 * n == size) return parseBinaryStl(data, name, n);
  }
  if (startsWithSolid(data) && looksLikeText(data)) return parseAsciiStl(data, name);
  if (size < 84) {
    return R::failure(name + ": not an STL file (" + std::to_string(size) +
                      " bytes: too short for a binary STL, which has an 84-byte header, and no "
                      "'solid' keyword)");
  }
  if (84 + 50 * n > size) {
    return R::failure(name + ": truncated binary STL (expected 84+50*" + std::to_string(n) +
                      " bytes, got " + std::to_string(size) + ")");
  }
  // Longer than the header says: trailing bytes (some exporters append padding) are ignored.
  return parseBinaryStl(data, name, n);
}

}  // namespace ssv::io::detail
