#pragma once
// Cache keys of the scene caches (SSV approximations, hull decompositions): FNV-1a 64 over the
// mesh's vertex and index bytes and over the key text, printed as 16 hex digits. The hash is
// of the in-memory doubles and ints, so it is exact (no tolerance) and platform-independent on
// little-endian IEEE machines.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "ssv/geometry/triangle_mesh.h"

namespace ssv::scenes::detail {

inline constexpr std::uint64_t kFnvOffset = 1469598103934665603ULL;

/// FNV-1a 64 of `n` bytes at `data`, continuing from `h`.
inline std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ULL;
  }
  return h;
}

/// Hash of a mesh's vertex coordinates and triangle indices.
inline std::uint64_t meshHash(const TriangleMesh& m) {
  std::uint64_t h = kFnvOffset;
  for (const Vec3& v : m.vertices) h = fnv1a(h, v.data(), sizeof(double) * 3);
  for (const auto& t : m.triangles) h = fnv1a(h, t.data(), sizeof(int) * 3);
  return h;
}

/// 16 lower-case hex digits.
inline std::string hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

/// The cache file of a key: dir/hex(FNV-1a(key)) + extension (e.g. ".ssvs.json"); empty when
/// `dir` is empty (caching off).
inline std::string cachePath(const std::string& dir, const std::string& key,
                             const char* extension) {
  if (dir.empty()) return std::string();
  return (std::filesystem::path(dir) / (hex(fnv1a(kFnvOffset, key.data(), key.size())) + extension))
      .string();
}

}  // namespace ssv::scenes::detail
