// Sketch-based region cutting (Kim et al. §5.1, §5.3) and the helpers shared by the sketch
// operations (triangle adjacency, closest point on a triangle, medial labelling).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <utility>


#include "ssv/approx/sketch.h"
#include "ssv/approx/triangle_bvh.h"
#include "ssv/geometry/assert.h"
#include "point_tree.h"

namespace ssv::approx {

namespace {

/// k-d tree over a point set (nanoflann 1.4), radius and nearest queries.
using CentroidTree = detail::PointTree;

/// Connected components of the triangles with `member[t]` true, through `adj`; labels in order
/// of the first triangle; −1 for non-members.
std::vector<int> componentsOf(const std::vector<std::vector<int>>& adj, const std::vector<char>& member,
                              int* count) {
  const int n = static_cast<int>(member.size());
  std::vector<int> comp(static_cast<std::size_t>(n), -1);
  int c = 0;
  std::vector<int> stack;
  for (int s = 0; s < n; ++s) {
    if (!member[s] || comp[s] >= 0) continue;
    comp[s] = c;
    stack.assign(1, s);
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for (int u : adj[t])
        if (member[u] && comp[u] < 0) {
          comp[u] = c;
          stack.push_back(u);
        }
    }
    ++c;
  }
  if (count) *count = c;
  return comp;
}

double maxCentroidRadius(const TriangleMesh& mesh, const std::vector<int>& tris) {
  double r = 0.0;
  for (int t : tris) {
    const Vec3 c = mesh.triangleCentroid(t);
    for (int k = 0; k < 3; ++k) r = std::max(r, (mesh.vertices[mesh.triangles[t][k]] - c).norm());
  }
  return r;
}

}  // namespace

std::vector<std::vector<int>> triangleAdjacency(const TriangleMesh& mesh) {
  const int n = mesh.numTriangles();
  std::vector<std::pair<std::uint64_t, int>> edges;
  edges.reserve(static_cast<std::size_t>(n) * 3);
  for (int t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) {
      std::uint64_t u = static_cast<std::uint32_t>(mesh.triangles[t][k]);
      std::uint64_t v = static_cast<std::uint32_t>(mesh.triangles[t][(k + 1) % 3]);
      if (u > v) std::swap(u, v);
      edges.push_back({(u << 32) | v, t});
    }
  std::sort(edges.begin(), edges.end());
  std::vector<std::vector<int>> adj(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].first == edges[i].first) ++j;
    for (std::size_t x = i; x < j; ++x)
      for (std::size_t y = i; y < j; ++y)
        if (edges[x].second != edges[y].second) adj[edges[x].second].push_back(edges[y].second);
    i = j;
  }
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  return adj;
}

std::vector<int> medialCutClasses(const Segmentation& segmentation) {
  std::vector<int> out;
  out.reserve(segmentation.medial.size());
  for (const MedialPoint& m : segmentation.medial) out.push_back(m.region);
  return out;
}

void labelMedialByNearestTriangle(const TriangleMesh& mesh, Segmentation* seg) {
  bool any = false;
  for (const MedialPoint& m : seg->medial) any = any || m.region < 0;
  if (!any || mesh.numTriangles() == 0) return;
  std::vector<Vec3> cents;
  cents.reserve(static_cast<std::size_t>(mesh.numTriangles()));
  for (int t = 0; t < mesh.numTriangles(); ++t) cents.push_back(mesh.triangleCentroid(t));
  CentroidTree tree(std::move(cents));
  for (MedialPoint& m : seg->medial)
    if (m.region < 0) m.region = seg->triangleRegion[static_cast<std::size_t>(tree.nearestIndex(m.position))];
}

Segmentation initialSegmentation(const TriangleMesh& mesh, std::vector<MedialPoint> medial,
                                 std::vector<std::vector<int>> medialNeighbors, bool byComponents) {
  Segmentation s;
  s.medial = std::move(medial);
  s.medialNeighbors = std::move(medialNeighbors);
  s.medialNeighbors.resize(s.medial.size());
  const int n = mesh.numTriangles();
  if (byComponents) {
    std::vector<char> all(static_cast<std::size_t>(n), 1);
    s.triangleRegion = componentsOf(triangleAdjacency(mesh), all, &s.regionCount);
    for (MedialPoint& m : s.medial) m.region = -1;
    labelMedialByNearestTriangle(mesh, &s);
  } else {
    s.triangleRegion.assign(static_cast<std::size_t>(n), 0);
    s.regionCount = n > 0 ? 1 : 0;
    for (MedialPoint& m : s.medial) m.region = 0;
  }
  return s;
}

std::vector<int> separateMedialByCuts(const std::vector<int>& cutLabels, MedialAxis* ma) {
  const int M = ma->size();
  std::vector<int> cls(static_cast<std::size_t>(M), -1);
  for (int m = 0; m < M; ++m) {
    const int t = m < static_cast<int>(ma->closestTriangle.size()) ? ma->closestTriangle[static_cast<std::size_t>(m)] : -1;
    if (t < 0) continue;
    SSV_ASSERT(static_cast<std::size_t>(t) < cutLabels.size());
    cls[static_cast<std::size_t>(m)] = cutLabels[static_cast<std::size_t>(t)];
  }
  for (int m = 0; m < M && static_cast<std::size_t>(m) < ma->neighbors.size(); ++m) {
    std::vector<int>& nb = ma->neighbors[static_cast<std::size_t>(m)];
    nb.erase(std::remove_if(nb.begin(), nb.end(),
                            [&](int q) { return cls[static_cast<std::size_t>(q)] != cls[static_cast<std::size_t>(m)]; }),
             nb.end());
  }
  return cls;
}

int remapTrianglesByCuts(const std::vector<int>& cutLabels, const MedialAxis& ma,
                         const std::vector<int>& medialClass, std::vector<int>* triangleMedial) {
  SSV_ASSERT(medialClass.size() == ma.points.size());
  std::vector<int>& tm = *triangleMedial;
  // One k-d tree per class, built on demand (classes in ascending order: std::map).
  std::map<int, std::pair<std::vector<int>, std::unique_ptr<CentroidTree>>> trees;
  int changed = 0;
  for (std::size_t t = 0; t < tm.size() && t < cutLabels.size(); ++t) {
    const int m = tm[t];
    if (m < 0 || medialClass[static_cast<std::size_t>(m)] == cutLabels[t]) continue;
    auto it = trees.find(cutLabels[t]);
    if (it == trees.end()) {
      std::vector<int> ids;
      std::vector<Vec3> pts;
      for (int q = 0; q < ma.size(); ++q)
        if (medialClass[static_cast<std::size_t>(q)] == cutLabels[t]) {
          ids.push_back(q);
          pts.push_back(ma.points[static_cast<std::size_t>(q)]);
        }
      it = trees.emplace(cutLabels[t], std::make_pair(std::move(ids), std::make_unique<CentroidTree>(std::move(pts)))).first;
    }
    const auto& [ids, tree] = it->second;
    if (tree->empty()) continue;
    tm[t] = ids[static_cast<std::size_t>(tree->nearestIndex(ma.points[static_cast<std::size_t>(m)]))];
    ++changed;
  }
  return changed;
}

namespace {

/// The cutting plane through the eye and the stroke's rays: unit normal n, offset n·eye.
struct CutPlane {
  Vec3 normal;
  double offset;
  double side(const Vec3& x) const { return normal.dot(x) - offset; }
};

/// Step 1: the triangles the plane crosses within the stroke extent a–b (seen from the camera,
/// in front of the near plane, `strokeMargin` NDC of slack at the ends), and per crossed
/// triangle the mean depth of its crossing points.
std::vector<char> crossedTriangles(const TriangleMesh& mesh, const Camera& camera, const Vec2& a,
                                   const Vec2& b, const CutPlane& plane, const CutOptions& options,
                                   std::vector<double>* crossDepth) {
  const int nt = mesh.numTriangles();
  const double len2d = (b - a).norm();
  std::vector<double> sd(static_cast<std::size_t>(mesh.numVertices()));
  for (int v = 0; v < mesh.numVertices(); ++v) sd[v] = plane.side(mesh.vertices[v]);
  const double margin = options.strokeMargin / len2d;
  const Vec2 dir2 = (b - a) / (len2d * len2d);
  std::vector<char> crossed(static_cast<std::size_t>(nt), 0);
  crossDepth->assign(static_cast<std::size_t>(nt), 0.0);
  for (int t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    std::array<bool, 3> pos{};
    for (int k = 0; k < 3; ++k) pos[k] = sd[tri[k]] > 0.0;
    if (pos[0] == pos[1] && pos[1] == pos[2]) continue;
    double tmin = std::numeric_limits<double>::infinity(), tmax = -tmin, depthSum = 0.0;
    bool inFront = true;
    for (int k = 0; k < 3; ++k) {
      const int i = tri[k], j = tri[(k + 1) % 3];
      if (pos[k] == pos[(k + 1) % 3]) continue;
      const double s = sd[i] / (sd[i] - sd[j]);
      const Vec3 p = mesh.vertices[i] + s * (mesh.vertices[j] - mesh.vertices[i]);
      double depth = 0.0;
      const Vec2 q = camera.project(p, &depth);
      if (!(depth > camera.nearPlane)) inFront = false;
      const double u = (q - a).dot(dir2);
      tmin = std::min(tmin, u);
      tmax = std::max(tmax, u);
      depthSum += 0.5 * depth;
    }
    if (!inFront || tmax < -margin || tmin > 1.0 + margin) continue;
    crossed[t] = 1;
    (*crossDepth)[t] = depthSum;
  }
  return crossed;
}

/// Steps 2 and 3: the boundary curves are the edge-connected chains of crossed triangles; the
/// nearest one wins, and the region it lies in is the label of most of its triangles (ties →
/// lowest label). Fills out.curveCount, out.curveTriangles (the curve's triangles in that
/// region) and out.region.
void chooseCurve(const std::vector<std::vector<int>>& adj, const std::vector<char>& crossed,
                 const std::vector<double>& crossDepth, const Segmentation& seg, CutResult& out) {
  const std::vector<int> curveOf = componentsOf(adj, crossed, &out.curveCount);
  std::vector<double> curveDepth(static_cast<std::size_t>(out.curveCount),
                                 std::numeric_limits<double>::infinity());
  for (int t : out.crossedTriangles)
    curveDepth[curveOf[t]] = std::min(curveDepth[curveOf[t]], crossDepth[t]);
  const int best = static_cast<int>(std::min_element(curveDepth.begin(), curveDepth.end()) -
                                    curveDepth.begin());
  // 3. The region it lies in: most curve triangles (ties → lowest label).
  std::map<int, int> votes;
  for (int t : out.crossedTriangles)
    if (curveOf[t] == best) ++votes[seg.triangleRegion[t]];
  int L = -1, bestVotes = -1;
  for (const auto& [label, v] : votes)
    if (v > bestVotes) {
      L = label;
      bestVotes = v;
    }
  for (int t : out.crossedTriangles)
    if (curveOf[t] == best && seg.triangleRegion[t] == L) out.curveTriangles.push_back(t);
  out.region = L;
}

/// Step 4: flood fills region L with the curve as a barrier; each part takes the plane side of
/// its triangles that touch the curve (positive: the new label N = seg.regionCount). False
/// (labels untouched) when the curve does not separate the region. `regionTris` receives L's
/// triangles.
bool splitRegion(const TriangleMesh& mesh, const std::vector<std::vector<int>>& adj,
                 const Segmentation& seg, const CutPlane& plane, CutResult& out,
                 std::vector<int>* regionTrisOut) {
  const int nt = mesh.numTriangles();
  const int L = out.region;
  std::vector<int>& regionTris = *regionTrisOut;
  std::vector<char> barrier(static_cast<std::size_t>(nt), 0), member(static_cast<std::size_t>(nt), 0);
  for (int t : out.curveTriangles) barrier[t] = 1;
  for (int t = 0; t < nt; ++t)
    if (seg.triangleRegion[t] == L) {
      regionTris.push_back(t);
      if (!barrier[t]) member[t] = 1;
    }
  int partCount = 0;
  const std::vector<int> part = componentsOf(adj, member, &partCount);
  std::vector<int> posVotes(static_cast<std::size_t>(partCount), 0),
      negVotes(static_cast<std::size_t>(partCount), 0);
  auto centroidSide = [&](int t) { return plane.side(mesh.triangleCentroid(t)) > 0.0; };
  for (int t : regionTris) {
    if (!member[t]) continue;
    bool touches = false;
    for (int u : adj[t]) touches = touches || barrier[u];
    if (!touches) continue;
    (centroidSide(t) ? posVotes : negVotes)[part[t]]++;
  }
  const int N = seg.regionCount;
  bool hasPos = false, hasNeg = false;
  std::vector<int> partLabel(static_cast<std::size_t>(partCount), L);
  for (int p = 0; p < partCount; ++p) {
    if (posVotes[p] == 0 && negVotes[p] == 0) continue;  // not touching the curve: keeps L
    if (posVotes[p] > negVotes[p]) {
      partLabel[p] = N;
      hasPos = true;
    } else {
      hasNeg = true;
    }
  }
  if (!(hasPos && hasNeg)) {
    out.message = "cut: the boundary curve does not separate region " + std::to_string(L) +
                  " (draw the line across the whole part)";
    return false;
  }
  std::vector<int>& labels = out.segmentation.triangleRegion;
  for (int t : regionTris) labels[t] = barrier[t] ? (centroidSide(t) ? N : L) : partLabel[part[t]];
  out.segmentation.regionCount = N + 1;
  out.newRegion = N;
  out.applied = true;
  return true;
}

/// Step 5a: per medial point of region L the side(s) its ball touches (bit 0 = L, bit 1 = N;
/// 0 for points of other regions); a ball touching nothing takes the side of the nearest
/// triangle.
std::vector<int> medialSides(const TriangleMesh& mesh, const std::vector<int>& regionTris,
                             const std::vector<MedialPoint>& med, const std::vector<int>& labels,
                             int L, int N, const CutOptions& options) {
  const std::size_t oldCount = med.size();
  std::vector<Vec3> cents;
  cents.reserve(regionTris.size());
  for (int t : regionTris) cents.push_back(mesh.triangleCentroid(t));
  const CentroidTree tree(std::move(cents));
  const double triRadius = maxCentroidRadius(mesh, regionTris);
  const double absTol = options.touchAbsolute * mesh.bounds().diagonal();
  std::vector<int> sides(oldCount, 0);
  for (std::size_t i = 0; i < oldCount; ++i) {
    if (med[i].region != L) continue;
    const Vec3& x = med[i].position;
    const double reach = med[i].radius * (1.0 + options.touchTolerance) + absTol;
    int mask = 0;
    for (int k : tree.within(x, reach + triRadius)) {
      const int t = regionTris[static_cast<std::size_t>(k)];
      const auto& tri = mesh.triangles[t];
      const Vec3 c = closestPointOnTriangle(x, mesh.vertices[tri[0]], mesh.vertices[tri[1]],
                                            mesh.vertices[tri[2]]);
      if ((c - x).norm() <= reach) mask |= labels[t] == N ? 2 : 1;
    }
    if (mask == 0 && !tree.empty())
      mask = labels[regionTris[static_cast<std::size_t>(tree.nearestIndex(x))]] == N ? 2 : 1;
    if (mask == 0) mask = 1;
    sides[i] = mask;
  }
  return sides;
}

/// Step 5b: duplicates the points touching both sides (the copy labelled N), relabels those
/// on N's side only, and rewires the neighbour edges so that none crosses the cut.
void splitMedialPoints(const Segmentation& seg, const std::vector<int>& sides, int N,
                       CutResult& out) {
  std::vector<MedialPoint>& med = out.segmentation.medial;
  std::vector<std::vector<int>>& nbr = out.segmentation.medialNeighbors;
  const std::size_t oldCount = sides.size();
  // Copy index of point i for side bit s.
  std::vector<int> copyN(oldCount, -1);
  for (std::size_t i = 0; i < oldCount; ++i) {
    if (sides[i] == 2) {
      med[i].region = N;
      copyN[i] = static_cast<int>(i);
    } else if (sides[i] == 3) {
      MedialPoint dup = med[i];
      dup.region = N;
      copyN[i] = static_cast<int>(med.size());
      med.push_back(dup);
      ++out.duplicatedMedialPoints;
    }
  }
  nbr.resize(med.size());
  auto hasL = [&](std::size_t i) { return sides[i] == 0 || (sides[i] & 1) != 0; };
  auto copyFor = [&](int j, bool sideN) -> int {
    // Index of j's copy on side sideN (−1 when j has none); points outside L keep their index.
    if (sides[static_cast<std::size_t>(j)] == 0) return j;
    if (sideN) return copyN[static_cast<std::size_t>(j)];
    return hasL(static_cast<std::size_t>(j)) ? j : -1;
  };
  std::vector<std::vector<int>> newNbr(med.size());
  for (std::size_t i = 0; i < oldCount; ++i) {
    for (int j : seg.medialNeighbors.size() > i ? seg.medialNeighbors[i] : std::vector<int>{}) {
      if (j < 0 || static_cast<std::size_t>(j) >= oldCount) continue;
      if (sides[i] == 0) {
        // i outside L: connect to every copy of j.
        if (sides[static_cast<std::size_t>(j)] == 0) {
          newNbr[i].push_back(j);
        } else {
          if (hasL(static_cast<std::size_t>(j))) newNbr[i].push_back(j);
          if (copyN[static_cast<std::size_t>(j)] >= 0) newNbr[i].push_back(copyN[static_cast<std::size_t>(j)]);
        }
        continue;
      }
      for (int s = 0; s < 2; ++s) {
        const bool sideN = s == 1;
        const int ci = sideN ? copyN[i] : (hasL(i) ? static_cast<int>(i) : -1);
        if (ci < 0) continue;
        const int cj = copyFor(j, sideN);
        if (cj >= 0) newNbr[static_cast<std::size_t>(ci)].push_back(cj);
      }
    }
  }
  for (auto& v : newNbr) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
  nbr = std::move(newNbr);
}

}  // namespace

Result<CutResult> cutRegion(const TriangleMesh& mesh, const Segmentation& seg, const Camera& camera,
                            const Vec2& a, const Vec2& b, const CutOptions& options) {
  using R = Result<CutResult>;
  const int nt = mesh.numTriangles();
  if (static_cast<int>(seg.triangleRegion.size()) != nt)
    return R::failure("cut: segmentation has " + std::to_string(seg.triangleRegion.size()) +
                      " triangle labels for a mesh of " + std::to_string(nt) + " triangles");
  if (!a.allFinite() || !b.allFinite()) return R::failure("cut: stroke point is not finite");
  const double len2d = (b - a).norm();
  if (!(len2d > 1e-9)) return R::failure("cut: stroke has zero length");

  CutResult out;
  out.segmentation = seg;
  const Ray ra = camera.unproject(a), rb = camera.unproject(b);
  const Vec3 n = ra.direction.cross(rb.direction).normalized();
  const CutPlane plane{n, n.dot(camera.eye)};
  out.planeNormal = plane.normal;
  out.planeOffset = plane.offset;
  std::vector<double> crossDepth;
  const std::vector<char> crossed =
      crossedTriangles(mesh, camera, a, b, plane, options, &crossDepth);
  for (int t = 0; t < nt; ++t)
    if (crossed[t]) out.crossedTriangles.push_back(t);
  if (out.crossedTriangles.empty()) {
    out.message = "cut: the line crosses no triangle of the mesh";
    return out;
  }
  const std::vector<std::vector<int>> adj = triangleAdjacency(mesh);
  chooseCurve(adj, crossed, crossDepth, seg, out);
  std::vector<int> regionTris;
  if (!splitRegion(mesh, adj, seg, plane, out, &regionTris)) return out;
  // Step 5 (§5.3): the region's medial points labelled by the side(s) their balls touch; a
  // point touching both sides is duplicated; no neighbour edge may cross the cut.
  const int L = out.region, N = out.newRegion;
  out.segmentation.medialNeighbors.resize(out.segmentation.medial.size());
  const std::vector<int> sides = medialSides(mesh, regionTris, out.segmentation.medial,
                                             out.segmentation.triangleRegion, L, N, options);
  splitMedialPoints(seg, sides, N, out);
  out.message = "cut region " + std::to_string(L) + " into " + std::to_string(L) + " and " +
                std::to_string(N);
  return out;
}

}  // namespace ssv::approx
