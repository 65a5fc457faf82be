#pragma once
// Internal (not installed): exact closest mesh points of a batch of query points, visited in
// a spatially coherent order (the Morton order of the points' cells on a 1024³ grid over their
// box, ties by index) in packets of TriangleBvh::kPacket, each packet seeded with the previous
// packet's triangles; runs of the order in parallel when asked. TriangleBvh's answer does not
// depend on hints or traversal order, so the hits are those of one closest() per point; a nearby
// predecessor's triangle only bounds the search tighter than the previous sample of a random
// sequence would.
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "ssv/approx/parallel.h"
#include "ssv/approx/triangle_bvh.h"
#include "ssv/geometry/types.h"

namespace ssv::approx::detail {

/// The 30-bit Morton code of the cell (i, j, k), each in 0..1023.
inline std::uint32_t mortonCode3(std::uint32_t i, std::uint32_t j, std::uint32_t k) {
  auto spread = [](std::uint32_t v) {
    v = (v | (v << 16)) & 0x030000FFu;
    v = (v | (v << 8)) & 0x0300F00Fu;
    v = (v | (v << 4)) & 0x030C30C3u;
    v = (v | (v << 2)) & 0x09249249u;
    return v;
  };
  return spread(i) | (spread(j) << 1) | (spread(k) << 2);
}

/// hits[i] = bvh.closest(points[i]) for every i (the same answers, in the same slots).
/// `ownHints` (optional, one per point, −1 = none): a triangle near each point (e.g. its answer
/// in an earlier, similar query), tried besides the previous packet's. `threads`: 1 = one run
/// on the calling thread (for callers already parallel over their batches), 0 = all cores.
inline std::vector<ClosestHit> closestHitsCoherent(const TriangleBvh& bvh,
                                                   const std::vector<Vec3>& points,
                                                   const std::vector<int>* ownHints = nullptr,
                                                   int threads = 1) {
  const std::size_t n = points.size();
  std::vector<ClosestHit> hits(n);
  if (n == 0) return hits;
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec3 extent = hi - lo;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> order(n);  // (Morton code, index)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t c[3];
    for (int a = 0; a < 3; ++a) {
      const double t = extent[a] > 0.0 ? (points[i][a] - lo[a]) / extent[a] : 0.0;
      c[a] = std::uint32_t(std::clamp(t * 1023.0, 0.0, 1023.0));
    }
    order[i] = {mortonCode3(c[0], c[1], c[2]), std::uint32_t(i)};
  }
  std::sort(order.begin(), order.end());
  // Runs of kCoherentChunk consecutive points along the curve in parallel (or one run), each
  // run's first packet unseeded (the hits do not depend on the split).
  constexpr int kCoherentChunk = 512;
  const bool oneRun = threads == 1 || n <= std::size_t(kCoherentChunk);
  parallelRanges(int(n), oneRun ? int(n) : kCoherentChunk, oneRun ? 1 : threads,
                 [&](int, int begin, int end) {
                   constexpr int P = TriangleBvh::kPacket;
                   static_assert(P <= 4, "closestPacket takes four hints per point");
                   std::array<Vec3, P> pts;
                   std::array<int, 4 * P> hints;
                   std::array<ClosestHit, P> out;
                   std::array<int, P> previous;
                   previous.fill(-1);
                   for (std::size_t b = std::size_t(begin); b < std::size_t(end); b += P) {
                     const int count = int(std::min<std::size_t>(P, std::size_t(end) - b));
                     for (int q = 0; q < count; ++q) {
                       const std::uint32_t i = order[b + std::size_t(q)].second;
                       pts[std::size_t(q)] = points[i];
                       for (int h = 0; h < 4; ++h)
                         hints[std::size_t(4 * q + h)] = h < P ? previous[std::size_t(h)] : -1;
                       // The point's own hint replaces the previous packet's hint for the same
                       // slot.
                       if (ownHints && (*ownHints)[i] >= 0)
                         hints[std::size_t(4 * q + q)] = (*ownHints)[i];
                     }
                     bvh.closestPacket(pts.data(), count, hints.data(), out.data());
                     for (int q = 0; q < count; ++q) {
                       hits[order[b + std::size_t(q)].second] = out[std::size_t(q)];
                       previous[std::size_t(q)] = out[std::size_t(q)].triangle;
                     }
                   }
                 });
  return hits;
}

}  // namespace ssv::approx::detail
