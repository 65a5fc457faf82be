// Region merging: of medial points after region growing (mergeRegions, Kim et al. §4.2), and
// of surface regions by the fits' error (reduceRegions). See region_growing.h and
// medial_segmentation.h.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <queue>
#include <set>
#include <tuple>

#include "region_adjacency.h"
#include "ssv/approx/approximate.h"
#include "ssv/approx/medial_segmentation.h"
#include "ssv/approx/parallel.h"
#include "ssv/approx/region_growing.h"
#include "ssv/geometry/assert.h"
#include "ssv/geometry/closest_point.h"

namespace ssv::approx {

int mergeRegions(const MedialAxis& ma, double diagonal, const RegionGrowingOptions& options,
                 std::vector<int>& region) {
  SSV_ASSERT(int(region.size()) == ma.size());
  int L = 0;
  for (int r : region) L = std::max(L, r + 1);
  std::vector<std::vector<int>> members(static_cast<std::size_t>(L));
  std::vector<RegionMoments> moments(static_cast<std::size_t>(L));
  for (int p = 0; p < ma.size(); ++p) {
    const int r = region[std::size_t(p)];
    SSV_ASSERT(r >= 0);
    members[std::size_t(r)].push_back(p);
    moments[std::size_t(r)].add(ma.points[std::size_t(p)], ma.radius[std::size_t(p)]);
  }
  std::vector<std::set<int>> adj(static_cast<std::size_t>(L));
  for (int p = 0; p < ma.size(); ++p)
    for (int q : ma.neighbors[std::size_t(p)]) {
      const int a = region[std::size_t(p)], b = region[std::size_t(q)];
      if (a != b) adj[std::size_t(a)].insert(b);
    }

  const double allowance = options.cellAllowance * ma.grid.cellSize;
  const double eps = options.epsilon * diagonal + allowance;
  const double bet = options.beta * diagonal + allowance;
  std::vector<int> version(static_cast<std::size_t>(L), 0);
  std::vector<bool> alive(static_cast<std::size_t>(L), true);
  using Entry = std::tuple<double, int, int, int, int>;  // cost, a, b, version a, version b
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  std::vector<int> unionPoints;
  auto evaluate = [&](int a, int b) {
    if (a > b) std::swap(a, b);
    RegionMoments m = moments[std::size_t(a)];
    m.add(moments[std::size_t(b)]);
    const double r1 = m.planeRms() / eps;
    const double r3 = m.ballError() / bet;
    if (r1 >= 1.0 || r3 >= 1.0) return;
    unionPoints = members[std::size_t(a)];
    unionPoints.insert(unionPoints.end(), members[std::size_t(b)].begin(),
                       members[std::size_t(b)].end());
    const double r2 = uncoveredFraction(ma, unionPoints, options.rasterCell) / options.alpha;
    if (r2 >= 1.0) return;
    heap.emplace(std::max({r1, r2, r3}), a, b, version[std::size_t(a)], version[std::size_t(b)]);
  };
  for (int a = 0; a < L; ++a)
    for (int b : adj[std::size_t(a)])
      if (a < b) evaluate(a, b);

  while (!heap.empty()) {
    const auto [cost, a, b, va, vb] = heap.top();
    heap.pop();
    (void)cost;
    if (!alive[std::size_t(a)] || !alive[std::size_t(b)] || version[std::size_t(a)] != va ||
        version[std::size_t(b)] != vb)
      continue;
    // Merge b into a (a < b).
    auto& ma_ = members[std::size_t(a)];
    ma_.insert(ma_.end(), members[std::size_t(b)].begin(), members[std::size_t(b)].end());
    members[std::size_t(b)].clear();
    moments[std::size_t(a)].add(moments[std::size_t(b)]);
    alive[std::size_t(b)] = false;
    ++version[std::size_t(a)];
    detail::mergeAdjacency(adj, a, b);
    for (int p : ma_) region[std::size_t(p)] = a;
    for (int c : adj[std::size_t(a)]) evaluate(a, c);
  }

  // Relabel in order of first medial point.
  std::vector<int> relabel(static_cast<std::size_t>(L), -1);
  int count = 0;
  for (int& r : region) {
    if (relabel[std::size_t(r)] < 0) relabel[std::size_t(r)] = count++;
    r = relabel[std::size_t(r)];
  }
  return count;
}

namespace {

// Distance from x to the SSV's core extended without end along its longest direction: the
// infinite line of an LSS, the strip of an RSS along its longer edge; a PSS's centre. Used by
// the balancing of reduceRegions: with the extension a region's distortion does not jump at
// the ends of its core, so a boundary moves to where the two neighbouring cores fit equally
// well instead of one ring of triangles per round.
double extendedCoreDistance(const SSV& s, const Vec3& x) {
  switch (kindOf(s)) {
    case SSVKind::kPoint:
      return (x - std::get<PointSSV>(s).center).norm();
    case SSVKind::kLine: {
      const auto& l = std::get<LineSSV>(s);
      const Vec3 d = l.b - l.a;
      const double n2 = d.squaredNorm();
      const Vec3 w = x - l.a;
      if (!(n2 > 0.0)) return w.norm();
      return (w - (w.dot(d) / n2) * d).norm();
    }
    case SSVKind::kRect: {
      const auto& q = std::get<RectSSV>(s);
      const bool firstLong = q.edge0.squaredNorm() >= q.edge1.squaredNorm();
      const Vec3 eL = firstLong ? q.edge0 : q.edge1;
      const Vec3 eS = firstLong ? q.edge1 : q.edge0;
      const Vec3 w = x - q.origin;
      const double l2 = eL.squaredNorm(), s2 = eS.squaredNorm();
      Vec3 c = Vec3::Zero();
      if (l2 > 0.0) c += (w.dot(eL) / l2) * eL;
      if (s2 > 0.0) c += std::clamp(w.dot(eS) / s2, 0.0, 1.0) * eS;
      return (w - c).norm();
    }
  }
  return 0.0;
}

// Whether `a`, `b` and the SSV fitted to their union are one capsule: all three LSS with
// axes within 10° of each other (a capsule split in two at a junction, §4.2 region
// merging; a bent tube such as two arcs of a torus fails on the angle).
bool oneCapsule(const SSV& a, const SSV& b, const SSV& u) {
  if (kindOf(a) != SSVKind::kLine || kindOf(b) != SSVKind::kLine || kindOf(u) != SSVKind::kLine)
    return false;
  const double cosMax = std::cos(10.0 * std::numbers::pi / 180.0);
  const Vec3 du = std::get<LineSSV>(u).direction();
  if (!(du.norm() > 0.0)) return false;
  for (const SSV* s : {&a, &b}) {
    const Vec3 d = std::get<LineSSV>(*s).direction();
    if (!(d.norm() > 0.0) || !(std::abs(d.normalized().dot(du.normalized())) >= cosMax))
      return false;
  }
  return true;
}

}  // namespace

int reduceRegions(const TriangleMesh& mesh, std::vector<int>& labels, int maxRegions,
                  const FitOptions& fit) {
  return reduceRegions(mesh, labels, maxRegions, -1.0, fit, MedialAxis{}, {});
}

int reduceRegions(const TriangleMesh& mesh, std::vector<int>& labels, int maxRegions,
                  const FitOptions& fit, const MedialAxis& ma,
                  const std::vector<int>& triangleMedial) {
  return reduceRegions(mesh, labels, maxRegions, -1.0, fit, ma, triangleMedial);
}

namespace {

/// reduceRegions' state: the labels being merged and balanced, the quick fits and their memo.
class RegionReducer {
 public:
  RegionReducer(const TriangleMesh& mesh, std::vector<int>& labels, int maxRegions,
                double maxMeanIncrease, const FitOptions& fit, const MedialAxis& ma,
                const std::vector<int>& triangleMedial, int threads, bool byError)
      : mesh_(mesh),
        labels_(labels),
        maxRegions_(maxRegions),
        maxMeanIncrease_(maxMeanIncrease),
        ma_(ma),
        triangleMedial_(triangleMedial),
        threads_(threads),
        byError_(byError),
        withMedial_(triangleMedial.size() == labels.size() && ma.size() > 0),
        nb_(triangleNeighbors(mesh)),
        quick_(quickFitOptions(fit)) {}

  /// One merge pass: pairs of surface-adjacent regions, the smallest increase Δ of Σ J·|O_j|
  /// first; a pair merges while more than maxRegions remain (maxRegions > 0), and after that
  /// while Δ ≤ 0, or Δ ≤ maxMeanIncrease · |O_a ∪ O_b| for two pieces of one capsule
  /// (oneCapsule: the two halves of a capsule split at a junction). Returns whether anything
  /// merged.
  bool mergePass();

  /// Balancing: merging alone keeps the growing's boundaries, so e.g. 10 arcs of a ring merge
  /// to 8 uneven ones. A few rounds of variational partitioning (Cohen-Steiner, Alliez &
  /// Desbrun 2004, "Variational Shape Approximation", with the regions' SSVs as proxies) move
  /// the boundaries (growFromSeeds). The count stays K and every region stays edge-connected.
  /// Of the start and the kBalanceRounds rounds, the labelling with the least Σ J·|O_j| is
  /// kept, so balancing never increases ε as measured by the (quick) fits; the rounds stop
  /// after kBalancePatience of them without a cheaper labelling. Returns whether the labelling
  /// changed.
  bool balance();

 private:
  /// Σ J·|O_j| of one region: its own error ½(ε₁+ε₂) (fitSSV's objective) weighted by its
  /// vertex count, and its SSV.
  struct QuickFit {
    double cost = 0.0;
    int vertices = 0;
    SSV ssv = PointSSV{};
  };
  /// The merge queue: Δ, a, b, va, vb, |O_a ∪ O_b|, whether a, b and their union are one capsule.
  using Entry = std::tuple<double, int, int, int, int, int, bool>;
  using Heap = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;
  /// A merge pass's regions: triangles, adjacency, own cost and SSV, version, alive.
  struct PassState {
    std::vector<std::vector<int>> tris;
    std::vector<std::set<int>> adj;
    std::vector<double> own;
    std::vector<SSV> ownSsv;
    std::vector<int> version;
    std::vector<bool> alive;
    Heap heap;
  };
  static constexpr int kMaxFitTriangles = 700;
  static constexpr int kBalanceRounds = 4;
  static constexpr int kBalancePatience = 1;

  /// Merge costs use a cheaper fit (a subset of the region's triangles, fewer vertices and
  /// evaluations, the medial prior only); the final SSVs are fitted again with the full options
  /// by the caller. The decisions compare fits of the same kind with each other, so they need
  /// no full-precision fits (docs/results.md, "Implementation measurements").
  static FitOptions quickFitOptions(const FitOptions& fit) {
    FitOptions quick = fit;
    quick.maxObjectiveVertices = std::min(quick.maxObjectiveVertices, 300);
    quick.maxTreeVertices = std::min(quick.maxTreeVertices, 600);
    quick.maxEvaluations = std::min(quick.maxEvaluations, 50);  // enough to rank merges
    quick.medialTolerance = std::numeric_limits<double>::infinity();
    return quick;
  }

  /// The region's own SSV (fitSSV with the medial prior of the medial points its triangles
  /// map to) and its vertex count.
  FitResult fitRegion(const std::vector<int>& region, int* vertexCount) const;
  /// Quick fits memoised by the region's content (its sorted triangle list; fitSSV is
  /// deterministic): the merge passes and the balancing meet the same regions again (a pair's
  /// union is the merged region, the balancing starts from the merged labelling, a later pass
  /// sees the pairs the balancing left alone). Lookups and insertions run on the calling
  /// thread, only the misses are fitted in parallel, so the result does not depend on the
  /// thread count.
  std::vector<QuickFit> fitMany(const std::vector<const std::vector<int>*>& regions);
  /// Queues the merge cost of each pair of regions.
  void pairCosts(PassState& st, const std::vector<std::pair<int, int>>& pairs);
  PassState startPass();
  /// Σ J·|O_j| of labelling `lab` with K regions, their SSVs into `ssvs`.
  double fitAll(const std::vector<int>& lab, int K, std::vector<SSV>* ssvs);
  /// A triangle's distortion w.r.t. an SSV: the mean |d(x, core) − r| over its vertices and
  /// centroid, the core extended along its longest direction (extendedCoreDistance).
  double distortion(const SSV& s, int t) const;
  /// One round: every region seeded at its triangle of least distortion, then all regions
  /// grown at once over the triangle adjacency, least distortion first.
  std::vector<int> growFromSeeds(const std::vector<SSV>& ssvs, int K) const;
  bool overCap(int count) const { return maxRegions_ > 0 && count > maxRegions_; }

  const TriangleMesh& mesh_;
  std::vector<int>& labels_;
  const int maxRegions_;
  const double maxMeanIncrease_;
  const MedialAxis& ma_;
  const std::vector<int>& triangleMedial_;
  const int threads_;
  const bool byError_;
  const bool withMedial_;
  const std::vector<std::array<int, 3>> nb_;
  const FitOptions quick_;
  std::map<std::vector<int>, QuickFit> memo_;
};

FitResult RegionReducer::fitRegion(const std::vector<int>& region, int* vertexCount) const {
  // The medial balls of all the region's triangles, in index order, and its vertex count
  // (marks instead of sorting: the region may hold most of the mesh).
  MedialBalls balls;
  if (withMedial_) {
    std::vector<char> seen(std::size_t(ma_.size()), 0);
    for (int t : region) {
      const int m = triangleMedial_[std::size_t(t)];
      if (m >= 0) seen[std::size_t(m)] = 1;
    }
    for (int m = 0; m < ma_.size(); ++m) {
      if (!seen[std::size_t(m)]) continue;
      balls.centers.push_back(ma_.points[std::size_t(m)]);
      balls.radii.push_back(ma_.radius[std::size_t(m)]);
    }
  }
  std::vector<char> seen(mesh_.vertices.size(), 0);
  int n = 0;
  for (int t : region)
    for (int v : mesh_.triangles[std::size_t(t)])
      if (!seen[std::size_t(v)]) {
        seen[std::size_t(v)] = 1;
        ++n;
      }
  *vertexCount = n;
  // The fit itself sees a fixed-stride subset of at most kMaxFitTriangles triangles (the
  // decisions compare errors; the final SSVs are fitted on the whole regions).
  if (int(region.size()) <= kMaxFitTriangles) return fitSSV(mesh_, region, balls, quick_);
  std::vector<int> sub(static_cast<std::size_t>(kMaxFitTriangles));
  const double stride = double(region.size()) / double(kMaxFitTriangles);
  for (int k = 0; k < kMaxFitTriangles; ++k)
    sub[std::size_t(k)] = region[std::size_t(std::floor(double(k) * stride))];
  return fitSSV(mesh_, sub, balls, quick_);
}

std::vector<RegionReducer::QuickFit> RegionReducer::fitMany(
    const std::vector<const std::vector<int>*>& regions) {
  std::vector<QuickFit> out(regions.size());
  std::vector<std::size_t> miss;
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const auto it = memo_.find(*regions[i]);
    if (it != memo_.end())
      out[i] = it->second;
    else
      miss.push_back(i);
  }
  parallelRows(int(miss.size()), threads_, [&](int k) {
    QuickFit& q = out[miss[std::size_t(k)]];
    const FitResult f = fitRegion(*regions[miss[std::size_t(k)]], &q.vertices);
    q.cost = f.objective * double(q.vertices);
    q.ssv = f.ssv;
  });
  for (std::size_t i : miss) memo_.emplace(*regions[i], out[i]);
  return out;
}

void RegionReducer::pairCosts(PassState& st, const std::vector<std::pair<int, int>>& pairs) {
  std::vector<std::vector<int>> unions(pairs.size());
  std::vector<const std::vector<int>*> rs(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto& ta = st.tris[std::size_t(pairs[i].first)];
    const auto& tb = st.tris[std::size_t(pairs[i].second)];
    unions[i].resize(ta.size() + tb.size());
    std::merge(ta.begin(), ta.end(), tb.begin(), tb.end(), unions[i].begin());
    rs[i] = &unions[i];
  }
  const std::vector<QuickFit> f = fitMany(rs);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const int x = std::min(pairs[i].first, pairs[i].second);
    const int y = std::max(pairs[i].first, pairs[i].second);
    const double c = f[i].cost - st.own[std::size_t(x)] - st.own[std::size_t(y)];
    st.heap.emplace(c, x, y, st.version[std::size_t(x)], st.version[std::size_t(y)], f[i].vertices,
                    oneCapsule(st.ownSsv[std::size_t(x)], st.ownSsv[std::size_t(y)], f[i].ssv));
  }
}

RegionReducer::PassState RegionReducer::startPass() {
  PassState st;
  int L = 0;
  for (int l : labels_) L = std::max(L, l + 1);
  st.tris.resize(static_cast<std::size_t>(L));
  for (std::size_t t = 0; t < labels_.size(); ++t)
    st.tris[std::size_t(labels_[t])].push_back(int(t));
  st.adj.resize(static_cast<std::size_t>(L));
  for (std::size_t t = 0; t < labels_.size(); ++t)
    for (int u : nb_[t])
      if (u >= 0 && labels_[std::size_t(u)] != labels_[t])
        st.adj[std::size_t(labels_[t])].insert(labels_[std::size_t(u)]);
  st.own.resize(static_cast<std::size_t>(L));
  st.ownSsv.assign(static_cast<std::size_t>(L), PointSSV{});
  std::vector<const std::vector<int>*> rs;
  for (const auto& r : st.tris) rs.push_back(&r);
  const std::vector<QuickFit> f = fitMany(rs);
  for (int l = 0; l < L; ++l) {
    st.own[std::size_t(l)] = f[std::size_t(l)].cost;
    st.ownSsv[std::size_t(l)] = f[std::size_t(l)].ssv;
  }
  st.version.assign(static_cast<std::size_t>(L), 0);
  st.alive.assign(static_cast<std::size_t>(L), true);
  std::vector<std::pair<int, int>> pairs;
  for (int a = 0; a < L; ++a)
    for (int b : st.adj[std::size_t(a)])
      if (b > a) pairs.emplace_back(a, b);
  pairCosts(st, pairs);
  return st;
}

bool RegionReducer::mergePass() {
  PassState st = startPass();
  int count = int(st.tris.size());
  bool merged = false;
  while ((overCap(count) || byError_) && !st.heap.empty()) {
    const auto [c, a, b, va, vb, nu, capsule] = st.heap.top();
    st.heap.pop();
    if (!st.alive[std::size_t(a)] || !st.alive[std::size_t(b)] ||
        st.version[std::size_t(a)] != va || st.version[std::size_t(b)] != vb)
      continue;
    if (!overCap(count) && !(c <= 0.0 || (capsule && c <= maxMeanIncrease_ * double(nu)))) continue;
    auto& ta = st.tris[std::size_t(a)];
    auto& tb = st.tris[std::size_t(b)];
    std::vector<int> u(ta.size() + tb.size());
    std::merge(ta.begin(), ta.end(), tb.begin(), tb.end(), u.begin());
    ta.swap(u);
    tb.clear();
    st.alive[std::size_t(b)] = false;
    ++st.version[std::size_t(a)];
    --count;
    merged = true;
    for (int t : ta) labels_[std::size_t(t)] = a;
    detail::mergeAdjacency(st.adj, a, b);
    const QuickFit q = fitMany({&ta})[0];  // the pair's union: memoised
    st.own[std::size_t(a)] = q.cost;
    st.ownSsv[std::size_t(a)] = q.ssv;
    if (overCap(count) || byError_) {
      std::vector<std::pair<int, int>> pairs;
      for (int x : st.adj[std::size_t(a)]) pairs.emplace_back(a, x);
      pairCosts(st, pairs);
    }
  }
  return merged;
}

double RegionReducer::fitAll(const std::vector<int>& lab, int K, std::vector<SSV>* ssvs) {
  std::vector<std::vector<int>> rt(static_cast<std::size_t>(K));
  for (std::size_t t = 0; t < lab.size(); ++t) rt[std::size_t(lab[t])].push_back(int(t));
  std::vector<const std::vector<int>*> rs;
  for (const auto& r : rt) rs.push_back(&r);
  const std::vector<QuickFit> f = fitMany(rs);
  ssvs->assign(std::size_t(K), PointSSV{});
  double sum = 0.0;
  for (int j = 0; j < K; ++j) {
    (*ssvs)[std::size_t(j)] = f[std::size_t(j)].ssv;
    sum += f[std::size_t(j)].cost;
  }
  return sum;
}

double RegionReducer::distortion(const SSV& s, int t) const {
  const double r = radiusOf(s);
  const auto& f = mesh_.triangles[std::size_t(t)];
  double e = std::abs(extendedCoreDistance(s, mesh_.triangleCentroid(t)) - r);
  for (int v : f) e += std::abs(extendedCoreDistance(s, mesh_.vertices[std::size_t(v)]) - r);
  return 0.25 * e;
}

std::vector<int> RegionReducer::growFromSeeds(const std::vector<SSV>& ssvs, int K) const {
  const int T = mesh_.numTriangles();
  std::vector<int> next(static_cast<std::size_t>(T), -1);
  using Grow = std::tuple<double, int, int>;  // distortion, triangle, region
  std::priority_queue<Grow, std::vector<Grow>, std::greater<Grow>> q;
  std::vector<int> seed(static_cast<std::size_t>(K), -1);
  std::vector<double> seedE(static_cast<std::size_t>(K), 0.0);
  for (int t = 0; t < T; ++t) {
    const int j = labels_[std::size_t(t)];
    const double e = distortion(ssvs[std::size_t(j)], t);
    if (seed[std::size_t(j)] < 0 || e < seedE[std::size_t(j)]) {
      seed[std::size_t(j)] = t;
      seedE[std::size_t(j)] = e;
    }
  }
  // A region that lost all its triangles in the previous round (its seed was claimed first
  // by a cheaper neighbour) has no seed and stays empty; compactLabels drops it.
  for (int j = 0; j < K; ++j)
    if (seed[std::size_t(j)] >= 0) q.emplace(seedE[std::size_t(j)], seed[std::size_t(j)], j);
  while (!q.empty()) {
    const auto [e, t, j] = q.top();
    q.pop();
    (void)e;
    if (next[std::size_t(t)] >= 0) continue;
    next[std::size_t(t)] = j;
    for (int u : nb_[std::size_t(t)])
      if (u >= 0 && next[std::size_t(u)] < 0) q.emplace(distortion(ssvs[std::size_t(j)], u), u, j);
  }
  // Triangles of a component no seed reached cannot exist (every component holds a
  // region), except through non-manifold edges that triangleNeighbors leaves unpaired:
  // keep them.
  for (int t = 0; t < T; ++t)
    if (next[std::size_t(t)] < 0) next[std::size_t(t)] = labels_[std::size_t(t)];
  return next;
}

bool RegionReducer::balance() {
  const int K = compactLabels(labels_);
  int sinceBest = 0;
  const std::vector<int> start = labels_;
  std::vector<SSV> ssvs;
  double bestCost = fitAll(labels_, K, &ssvs);
  std::vector<int> best = labels_;
  for (int round = 0; round < kBalanceRounds; ++round) {
    std::vector<int> next = growFromSeeds(ssvs, K);
    if (next == labels_) break;
    std::vector<SSV> nextSsvs;
    const double c = fitAll(next, K, &nextSsvs);
    // Σ J·|O_j| of the fits is noisy between rounds (ε₂ samples a discrete vertex set), so
    // the cheapest labelling seen, the start included, is kept; the rounds run on while each
    // is cheaper than all before it.
    if (c < bestCost) {
      bestCost = c;
      best = next;
      sinceBest = 0;
    } else if (++sinceBest >= kBalancePatience) {
      break;
    }
    labels_.swap(next);
    ssvs.swap(nextSsvs);
  }
  labels_.swap(best);
  return labels_ != start;
}

}  // namespace

int reduceRegions(const TriangleMesh& mesh, std::vector<int>& labels, int maxRegions,
                  double maxMeanIncrease, const FitOptions& fit, const MedialAxis& ma,
                  const std::vector<int>& triangleMedial, int threads) {
  int L0 = 0;
  for (int l : labels) L0 = std::max(L0, l + 1);
  const bool byCount = maxRegions > 0 && L0 > maxRegions;
  const bool byError = maxMeanIncrease >= 0.0 && L0 > 1;
  if (!byCount && !byError) return compactLabels(labels);
  RegionReducer reducer(mesh, labels, maxRegions, maxMeanIncrease, fit, ma, triangleMedial, threads,
                        byError);
  // Merge, balance; with the error bound, merge again after a balancing that moved the
  // boundaries (a junction piece absorbed by one arm is handed back to the others, which then
  // become adjacent), at most kPasses times.
  constexpr int kPasses = 4;
  for (int pass = 0; pass < kPasses; ++pass) {
    if (!reducer.mergePass()) break;
    if (!reducer.balance() || !byError) break;
  }
  return compactLabels(labels);
}

}  // namespace ssv::approx
