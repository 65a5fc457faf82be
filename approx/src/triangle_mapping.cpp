// Triangle → medial point mapping and surface clean-up of the medial segmentation (Kim et al.
// §4.2 "we map the surface boundary of the mesh to the segmented medial surface by associating
// each mesh triangle with the nearest MA points").
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <set>
#include <tuple>

#include "half_edges.h"
#include "point_tree.h"
#include "ssv/approx/medial_segmentation.h"
#include "ssv/approx/parallel.h"
#include "ssv/geometry/assert.h"

namespace ssv::approx {

std::vector<int> mapTrianglesToMedial(const TriangleMesh& mesh, const DistanceField& field,
                                      const MedialAxis& ma) {
  const int T = mesh.numTriangles();
  std::vector<int> owner(static_cast<std::size_t>(T), -1);
  if (ma.size() == 0) return owner;
  const detail::PointTree tree(ma.points);
  const GridSpec& g = field.grid;
  const double h = g.cellSize;
  double maxRadius = 0.0;
  for (double r : ma.radius) maxRadius = std::max(maxRadius, r);
  const double maxS = 2.0 * maxRadius + 3.0 * h;
  const int kNear = std::min(16, ma.size());
  parallelRanges(T, 256, 0, [&](int, int begin, int end) {
    for (int t = begin; t < end; ++t) {
      const Vec3 p = mesh.triangleCentroid(t);
      const Vec3 nrm = mesh.triangleNormal(t);
      Vec3 last = p;
      const double len = nrm.norm();
      if (len > 0.0) {
        const Vec3 dir = -nrm / len;
        for (double s = 0.5 * h; s <= maxS; s += 0.5 * h) {
          const Vec3 x = p + s * dir;
          const Vec3 u = (x - g.origin) / h;
          const int id =
              field.at(int(std::floor(u.x())), int(std::floor(u.y())), int(std::floor(u.z())));
          if (id < 0) {
            if (s <= 2.0 * h) continue;
            break;
          }
          if (field.distance[std::size_t(id)] < s - 1.5 * h) break;  // crossed the medial axis
          last = x;
        }
      }
      const std::vector<int> near = tree.kNearest(last, kNear);
      int best = -1;
      double bestGap = std::numeric_limits<double>::infinity();
      for (int m : near) {
        const double gap = (p - ma.points[std::size_t(m)]).norm() - ma.radius[std::size_t(m)];
        if (gap < bestGap || (gap == bestGap && m < best)) {
          bestGap = gap;
          best = m;
        }
      }
      owner[std::size_t(t)] = best;
    }
  });
  return owner;
}

std::vector<std::array<int, 3>> triangleNeighbors(const TriangleMesh& mesh) {
  const int T = mesh.numTriangles();
  const std::vector<detail::HalfEdge> edges = detail::sortedHalfEdges(mesh);
  std::vector<std::array<int, 3>> nb(static_cast<std::size_t>(T), {-1, -1, -1});
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    // Pair consecutive entries (exactly two for a manifold edge).
    for (std::size_t k = i; k + 1 < j; k += 2) {
      nb[std::size_t(edges[k].tri)][std::size_t(edges[k].k)] = edges[k + 1].tri;
      nb[std::size_t(edges[k + 1].tri)][std::size_t(edges[k + 1].k)] = edges[k].tri;
    }
    i = j;
  }
  return nb;
}

namespace {

double edgeLength(const TriangleMesh& mesh, int t, int e) {
  const auto& tr = mesh.triangles[std::size_t(t)];
  return (mesh.vertices[std::size_t(tr[std::size_t(e)])] -
          mesh.vertices[std::size_t(tr[std::size_t((e + 1) % 3)])])
      .norm();
}

int compact(std::vector<int>& labels) {
  std::map<int, int> re;
  for (int& l : labels) {
    auto it = re.find(l);
    if (it == re.end()) it = re.emplace(l, int(re.size())).first;
    l = it->second;
  }
  return int(re.size());
}

}  // namespace

int cleanSurfaceRegions(const TriangleMesh& mesh, std::vector<int>& labels, double minAreaFraction,
                        int smoothingPasses) {
  const int T = mesh.numTriangles();
  SSV_ASSERT(int(labels.size()) == T);
  if (T == 0) return 0;
  const auto nb = triangleNeighbors(mesh);
  std::vector<double> area(static_cast<std::size_t>(T));
  double total = 0.0;
  for (int t = 0; t < T; ++t) total += (area[std::size_t(t)] = mesh.triangleArea(t));
  std::vector<double> edgeLen(static_cast<std::size_t>(3 * T));
  for (int t = 0; t < T; ++t)
    for (int e = 0; e < 3; ++e) edgeLen[std::size_t(3 * t + e)] = edgeLength(mesh, t, e);

  // 1. Majority filter.
  for (int pass = 0; pass < smoothingPasses; ++pass) {
    std::vector<int> next = labels;
    for (int t = 0; t < T; ++t) {
      const auto& n = nb[std::size_t(t)];
      int l[3];
      for (int e = 0; e < 3; ++e)
        l[e] = n[std::size_t(e)] >= 0 ? labels[std::size_t(n[std::size_t(e)])] : -1;
      const int own = labels[std::size_t(t)];
      int take = own;
      if (l[0] >= 0 && l[0] != own && (l[0] == l[1] || l[0] == l[2]))
        take = l[0];
      else if (l[1] >= 0 && l[1] != own && l[1] == l[2])
        take = l[1];
      next[std::size_t(t)] = take;
    }
    labels.swap(next);
  }
  int nextLabel = compact(labels);

  // 2. Connectivity and small-region clean-up in one pass over the pieces (maximal connected
  // sets of equal labels). A union-find over pieces holds the current groups; two adjacent
  // groups never share a label (absorbing a group into label l unites it with every adjacent
  // group of l), so a label's groups are its connected pieces. Phase A: every group that is
  // not its label's largest (an island) goes, smallest first, to the neighbouring label with
  // the longest shared boundary (none: a label of its own). Phase B: labels below the area
  // threshold go, smallest first, to their neighbouring label with the longest shared
  // boundary. Ties: lower area first, then lower piece index; lower label on equal lengths.
  std::vector<int> piece(static_cast<std::size_t>(T), -1);
  std::vector<double> gArea;
  std::vector<int> gLabel;
  {
    std::vector<int> stack;
    for (int t = 0; t < T; ++t) {
      if (piece[std::size_t(t)] >= 0) continue;
      const int id = int(gArea.size());
      gArea.push_back(0.0);
      gLabel.push_back(labels[std::size_t(t)]);
      piece[std::size_t(t)] = id;
      stack.assign(1, t);
      while (!stack.empty()) {
        const int u = stack.back();
        stack.pop_back();
        gArea[std::size_t(id)] += area[std::size_t(u)];
        for (int v : nb[std::size_t(u)])
          if (v >= 0 && piece[std::size_t(v)] < 0 &&
              labels[std::size_t(v)] == labels[std::size_t(u)]) {
            piece[std::size_t(v)] = id;
            stack.push_back(v);
          }
      }
    }
  }
  const int P = int(gArea.size());
  // Shared boundary length between adjacent groups (keys are group roots), summed over the
  // boundary edges in (t, e) order.
  std::vector<std::map<int, double>> gAdj(static_cast<std::size_t>(P));
  for (int t = 0; t < T; ++t)
    for (int e = 0; e < 3; ++e) {
      const int u = nb[std::size_t(t)][std::size_t(e)];
      if (u >= 0 && piece[std::size_t(u)] != piece[std::size_t(t)])
        gAdj[std::size_t(piece[std::size_t(t)])][piece[std::size_t(u)]] +=
            edgeLen[std::size_t(3 * t + e)];
    }
  std::vector<int> parent(static_cast<std::size_t>(P));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[std::size_t(x)] != x) {
      parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
      x = parent[std::size_t(x)];
    }
    return x;
  };
  std::vector<int> gVersion(static_cast<std::size_t>(P), 0);
  std::vector<std::set<int>> labelGroups(static_cast<std::size_t>(nextLabel));
  for (int q = 0; q < P; ++q) labelGroups[std::size_t(gLabel[std::size_t(q)])].insert(q);
  // The neighbouring label sharing the longest boundary with group g (−1: none).
  auto bestNeighbor = [&](int g) {
    std::map<int, double> byLabel;
    for (const auto& [h, len] : gAdj[std::size_t(g)]) byLabel[gLabel[std::size_t(h)]] += len;
    int best = -1;
    double bl = -1.0;
    for (const auto& [l, len] : byLabel)
      if (len > bl) {
        bl = len;
        best = l;
      }
    return best;
  };
  // Unites groups a and b (roots, adjacent); the root is the lower index. Returns it.
  auto unite = [&](int a, int b) {
    if (a > b) std::swap(a, b);
    auto& ra = gAdj[std::size_t(a)];
    auto& rb = gAdj[std::size_t(b)];
    ra.erase(b);
    rb.erase(a);
    for (const auto& [x, len] : rb) {
      ra[x] += len;
      auto& ax = gAdj[std::size_t(x)];
      ax.erase(b);
      ax[a] += len;
    }
    rb.clear();
    parent[std::size_t(b)] = a;
    gArea[std::size_t(a)] += gArea[std::size_t(b)];
    ++gVersion[std::size_t(a)];
    return a;
  };
  // Moves group g into label l: united with every adjacent group of l. Returns the new root.
  auto absorb = [&](int g, int l) {
    labelGroups[std::size_t(gLabel[std::size_t(g)])].erase(g);
    std::vector<int> same;
    for (const auto& kv : gAdj[std::size_t(g)])
      if (gLabel[std::size_t(kv.first)] == l) same.push_back(kv.first);
    int r = g;
    for (int h : same) {
      labelGroups[std::size_t(l)].erase(h);
      r = unite(r, h);
    }
    gLabel[std::size_t(r)] = l;
    labelGroups[std::size_t(l)].insert(r);
    return r;
  };
  auto mainGroup = [&](int l) {
    int best = -1;
    for (int g : labelGroups[std::size_t(l)])  // ascending roots: lower root wins ties
      if (best < 0 || gArea[std::size_t(g)] > gArea[std::size_t(best)]) best = g;
    return best;
  };
  using Entry = std::tuple<double, int, int>;  // area, group root or label, version
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  auto pushIslands = [&](int l) {
    const int m = mainGroup(l);
    for (int g : labelGroups[std::size_t(l)])
      if (g != m) heap.emplace(gArea[std::size_t(g)], g, gVersion[std::size_t(g)]);
  };
  for (int l = 0; l < nextLabel; ++l) pushIslands(l);
  while (!heap.empty()) {  // phase A: islands
    const auto [a, g, v] = heap.top();
    heap.pop();
    (void)a;
    if (find(g) != g || gVersion[std::size_t(g)] != v) continue;
    if (mainGroup(gLabel[std::size_t(g)]) == g) continue;
    const int l = bestNeighbor(g);
    if (l < 0) {  // a component of its own: its own label
      labelGroups[std::size_t(gLabel[std::size_t(g)])].erase(g);
      gLabel[std::size_t(g)] = nextLabel++;
      labelGroups.push_back({g});
      continue;
    }
    absorb(g, l);
    pushIslands(l);  // the main group of l may have changed
  }
  // Phase B: small labels (each now one group).
  std::vector<double> labelArea(static_cast<std::size_t>(nextLabel), 0.0);
  std::vector<int> labelVersion(static_cast<std::size_t>(nextLabel), 0);
  const double minArea = minAreaFraction * total;
  for (int l = 0; l < nextLabel; ++l) {
    SSV_ASSERT(labelGroups[std::size_t(l)].size() <= 1);
    for (int g : labelGroups[std::size_t(l)]) labelArea[std::size_t(l)] = gArea[std::size_t(g)];
    if (!labelGroups[std::size_t(l)].empty() && labelArea[std::size_t(l)] < minArea)
      heap.emplace(labelArea[std::size_t(l)], l, 0);
  }
  while (!heap.empty()) {
    const auto [a, l, v] = heap.top();
    heap.pop();
    (void)a;
    if (labelGroups[std::size_t(l)].empty() || labelVersion[std::size_t(l)] != v) continue;
    const int g = *labelGroups[std::size_t(l)].begin();
    const int to = bestNeighbor(g);
    if (to < 0) continue;
    absorb(g, to);
    SSV_ASSERT(labelGroups[std::size_t(l)].empty() && labelGroups[std::size_t(to)].size() == 1);
    labelArea[std::size_t(to)] += labelArea[std::size_t(l)];
    const int vt = ++labelVersion[std::size_t(to)];
    if (labelArea[std::size_t(to)] < minArea) heap.emplace(labelArea[std::size_t(to)], to, vt);
  }
  for (int t = 0; t < T; ++t)
    labels[std::size_t(t)] = gLabel[std::size_t(find(piece[std::size_t(t)]))];
  return compact(labels);
}

}  // namespace ssv::approx
