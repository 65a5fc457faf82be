// Triangle → medial point mapping and surface clean-up of the medial segmentation (Kim et al.
// §4.2 "we map the surface boundary of the mesh to the segmented medial surface by associating
// each mesh triangle with the nearest MA points").
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <span>

#include "point_tree.h"
#include "ssv/approx/medial_segmentation.h"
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
  const int chunk = 256;
  const int chunks = (T + chunk - 1) / chunk;
  parallelRows(chunks, 0, [&](int ch) {
    for (int t = ch * chunk; t < std::min(T, (ch + 1) * chunk); ++t) {
      const Vec3 p = mesh.triangleCentroid(t);
      const Vec3 nrm = mesh.triangleNormal(t);
      Vec3 last = p;
      const double len = nrm.norm();
      if (len > 0.0) {
        const Vec3 dir = -nrm / len;
        for (double s = 0.5 * h; s <= maxS; s += 0.5 * h) {
          const Vec3 x = p + s * dir;
          const Vec3 u = (x - g.origin) / h;
          const int id = field.at(int(std::floor(u.x())), int(std::floor(u.y())),
                                  int(std::floor(u.z())));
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
  struct E {
    int a, b, t, e;
  };
  // Half-edges in (a, b, t, e) order (a < b the edge's vertices): a counting sort by a keeps
  // the (t, e) order within a bucket, then each small bucket is sorted stably by b.
  int V = 0;
  for (const auto& tr : mesh.triangles)
    for (int v : tr) V = std::max(V, v + 1);
  std::vector<int> start(static_cast<std::size_t>(V) + 1, 0);
  for (int t = 0; t < T; ++t)
    for (int e = 0; e < 3; ++e) {
      const int a = mesh.triangles[std::size_t(t)][std::size_t(e)];
      const int b = mesh.triangles[std::size_t(t)][std::size_t((e + 1) % 3)];
      ++start[std::size_t(std::min(a, b)) + 1];
    }
  for (int v = 0; v < V; ++v) start[std::size_t(v) + 1] += start[std::size_t(v)];
  std::vector<E> edges(static_cast<std::size_t>(3 * T));
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int t = 0; t < T; ++t)
      for (int e = 0; e < 3; ++e) {
        int a = mesh.triangles[std::size_t(t)][std::size_t(e)];
        int b = mesh.triangles[std::size_t(t)][std::size_t((e + 1) % 3)];
        if (a > b) std::swap(a, b);
        edges[std::size_t(fill[std::size_t(a)]++)] = {a, b, t, e};
      }
  }
  for (int v = 0; v < V; ++v)
    std::stable_sort(edges.begin() + start[std::size_t(v)], edges.begin() + start[std::size_t(v) + 1],
                     [](const E& x, const E& y) { return x.b < y.b; });
  std::vector<std::array<int, 3>> nb(static_cast<std::size_t>(T), {-1, -1, -1});
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].a == edges[i].a && edges[j].b == edges[i].b) ++j;
    // Pair consecutive entries (exactly two for a manifold edge).
    for (std::size_t k = i; k + 1 < j; k += 2) {
      nb[std::size_t(edges[k].t)][std::size_t(edges[k].e)] = edges[k + 1].t;
      nb[std::size_t(edges[k + 1].t)][std::size_t(edges[k + 1].e)] = edges[k].t;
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

int cleanSurfaceRegions(const TriangleMesh& mesh, std::vector<int>& labels,
                        double minAreaFraction, int smoothingPasses) {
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
      for (int e = 0; e < 3; ++e) l[e] = n[std::size_t(e)] >= 0 ? labels[std::size_t(n[std::size_t(e)])] : -1;
      const int own = labels[std::size_t(t)];
      int take = own;
      if (l[0] >= 0 && l[0] != own && (l[0] == l[1] || l[0] == l[2])) take = l[0];
      else if (l[1] >= 0 && l[1] != own && l[1] == l[2]) take = l[1];
      next[std::size_t(t)] = take;
    }
    labels.swap(next);
  }
  int nextLabel = compact(labels);

  // 2. Connectivity and small-region clean-up.
  std::vector<int> piece(static_cast<std::size_t>(T));
  std::vector<int> stack;
  for (int iter = 0; iter < 10000; ++iter) {
    // Pieces = connected components of equal labels.
    std::fill(piece.begin(), piece.end(), -1);
    std::vector<double> pieceArea;
    std::vector<int> pieceLabel, pieceFirst;
    std::vector<int> order;  // triangles grouped by piece
    std::vector<int> pieceBegin;
    for (int t = 0; t < T; ++t) {
      if (piece[std::size_t(t)] >= 0) continue;
      const int id = int(pieceArea.size());
      pieceArea.push_back(0.0);
      pieceLabel.push_back(labels[std::size_t(t)]);
      pieceFirst.push_back(t);
      pieceBegin.push_back(int(order.size()));
      piece[std::size_t(t)] = id;
      stack.assign(1, t);
      while (!stack.empty()) {
        const int u = stack.back();
        stack.pop_back();
        pieceArea[std::size_t(id)] += area[std::size_t(u)];
        order.push_back(u);
        for (int v : nb[std::size_t(u)])
          if (v >= 0 && piece[std::size_t(v)] < 0 && labels[std::size_t(v)] == labels[std::size_t(u)]) {
            piece[std::size_t(v)] = id;
            stack.push_back(v);
          }
      }
    }
    const int P = int(pieceArea.size());
    pieceBegin.push_back(int(order.size()));
    std::vector<int> mainPiece(static_cast<std::size_t>(nextLabel), -1);
    std::vector<double> labelArea(static_cast<std::size_t>(nextLabel), 0.0);
    for (int q = 0; q < P; ++q) {
      const int l = pieceLabel[std::size_t(q)];
      labelArea[std::size_t(l)] += pieceArea[std::size_t(q)];
      if (mainPiece[std::size_t(l)] < 0 || pieceArea[std::size_t(q)] > pieceArea[std::size_t(mainPiece[std::size_t(l)])])
        mainPiece[std::size_t(l)] = q;
    }
    // Boundary lengths piece → neighbouring labels.
    // Per piece: (neighbouring label, shared boundary length), ascending by label; each length
    // summed over the boundary edges in (t, e) order.
    std::vector<int> borderBegin(static_cast<std::size_t>(P) + 1, 0);
    std::vector<std::pair<int, double>> border;
    {
      struct H {
        int piece, label;
        double len;
      };
      std::vector<H> hs;
      for (int t = 0; t < T; ++t)
        for (int e = 0; e < 3; ++e) {
          const int u = nb[std::size_t(t)][std::size_t(e)];
          if (u >= 0 && labels[std::size_t(u)] != labels[std::size_t(t)])
            hs.push_back({piece[std::size_t(t)], labels[std::size_t(u)], edgeLen[std::size_t(3 * t + e)]});
        }
      std::stable_sort(hs.begin(), hs.end(), [](const H& x, const H& y) {
        return x.piece < y.piece || (x.piece == y.piece && x.label < y.label);
      });
      for (std::size_t i = 0; i < hs.size();) {
        std::size_t j = i;
        double len = 0.0;
        for (; j < hs.size() && hs[j].piece == hs[i].piece && hs[j].label == hs[i].label; ++j)
          len += hs[j].len;
        border.emplace_back(hs[i].label, len);
        ++borderBegin[std::size_t(hs[i].piece) + 1];
        i = j;
      }
      for (int q = 0; q < P; ++q) borderBegin[std::size_t(q) + 1] += borderBegin[std::size_t(q)];
    }
    auto borderOf = [&](int q) {
      return std::span<const std::pair<int, double>>(
          border.data() + borderBegin[std::size_t(q)],
          std::size_t(borderBegin[std::size_t(q) + 1] - borderBegin[std::size_t(q)]));
    };
    auto bestNeighbor = [&](int q) {
      int best = -1;
      double bl = -1.0;
      for (const auto& [l, len] : borderOf(q))
        if (len > bl) {
          bl = len;
          best = l;
        }
      return best;
    };
    auto assignPiece = [&](int q, int l) {
      for (int i = pieceBegin[std::size_t(q)]; i < pieceBegin[std::size_t(q) + 1]; ++i)
        labels[std::size_t(order[std::size_t(i)])] = l;
    };
    // Islands (non-main pieces), smallest first.
    std::vector<int> islands;
    for (int q = 0; q < P; ++q)
      if (mainPiece[std::size_t(pieceLabel[std::size_t(q)])] != q) islands.push_back(q);
    if (!islands.empty()) {
      std::stable_sort(islands.begin(), islands.end(), [&](int a, int b) {
        return pieceArea[std::size_t(a)] < pieceArea[std::size_t(b)];
      });
      // Reassign only islands whose neighbourhood is not touched by an earlier move this round.
      std::vector<char> changed(static_cast<std::size_t>(nextLabel + P + 1), 0);
      bool moved = false;
      for (int q : islands) {
        const int l = bestNeighbor(q);
        if (l < 0) {
          assignPiece(q, nextLabel++);
          moved = true;
          continue;
        }
        bool stale = changed[std::size_t(pieceLabel[std::size_t(q)])] != 0;
        for (const auto& kv : borderOf(q)) stale = stale || changed[std::size_t(kv.first)];
        if (stale && moved) continue;
        assignPiece(q, l);
        changed[std::size_t(l)] = 1;
        changed[std::size_t(pieceLabel[std::size_t(q)])] = 1;
        moved = true;
      }
      continue;
    }
    // Labels below the area threshold that have a neighbour, smallest first; a label is moved
    // in this round only if neither it nor its neighbours changed yet in this round.
    std::vector<int> smalls;
    for (int l = 0; l < nextLabel; ++l) {
      const int q = mainPiece[std::size_t(l)];
      if (q < 0 || labelArea[std::size_t(l)] >= minAreaFraction * total) continue;
      if (bestNeighbor(q) < 0) continue;
      smalls.push_back(l);
    }
    if (smalls.empty()) break;
    std::stable_sort(smalls.begin(), smalls.end(), [&](int a, int b) {
      return labelArea[std::size_t(a)] < labelArea[std::size_t(b)];
    });
    std::vector<char> changed(static_cast<std::size_t>(nextLabel), 0);
    for (int l : smalls) {
      const int q = mainPiece[std::size_t(l)];
      bool stale = changed[std::size_t(l)] != 0;
      for (const auto& kv : borderOf(q)) stale = stale || changed[std::size_t(kv.first)];
      if (stale) continue;
      const int to = bestNeighbor(q);
      assignPiece(q, to);
      changed[std::size_t(l)] = 1;
      changed[std::size_t(to)] = 1;
    }
  }
  return compact(labels);
}

}  // namespace ssv::approx
