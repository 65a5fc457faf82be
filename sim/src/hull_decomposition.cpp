#include "ssv/sim/hull_decomposition.h"

#include <HACD/hacdHACD.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "ssv/geometry/assert.h"

namespace ssv::sim {

namespace {

/// The cell key of every vertex: n cubic cells of side longest-edge / n along each axis from
/// box.min, 21 bits per axis.
std::vector<std::uint64_t> vertexCells(const TriangleMesh& mesh, const Aabb& box, int n) {
  const double longest = box.extent().maxCoeff();
  const double h = longest / n;
  const int nv = mesh.numVertices();
  std::vector<std::uint64_t> cell(static_cast<size_t>(nv));
  for (int i = 0; i < nv; ++i) {
    std::uint64_t key = 0;
    for (int k = 0; k < 3; ++k) {
      const double t = (mesh.vertices[static_cast<size_t>(i)][k] - box.min[k]) / h;
      const auto c =
          static_cast<std::uint64_t>(std::clamp(std::floor(t), 0.0, static_cast<double>(n - 1)));
      key = (key << 21) | c;
    }
    cell[static_cast<size_t>(i)] = key;
  }
  return cell;
}

/// The vertices grouped by cell: `group` of every vertex (groups in increasing cell order) and
/// each group's representative, the group's vertex nearest to the group mean (ties: lowest
/// index).
struct VertexGroups {
  std::vector<int> group;
  std::vector<int> representative;
};

VertexGroups groupByCell(const TriangleMesh& mesh, const std::vector<std::uint64_t>& cell) {
  const int nv = mesh.numVertices();
  std::vector<int> order(static_cast<size_t>(nv));
  for (int i = 0; i < nv; ++i) order[static_cast<size_t>(i)] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return cell[static_cast<size_t>(a)] != cell[static_cast<size_t>(b)]
               ? cell[static_cast<size_t>(a)] < cell[static_cast<size_t>(b)]
               : a < b;
  });
  VertexGroups out;
  out.group.resize(static_cast<size_t>(nv));
  for (size_t g0 = 0; g0 < order.size();) {
    size_t g1 = g0;
    Vec3 mean = Vec3::Zero();
    while (g1 < order.size() &&
           cell[static_cast<size_t>(order[g1])] == cell[static_cast<size_t>(order[g0])]) {
      mean += mesh.vertices[static_cast<size_t>(order[g1])];
      ++g1;
    }
    mean /= static_cast<double>(g1 - g0);
    int best = order[g0];
    double bestD = INFINITY;
    for (size_t k = g0; k < g1; ++k) {
      const double d = (mesh.vertices[static_cast<size_t>(order[k])] - mean).squaredNorm();
      if (d < bestD) {  // strict: ties keep the lowest index (order is sorted by index in a cell)
        bestD = d;
        best = order[k];
      }
      out.group[static_cast<size_t>(order[k])] = static_cast<int>(out.representative.size());
    }
    out.representative.push_back(best);
    g0 = g1;
  }
  return out;
}

/// The input triangles kept over the groups, in increasing index: degenerate ones (two corners
/// in one group) dropped, of duplicates (same three groups, either orientation) the first.
std::vector<int> keptTriangles(const TriangleMesh& mesh, const std::vector<int>& group) {
  struct Tri {
    std::array<int, 3> sorted;
    int index;
  };
  std::vector<Tri> tris;
  tris.reserve(mesh.triangles.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    std::array<int, 3> g;
    for (int k = 0; k < 3; ++k)
      g[static_cast<size_t>(k)] =
          group[static_cast<size_t>(mesh.triangles[t][static_cast<size_t>(k)])];
    if (g[0] == g[1] || g[1] == g[2] || g[0] == g[2]) continue;
    std::array<int, 3> s = g;
    std::sort(s.begin(), s.end());
    tris.push_back({s, static_cast<int>(t)});
  }
  std::sort(tris.begin(), tris.end(), [](const Tri& a, const Tri& b) {
    return a.sorted != b.sorted ? a.sorted < b.sorted : a.index < b.index;
  });
  std::vector<int> kept;
  for (size_t k = 0; k < tris.size(); ++k) {
    if (k == 0 || tris[k].sorted != tris[k - 1].sorted) kept.push_back(tris[k].index);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

/// Vertex clustering with n cells along the longest bounding-box edge (see
/// simplifyByVertexClustering): output vertices are the representatives of the groups the kept
/// triangles use, in group order.
TriangleMesh clusterVertices(const TriangleMesh& mesh, const Aabb& box, int n) {
  const VertexGroups groups = groupByCell(mesh, vertexCells(mesh, box, n));
  const std::vector<int>& group = groups.group;
  const std::vector<int> kept = keptTriangles(mesh, group);
  std::vector<int> newIndex(groups.representative.size(), -1);
  for (int t : kept)
    for (int k = 0; k < 3; ++k)
      newIndex[static_cast<size_t>(group[static_cast<size_t>(
          mesh.triangles[static_cast<size_t>(t)][static_cast<size_t>(k)])])] = 0;
  TriangleMesh out;
  for (size_t g = 0; g < groups.representative.size(); ++g) {
    if (newIndex[g] < 0) continue;
    newIndex[g] = out.numVertices();
    out.vertices.push_back(mesh.vertices[static_cast<size_t>(groups.representative[g])]);
  }
  out.triangles.reserve(kept.size());
  for (int t : kept) {
    std::array<int, 3> tri;
    for (int k = 0; k < 3; ++k)
      tri[static_cast<size_t>(k)] = newIndex[static_cast<size_t>(group[static_cast<size_t>(
          mesh.triangles[static_cast<size_t>(t)][static_cast<size_t>(k)])])];
    out.triangles.push_back(tri);
  }
  return out;
}

}  // namespace

TriangleMesh simplifyByVertexClustering(const TriangleMesh& mesh, int targetTriangles) {
  if (targetTriangles <= 0 || mesh.numTriangles() <= targetTriangles) return mesh;
  const Aabb box = mesh.bounds();
  if (!(box.extent().maxCoeff() > 0.0)) return TriangleMesh{};
  // Largest n in [1, 1024] with ≤ targetTriangles triangles (the count grows ~n² with n).
  int lo = 1, hi = 1024;
  TriangleMesh best = clusterVertices(mesh, box, lo);
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    TriangleMesh m = clusterVertices(mesh, box, mid);
    if (m.numTriangles() <= targetTriangles) {
      lo = mid;
      best = std::move(m);
    } else {
      hi = mid;
    }
  }
  return best;
}

std::string hullOptionsKey(const HullOptions& o) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "hull-v%d|cluster=%d|minClusters=%d|concavity=%.17g|maxVerts=%d|alpha=%.17g|"
                "beta=%.17g|connect=%.17g|extra=%d",
                kHullDecompositionVersion, o.targetTriangles, o.minClusters, o.concavity,
                o.maxVerticesPerHull, o.compacityWeight, o.volumeWeight, o.connectDistance,
                o.addExtraDistPoints ? 1 : 0);
  return buf;
}

Result<HullDecompositionResult> decomposeConvexHulls(const TriangleMesh& mesh,
                                                     const HullOptions& options) {
  using R = Result<HullDecompositionResult>;
  if (mesh.numTriangles() == 0) return R::failure("mesh has no triangles");
  const auto t0 = std::chrono::steady_clock::now();
  const TriangleMesh simple = simplifyByVertexClustering(mesh, options.targetTriangles);
  if (simple.numTriangles() == 0) return R::failure("mesh simplification left no triangles");
  std::vector<HACD::Vec3<HACD::Real>> points(simple.vertices.size());
  for (size_t i = 0; i < simple.vertices.size(); ++i) {
    points[i].X() = simple.vertices[i].x();
    points[i].Y() = simple.vertices[i].y();
    points[i].Z() = simple.vertices[i].z();
  }
  std::vector<HACD::Vec3<long>> triangles(simple.triangles.size());
  for (size_t i = 0; i < simple.triangles.size(); ++i) {
    triangles[i].X() = simple.triangles[i][0];
    triangles[i].Y() = simple.triangles[i][1];
    triangles[i].Z() = simple.triangles[i][2];
  }
  HACD::HACD hacd;
  hacd.SetPoints(points.data());
  hacd.SetNPoints(points.size());
  hacd.SetTriangles(triangles.data());
  hacd.SetNTriangles(triangles.size());
  hacd.SetCompacityWeight(options.compacityWeight);
  hacd.SetVolumeWeight(options.volumeWeight);
  hacd.SetNClusters(static_cast<size_t>(std::max(1, options.minClusters)));
  hacd.SetNVerticesPerCH(static_cast<size_t>(std::max(4, options.maxVerticesPerHull)));
  hacd.SetConcavity(options.concavity);
  hacd.SetConnectDist(options.connectDistance);
  hacd.SetAddExtraDistPoints(options.addExtraDistPoints);
  hacd.SetAddNeighboursDistPoints(false);
  hacd.SetAddFacesPoints(false);
  if (!hacd.Compute()) return R::failure("HACD convex decomposition failed");
  HullDecompositionResult r;
  r.simplifiedTriangles = simple.numTriangles();
  r.simplifiedVertices = simple.numVertices();
  const size_t n = hacd.GetNClusters();
  for (size_t c = 0; c < n; ++c) {
    std::vector<HACD::Vec3<HACD::Real>> hp(hacd.GetNPointsCH(c));
    std::vector<HACD::Vec3<long>> ht(hacd.GetNTrianglesCH(c));
    if (hp.size() < 4) continue;  // flat or degenerate cluster: no volume to collide with
    hacd.GetCH(c, hp.data(), ht.data());
    std::vector<Vec3> hull;
    hull.reserve(hp.size());
    for (const auto& p : hp) hull.emplace_back(p.X(), p.Y(), p.Z());
    r.hulls.push_back(std::move(hull));
  }
  if (r.hulls.empty()) return R::failure("HACD returned no convex hulls");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace ssv::sim
