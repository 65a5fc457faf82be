#pragma once
// Shared by the procedural meshes (mesh_primitives.cpp) and the SSV surface mesher
// (ssv_mesh.cpp): rings of vertex indices stitched into bands.

#include <algorithm>
#include <cmath>
#include <vector>

#include "ssv/geometry/assert.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::mesh_detail {

/// Appends the band between two rings of equal length (closed loops, index lists) to `out`.
/// Consecutive equal indices in a ring mark a collapsed ring (a pole or a corner); the
/// triangles that would be degenerate are skipped. Orientation: `lo` below `hi` as seen with the
/// ring running counter-clockwise about the outward normal's "up" gives outward triangles.
inline void stitchRings(const std::vector<int>& lo, const std::vector<int>& hi, TriangleMesh& out) {
  SSV_ASSERT(lo.size() == hi.size());
  const std::size_t n = lo.size();
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t j1 = (j + 1) % n;
    const int a0 = lo[j], a1 = lo[j1], b0 = hi[j], b1 = hi[j1];
    if (a0 != a1) out.triangles.push_back({a0, a1, b1});
    if (b0 != b1) out.triangles.push_back({a0, b1, b0});
  }
}

inline int addVertex(TriangleMesh& m, const Vec3& p) {
  m.vertices.push_back(p);
  return m.numVertices() - 1;
}

/// Number of pieces for a length `length` at target spacing `step` (≥ 1).
inline int piecesFor(double length, double step) {
  return std::max(1, static_cast<int>(std::lround(length / step)));
}
}  // namespace ssv::mesh_detail
