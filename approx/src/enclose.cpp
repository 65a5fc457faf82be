// Enclosing fits: radii grown until the union covers every mesh triangle. See enclose.h.
#include "ssv/approx/enclose.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "ssv/approx/fit.h"
#include "ssv/approx/voxelize.h"
#include "ssv/geometry/assert.h"
#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/mass_properties.h"
#include "union_find.h"

namespace ssv::approx {
namespace {

/// The radius SSV s needs to hold the points `pts` (their largest core distance).
double radiusToHold(const SSV& s, const Vec3* pts, int n) {
  double r = 0.0;
  for (int i = 0; i < n; ++i) r = std::max(r, distanceToCore(s, pts[i]));
  return r;
}

SSV withRadiusOf(SSV s, double r) {
  std::visit([&](auto& v) { v.radius = r; }, s);
  return s;
}

/// The pieces encloseTriangle settled (each held whole by at least one SSV) and the SSVs grown.
struct EnclosePieces {
  std::vector<std::array<Vec3, 3>> pieces;
  std::vector<char> grown;
};

/// Which SSVs hold which pieces: holds[i·m + j] when SSV j holds piece i whole, count[i] the
/// number of SSVs holding piece i, and the SSVs by volume, largest first (ties by index).
struct EnclosePieceHolders {
  std::vector<char> holds;
  std::vector<int> count;
  std::vector<std::size_t> order;
};

EnclosePieceHolders enclosePieceHolders(const EnclosePieces& work, const std::vector<SSV>& ssvs) {
  const std::size_t m = ssvs.size(), n = work.pieces.size();
  EnclosePieceHolders h{std::vector<char>(n * m, 0), std::vector<int>(n, 0), {}};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j)
      if (radiusToHold(ssvs[j], work.pieces[i].data(), 3) <= radiusOf(ssvs[j])) {
        h.holds[i * m + j] = 1;
        ++h.count[i];
      }
  h.order.resize(m);
  for (std::size_t j = 0; j < m; ++j) h.order[j] = j;
  std::stable_sort(h.order.begin(), h.order.end(), [&](std::size_t x, std::size_t y) {
    return ssvVolume(ssvs[x]) > ssvVolume(ssvs[y]);
  });
  return h;
}

/// Shrinks each SSV's radius, largest volume first, to the least that still holds every piece
/// no other SSV holds (at least min(its radius, floor)): coverage is kept exactly, and growth
/// made redundant by later growth is taken back.
void shrinkRadii(const EnclosePieces& work, double margin, double floor, std::vector<SSV>* ssvs) {
  const std::size_t m = ssvs->size(), n = work.pieces.size();
  EnclosePieceHolders holders = enclosePieceHolders(work, *ssvs);
  std::vector<char>& holds = holders.holds;
  std::vector<int>& count = holders.count;
  const std::vector<std::size_t>& order = holders.order;
  for (std::size_t j : order) {
    SSV& s = (*ssvs)[j];
    double need = std::min(radiusOf(s), floor);
    for (std::size_t i = 0; i < n; ++i)
      if (holds[i * m + j] && count[i] == 1)
        need = std::max(need, radiusToHold(s, work.pieces[i].data(), 3) + margin);
    if (need >= radiusOf(s)) continue;
    s = withRadiusOf(s, need);
    for (std::size_t i = 0; i < n; ++i)
      if (holds[i * m + j] && radiusToHold(s, work.pieces[i].data(), 3) > need) {
        holds[i * m + j] = 0;
        --count[i];
        SSV_ASSERT(count[i] >= 1);
      }
  }
}

/// Core parameters encloseNudged moves: a point's centre (3), a segment's ends (6), a
/// rectangle's origin (3), its two edge lengths (2, about its centre) and its turn about the
/// centre (3 axes; h / its half-diagonal radians, so that a corner moves by about h).
int encloseParamCount(const SSV& s) {
  return std::holds_alternative<PointSSV>(s) ? 3 : std::holds_alternative<LineSSV>(s) ? 6 : 8;
}

/// `s` with core parameter k moved by h (mesh units).
SSV encloseNudged(SSV s, int k, double h) {
  if (auto* p = std::get_if<PointSSV>(&s)) {
    p->center[k] += h;
  } else if (auto* l = std::get_if<LineSSV>(&s)) {
    (k < 3 ? l->a : l->b)[k % 3] += h;
  } else {
    RectSSV& r = std::get<RectSSV>(s);
    if (k < 3) {
      r.origin[k] += h;
    } else if (k < 5) {
      // An edge stays at least 1 % of the radius long (a shorter one would lose its direction
      // to rounding against the coordinates).
      Vec3& e = k == 3 ? r.edge0 : r.edge1;
      const double len = e.norm(), shortest = 0.01 * r.radius;
      const double grow = std::max(2.0 * h, shortest - len);
      if (!(len > 0.0) || (h < 0.0 && !(grow < 0.0))) return s;
      r.origin -= 0.5 * grow / len * e;
      e *= (len + grow) / len;
    } else {
      const double arm = 0.5 * (r.edge0 + r.edge1).norm();
      if (!(arm > 0.0)) return s;
      const Mat3 turn = Eigen::AngleAxisd(h / arm, Vec3::Unit(k - 5)).toRotationMatrix();
      const Vec3 centre = r.center();
      r.edge0 = turn * r.edge0;
      r.edge1 = turn * r.edge1;
      r.origin = centre - 0.5 * (r.edge0 + r.edge1);
    }
  }
  return s;
}

/// The volume of `core` with the least radius that holds `pts` (+ margin); that radius in *r.
double encloseHullVolume(const SSV& core, const std::vector<Vec3>& pts, double margin, double* r) {
  *r = radiusToHold(core, pts.data(), int(pts.size())) + margin;
  return ssvVolume(withRadiusOf(core, *r));
}

/// Pattern search over the core of `s` (encloseNudged steps from a quarter of its radius,
/// halved when no step helps, at most `maxEvals` volumes) for the smallest SSV holding `pts`.
SSV encloseSmallestHolding(const SSV& s, const std::vector<Vec3>& pts, double margin,
                           int maxEvals) {
  double r = 0.0;
  SSV best = s;
  double vol = encloseHullVolume(best, pts, margin, &r);
  best = withRadiusOf(best, r);
  const int n = encloseParamCount(s);
  double h = 0.25 * radiusOf(s);
  const double hMin = 1e-3 * radiusOf(s);
  for (int evals = 0; h > hMin && evals < maxEvals;) {
    bool moved = false;
    for (int k = 0; k < n && evals < maxEvals; ++k)
      for (double sign : {1.0, -1.0}) {
        const SSV trial = encloseNudged(best, k, sign * h);
        const double v = encloseHullVolume(trial, pts, margin, &r);
        ++evals;
        if (v < vol) {
          vol = v;
          best = withRadiusOf(trial, r);
          moved = true;
          break;
        }
      }
    if (!moved) h *= 0.5;
  }
  return best;
}

/// Moves each SSV's core, largest volume first, to where the least radius holding the pieces
/// no other SSV holds gives the smallest volume (encloseSmallestHolding); kept when smaller.
/// Every piece stays held: the moved SSV holds its own, the others are unchanged.
void repositionCores(const EnclosePieces& work, double margin, int maxEvals,
                     std::vector<SSV>* ssvs) {
  const std::size_t m = ssvs->size(), n = work.pieces.size();
  EnclosePieceHolders holders = enclosePieceHolders(work, *ssvs);
  std::vector<char>& holds = holders.holds;
  std::vector<int>& count = holders.count;
  const std::vector<std::size_t>& order = holders.order;
  for (std::size_t j : order) {
    std::vector<Vec3> pts;
    for (std::size_t i = 0; i < n; ++i)
      if (holds[i * m + j] && count[i] == 1)
        pts.insert(pts.end(), work.pieces[i].begin(), work.pieces[i].end());
    if (pts.empty()) continue;
    const SSV moved = encloseSmallestHolding((*ssvs)[j], pts, margin, maxEvals);
    if (!(ssvVolume(moved) < ssvVolume((*ssvs)[j]))) continue;
    (*ssvs)[j] = moved;
    for (std::size_t i = 0; i < n; ++i) {
      const char now = radiusToHold(moved, work.pieces[i].data(), 3) <= radiusOf(moved) ? 1 : 0;
      count[i] += now - holds[i * m + j];
      holds[i * m + j] = now;
      SSV_ASSERT(count[i] >= 1);
    }
  }
}

/// Covers the triangle (a, b, c): kept when one SSV holds its corners, split while larger
/// than splitEdge (and above maxDepth), else the SSV whose radius grows over it for the
/// smallest volume increase is grown.
void encloseTriangle(const Vec3& a, const Vec3& b, const Vec3& c, int depth, double splitEdge,
                     const EncloseOptions& o, double margin, EncloseResult* res,
                     EnclosePieces* work) {
  const Vec3 pts[3] = {a, b, c};
  std::vector<SSV>& s = res->ssvs;
  for (const SSV& v : s)
    if (radiusToHold(v, pts, 3) <= radiusOf(v)) {
      work->pieces.push_back({a, b, c});
      return;
    }
  const double edge = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  if (depth < o.maxDepth && edge > splitEdge) {
    const Vec3 ab = 0.5 * (a + b), bc = 0.5 * (b + c), ca = 0.5 * (c + a);
    encloseTriangle(a, ab, ca, depth + 1, splitEdge, o, margin, res, work);
    encloseTriangle(ab, b, bc, depth + 1, splitEdge, o, margin, res, work);
    encloseTriangle(ca, bc, c, depth + 1, splitEdge, o, margin, res, work);
    encloseTriangle(ab, bc, ca, depth + 1, splitEdge, o, margin, res, work);
    return;
  }
  std::size_t best = 0;
  double bestCost = std::numeric_limits<double>::infinity(), bestRadius = 0.0;
  for (std::size_t j = 0; j < s.size(); ++j) {
    const double r = radiusToHold(s[j], pts, 3) + margin;
    const double cost = ssvVolume(withRadiusOf(s[j], r)) - ssvVolume(s[j]);
    if (cost < bestCost) {
      bestCost = cost;
      best = j;
      bestRadius = r;
    }
  }
  res->volumeAdded += bestCost;
  s[best] = withRadiusOf(s[best], bestRadius);
  work->grown[best] = 1;
  work->pieces.push_back({a, b, c});
}

/// max(0, min_j sd_j(x)) over each triangle's corners, edge midpoints and centroid.
double worstUncoveredPoint(const TriangleMesh& mesh, const std::vector<SSV>& ssvs) {
  double worst = 0.0;
  for (const auto& tri : mesh.triangles) {
    const Vec3 &a = mesh.vertices[std::size_t(tri[0])], &b = mesh.vertices[std::size_t(tri[1])],
               &c = mesh.vertices[std::size_t(tri[2])];
    for (const Vec3& x : {a, b, c, Vec3(0.5 * (a + b)), Vec3(0.5 * (b + c)), Vec3(0.5 * (c + a)),
                          Vec3((a + b + c) / 3.0)}) {
      double best = std::numeric_limits<double>::infinity();
      for (const SSV& s : ssvs) best = std::min(best, signedDistance(s, x));
      worst = std::max(worst, best);
    }
  }
  return worst;
}

/// The radii-only enclosure of `ssvs` (encloseTriangle over every triangle, then shrinkRadii);
/// `grown` and `worstUncovered` are left to the caller.
EncloseResult growRadiiToEnclose(const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                                 const EncloseOptions& options, double diag) {
  EncloseResult res;
  res.ssvs = ssvs;
  EnclosePieces work;
  work.grown.assign(ssvs.size(), 0);
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const auto& tri = mesh.triangles[std::size_t(t)];
    encloseTriangle(mesh.vertices[std::size_t(tri[0])], mesh.vertices[std::size_t(tri[1])],
                    mesh.vertices[std::size_t(tri[2])], 0, options.splitEdge * diag, options,
                    options.margin * diag, &res, &work);
  }
  shrinkRadii(work, options.margin * diag, 1e-3 * diag, &res.ssvs);
  for (int pass = 0; pass < options.movePasses && options.moveEvaluations > 0; ++pass) {
    repositionCores(work, options.margin * diag, options.moveEvaluations, &res.ssvs);
    shrinkRadii(work, options.margin * diag, 1e-3 * diag, &res.ssvs);
  }
  return res;
}

/// Per triangle, how far it lies outside the union of `base` (max over its corners and
/// centroid of min_j sd_j, mesh units), when that exceeds both `tau` and `share` times the
/// growth the enclosure `grown` gave the SSV nearest there (the triangles that set the larger
/// radii); −∞ for the others.
std::vector<double> encloseForcingDepths(const TriangleMesh& mesh, const std::vector<SSV>& base,
                                         const std::vector<SSV>& grown, double tau, double share) {
  std::vector<double> depth(mesh.triangles.size(), -std::numeric_limits<double>::infinity());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 &a = mesh.vertices[std::size_t(tri[0])], &b = mesh.vertices[std::size_t(tri[1])],
               &c = mesh.vertices[std::size_t(tri[2])];
    double worst = -std::numeric_limits<double>::infinity();
    std::size_t nearest = 0;
    for (const Vec3& x : {a, b, c, Vec3((a + b + c) / 3.0)}) {
      double best = std::numeric_limits<double>::infinity();
      std::size_t k = 0;
      for (std::size_t j = 0; j < base.size(); ++j) {
        const double sd = signedDistance(base[j], x);
        if (sd < best) {
          best = sd;
          k = j;
        }
      }
      if (best > worst) {
        worst = best;
        nearest = k;
      }
    }
    const double growth = radiusOf(grown[nearest]) - radiusOf(base[nearest]);
    if (worst > tau && worst > share * growth) depth[t] = worst;
  }
  return depth;
}

/// A surface-connected set of far-outside triangles and its weight Σ area · depth.
struct EncloseCluster {
  std::vector<int> triangles;  ///< ascending
  double weight = 0.0;
};

/// The triangles deeper than `tau` outside, clustered by shared vertices, heaviest first (ties:
/// the cluster with the lower first triangle).
std::vector<EncloseCluster> encloseFarClusters(const TriangleMesh& mesh,
                                               const std::vector<double>& depth, double tau) {
  const std::size_t nt = mesh.triangles.size();
  std::vector<int> parent(nt);
  for (std::size_t t = 0; t < nt; ++t) parent[t] = int(t);
  std::vector<int> atVertex(mesh.vertices.size(), -1);  // a far triangle at the vertex
  for (std::size_t t = 0; t < nt; ++t) {
    if (!(depth[t] > tau)) continue;
    for (int v : mesh.triangles[t]) {
      int& other = atVertex[std::size_t(v)];
      if (other < 0) {
        other = int(t);
        continue;
      }
      const int r0 = findRoot(parent, other), r1 = findRoot(parent, int(t));
      if (r0 != r1) parent[std::size_t(std::max(r0, r1))] = std::min(r0, r1);
    }
  }
  std::vector<int> clusterOfRoot(nt, -1);
  std::vector<EncloseCluster> clusters;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!(depth[t] > tau)) continue;
    const auto& tri = mesh.triangles[t];
    int& k = clusterOfRoot[std::size_t(findRoot(parent, int(t)))];
    if (k < 0) {
      k = int(clusters.size());
      clusters.emplace_back();
    }
    const Vec3 &a = mesh.vertices[std::size_t(tri[0])], &b = mesh.vertices[std::size_t(tri[1])],
               &c = mesh.vertices[std::size_t(tri[2])];
    clusters[std::size_t(k)].triangles.push_back(int(t));
    clusters[std::size_t(k)].weight += 0.5 * (b - a).cross(c - a).norm() * depth[t];
  }
  std::stable_sort(
      clusters.begin(), clusters.end(),
      [](const EncloseCluster& x, const EncloseCluster& y) { return x.weight > y.weight; });
  return clusters;
}

/// The union of the bounds of `ssvs`.
Aabb encloseUnionBounds(const std::vector<SSV>& ssvs) {
  Aabb box = ssvBounds(ssvs.front());
  for (const SSV& s : ssvs) {
    const Aabb b = ssvBounds(s);
    box.min = box.min.cwiseMin(b.min);
    box.max = box.max.cwiseMax(b.max);
  }
  return box;
}

/// The state of the search for added SSVs: the input, the SSVs added so far (as fitted) and
/// the best enclosure with them, its union's cell count on `grid`.
struct EncloseSearch {
  const TriangleMesh& mesh;
  const std::vector<SSV>& input;
  const EncloseOptions& options;
  double diag = 0.0;
  GridSpec grid;
  std::vector<SSV> added;
  EncloseResult best;
  std::int64_t bestCells = 0;
};

/// The radii-only enclosure of the input followed by `added`, and its union's cell count.
EncloseResult encloseWithAdded(const EncloseSearch& s, const std::vector<SSV>& added,
                               std::int64_t* cells) {
  std::vector<SSV> all = s.input;
  all.insert(all.end(), added.begin(), added.end());
  EncloseResult r = growRadiiToEnclose(s.mesh, all, s.options, s.diag);
  *cells = voxelizeSSVs(r.ssvs, s.grid).insideCount;
  return r;
}

/// One round: fits SSVs to the heaviest far clusters left (the input at its radii, the added
/// SSVs as enclosed), keeps them when the union shrinks, then drops each new one whose removal
/// does not grow the union. Returns whether SSVs were added.
bool encloseAddRound(int cap, EncloseSearch* s) {
  std::vector<SSV> base = s->input;
  base.insert(base.end(), s->best.ssvs.begin() + std::ptrdiff_t(s->input.size()),
              s->best.ssvs.end());
  const double tau = s->options.farOutside * s->diag;
  const std::vector<EncloseCluster> clusters = encloseFarClusters(
      s->mesh, encloseForcingDepths(s->mesh, base, s->best.ssvs, tau, s->options.forcingShare),
      tau);
  const int room =
      std::min({cap - int(s->added.size()), s->options.addPerRound, int(clusters.size())});
  if (room <= 0) return false;
  std::vector<SSV> fitted;
  for (int k = 0; k < room; ++k)
    fitted.push_back(fitSSV(s->mesh, clusters[std::size_t(k)].triangles).ssv);
  // The whole batch (then each new SSV dropped again when the union is no larger without it),
  // else each cluster's SSV alone, heaviest first.
  std::int64_t cells = 0;
  std::vector<SSV> trial = s->added;
  trial.insert(trial.end(), fitted.begin(), fitted.end());
  EncloseResult r = encloseWithAdded(*s, trial, &cells);
  if (cells < s->bestCells) {
    s->added = std::move(trial);
    s->best = std::move(r);
    s->bestCells = cells;
    const std::size_t first = s->added.size() - fitted.size();
    for (std::size_t j = s->added.size(); j-- > first;) {
      std::vector<SSV> fewer = s->added;
      fewer.erase(fewer.begin() + std::ptrdiff_t(j));
      EncloseResult q = encloseWithAdded(*s, fewer, &cells);
      if (cells > s->bestCells) continue;
      s->added = std::move(fewer);
      s->best = std::move(q);
      s->bestCells = cells;
    }
    return true;
  }
  bool any = false;
  for (const SSV& f : fitted) {
    std::vector<SSV> one = s->added;
    one.push_back(f);
    EncloseResult q = encloseWithAdded(*s, one, &cells);
    if (cells >= s->bestCells) continue;
    s->added = std::move(one);
    s->best = std::move(q);
    s->bestCells = cells;
    any = true;
  }
  return any;
}

}  // namespace

EncloseResult encloseMesh(const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                          const EncloseOptions& options) {
  SSV_ASSERT(!ssvs.empty());
  const double diag = mesh.bounds().diagonal();
  EncloseSearch search{
      mesh, ssvs, options, diag, {}, {}, growRadiiToEnclose(mesh, ssvs, options, diag), 0};
  const int cap = options.maxAdded < 0 ? int(ssvs.size()) : options.maxAdded;
  if (cap > 0 && mesh.numTriangles() > 0) {
    search.grid =
        makeGridSpec(encloseUnionBounds(search.best.ssvs), std::max(4, options.volumeGrid), 1);
    search.bestCells = voxelizeSSVs(search.best.ssvs, search.grid).insideCount;
    for (int round = 0; round < options.rounds; ++round)
      if (!encloseAddRound(cap, &search)) break;
  }
  EncloseResult res = std::move(search.best);
  res.added = int(res.ssvs.size() - ssvs.size());
  res.grown = 0;
  for (std::size_t j = 0; j < ssvs.size(); ++j)
    res.grown += radiusOf(res.ssvs[j]) > radiusOf(ssvs[j]) ? 1 : 0;
  res.worstUncovered = worstUncoveredPoint(mesh, res.ssvs);
  return res;
}

}  // namespace ssv::approx
