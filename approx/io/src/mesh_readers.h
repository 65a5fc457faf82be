#pragma once
/// \file
/// Internal: the individual mesh parsers behind readMesh, and small text-scanning helpers they
/// share. Every parser takes the whole file in memory and a display name used as the prefix of
/// every error message ("NAME: problem"). Parsers never trust counts from headers (no
/// allocation before the data is known to be there) and never index outside the input.

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ssv/geometry/result.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::io::detail {

Result<TriangleMesh> parseOff(std::string_view data, const std::string& name);
Result<TriangleMesh> parseObj(std::string_view data, const std::string& name);
Result<TriangleMesh> parseStl(std::string_view data, const std::string& name);
Result<TriangleMesh> parsePly(std::string_view data, const std::string& name);
/// `baseDir` resolves external buffer URIs of a .gltf ("" = current directory).
Result<TriangleMesh> parseGltf(std::string_view data, const std::string& name,
                               const std::string& baseDir);

/// Merges vertices with exactly equal coordinates (-0 == +0); new vertices are numbered in
/// order of first appearance, so the result is deterministic. Unreferenced vertices are kept
/// (after the referenced ones, in input order).
void weldCoincidentVertices(TriangleMesh& mesh);

/// Appends the fan triangulation (v0, vi, vi+1) of a polygon.
inline void appendFan(const std::vector<int>& poly, std::vector<std::array<int, 3>>& out) {
  for (size_t i = 1; i + 1 < poly.size(); ++i) out.push_back({poly[0], poly[i], poly[i + 1]});
}

/// A token for messages: printable ASCII only, at most 24 characters.
inline std::string printable(std::string_view s) {
  std::string r;
  for (char c : s.substr(0, 24)) {
    const unsigned char u = static_cast<unsigned char>(c);
    r += (u >= 32 && u < 127) ? c : '?';
  }
  if (s.size() > 24) r += "...";
  return r;
}

/// printable(s) in single quotes (built by appending: avoids a GCC 12 -Wrestrict false positive).
inline std::string quoted(std::string_view s) {
  std::string r(1, '\'');
  r += printable(s);
  r += '\'';
  return r;
}

inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

/// Splits a string into whitespace-separated tokens (no allocation of the characters).
inline void tokenize(std::string_view line, std::vector<std::string_view>& tokens) {
  tokens.clear();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) ++i;
    const size_t b = i;
    while (i < line.size() && !isSpace(line[i])) ++i;
    if (i > b) tokens.push_back(line.substr(b, i - b));
  }
}

/// Parses a whole token as a double (accepts a leading '+'; "nan"/"inf" parse and are then
/// caught by the finiteness checks of the callers).
inline bool parseDouble(std::string_view t, double& v) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  if (t.empty()) return false;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

/// Parses a whole token as a signed 64-bit integer.
inline bool parseInt(std::string_view t, std::int64_t& v) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  if (t.empty()) return false;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

/// Iterates over lines ('\n' separated, a trailing '\r' is dropped), counting from 1.
class LineReader {
 public:
  explicit LineReader(std::string_view data) : data_(data) {}
  bool next(std::string_view& line) {
    if (pos_ >= data_.size()) return false;
    size_t e = data_.find('\n', pos_);
    if (e == std::string_view::npos) e = data_.size();
    line = data_.substr(pos_, e - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = e < data_.size() ? e + 1 : data_.size();  // never past the end (binary data follows)
    ++lineNo_;
    return true;
  }
  int lineNumber() const { return lineNo_; }
  size_t position() const { return pos_; }

 private:
  std::string_view data_;
  size_t pos_ = 0;
  int lineNo_ = 0;
};

/// True when the bytes look like text (no NUL and few control characters in the first 4 KiB).
inline bool looksLikeText(std::string_view data) {
  const size_t n = std::min<size_t>(data.size(), 4096);
  size_t bad = 0;
  for (size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(data[i]);
    if (c == 0) return false;
    if (c < 32 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != '\v') ++bad;
  }
  return bad * 100 <= n;
}

inline bool finite3(const Vec3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

}  // namespace ssv::io::detail
