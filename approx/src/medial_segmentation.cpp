// Medial-axis segmentation pipeline (Kim et al. §4). See medial_segmentation.h.
#include "ssv/approx/medial_segmentation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <ctime>
#include <map>
#include <queue>
#include <set>
#include <tuple>

#include "ssv/approx/approximate.h"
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
      o.minRegionArea = 0.03;
      break;
    case SegmentationLevel::kCoarse:
      g.epsilon = 0.020;
      g.gamma = 0.040;
      g.alpha = 0.55;
      g.beta = 0.035;
      o.minRegionArea = 0.05;
      break;
  }
  return o;
}

namespace {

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

}  // namespace

int reduceRegions(const TriangleMesh& mesh, std::vector<int>& labels, int maxRegions,
                  const FitOptions& fit) {
  return reduceRegions(mesh, labels, maxRegions, fit, MedialAxis{}, {});
}

int reduceRegions(const TriangleMesh& mesh, std::vector<int>& labels, int maxRegions,
                  const FitOptions& fit, const MedialAxis& ma,
                  const std::vector<int>& triangleMedial) {
  int L = 0;
  for (int l : labels) L = std::max(L, l + 1);
  if (maxRegions <= 0 || L <= maxRegions) return compactLabels(labels);
  const bool withMedial = triangleMedial.size() == labels.size() && ma.size() > 0;
  std::vector<std::vector<int>> tris(static_cast<std::size_t>(L));
  for (std::size_t t = 0; t < labels.size(); ++t) tris[std::size_t(labels[t])].push_back(int(t));
  const auto nb = triangleNeighbors(mesh);
  std::vector<std::set<int>> adj(static_cast<std::size_t>(L));
  for (std::size_t t = 0; t < labels.size(); ++t)
    for (int u : nb[t])
      if (u >= 0 && labels[std::size_t(u)] != labels[t]) adj[std::size_t(labels[t])].insert(labels[std::size_t(u)]);

  // Merge costs use a cheaper fit (fewer vertices and evaluations); the final SSVs are fitted
  // again with the full options by the caller.
  FitOptions quick = fit;
  quick.maxObjectiveVertices = std::min(quick.maxObjectiveVertices, 600);
  quick.maxTreeVertices = std::min(quick.maxTreeVertices, 1200);
  quick.maxEvaluations = std::min(quick.maxEvaluations, 150);
  // The region's own SSV (fitSSV with the medial prior of the medial points its triangles map
  // to) and its vertex count.
  auto fitRegion = [&](const std::vector<int>& region, int* vertexCount) {
    MedialBalls balls;
    std::vector<int> ms;
    if (withMedial) {
      for (int t : region) ms.push_back(triangleMedial[std::size_t(t)]);
      std::sort(ms.begin(), ms.end());
      ms.erase(std::unique(ms.begin(), ms.end()), ms.end());
      for (int m : ms) {
        if (m < 0) continue;
        balls.centers.push_back(ma.points[std::size_t(m)]);
        balls.radii.push_back(ma.radius[std::size_t(m)]);
      }
    }
    std::vector<int> vs;
    vs.reserve(region.size() * 3);
    for (int t : region)
      for (int v : mesh.triangles[std::size_t(t)]) vs.push_back(v);
    std::sort(vs.begin(), vs.end());
    *vertexCount = int(std::unique(vs.begin(), vs.end()) - vs.begin());
    return fitSSV(mesh, region, balls, quick);
  };
  // Σ J·|O_j| of one region: its own error ½(ε₁+ε₂) (fitSSV's objective) weighted by its
  // vertex count.
  auto cost = [&](const std::vector<int>& region) {
    int n = 0;
    const FitResult f = fitRegion(region, &n);
    return f.objective * double(n);
  };
  std::vector<double> own(static_cast<std::size_t>(L));
  parallelRows(L, 0, [&](int l) { own[std::size_t(l)] = cost(tris[std::size_t(l)]); });

  std::vector<int> version(static_cast<std::size_t>(L), 0);
  std::vector<bool> alive(static_cast<std::size_t>(L), true);
  using Entry = std::tuple<double, int, int, int, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  auto pairCosts = [&](const std::vector<std::pair<int, int>>& pairs) {
    std::vector<double> out(pairs.size());
    parallelRows(int(pairs.size()), 0, [&](int i) {
      const auto [a, b] = pairs[std::size_t(i)];
      std::vector<int> u = tris[std::size_t(a)];
      u.insert(u.end(), tris[std::size_t(b)].begin(), tris[std::size_t(b)].end());
      std::sort(u.begin(), u.end());
      out[std::size_t(i)] = cost(u) - own[std::size_t(a)] - own[std::size_t(b)];
    });
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const int x = std::min(pairs[i].first, pairs[i].second);
      const int y = std::max(pairs[i].first, pairs[i].second);
      heap.emplace(out[i], x, y, version[std::size_t(x)], version[std::size_t(y)]);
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
  while (count > maxRegions && !heap.empty()) {
    const auto [c, a, b, va, vb] = heap.top();
    heap.pop();
    (void)c;
    if (!alive[std::size_t(a)] || !alive[std::size_t(b)] || version[std::size_t(a)] != va ||
        version[std::size_t(b)] != vb)
      continue;
    auto& ta = tris[std::size_t(a)];
    ta.insert(ta.end(), tris[std::size_t(b)].begin(), tris[std::size_t(b)].end());
    std::sort(ta.begin(), ta.end());
    tris[std::size_t(b)].clear();
    alive[std::size_t(b)] = false;
    ++version[std::size_t(a)];
    --count;
    for (int t : ta) labels[std::size_t(t)] = a;
    for (int x : adj[std::size_t(b)]) {
      adj[std::size_t(x)].erase(b);
      if (x != a) {
        adj[std::size_t(x)].insert(a);
        adj[std::size_t(a)].insert(x);
      }
    }
    adj[std::size_t(b)].clear();
    adj[std::size_t(a)].erase(b);
    own[std::size_t(a)] = cost(ta);
    if (count > maxRegions) {
      std::vector<std::pair<int, int>> pairs;
      for (int x : adj[std::size_t(a)]) pairs.emplace_back(a, x);
      pairCosts(pairs);
    }
  }
  const int K = compactLabels(labels);

  // Balancing: merging alone keeps the growing's boundaries, so e.g. 10 arcs of a ring merge
  // to 8 uneven ones. A few rounds of variational partitioning (Cohen-Steiner, Alliez &
  // Desbrun 2004, "Variational Shape Approximation", with the regions' SSVs as proxies) move
  // the boundaries: fit every region's SSV, seed each region at its triangle of least
  // distortion, then grow all regions at once over the triangle adjacency, least distortion
  // first, where a triangle's distortion w.r.t. an SSV is the mean |d(x, core) − r| over its
  // vertices and centroid, the core extended along its longest direction
  // (extendedCoreDistance). The count stays K and every region stays edge-connected. Of the
  // start and the kBalanceRounds rounds, the labelling with the least Σ J·|O_j| is returned,
  // so balancing never increases ε as measured by the (quick) fits.
  constexpr int kBalanceRounds = 8;
  auto fitAll = [&](const std::vector<int>& lab, std::vector<SSV>* ssvs) {
    std::vector<std::vector<int>> rt(static_cast<std::size_t>(K));
    for (std::size_t t = 0; t < lab.size(); ++t) rt[std::size_t(lab[t])].push_back(int(t));
    std::vector<double> c(static_cast<std::size_t>(K), 0.0);
    ssvs->assign(std::size_t(K), PointSSV{});
    parallelRows(K, 0, [&](int j) {
      int n = 0;
      const FitResult f = fitRegion(rt[std::size_t(j)], &n);
      (*ssvs)[std::size_t(j)] = f.ssv;
      c[std::size_t(j)] = f.objective * double(n);
    });
    double sum = 0.0;
    for (double x : c) sum += x;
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
    for (int j = 0; j < K; ++j) q.emplace(seedE[std::size_t(j)], seed[std::size_t(j)], j);
    while (!q.empty()) {
      const auto [e, t, j] = q.top();
      q.pop();
      (void)e;
      if (next[std::size_t(t)] >= 0) continue;
      next[std::size_t(t)] = j;
      for (int u : nb[std::size_t(t)])
        if (u >= 0 && next[std::size_t(u)] < 0) q.emplace(distortion(ssvs[std::size_t(j)], u), u, j);
    }
    // Triangles of a component no seed reached cannot exist (every component holds a region),
    // except through non-manifold edges that triangleNeighbors leaves unpaired: keep them.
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
    }
    labels.swap(next);
    ssvs.swap(nextSsvs);
  }
  labels.swap(best);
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
  say(talk, "distance field: grid %d", options.grid);
  const DistanceField field = computeDistanceField(mesh, fo);
  res.interiorCells = field.interiorCount();
  say(talk, "distance field: %dx%dx%d cells, %d interior", field.grid.nx, field.grid.ny,
      field.grid.nz, res.interiorCells);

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
    if (options.maxSSVs > 0 && res.mappedRegions > options.maxSSVs) {
      const int n = reduceRegions(mesh, labels, options.maxSSVs, options.fit, ma,
                                  res.triangleMedial);
      say(talk, "max-ssvs: %d -> %d regions", res.mappedRegions, n);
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
