#pragma once
// Internal (not installed): a mesh's half-edges in a canonical order, for edge pairing
// (triangleNeighbors in triangle_mapping.cpp, the edges of closest_point_transform.cpp).
#include <algorithm>
#include <vector>

#include "large_buffer.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx::detail {

struct HalfEdge {
  int lo, hi;    ///< the edge's vertices, lo ≤ hi
  int tri, k;    ///< triangle, and its edge k (vertices k, k+1)
  bool forward;  ///< the triangle runs lo → hi
};

/// All 3·T half-edges sorted by (lo, hi, tri, k): a counting sort by lo (triangles visited in
/// increasing order, so each bucket is already in (tri, k) order), then each small bucket
/// stably by hi. O(T + V) plus the buckets' sorts, instead of a comparison sort of 3·T entries.
inline std::vector<HalfEdge> sortedHalfEdges(const TriangleMesh& mesh) {
  const int T = mesh.numTriangles();
  int V = 0;
  for (const auto& tr : mesh.triangles)
    for (int v : tr) V = std::max(V, v + 1);
  std::vector<int> start(static_cast<std::size_t>(V) + 1, 0);
  for (const auto& tr : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      ++start[std::size_t(std::min(tr[std::size_t(k)], tr[std::size_t((k + 1) % 3)])) + 1];
  for (int v = 0; v < V; ++v) start[std::size_t(v) + 1] += start[std::size_t(v)];
  std::vector<HalfEdge> he = largeVector<HalfEdge>(static_cast<std::size_t>(3 * T));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int t = 0; t < T; ++t)
    for (int k = 0; k < 3; ++k) {
      const int u = mesh.triangles[std::size_t(t)][std::size_t(k)];
      const int v = mesh.triangles[std::size_t(t)][std::size_t((k + 1) % 3)];
      he[std::size_t(fill[std::size_t(std::min(u, v))]++)] = {std::min(u, v), std::max(u, v), t, k,
                                                              u < v};
    }
  // Each bucket stably by hi: the buckets hold a vertex's few edges, insertion-sorted (a
  // std::stable_sort per bucket would allocate its buffer each time); a long bucket (a fan's
  // apex) by std::stable_sort.
  const auto byHi = [](const HalfEdge& a, const HalfEdge& b) { return a.hi < b.hi; };
  for (int v = 0; v < V; ++v) {
    const std::size_t b = std::size_t(start[std::size_t(v)]);
    const std::size_t e = std::size_t(start[std::size_t(v) + 1]);
    if (e - b > 32) {
      std::stable_sort(he.begin() + std::ptrdiff_t(b), he.begin() + std::ptrdiff_t(e), byHi);
      continue;
    }
    for (std::size_t i = b + 1; i < e; ++i) {
      const HalfEdge x = he[i];
      std::size_t k = i;
      for (; k > b && byHi(x, he[k - 1]); --k) he[k] = he[k - 1];
      he[k] = x;
    }
  }
  return he;
}

}  // namespace ssv::approx::detail
