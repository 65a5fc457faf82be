// Approximation error (Kim et al. eqs. 2–4), two-sided Hausdorff and volume IoU. See error.h.
#include "ssv/approx/error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <type_traits>

#include "closest_hits.h"
#include "point_tree.h"
#include "ssv/approx/parallel.h"
#include "ssv/approx/triangle_bvh.h"
#include "ssv/approx/voxelize.h"
#include "ssv/geometry/assert.h"
#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/mass_properties.h"
#include "ssv/geometry/random.h"
#include "ssv/geometry/sampling.h"
#include "union_distance.h"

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

namespace {

/// O_j, the distinct vertices of each region's triangles (sorted), and every vertex a
/// triangle uses (in index order).
struct RegionVertices {
  std::vector<std::vector<int>> ofRegion;
  std::vector<Vec3> allUsed;
};

RegionVertices regionVertices(const TriangleMesh& mesh, const std::vector<int>& triangleRegion,
                              std::size_t m) {
  RegionVertices rv;
  rv.ofRegion.resize(m);
  // Vertex → incident triangles (CSR), then the vertices in index order, each into the regions
  // of its triangles once: every list comes out ascending and distinct, with no sort.
  const std::size_t V = mesh.vertices.size();
  std::vector<int> start(V + 1, 0);
  for (const auto& tr : mesh.triangles)
    for (int v : tr) ++start[static_cast<std::size_t>(v) + 1];
  for (std::size_t v = 0; v < V; ++v) start[v + 1] += start[v];
  std::vector<int> inc(static_cast<std::size_t>(start[V]));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    SSV_ASSERT(triangleRegion[t] >= 0 && static_cast<std::size_t>(triangleRegion[t]) < m);
    for (int v : mesh.triangles[t]) inc[static_cast<std::size_t>(fill[std::size_t(v)]++)] = int(t);
  }
  std::vector<int> last(m, -1);
  for (std::size_t v = 0; v < V; ++v) {
    if (start[v] == start[v + 1]) continue;
    rv.allUsed.push_back(mesh.vertices[v]);
    for (int k = start[v]; k < start[v + 1]; ++k) {
      const std::size_t j =
          static_cast<std::size_t>(triangleRegion[std::size_t(inc[std::size_t(k)])]);
      if (last[j] == int(v)) continue;
      last[j] = int(v);
      rv.ofRegion[j].push_back(int(v));
    }
  }
  return rv;
}

/// ε₁ (eq. 3): mean over the (region, vertex ∈ O_j) pairs of |d(v, core_j) − r_j|.
double epsilon1(const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                const std::vector<std::vector<int>>& regionVerts) {
  double sum1 = 0.0;
  std::size_t n1 = 0;
  for (std::size_t j = 0; j < ssvs.size(); ++j) {
    const double r = radiusOf(ssvs[j]);
    for (int v : regionVerts[j])
      sum1 += std::abs(distanceToCore(ssvs[j], mesh.vertices[static_cast<std::size_t>(v)]) - r);
    n1 += regionVerts[j].size();
  }
  return n1 > 0 ? sum1 / static_cast<double>(n1) : 0.0;
}

/// What the surface samples of the SSVs measure.
struct SampleSide {
  double epsilon2 = 0.0;   ///< eq. (4)
  double hausdorff = 0.0;  ///< max distance of ε₂ samples on ∂U to the mesh (0 without `bvh`)
  double unionSum = 0.0;   ///< Σ weight · distance to the mesh over the union samples on ∂U
  double unionWeight = 0.0;  ///< Σ weight over the same samples (the area of ∂U they stand for)
  std::size_t unionCount = 0;
  double unionMax = 0.0;  ///< max distance to the mesh over the same samples
};

/// The inputs shared by every SSV's samples.
struct SampleContext {
  const TriangleMesh& mesh;
  const std::vector<SSV>& ssvs;
  const std::vector<Aabb>& boxes;  ///< ssvBounds per SSV
  const RegionVertices& verts;
  const detail::PointTree& allTree;  ///< all used vertices (for SSVs with an empty region)
  const TriangleBvh* bvh;            ///< null: no distances to the mesh
  const ErrorOptions& options;
  double tol;  ///< onUnionSurface tolerance, mesh units
};

/// SSV j's `count` ε₂ samples (seed `seed`): their nearest-region-vertex distances into `dist`;
/// the farthest of them on ∂U from the mesh into out.hausdorff (with a `bvh`).
void sampleEpsilon2(const SampleContext& c, std::size_t j, int count, std::uint64_t seed,
                    std::vector<double>& dist, SampleSide& out) {
  const std::vector<SurfaceSample> samples = sampleSurfaceWithNormals(c.ssvs[j], count, seed);
  std::vector<Vec3> pts;
  const std::vector<int>& ids = c.verts.ofRegion[j];
  pts.reserve(ids.size());
  for (int v : ids) pts.push_back(c.mesh.vertices[static_cast<std::size_t>(v)]);
  const detail::PointTree regionTree(std::move(pts));
  const detail::PointTree& tree = ids.empty() ? c.allTree : regionTree;
  dist.reserve(samples.size());
  int hint = -1;
  double h = 0.0;
  for (const SurfaceSample& sample : samples) {
    dist.push_back(tree.nearest(sample.point));
    // The distance to a vertex bounds the distance to the mesh, so a sample whose nearest
    // vertex is closer than the running maximum cannot raise it (with room for rounding).
    if (!c.bvh || dist.back() * (1.0 + 1e-9) < h) continue;
    if (!onUnionSurface(c.ssvs, c.boxes, j, sample.point, sample.normal, c.tol)) continue;
    const ClosestHit hit = c.bvh->closest(sample.point, hint);
    hint = hit.triangle;
    h = std::max(h, std::sqrt(hit.distanceSquared));
  }
  out.hausdorff = h;
}

/// SSV j's `count` union samples (seed `seed`), each standing for `weight` of its area: the
/// weighted sum of the distances to the mesh of those on ∂U into `out`.
void sampleUnion(const SampleContext& c, std::size_t j, int count, std::uint64_t seed,
                 double weight, SampleSide& out) {
  std::vector<Vec3> exposed;
  for (const SurfaceSample& sample : sampleSurfaceWithNormals(c.ssvs[j], count, seed))
    if (onUnionSurface(c.ssvs, c.boxes, j, sample.point, sample.normal, c.tol))
      exposed.push_back(sample.point);
  double sum = 0.0, farthest = 0.0;
  const std::size_t n = exposed.size();
  for (const ClosestHit& hit : detail::closestHitsCoherent(*c.bvh, exposed)) {
    const double d = std::sqrt(hit.distanceSquared);
    sum += d;  // in sample order
    farthest = std::max(farthest, d);
  }
  out.unionMax = farthest;
  out.unionSum = weight * sum;
  out.unionWeight = weight * static_cast<double>(n);
  out.unionCount = n;
}

/// `total` samples split over the SSVs by area, at least `floor` each.
std::vector<int> sampleCounts(double total, int floor, const std::vector<double>& area) {
  double totalArea = 0.0;
  for (double a : area) totalArea += a;
  std::vector<int> counts(area.size(), std::max(1, floor));
  if (totalArea <= 0.0) return counts;
  for (std::size_t j = 0; j < area.size(); ++j)
    counts[j] = std::max({1, floor, static_cast<int>(std::lround(total * area[j] / totalArea))});
  return counts;
}

/// ε₂, the Hausdorff maximum of the SSV side and the SSV → mesh union mean. ε₂: samplesPerSSV
/// · m samples split over the SSVs by area (at least minSamples each). The union mean: its own
/// unionSamples samples split by area (at least one each), each weighted by its SSV's area over
/// its count, so it is an area-uniform mean over ∂U. Seeds drawn in SSV order (the ε₂ seeds
/// first), the SSVs in parallel, the sums taken in SSV order afterwards (the result does not
/// depend on the thread count).
SampleSide sampleSide(const SampleContext& c) {
  const std::size_t m = c.ssvs.size();
  std::vector<double> area(m);
  for (std::size_t j = 0; j < m; ++j) area[j] = ssvSurfaceArea(c.ssvs[j]);
  const double perSsv = static_cast<double>(std::max(1, c.options.samplesPerSSV));
  const std::vector<int> counts = sampleCounts(perSsv * double(m), c.options.minSamples, area);
  const std::vector<int> unionCounts =
      sampleCounts(static_cast<double>(std::max(1, c.options.unionSamples)), 1, area);
  std::vector<std::uint64_t> seeds(m), unionSeeds(m);
  std::uint64_t seedState = c.options.seed;
  for (std::size_t j = 0; j < m; ++j) seeds[j] = splitmix64(seedState);
  for (std::size_t j = 0; j < m; ++j) unionSeeds[j] = splitmix64(seedState);
  std::vector<std::vector<double>> sampleDist(m);
  std::vector<SampleSide> of(m);
  const bool withUnion = c.options.computeUnion && c.bvh;
  parallelRows(int(m), 0, [&](int jj) {
    const std::size_t j = static_cast<std::size_t>(jj);
    sampleEpsilon2(c, j, counts[j], seeds[j], sampleDist[j], of[j]);
    if (withUnion)
      sampleUnion(c, j, unionCounts[j], unionSeeds[j], area[j] / double(unionCounts[j]), of[j]);
  });
  SampleSide out;
  double sum2 = 0.0;
  std::size_t n2 = 0;
  for (std::size_t j = 0; j < m; ++j) {
    for (double d : sampleDist[j]) sum2 += d;
    n2 += sampleDist[j].size();
    out.hausdorff = std::max(out.hausdorff, of[j].hausdorff);
    out.unionSum += of[j].unionSum;
    out.unionWeight += of[j].unionWeight;
    out.unionCount += of[j].unionCount;
    out.unionMax = std::max(out.unionMax, of[j].unionMax);
  }
  out.epsilon2 = n2 > 0 ? sum2 / static_cast<double>(n2) : 0.0;
  return out;
}

/// The mesh → union half: |min_j sd_j(x)| over the used vertices (maximum and sum) and the
/// triangle centroids (maximum), in chunks whose sums are added in chunk order.
struct MeshSide {
  double hausdorff = 0.0;
  double vertexSum = 0.0;
};

MeshSide meshSide(const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                  const std::vector<Vec3>& allUsed) {
  const detail::CoreBoxes cores = detail::coreBoxesOf(ssvs);
  const double slack = detail::unionDistanceSlack(mesh.bounds());
  auto toUnion = [&](const Vec3& x) {
    return std::abs(detail::minSignedDistance(ssvs, cores, x, slack));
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
  MeshSide out;
  for (std::size_t c = 0; c < chunks; ++c) {
    out.hausdorff = std::max(out.hausdorff, chunkMax[c]);
    out.vertexSum += chunkSum[c];
  }
  return out;
}

}  // namespace

ApproximationError computeError(const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                                const std::vector<int>& triangleRegion, const ErrorOptions& options,
                                const TriangleBvh* meshBvh) {
  SSV_ASSERT(triangleRegion.size() == mesh.triangles.size());
  ApproximationError err;
  err.bboxDiagonal = mesh.bounds().diagonal();
  const std::size_t m = ssvs.size();
  if (m == 0 || mesh.triangles.empty()) return err;
  const RegionVertices verts = regionVertices(mesh, triangleRegion, m);
  err.epsilon1 = epsilon1(mesh, ssvs, verts.ofRegion);

  std::vector<Aabb> boxes(m);
  for (std::size_t j = 0; j < m; ++j) boxes[j] = ssvBounds(ssvs[j]);
  std::unique_ptr<TriangleBvh> ownBvh;
  const bool toUnionSurface = options.computeHausdorff || options.computeUnion;
  if (toUnionSurface && !meshBvh) ownBvh = std::make_unique<TriangleBvh>(mesh);
  const TriangleBvh* bvh = toUnionSurface ? (meshBvh ? meshBvh : ownBvh.get()) : nullptr;
  bool anyEmpty = false;
  for (const auto& ids : verts.ofRegion) anyEmpty = anyEmpty || ids.empty();
  const detail::PointTree allTree(anyEmpty ? verts.allUsed : std::vector<Vec3>{});
  const SampleContext context{mesh,    ssvs, boxes,   verts,
                              allTree, bvh,  options, 1e-9 * std::max(err.bboxDiagonal, 1e-300)};
  const SampleSide samples = sampleSide(context);
  err.epsilon2 = samples.epsilon2;
  err.epsilon = 0.5 * (err.epsilon1 + err.epsilon2);

  if (toUnionSurface) {
    const MeshSide fromMesh = meshSide(mesh, ssvs, verts.allUsed);
    const double V = static_cast<double>(verts.allUsed.size());
    const double hausdorff = std::max(fromMesh.hausdorff, samples.hausdorff);
    if (options.computeHausdorff) err.hausdorff = hausdorff;
    if (options.computeUnion) {
      UnionError u;
      u.meshToSsv = V > 0 ? fromMesh.vertexSum / V : 0.0;
      u.ssvToMesh = samples.unionWeight > 0.0 ? samples.unionSum / samples.unionWeight : 0.0;
      u.samples = static_cast<std::int64_t>(samples.unionCount);
      u.exposedArea = samples.unionWeight;
      u.ssvToMeshMax = samples.unionMax;
      u.epsilon = 0.5 * (u.meshToSsv + u.ssvToMesh);
      u.hausdorff = hausdorff;
      err.unionError = u;
    }
  }
  if (options.computeIoU) {
    const VolumeOverlap v = volumeOverlap(mesh, ssvs, std::max(1, options.iouGrid));
    err.iou = v.iou;
    err.outsideFraction = v.outsideFraction;
  }
  return err;
}

}  // namespace ssv::approx
