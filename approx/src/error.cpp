// Approximation error (Kim et al. eqs. 2–4), two-sided Hausdorff and volume IoU. See error.h.
#include "ssv/approx/error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <type_traits>

#include "point_tree.h"
#include "ssv/approx/parallel.h"
#include "ssv/approx/triangle_bvh.h"
#include "ssv/approx/voxelize.h"
#include "ssv/geometry/assert.h"
#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/mass_properties.h"
#include "ssv/geometry/random.h"
#include "ssv/geometry/sampling.h"

namespace ssv::approx {
namespace {

bool inside(const Aabb& b, const Vec3& x) {
  return (x.array() >= b.min.array()).all() && (x.array() <= b.max.array()).all();
}

}  // namespace

bool onUnionSurface(const std::vector<SSV>& ssvs, const std::vector<Aabb>& boxes, std::size_t j,
                    const Vec3& p, const Vec3& n, double tol) {
  for (std::size_t k = 0; k < ssvs.size(); ++k) {
    if (k == j || !inside(boxes[k], p)) continue;
    const double sd = signedDistance(ssvs[k], p);
    if (sd < -tol) return false;
    if (sd > tol) continue;
    const Vec3 out = p - closestPointOnCore(ssvs[k], p);  // k's outward direction at p
    const double dot = out.dot(n);
    if (dot < 0.0 || (dot > 0.0 && k < j)) return false;
  }
  return true;
}

bool iouAvailable() { return true; }

ApproximationError computeError(const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                                const std::vector<int>& triangleRegion,
                                const ErrorOptions& options) {
  SSV_ASSERT(triangleRegion.size() == mesh.triangles.size());
  ApproximationError err;
  err.bboxDiagonal = mesh.bounds().diagonal();
  const std::size_t m = ssvs.size();
  if (m == 0 || mesh.triangles.empty()) return err;

  // O_j: distinct vertices of each region's triangles.
  std::vector<std::vector<int>> regionVerts(m);
  std::vector<char> used(mesh.vertices.size(), 0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const int j = triangleRegion[t];
    SSV_ASSERT(j >= 0 && static_cast<std::size_t>(j) < m);
    for (int v : mesh.triangles[t]) {
      regionVerts[static_cast<std::size_t>(j)].push_back(v);
      used[static_cast<std::size_t>(v)] = 1;
    }
  }
  std::vector<Vec3> allUsed;
  for (std::size_t v = 0; v < used.size(); ++v) {
    if (used[v]) allUsed.push_back(mesh.vertices[v]);
  }

  // ε₁ (eq. 3).
  double sum1 = 0.0;
  std::size_t n1 = 0;
  for (std::size_t j = 0; j < m; ++j) {
    auto& ids = regionVerts[j];
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    const double r = radiusOf(ssvs[j]);
    for (int v : ids)
      sum1 += std::abs(distanceToCore(ssvs[j], mesh.vertices[static_cast<std::size_t>(v)]) - r);
    n1 += ids.size();
  }
  err.epsilon1 = n1 > 0 ? sum1 / static_cast<double>(n1) : 0.0;

  // Sample counts in proportion to area.
  std::vector<double> area(m);
  double totalArea = 0.0;
  for (std::size_t j = 0; j < m; ++j) {
    area[j] = ssvSurfaceArea(ssvs[j]);
    totalArea += area[j];
  }
  const double totalSamples =
      static_cast<double>(std::max(1, options.samplesPerSSV)) * static_cast<double>(m);
  std::vector<Aabb> boxes(m);
  for (std::size_t j = 0; j < m; ++j) boxes[j] = ssvBounds(ssvs[j]);
  const double tol = 1e-9 * std::max(err.bboxDiagonal, 1e-300);

  // ε₂ (eq. 4) and the SSV → mesh half of the Hausdorff distance.
  std::unique_ptr<TriangleBvh> bvh;
  const bool toUnionSurface = options.computeHausdorff || options.computeUnion;
  if (toUnionSurface) bvh = std::make_unique<TriangleBvh>(mesh);
  bool anyEmpty = false;
  for (const auto& ids : regionVerts) anyEmpty = anyEmpty || ids.empty();
  const detail::PointTree allTree(anyEmpty ? allUsed : std::vector<Vec3>{});
  // Seeds in SSV order, then the SSVs in parallel; the per-sample distances are summed in the
  // original order afterwards, so the result is the same for any thread count.
  std::vector<std::uint64_t> seeds(m);
  std::uint64_t seedState = options.seed;
  for (std::size_t j = 0; j < m; ++j) seeds[j] = splitmix64(seedState);
  std::vector<std::vector<double>> sampleDist(m);
  std::vector<double> hOf(m, 0.0), unionSumOf(m, 0.0);
  std::vector<std::size_t> unionCountOf(m, 0);
  parallelRows(int(m), 0, [&](int jj) {
    const std::size_t j = static_cast<std::size_t>(jj);
    int count = options.minSamples;
    if (totalArea > 0.0) {
      count = std::max(options.minSamples,
                       static_cast<int>(std::lround(totalSamples * area[j] / totalArea)));
    }
    count = std::max(1, count);
    const std::vector<SurfaceSample> samples = sampleSurfaceWithNormals(ssvs[j], count, seeds[j]);
    std::vector<Vec3> pts;
    pts.reserve(regionVerts[j].size());
    for (int v : regionVerts[j]) pts.push_back(mesh.vertices[static_cast<std::size_t>(v)]);
    const detail::PointTree regionTree(std::move(pts));
    const detail::PointTree& tree = regionVerts[j].empty() ? allTree : regionTree;
    std::vector<double>& dist = sampleDist[j];
    dist.reserve(samples.size());
    int hint = -1;
    double h = 0.0, unionSum = 0.0;
    std::size_t unionCount = 0;
    // The union mean uses every stride-th sample (at most unionSamplesPerSSV per SSV).
    const std::size_t stride = static_cast<std::size_t>(
        (samples.size() + std::size_t(std::max(1, options.unionSamplesPerSSV)) - 1) /
        std::size_t(std::max(1, options.unionSamplesPerSSV)));
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Vec3& s = samples[i].point;
      dist.push_back(tree.nearest(s));
      const bool forUnion = options.computeUnion && i % std::max<std::size_t>(1, stride) == 0;
      // Otherwise only the maximum is wanted: the distance to a vertex bounds the distance to
      // the mesh, so a sample whose nearest vertex is closer than the running maximum cannot
      // raise it (with room for rounding).
      if (!bvh || (!forUnion && dist.back() * (1.0 + 1e-9) < h)) continue;
      if (!onUnionSurface(ssvs, boxes, j, s, samples[i].normal, tol)) continue;
      const ClosestHit hit = bvh->closest(s, hint);
      hint = hit.triangle;
      const double d = std::sqrt(hit.distanceSquared);
      h = std::max(h, d);
      if (!forUnion) continue;
      unionSum += d;
      ++unionCount;
    }
    hOf[j] = h;
    unionSumOf[j] = unionSum;
    unionCountOf[j] = unionCount;
  });
  double sum2 = 0.0;
  std::size_t n2 = 0;
  double hSsvToMesh = 0.0, unionSum = 0.0;
  std::size_t unionCount = 0;
  for (std::size_t j = 0; j < m; ++j) {
    for (double d : sampleDist[j]) sum2 += d;
    n2 += sampleDist[j].size();
    hSsvToMesh = std::max(hSsvToMesh, hOf[j]);
    unionSum += unionSumOf[j];
    unionCount += unionCountOf[j];
  }
  err.epsilon2 = n2 > 0 ? sum2 / static_cast<double>(n2) : 0.0;
  err.epsilon = 0.5 * (err.epsilon1 + err.epsilon2);

  // Mesh → SSV union half: vertices (the union mean and the maximum), then triangle centroids
  // (the maximum only), in chunks; per-chunk sums are added in chunk order afterwards.
  if (toUnionSurface) {
    auto toUnion = [&](const Vec3& x) {
      double best = std::numeric_limits<double>::infinity();
      for (const SSV& s : ssvs) best = std::min(best, signedDistance(s, x));
      return std::abs(best);
    };
    const int V = int(allUsed.size()), T = mesh.numTriangles();
    constexpr int kChunk = 1024;
    const std::size_t chunks = static_cast<std::size_t>((V + T + kChunk - 1) / kChunk);
    std::vector<double> chunkMax(chunks, 0.0), chunkSum(chunks, 0.0);
    parallelRanges(V + T, kChunk, 0, [&](int c, int begin, int end) {
      double h = 0.0, sum = 0.0;
      for (int i = begin; i < end; ++i) {
        const double d =
            toUnion(i < V ? allUsed[static_cast<std::size_t>(i)] : mesh.triangleCentroid(i - V));
        h = std::max(h, d);
        if (i < V) sum += d;
      }
      chunkMax[static_cast<std::size_t>(c)] = h;
      chunkSum[static_cast<std::size_t>(c)] = sum;
    });
    double hMeshToSsv = 0.0, meshSum = 0.0;
    for (std::size_t c = 0; c < chunks; ++c) {
      hMeshToSsv = std::max(hMeshToSsv, chunkMax[c]);
      meshSum += chunkSum[c];
    }
    const double hausdorff = std::max(hMeshToSsv, hSsvToMesh);
    if (options.computeHausdorff) err.hausdorff = hausdorff;
    if (options.computeUnion) {
      UnionError u;
      u.meshToSsv = V > 0 ? meshSum / static_cast<double>(V) : 0.0;
      u.ssvToMesh = unionCount > 0 ? unionSum / static_cast<double>(unionCount) : 0.0;
      u.epsilon = 0.5 * (u.meshToSsv + u.ssvToMesh);
      u.hausdorff = hausdorff;
      err.unionError = u;
    }
  }

  if (options.computeIoU) err.iou = volumeIoU(mesh, ssvs, std::max(1, options.iouGrid));
  return err;
}

}  // namespace ssv::approx
