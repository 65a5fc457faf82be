// Medial-axis segmentation pipeline (Kim et al. §4). See medial_segmentation.h.
#include "ssv/approx/medial_segmentation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <ctime>
#include <limits>
#include <map>
#include <numbers>
#include <queue>
#include <set>
#include <tuple>

#include "region_adjacency.h"
#include "ssv/approx/approximate.h"
#include "ssv/approx/parallel.h"
#include "ssv/approx/sketch.h"
#include "ssv/geometry/assert.h"
#include "ssv/geometry/closest_point.h"

namespace ssv::approx {

const char* segmentationLevelName(SegmentationLevel level) {
  switch (level) {
    case SegmentationLevel::kTight: return "tight";
    case SegmentationLevel::kBalanced: return "balanced";
    case SegmentationLevel::kCoarse: return "coarse";
  }
  return "?";
}

bool parseSegmentationLevel(const std::string& text, SegmentationLevel* level) {
  if (text == "tight") *level = SegmentationLevel::kTight;
  else if (text == "balanced") *level = SegmentationLevel::kBalanced;
  else if (text == "coarse") *level = SegmentationLevel::kCoarse;
  else return false;
  return true;
}

MedialSegmentationOptions medialPreset(SegmentationLevel level) {
  MedialSegmentationOptions o;
  RegionGrowingOptions& g = o.growing;
  switch (level) {
    case SegmentationLevel::kTight:
      g.epsilon = 0.008;
      g.gamma = 0.016;
      g.alpha = 0.35;
      g.beta = 0.012;
      o.minRegionArea = 0.01;
      break;
    case SegmentationLevel::kBalanced:
      g.epsilon = 0.012;
      g.gamma = 0.025;
      g.alpha = 0.45;
      g.beta = 0.020;
      // Fine surface regions; the merging by error then joins those one SSV fits as well, and
      // at most 20 remain.
      o.minRegionArea = 0.005;
      o.levelMaxSSVs = 20;
      break;
    case SegmentationLevel::kCoarse:
      g.epsilon = 0.020;
      g.gamma = 0.040;
      g.alpha = 0.55;
      g.beta = 0.035;
      o.minRegionArea = 0.05;
      break;
  }
  // Region merging by the fits (merges that do not increase ε, and pieces of one capsule whose
  // union's mean error rises by at most 0.2 % of the diagonal), then balancing.
  o.mergeByError = true;
  o.mergeIncrease = 0.002;
  return o;
}

namespace {

// The options' progress callback: false when it cancels the call.
bool keepGoing(const MedialSegmentationOptions& options, const char* stage, double fraction) {
  return !options.onProgress || options.onProgress(stage, fraction);
}

// Progress on stderr only (with elapsed wall time; never written to any output file).
void say(bool on, const char* fmt, ...) {
  if (!on) return;
  static const auto start = std::chrono::steady_clock::now();
  static const std::clock_t cpuStart = std::clock();
  std::va_list ap;
  va_start(ap, fmt);
  // Wall time and process CPU time (all threads) since the first message.
  std::fprintf(stderr, "[medial %6.2fs wall %6.2fs cpu] ",
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
               double(std::clock() - cpuStart) / CLOCKS_PER_SEC);
  std::vfprintf(stderr, fmt, ap);
  std::fprintf(stderr, "\n");
  va_end(ap);
}

// Distance from x to the SSV's core extended without end along its longest direction: the
// infinite line of an LSS, the strip of an RSS along its longer edge; a PSS's centre. Used by
// the balancing of reduceRegions: with the extension a region's distortion does not jump at
// the ends of its core, so a boundary moves to where the two neighbouring cores fit equally
// well instead of one ring of triangles per round.
double extendedCoreDistance(const SSV& s, const Vec3& x) {
  switch (kindOf(s)) {
    case SSVKind::kPoint: return (x - std::get<PointSSV>(s).center).norm();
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

int reduceRegions(const TriangleMesh& mesh, std::vector<int>& labels, int maxRegions,
                  double maxMeanIncrease, const FitOptions& fit, const MedialAxis& ma,
                  const std::vector<int>& triangleMedial, int threads) {
  int L0 = 0;
  for (int l : labels) L0 = std::max(L0, l + 1);
  const bool byCount = maxRegions > 0 && L0 > maxRegions;
  const bool byError = maxMeanIncrease >= 0.0 && L0 > 1;
  if (!byCount && !byError) return compactLabels(labels);
  const bool withMedial = triangleMedial.size() == labels.size() && ma.size() > 0;
  const auto nb = triangleNeighbors(mesh);

  // Merge costs use a cheaper fit (a subset of the region's triangles, fewer vertices and
  // evaluations, the medial prior only); the final SSVs are fitted again with the full options
  // by the caller. The decisions compare fits of the same kind with each other, so they need
  // no full-precision fits (this keeps the merging and balancing at a few seconds on 75k
  // triangles, several times faster than with the full-region fits).
  FitOptions quick = fit;
  quick.maxObjectiveVertices = std::min(quick.maxObjectiveVertices, 300);
  quick.maxTreeVertices = std::min(quick.maxTreeVertices, 600);
  // 50 evaluations (80 up to approximation version 8): the merges come out the same on bunny00
  // and within noise elsewhere (43 CGAL meshes: the same median ε/diag, mean 1.97 → 1.94 %),
  // for 0.1 s of bunny00's 1.36 s.
  quick.maxEvaluations = std::min(quick.maxEvaluations, 50);
  quick.medialTolerance = std::numeric_limits<double>::infinity();
  constexpr int kMaxFitTriangles = 700;
  const int V = int(mesh.vertices.size());
  // The region's own SSV (fitSSV with the medial prior of the medial points its triangles map
  // to) and its vertex count.
  auto fitRegion = [&](const std::vector<int>& region, int* vertexCount) {
    // The medial balls of all the region's triangles, in index order, and its vertex count
    // (marks instead of sorting: the region may hold most of the mesh).
    MedialBalls balls;
    if (withMedial) {
      std::vector<char> seen(std::size_t(ma.size()), 0);
      for (int t : region) {
        const int m = triangleMedial[std::size_t(t)];
        if (m >= 0) seen[std::size_t(m)] = 1;
      }
      for (int m = 0; m < ma.size(); ++m) {
        if (!seen[std::size_t(m)]) continue;
        balls.centers.push_back(ma.points[std::size_t(m)]);
        balls.radii.push_back(ma.radius[std::size_t(m)]);
      }
    }
    {
      std::vector<char> seen(std::size_t(V), 0);
      int n = 0;
      for (int t : region)
        for (int v : mesh.triangles[std::size_t(t)])
          if (!seen[std::size_t(v)]) {
            seen[std::size_t(v)] = 1;
            ++n;
          }
      *vertexCount = n;
    }
    // The fit itself sees a fixed-stride subset of at most kMaxFitTriangles triangles (the
    // decisions compare errors; the final SSVs are fitted on the whole regions).
    if (int(region.size()) <= kMaxFitTriangles)
      return fitSSV(mesh, region, balls, quick);
    std::vector<int> sub(static_cast<std::size_t>(kMaxFitTriangles));
    const double stride = double(region.size()) / double(kMaxFitTriangles);
    for (int k = 0; k < kMaxFitTriangles; ++k)
      sub[std::size_t(k)] = region[std::size_t(std::floor(double(k) * stride))];
    return fitSSV(mesh, sub, balls, quick);
  };
  // Σ J·|O_j| of one region: its own error ½(ε₁+ε₂) (fitSSV's objective) weighted by its
  // vertex count, and its SSV. Memoised by the region's content (its sorted triangle list;
  // fitSSV is deterministic): the merge passes and the balancing meet the same regions again
  // (a pair's union is the merged region, the balancing starts from the merged labelling, a
  // later pass sees the pairs the balancing left alone). Lookups and insertions run on the
  // calling thread, only the misses are fitted in parallel, so the result does not depend on
  // the thread count.
  struct QuickFit {
    double cost = 0.0;
    int vertices = 0;
    SSV ssv = PointSSV{};
  };
  std::map<std::vector<int>, QuickFit> memo;
  auto fitMany = [&](const std::vector<const std::vector<int>*>& regions) {
    std::vector<QuickFit> out(regions.size());
    std::vector<std::size_t> miss;
    for (std::size_t i = 0; i < regions.size(); ++i) {
      const auto it = memo.find(*regions[i]);
      if (it != memo.end()) out[i] = it->second;
      else miss.push_back(i);
    }
    parallelRows(int(miss.size()), threads, [&](int k) {
      QuickFit& q = out[miss[std::size_t(k)]];
      const FitResult f = fitRegion(*regions[miss[std::size_t(k)]], &q.vertices);
      q.cost = f.objective * double(q.vertices);
      q.ssv = f.ssv;
    });
    for (std::size_t i : miss) memo.emplace(*regions[i], out[i]);
    return out;
  };

  // One merge pass: pairs of surface-adjacent regions, the smallest increase Δ of Σ J·|O_j|
  // first; a pair merges while more than maxRegions remain (maxRegions > 0), and after that
  // while Δ ≤ 0, or Δ ≤ maxMeanIncrease · |O_a ∪ O_b| for two pieces of one capsule
  // (oneCapsule: the two halves of a capsule split at a junction). Returns whether anything
  // merged.
  auto mergePass = [&]() {
    int L = 0;
    for (int l : labels) L = std::max(L, l + 1);
    std::vector<std::vector<int>> tris(static_cast<std::size_t>(L));
    for (std::size_t t = 0; t < labels.size(); ++t) tris[std::size_t(labels[t])].push_back(int(t));
    std::vector<std::set<int>> adj(static_cast<std::size_t>(L));
    for (std::size_t t = 0; t < labels.size(); ++t)
      for (int u : nb[t])
        if (u >= 0 && labels[std::size_t(u)] != labels[t])
          adj[std::size_t(labels[t])].insert(labels[std::size_t(u)]);
    std::vector<double> own(static_cast<std::size_t>(L));
    std::vector<SSV> ownSsv(static_cast<std::size_t>(L), PointSSV{});
    {
      std::vector<const std::vector<int>*> rs;
      for (const auto& r : tris) rs.push_back(&r);
      const std::vector<QuickFit> f = fitMany(rs);
      for (int l = 0; l < L; ++l) {
        own[std::size_t(l)] = f[std::size_t(l)].cost;
        ownSsv[std::size_t(l)] = f[std::size_t(l)].ssv;
      }
    }
    std::vector<int> version(static_cast<std::size_t>(L), 0);
    std::vector<bool> alive(static_cast<std::size_t>(L), true);
    // Δ, a, b, va, vb, |O_a ∪ O_b|, whether a, b and their union are one capsule
    using Entry = std::tuple<double, int, int, int, int, int, bool>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
    auto pairCosts = [&](const std::vector<std::pair<int, int>>& pairs) {
      std::vector<std::vector<int>> unions(pairs.size());
      std::vector<const std::vector<int>*> rs(pairs.size());
      for (std::size_t i = 0; i < pairs.size(); ++i) {
        const auto& ta = tris[std::size_t(pairs[i].first)];
        const auto& tb = tris[std::size_t(pairs[i].second)];
        unions[i].resize(ta.size() + tb.size());
        std::merge(ta.begin(), ta.end(), tb.begin(), tb.end(), unions[i].begin());
        rs[i] = &unions[i];
      }
      const std::vector<QuickFit> f = fitMany(rs);
      for (std::size_t i = 0; i < pairs.size(); ++i) {
        const int x = std::min(pairs[i].first, pairs[i].second);
        const int y = std::max(pairs[i].first, pairs[i].second);
        const double c = f[i].cost - own[std::size_t(x)] - own[std::size_t(y)];
        heap.emplace(c, x, y, version[std::size_t(x)], version[std::size_t(y)], f[i].vertices,
                     oneCapsule(ownSsv[std::size_t(x)], ownSsv[std::size_t(y)], f[i].ssv));
      }
    };
    {
      std::vector<std::pair<int, int>> pairs;
      for (int a = 0; a < L; ++a)
        for (int b : adj[std::size_t(a)])
          if (b > a) pairs.emplace_back(a, b);
      pairCosts(pairs);
    }
    int count = L;
    bool merged = false;
    auto overCap = [&] { return maxRegions > 0 && count > maxRegions; };
    while ((overCap() || byError) && !heap.empty()) {
      const auto [c, a, b, va, vb, nu, capsule] = heap.top();
      heap.pop();
      if (!alive[std::size_t(a)] || !alive[std::size_t(b)] || version[std::size_t(a)] != va ||
          version[std::size_t(b)] != vb)
        continue;
      if (!overCap() && !(c <= 0.0 || (capsule && c <= maxMeanIncrease * double(nu)))) continue;
      auto& ta = tris[std::size_t(a)];
      {
        std::vector<int> u(ta.size() + tris[std::size_t(b)].size());
        std::merge(ta.begin(), ta.end(), tris[std::size_t(b)].begin(), tris[std::size_t(b)].end(),
                   u.begin());
        ta.swap(u);
      }
      tris[std::size_t(b)].clear();
      alive[std::size_t(b)] = false;
      ++version[std::size_t(a)];
      --count;
      merged = true;
      for (int t : ta) labels[std::size_t(t)] = a;
      detail::mergeAdjacency(adj, a, b);
      {
        const QuickFit q = fitMany({&ta})[0];  // the pair's union: memoised
        own[std::size_t(a)] = q.cost;
        ownSsv[std::size_t(a)] = q.ssv;
      }
      if (overCap() || byError) {
        std::vector<std::pair<int, int>> pairs;
        for (int x : adj[std::size_t(a)]) pairs.emplace_back(a, x);
        pairCosts(pairs);
      }
    }
    return merged;
  };

  // Balancing: merging alone keeps the growing's boundaries, so e.g. 10 arcs of a ring merge
  // to 8 uneven ones. A few rounds of variational partitioning (Cohen-Steiner, Alliez &
  // Desbrun 2004, "Variational Shape Approximation", with the regions' SSVs as proxies) move
  // the boundaries: fit every region's SSV, seed each region at its triangle of least
  // distortion, then grow all regions at once over the triangle adjacency, least distortion
  // first, where a triangle's distortion w.r.t. an SSV is the mean |d(x, core) − r| over its
  // vertices and centroid, the core extended along its longest direction
  // (extendedCoreDistance). The count stays K and every region stays edge-connected. Of the
  // start and the kBalanceRounds rounds, the labelling with the least Σ J·|O_j| is returned,
  // so balancing never increases ε as measured by the (quick) fits. Returns whether the
  // labelling changed.
  constexpr int kBalanceRounds = 4;
  constexpr int kBalancePatience = 2;  // rounds without a cheaper labelling before stopping
  auto balance = [&]() {
    const int K = compactLabels(labels);
    int sinceBest = 0;
    auto fitAll = [&](const std::vector<int>& lab, std::vector<SSV>* ssvs) {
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
    };
    const int T = mesh.numTriangles();
    auto distortion = [&](const SSV& s, int t) {
      const double r = radiusOf(s);
      const auto& f = mesh.triangles[std::size_t(t)];
      double e = std::abs(extendedCoreDistance(s, mesh.triangleCentroid(t)) - r);
      for (int v : f) e += std::abs(extendedCoreDistance(s, mesh.vertices[std::size_t(v)]) - r);
      return 0.25 * e;
    };
    const std::vector<int> start = labels;
    std::vector<SSV> ssvs;
    double bestCost = fitAll(labels, &ssvs);
    std::vector<int> best = labels;
    for (int round = 0; round < kBalanceRounds; ++round) {
      std::vector<int> next(static_cast<std::size_t>(T), -1);
      using Grow = std::tuple<double, int, int>;  // distortion, triangle, region
      std::priority_queue<Grow, std::vector<Grow>, std::greater<Grow>> q;
      std::vector<int> seed(static_cast<std::size_t>(K), -1);
      std::vector<double> seedE(static_cast<std::size_t>(K), 0.0);
      for (int t = 0; t < T; ++t) {
        const int j = labels[std::size_t(t)];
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
        for (int u : nb[std::size_t(t)])
          if (u >= 0 && next[std::size_t(u)] < 0) q.emplace(distortion(ssvs[std::size_t(j)], u), u, j);
      }
      // Triangles of a component no seed reached cannot exist (every component holds a
      // region), except through non-manifold edges that triangleNeighbors leaves unpaired:
      // keep them.
      for (int t = 0; t < T; ++t)
        if (next[std::size_t(t)] < 0) next[std::size_t(t)] = labels[std::size_t(t)];
      if (next == labels) break;
      std::vector<SSV> nextSsvs;
      const double c = fitAll(next, &nextSsvs);
      // Σ J·|O_j| of the fits is noisy between rounds (ε₂ samples a discrete vertex set), so
      // the rounds run on and the cheapest labelling seen, the start included, is kept.
      if (c < bestCost) {
        bestCost = c;
        best = next;
        sinceBest = 0;
      } else if (++sinceBest >= kBalancePatience) {
        break;
      }
      labels.swap(next);
      ssvs.swap(nextSsvs);
    }
    labels.swap(best);
    return labels != start;
  };

  // Merge, balance; with the error bound, merge again after a balancing that moved the
  // boundaries (a junction piece absorbed by one arm is handed back to the others, which then
  // become adjacent), at most kPasses times.
  constexpr int kPasses = 4;
  for (int pass = 0; pass < kPasses; ++pass) {
    if (!mergePass()) break;
    // Every balancing stops after kBalancePatience rounds without a cheaper labelling (on the
    // large organic meshes no round beats the merged start, so later rounds only cost fits:
    // −0.2 s of bunny00's 1.8 s; of the 43 CGAL meshes only anchor_dense and pinion change).
    if (!balance() || !byError) break;
  }
  return compactLabels(labels);
}

Result<MedialSegmentationResult> segmentMedial(const TriangleMesh& mesh,
                                               const MedialSegmentationOptions& options) {
  using R = Result<MedialSegmentationResult>;
  if (mesh.triangles.empty()) return R::failure("medial segmentation: mesh has no triangles");
  if (!options.preGrowthCuts.empty() && options.preGrowthCuts.size() != mesh.triangles.size())
    return R::failure("medial segmentation: preGrowthCuts needs one label per triangle");
  if (options.grid < 8) {
    return R::failure("medial segmentation: grid must be at least 8, got " +
                      std::to_string(options.grid));
  }
  const bool talk = options.progress;
  const double diag = mesh.bounds().diagonal();
  MedialSegmentationResult res;

  DistanceFieldOptions fo;
  fo.grid = options.grid;
  fo.threads = options.threads;
  if (!keepGoing(options, "distance field", 0.0)) return R::failure(kCancelled);
  say(talk, "distance field: grid %d", options.grid);
  const DistanceField field = computeDistanceField(mesh, fo);
  res.interiorCells = field.interiorCount();
  say(talk, "distance field: %dx%dx%d cells, %d interior", field.grid.nx, field.grid.ny,
      field.grid.nz, res.interiorCells);

  if (!keepGoing(options, "medial axis", 0.4)) return R::failure(kCancelled);
  MedialAxisOptions mo;
  mo.separationAngleDeg = options.separationAngleDeg;
  mo.threads = options.threads;
  res.medialAxis = computeMedialAxis(field, mo);
  std::vector<int> cutClass;  // §5.3 cuts before growing (sketch_cut.cpp)
  if (!options.preGrowthCuts.empty()) cutClass = separateMedialByCuts(options.preGrowthCuts, &res.medialAxis);
  const MedialAxis& ma = res.medialAxis;
  say(talk, "medial axis: %d points (separation angle >= %g deg)", ma.size(),
      options.separationAngleDeg);
  const int M = ma.size();
  res.medialRegion.assign(std::size_t(M), -1);

  Segmentation& seg = res.segmentation;
  if (options.stage == MedialStage::kMedialAxis) {
    for (int m = 0; m < M; ++m) seg.medial.push_back({ma.points[std::size_t(m)], ma.radius[std::size_t(m)], -1});
    seg.medialNeighbors = ma.neighbors;
    return res;
  }

  if (!keepGoing(options, "region growing", 0.6)) return R::failure(kCancelled);
  std::vector<int> labels;
  if (M == 0) {
    say(talk, "no medial points (mesh too thin for the grid): one region per component");
    int n = 0;
    labels = connectedComponents(mesh, &n);
    res.triangleMedial.assign(mesh.triangles.size(), -1);
  } else {
    const RegionGrowingResult grown = growRegions(ma, diag, options.growing);
    res.grownRegions = grown.grownCount;
    res.mergedRegions = grown.regionCount;
    say(talk, "region growing: %d regions, %d after merging", grown.grownCount, grown.regionCount);
    if (!keepGoing(options, "triangle mapping", 0.7)) return R::failure(kCancelled);
    res.triangleMedial = mapTrianglesToMedial(mesh, field, ma);
    if (!cutClass.empty()) remapTrianglesByCuts(options.preGrowthCuts, ma, cutClass, &res.triangleMedial);
    say(talk, "mapped %d triangles to medial points", mesh.numTriangles());
    labels.resize(mesh.triangles.size());
    for (std::size_t t = 0; t < labels.size(); ++t)
      labels[t] = grown.region[std::size_t(res.triangleMedial[t])];
    // Keep the growing labels around to label medial points that own no triangle.
    const std::vector<int> medialGrown = grown.region;
    res.mappedRegions =
        cleanSurfaceRegions(mesh, labels, options.minRegionArea, options.smoothingPasses);
    say(talk, "mapping: %d surface regions", res.mappedRegions);
    if (!keepGoing(options, "merging", 0.8)) return R::failure(kCancelled);
    const int cap = options.maxSSVs > 0 ? options.maxSSVs : options.levelMaxSSVs;
    if ((cap > 0 && res.mappedRegions > cap) || options.mergeByError) {
      const double increase =
          options.mergeByError ? std::max(0.0, options.mergeIncrease) * diag : -1.0;
      const int n = reduceRegions(mesh, labels, cap, increase, options.fit, ma,
                                  res.triangleMedial, options.threads);
      say(talk, "merging (at most %d, by error %s): %d -> %d regions", cap,
          options.mergeByError ? "on" : "off", res.mappedRegions, n);
    }
    compactLabels(labels);

    // Medial labels: majority over owned triangles; else majority of the grown region's
    // triangles; else propagated from labelled neighbours.
    std::vector<std::map<int, int>> owned(static_cast<std::size_t>(M));
    int G = 0;
    for (int g : medialGrown) G = std::max(G, g + 1);
    std::vector<std::map<int, int>> byGrown(static_cast<std::size_t>(G));
    for (std::size_t t = 0; t < labels.size(); ++t) {
      const int m = res.triangleMedial[t];
      ++owned[std::size_t(m)][labels[t]];
      ++byGrown[std::size_t(medialGrown[std::size_t(m)])][labels[t]];
    }
    auto argmax = [](const std::map<int, int>& h) {
      int best = -1, bc = 0;
      for (const auto& [l, c] : h)
        if (c > bc) {
          bc = c;
          best = l;
        }
      return best;
    };
    std::vector<int> frontier;
    for (int m = 0; m < M; ++m) {
      int l = argmax(owned[std::size_t(m)]);
      if (l < 0) l = argmax(byGrown[std::size_t(medialGrown[std::size_t(m)])]);
      res.medialRegion[std::size_t(m)] = l;
      if (l >= 0) frontier.push_back(m);
    }
    for (std::size_t f = 0; f < frontier.size(); ++f) {  // BFS in index order
      const int m = frontier[f];
      for (int q : ma.neighbors[std::size_t(m)])
        if (res.medialRegion[std::size_t(q)] < 0) {
          res.medialRegion[std::size_t(q)] = res.medialRegion[std::size_t(m)];
          frontier.push_back(q);
        }
    }
    // §5.3: a medial point whose ball touches triangles of k > 1 regions is duplicated.
    std::vector<int> firstCopy(static_cast<std::size_t>(M) + 1, 0);
    for (int m = 0; m < M; ++m) {
      const auto& h = owned[std::size_t(m)];
      firstCopy[std::size_t(m) + 1] = firstCopy[std::size_t(m)] + std::max<int>(1, int(h.size()));
      if (h.size() <= 1) {
        seg.medial.push_back({ma.points[std::size_t(m)], ma.radius[std::size_t(m)],
                              res.medialRegion[std::size_t(m)]});
      } else {
        for (const auto& kv : h) seg.medial.push_back({ma.points[std::size_t(m)], ma.radius[std::size_t(m)], kv.first});
      }
    }
    seg.medialNeighbors.assign(seg.medial.size(), {});
    for (int m = 0; m < M; ++m)
      for (int c = firstCopy[std::size_t(m)]; c < firstCopy[std::size_t(m) + 1]; ++c)
        for (int q : ma.neighbors[std::size_t(m)])
          for (int d = firstCopy[std::size_t(q)]; d < firstCopy[std::size_t(q) + 1]; ++d)
            seg.medialNeighbors[std::size_t(c)].push_back(d);
  }
  seg.triangleRegion = labels;
  seg.regionCount = 0;
  for (int l : labels) seg.regionCount = std::max(seg.regionCount, l + 1);
  say(talk, "segmentation: %d regions, %zu medial points (with duplicates)", seg.regionCount,
      seg.medial.size());
  return res;
}

}  // namespace ssv::approx
