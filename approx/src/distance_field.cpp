#include "ssv/approx/distance_field.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "ssv/approx/triangle_bvh.h"
#include "ssv/geometry/assert.h"

namespace ssv::approx {

void parallelRows(int rows, int threads, const std::function<void(int)>& body) {
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::max(1, std::min(threads, rows));
  if (threads <= 1) {
    for (int r = 0; r < rows; ++r) body(r);
    return;
  }
  // Dynamic chunks: every row's output is independent of which worker computes it.
  std::atomic<int> next{0};
  const int chunk = std::max(1, rows / (threads * 16));
  auto worker = [&]() {
    for (;;) {
      const int begin = next.fetch_add(chunk);
      if (begin >= rows) return;
      const int end = std::min(rows, begin + chunk);
      for (int r = begin; r < end; ++r) body(r);
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(std::size_t(threads - 1));
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
}

DistanceField computeDistanceField(const TriangleMesh& mesh, const DistanceFieldOptions& options) {
  DistanceField f;
  const Aabb box = mesh.bounds();
  SSV_ASSERT(!box.empty());
  f.grid = makeGridSpec(box, std::max(2, options.grid), std::max(0, options.padCells));
  const GridSpec& g = f.grid;
  const VoxelGrid vox = voxelizeInterior(mesh, g);

  f.interiorIndex.assign(std::size_t(g.cellCount()), -1);
  f.cell.reserve(std::size_t(vox.insideCount));
  for (std::int64_t c = 0; c < g.cellCount(); ++c) {
    if (vox.inside[std::size_t(c)]) {
      f.interiorIndex[std::size_t(c)] = std::int32_t(f.cell.size());
      f.cell.push_back(c);
    }
  }
  const std::size_t n = f.cell.size();
  f.distance.assign(n, 0.0);
  f.closestPoint.assign(n, Vec3::Zero());
  f.closestTriangle.assign(n, -1);
  if (n == 0) return f;

  // Faces buried inside the union of overlapping components (every cell around the centroid
  // is interior) are not part of the boundary: leave them out of the closest-point search.
  TriangleMesh boundary;
  boundary.vertices = mesh.vertices;
  std::vector<int> boundaryToMesh;
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const Vec3 u = (mesh.triangleCentroid(t) - g.origin) / g.cellSize;
    const int ci = int(std::floor(u.x())), cj = int(std::floor(u.y())), ck = int(std::floor(u.z()));
    bool buried = true;
    for (int dk = -1; dk <= 1 && buried; ++dk)
      for (int dj = -1; dj <= 1 && buried; ++dj)
        for (int di = -1; di <= 1 && buried; ++di) buried = f.at(ci + di, cj + dj, ck + dk) >= 0;
    if (!buried) {
      boundary.triangles.push_back(mesh.triangles[std::size_t(t)]);
      boundaryToMesh.push_back(t);
    }
  }
  if (boundary.triangles.empty()) {
    boundary.triangles = mesh.triangles;
    boundaryToMesh.resize(mesh.triangles.size());
    for (std::size_t t = 0; t < boundaryToMesh.size(); ++t) boundaryToMesh[t] = int(t);
  }
  const TriangleBvh bvh(boundary);
  // One z-slice per task, rows in increasing j: a cell's hints (the closest triangles of the
  // already computed cells (i−1,j), (i−1,j−1), (i,j−1), (i+1,j−1) of its slice) depend only on
  // the slice, so the result is the same for any thread count.
  parallelRows(g.nz, options.threads, [&](int k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::int32_t id = f.interiorIndex[std::size_t(g.index(i, j, k))];
        if (id < 0) continue;
        int hints[4];
        int nh = 0;
        const int nbr[4] = {f.at(i - 1, j, k), f.at(i - 1, j - 1, k), f.at(i, j - 1, k),
                            f.at(i + 1, j - 1, k)};
        for (int c : nbr)
          if (c >= 0) hints[nh++] = f.closestTriangle[std::size_t(c)];  // boundary indices
        const ClosestHit hit = bvh.closest(g.center(i, j, k), hints, nh);
        f.distance[std::size_t(id)] = std::sqrt(hit.distanceSquared);
        f.closestPoint[std::size_t(id)] = hit.point;
        f.closestTriangle[std::size_t(id)] = hit.triangle;
      }
    }
  });
  for (auto& t : f.closestTriangle) t = boundaryToMesh[std::size_t(t)];
  return f;
}

}  // namespace ssv::approx
