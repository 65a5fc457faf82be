#include "ssv/approx/distance_field.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "closest_point_transform.h"
#include "large_buffer.h"
#include "ssv/approx/parallel.h"
#include "ssv/approx/triangle_bvh.h"
#include "ssv/approx/voxelize.h"
#include "ssv/approx/winding_number.h"
#include "ssv/geometry/assert.h"

namespace ssv::approx {

namespace {

/// The grid's interior cells (voxelizeInterior) in increasing cell order, with f's per-cell
/// arrays sized for them.
void interiorCells(const MeshSolid& solid, DistanceField& f) {
  const GridSpec& g = f.grid;
  const VoxelGrid vox = voxelizeInterior(solid, g);
  f.interiorIndex = detail::largeVector<std::int32_t>(std::size_t(g.cellCount()), -1);
  f.cell.reserve(std::size_t(vox.insideCount));
  detail::adviseHugePages(f.cell.data(), std::size_t(vox.insideCount) * sizeof(std::int64_t));
  for (std::int64_t c = 0; c < g.cellCount(); ++c) {
    if (vox.inside[std::size_t(c)]) {
      f.interiorIndex[std::size_t(c)] = std::int32_t(f.cell.size());
      f.cell.push_back(c);
    }
  }
  const std::size_t n = f.cell.size();
  f.distance = detail::largeVector<double>(n, 0.0);
  f.closestPoint = detail::largeVector<Vec3>(n, Vec3::Zero());
  f.closestTriangle = detail::largeVector<int>(n, -1);
}

/// The faces of the closest-point search and their mesh triangle indices.
struct BoundaryFaces {
  TriangleMesh mesh;
  std::vector<int> toMesh;
};

/// Faces buried inside the union of overlapping (or self-intersecting) components are not part
/// of the boundary: they are left out of the closest-point search. A face is buried when the
/// interior lies on both of its sides: the winding number just outside it (10⁻³ cells along its
/// outward normal) is neither 0 (outside) nor −1 (the face's inner side at 0). Only faces whose
/// 27 surrounding cells are all interior are tested (the others have an exterior cell within a
/// cell and are kept), so the walls of tunnels and gaps narrower than a cell stay in the
/// search. Every face when none would remain.
BoundaryFaces boundaryFaces(const MeshSolid& solid, const DistanceField& f, int threads) {
  const TriangleMesh& mesh = solid.mesh();
  const GridSpec& g = f.grid;
  BoundaryFaces out;
  TriangleMesh& boundary = out.mesh;
  std::vector<int>& boundaryToMesh = out.toMesh;
  boundary.vertices = mesh.vertices;
  const int T = mesh.numTriangles();
  std::vector<char> buried(std::size_t(T), 0);
  parallelRanges(T, 4096, threads, [&](int, int begin, int end) {
    for (int t = begin; t < end; ++t) {
      const Vec3 u = (mesh.triangleCentroid(t) - g.origin) / g.cellSize;
      const int ci = int(std::floor(u.x())), cj = int(std::floor(u.y())),
                ck = int(std::floor(u.z()));
      bool b = true;
      for (int dk = -1; dk <= 1 && b; ++dk)
        for (int dj = -1; dj <= 1 && b; ++dj)
          for (int di = -1; di <= 1 && b; ++di) b = f.at(ci + di, cj + dj, ck + dk) >= 0;
      buried[std::size_t(t)] = b ? 1 : 0;
    }
  });
  std::vector<int> candidates;
  std::vector<Vec3> outside;
  for (int t = 0; t < T; ++t) {
    if (!buried[std::size_t(t)]) continue;
    const Vec3 n = mesh.triangleNormal(t);
    const double len = n.norm();
    if (!(len > 0.0)) continue;  // degenerate: no side to test, stays out
    candidates.push_back(t);
    outside.push_back(mesh.triangleCentroid(t) + (1e-3 * g.cellSize / len) * n);
  }
  const std::vector<int> w = windingNumbers(solid, g, outside);
  for (std::size_t c = 0; c < candidates.size(); ++c)
    if (w[c] == 0 || w[c] == -1) buried[std::size_t(candidates[c])] = 0;
  for (int t = 0; t < T; ++t) {
    if (buried[std::size_t(t)]) continue;
    boundary.triangles.push_back(mesh.triangles[std::size_t(t)]);
    boundaryToMesh.push_back(t);
  }
  if (boundary.triangles.empty()) {
    boundary.triangles = mesh.triangles;
    boundaryToMesh.resize(mesh.triangles.size());
    for (std::size_t t = 0; t < boundaryToMesh.size(); ++t) boundaryToMesh[t] = int(t);
  }
  return out;
}

/// The closest points by the scan-converted characteristic polyhedra (closest_point_transform.h)
/// when every face is boundary (triangle indices are then the mesh's) and the mesh meets their
/// preconditions; cells no polyhedron reached (none are expected) by the BVH. False, writing
/// nothing, when the polyhedra refuse the mesh.
bool closestByScanConversion(const TriangleMesh& boundary, DistanceField& f, int threads) {
  const GridSpec& g = f.grid;
  const std::size_t n = f.cell.size();
  const detail::ClosestPointOutput out{f.distance.data(), f.closestPoint.data(),
                                       f.closestTriangle.data()};
  if (!detail::scanConvertClosestPoints(boundary, g, f.interiorIndex, int(n), threads, out))
    return false;
  f.byPolyhedra = true;
  std::vector<std::int64_t> missed;         // cells no polyhedron reached (none are expected)
  for (std::size_t id = 0; id < n; ++id) {  // squared distances → distances
    if (f.closestTriangle[id] < 0)
      missed.push_back(std::int64_t(id));
    else
      f.distance[id] = std::sqrt(f.distance[id]);
  }
  if (!missed.empty()) {
    const TriangleBvh bvh(boundary, threads);
    parallelRanges(int(missed.size()), 256, threads, [&](int, int begin, int end) {
      for (int q = begin; q < end; ++q) {
        const std::size_t id = std::size_t(missed[std::size_t(q)]);
        int i, j, k;
        g.coords(f.cell[id], &i, &j, &k);
        const ClosestHit hit = bvh.closest(g.center(i, j, k));
        f.distance[id] = std::sqrt(hit.distanceSquared);
        f.closestPoint[id] = hit.point;
        f.closestTriangle[id] = hit.triangle;
      }
    });
  }
  return true;
}

/// The closest points by TriangleBvh queries, mapped back to mesh triangle indices.
void closestByBvh(const BoundaryFaces& boundary, DistanceField& f, int threads) {
  const GridSpec& g = f.grid;
  const TriangleBvh bvh(boundary.mesh, threads);
  // One z-slice per task, rows in increasing j, a row's interior cells in packets of up to
  // TriangleBvh::kPacket consecutive ones (one traversal for the packet). A cell's hints are
  // the closest triangles of the cells (i−1,j), (i−1,j−1), (i,j−1), (i+1,j−1) of its slice where
  // already computed (−1 otherwise); they depend only on the slice, and the answer does not
  // depend on them anyway, so the result is the same for any thread count.
  parallelRows(g.nz, threads, [&](int k) {
    constexpr int P = TriangleBvh::kPacket;
    std::vector<int> row;
    row.reserve(std::size_t(g.nx));
    for (int j = 0; j < g.ny; ++j) {
      row.clear();
      for (int i = 0; i < g.nx; ++i)
        if (f.interiorIndex[std::size_t(g.index(i, j, k))] >= 0) row.push_back(i);
      for (std::size_t start = 0; start < row.size(); start += P) {
        const int cnt = int(std::min<std::size_t>(P, row.size() - start));
        Vec3 pts[P];
        int hints[4 * P];
        std::int32_t ids[P];
        for (int m = 0; m < cnt; ++m) {
          const int i = row[start + std::size_t(m)];
          ids[m] = f.interiorIndex[std::size_t(g.index(i, j, k))];
          pts[m] = g.center(i, j, k);
          const int nbr[4] = {f.at(i - 1, j, k), f.at(i - 1, j - 1, k), f.at(i, j - 1, k),
                              f.at(i + 1, j - 1, k)};
          for (int h = 0; h < 4; ++h)  // boundary indices (−1: not computed yet)
            hints[4 * m + h] = nbr[h] >= 0 ? f.closestTriangle[std::size_t(nbr[h])] : -1;
        }
        ClosestHit hits[P];
        bvh.closestPacket(pts, cnt, hints, hits);
        for (int m = 0; m < cnt; ++m) {
          const std::size_t id = std::size_t(ids[m]);
          f.distance[id] = std::sqrt(hits[m].distanceSquared);
          f.closestPoint[id] = hits[m].point;
          f.closestTriangle[id] = hits[m].triangle;
        }
      }
    }
  });
  for (auto& t : f.closestTriangle) t = boundary.toMesh[std::size_t(t)];
}

}  // namespace

DistanceField computeDistanceField(const TriangleMesh& mesh, const DistanceFieldOptions& options,
                                   const MeshSolid* solid) {
  DistanceField f;
  const Aabb box = mesh.bounds();
  SSV_ASSERT(!box.empty());
  f.grid = makeGridSpec(box, std::max(2, options.grid), std::max(0, options.padCells));
  // The closedness and a soup's winding-number tree, decided and built once for the interior
  // and the buried faces.
  std::optional<MeshSolid> own;
  if (!solid) solid = &own.emplace(mesh);
  SSV_ASSERT(&solid->mesh() == &mesh);
  interiorCells(*solid, f);
  const std::size_t n = f.cell.size();
  if (n == 0) return f;
  const BoundaryFaces boundary = boundaryFaces(*solid, f, options.threads);
  // Cost model of the two searches (both give TriangleBvh::closest's answer): the polyhedra
  // cost per feature (≈ 3 per triangle) and per cell they sweep, the BVH per cell and
  // log(triangles); the polyhedra pay with few features per interior cell and enough triangles
  // that a tree search per cell is costly (docs/results.md, "Implementation measurements").
  const std::size_t T = boundary.mesh.triangles.size();
  const bool cptPays = T >= 500 && 3.0 * double(T) < 0.8 * double(n);
  if (options.scanConversion && cptPays && T == mesh.triangles.size() &&
      closestByScanConversion(boundary.mesh, f, options.threads))
    return f;
  closestByBvh(boundary, f, options.threads);
  return f;
}

}  // namespace ssv::approx
