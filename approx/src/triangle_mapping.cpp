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
  constexpr int kMaxNear = 16;
  const int kNear = std::min(kMaxNear, ma.size());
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
      std::uint32_t near[kMaxNear];
      double nearD2[kMaxNear];
      const int found = tree.kNearest(last, kNear, near, nearD2);
      int best = -1;
      double bestGap = std::numeric_limits<double>::infinity();
      for (int n = 0; n < found; ++n) {
        const int m = int(near[n]);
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

namespace {

/// Step 1, the majority filter: `passes` times, a triangle takes the label two of its three
/// neighbours share (when it differs from its own).
void majorityFilter(const std::vector<std::array<int, 3>>& nb, std::vector<int>& labels,
                    int passes) {
  const int T = int(labels.size());
  for (int pass = 0; pass < passes; ++pass) {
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
}

/// The pieces: maximal edge-connected sets of equal labels, numbered in order of first
/// triangle, with their area and label.
struct Pieces {
  std::vector<int> ofTriangle;
  std::vector<double> area;
  std::vector<int> label;
};

Pieces findPieces(const std::vector<std::array<int, 3>>& nb, const std::vector<int>& labels,
                  const std::vector<double>& area) {
  const int T = int(labels.size());
  Pieces p;
  p.ofTriangle.assign(static_cast<std::size_t>(T), -1);
  std::vector<int> stack;
  for (int t = 0; t < T; ++t) {
    if (p.ofTriangle[std::size_t(t)] >= 0) continue;
    const int id = int(p.area.size());
    p.area.push_back(0.0);
    p.label.push_back(labels[std::size_t(t)]);
    p.ofTriangle[std::size_t(t)] = id;
    stack.assign(1, t);
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      p.area[std::size_t(id)] += area[std::size_t(u)];
      for (int v : nb[std::size_t(u)])
        if (v >= 0 && p.ofTriangle[std::size_t(v)] < 0 &&
            labels[std::size_t(v)] == labels[std::size_t(u)]) {
          p.ofTriangle[std::size_t(v)] = id;
          stack.push_back(v);
        }
    }
  }
  return p;
}

/// Step 2, connectivity and small-region clean-up over the pieces. A union-find over pieces
/// holds the current groups; two adjacent groups never share a label (absorbing a group into
/// label l unites it with every adjacent group of l), so a label's groups are its connected
/// pieces. Ties: lower area first, then lower piece index; lower label on equal lengths.
class GroupMerger {
 public:
  /// Shared boundary lengths between adjacent pieces, summed over the boundary edges in (t, e)
  /// order. `labelCount`: labels are 0..labelCount−1.
  GroupMerger(Pieces pieces, const std::vector<std::array<int, 3>>& nb,
              const std::vector<double>& edgeLen, int labelCount)
      : p_(std::move(pieces)), nextLabel_(labelCount) {
    const int P = int(p_.area.size());
    const int T = int(p_.ofTriangle.size());
    gAdj_.resize(static_cast<std::size_t>(P));
    for (int t = 0; t < T; ++t)
      for (int e = 0; e < 3; ++e) {
        const int u = nb[std::size_t(t)][std::size_t(e)];
        const int pt = p_.ofTriangle[std::size_t(t)];
        if (u >= 0 && p_.ofTriangle[std::size_t(u)] != pt)
          gAdj_[std::size_t(pt)][p_.ofTriangle[std::size_t(u)]] += edgeLen[std::size_t(3 * t + e)];
      }
    parent_.resize(static_cast<std::size_t>(P));
    std::iota(parent_.begin(), parent_.end(), 0);
    version_.assign(static_cast<std::size_t>(P), 0);
    labelGroups_.resize(static_cast<std::size_t>(nextLabel_));
    for (int q = 0; q < P; ++q) labelGroups_[std::size_t(p_.label[std::size_t(q)])].insert(q);
  }

  /// Phase A: every group that is not its label's largest (an island) goes, smallest first,
  /// to the neighbouring label with the longest shared boundary (none: a label of its own).
  void mergeIslands() {
    for (int l = 0; l < nextLabel_; ++l) pushIslands(l);
    while (!heap_.empty()) {
      const auto [a, g, v] = heap_.top();
      heap_.pop();
      (void)a;
      if (find(g) != g || version_[std::size_t(g)] != v) continue;
      if (mainGroup(p_.label[std::size_t(g)]) == g) continue;
      const int l = bestNeighbor(g);
      if (l < 0) {  // a component of its own: its own label
        labelGroups_[std::size_t(p_.label[std::size_t(g)])].erase(g);
        p_.label[std::size_t(g)] = nextLabel_++;
        labelGroups_.push_back({g});
        continue;
      }
      absorb(g, l);
      pushIslands(l);  // the main group of l may have changed
    }
  }

  /// Phase B: labels (each now one group) below `minArea` go, smallest first, to their
  /// neighbouring label with the longest shared boundary.
  void mergeSmallLabels(double minArea) {
    std::vector<double> labelArea(static_cast<std::size_t>(nextLabel_), 0.0);
    std::vector<int> labelVersion(static_cast<std::size_t>(nextLabel_), 0);
    for (int l = 0; l < nextLabel_; ++l) {
      SSV_ASSERT(labelGroups_[std::size_t(l)].size() <= 1);
      for (int g : labelGroups_[std::size_t(l)])
        labelArea[std::size_t(l)] = p_.area[std::size_t(g)];
      if (!labelGroups_[std::size_t(l)].empty() && labelArea[std::size_t(l)] < minArea)
        heap_.emplace(labelArea[std::size_t(l)], l, 0);
    }
    while (!heap_.empty()) {
      const auto [a, l, v] = heap_.top();
      heap_.pop();
      (void)a;
      if (labelGroups_[std::size_t(l)].empty() || labelVersion[std::size_t(l)] != v) continue;
      const int g = *labelGroups_[std::size_t(l)].begin();
      const int to = bestNeighbor(g);
      if (to < 0) continue;
      absorb(g, to);
      SSV_ASSERT(labelGroups_[std::size_t(l)].empty() && labelGroups_[std::size_t(to)].size() == 1);
      labelArea[std::size_t(to)] += labelArea[std::size_t(l)];
      const int vt = ++labelVersion[std::size_t(to)];
      if (labelArea[std::size_t(to)] < minArea) heap_.emplace(labelArea[std::size_t(to)], to, vt);
    }
  }

  /// The label of triangle t's group.
  int labelOfTriangle(int t) { return p_.label[std::size_t(find(p_.ofTriangle[std::size_t(t)]))]; }

 private:
  int find(int x) {
    while (parent_[std::size_t(x)] != x) {
      parent_[std::size_t(x)] = parent_[std::size_t(parent_[std::size_t(x)])];
      x = parent_[std::size_t(x)];
    }
    return x;
  }
  /// The neighbouring label sharing the longest boundary with group g (−1: none).
  int bestNeighbor(int g) const {
    std::map<int, double> byLabel;
    for (const auto& [h, len] : gAdj_[std::size_t(g)]) byLabel[p_.label[std::size_t(h)]] += len;
    int best = -1;
    double bl = -1.0;
    for (const auto& [l, len] : byLabel)
      if (len > bl) {
        bl = len;
        best = l;
      }
    return best;
  }
  /// Unites groups a and b (roots, adjacent); the root is the lower index. Returns it.
  int unite(int a, int b) {
    if (a > b) std::swap(a, b);
    auto& ra = gAdj_[std::size_t(a)];
    auto& rb = gAdj_[std::size_t(b)];
    ra.erase(b);
    rb.erase(a);
    for (const auto& [x, len] : rb) {
      ra[x] += len;
      auto& ax = gAdj_[std::size_t(x)];
      ax.erase(b);
      ax[a] += len;
    }
    rb.clear();
    parent_[std::size_t(b)] = a;
    p_.area[std::size_t(a)] += p_.area[std::size_t(b)];
    ++version_[std::size_t(a)];
    return a;
  }
  /// Moves group g into label l: united with every adjacent group of l. Returns the new root.
  int absorb(int g, int l) {
    labelGroups_[std::size_t(p_.label[std::size_t(g)])].erase(g);
    std::vector<int> same;
    for (const auto& kv : gAdj_[std::size_t(g)])
      if (p_.label[std::size_t(kv.first)] == l) same.push_back(kv.first);
    int r = g;
    for (int h : same) {
      labelGroups_[std::size_t(l)].erase(h);
      r = unite(r, h);
    }
    p_.label[std::size_t(r)] = l;
    labelGroups_[std::size_t(l)].insert(r);
    return r;
  }
  int mainGroup(int l) const {
    int best = -1;
    for (int g : labelGroups_[std::size_t(l)])  // ascending roots: lower root wins ties
      if (best < 0 || p_.area[std::size_t(g)] > p_.area[std::size_t(best)]) best = g;
    return best;
  }
  void pushIslands(int l) {
    const int m = mainGroup(l);
    for (int g : labelGroups_[std::size_t(l)])
      if (g != m) heap_.emplace(p_.area[std::size_t(g)], g, version_[std::size_t(g)]);
  }

  using Entry = std::tuple<double, int, int>;  // area, group root or label, version
  Pieces p_;                                   // area and label per group root
  int nextLabel_;
  std::vector<std::map<int, double>> gAdj_;  // keys are group roots
  std::vector<int> parent_, version_;
  std::vector<std::set<int>> labelGroups_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap_;
};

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
  majorityFilter(nb, labels, smoothingPasses);
  const int labelCount = compact(labels);
  GroupMerger groups(findPieces(nb, labels, area), nb, edgeLen, labelCount);
  groups.mergeIslands();
  groups.mergeSmallLabels(minAreaFraction * total);
  for (int t = 0; t < T; ++t) labels[std::size_t(t)] = groups.labelOfTriangle(t);
  return compact(labels);
}

}  // namespace ssv::approx
