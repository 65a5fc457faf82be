// The approximation pipeline: regions (components / given / k-means / medial) → one SSV per
// region (fitSSV) → error (computeError).
#include "ssv/approx/approximate.h"
#include "ssv/approx/parallel.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <limits>
#include <string>

namespace ssv::approx {

const char* methodName(RegionMethod m) {
  switch (m) {
    case RegionMethod::kComponents: return "components";
    case RegionMethod::kGiven: return "given";
    case RegionMethod::kMedial: return "medial";
    case RegionMethod::kKMeans: return "kmeans";
    case RegionMethod::kAuto: return "auto";
    case RegionMethod::kSlabs: return "slabs";
  }
  return "?";
}

namespace {

/// One SSV per region (plain fits, no medial prior), regions given as labels 0..count−1.
std::vector<FitResult> fitRegions(const TriangleMesh& mesh, const std::vector<int>& labels,
                                  int count, const FitOptions& fit, int threads) {
  std::vector<std::vector<int>> regions(static_cast<std::size_t>(count));
  for (std::size_t t = 0; t < labels.size(); ++t)
    regions[static_cast<std::size_t>(labels[t])].push_back(static_cast<int>(t));
  std::vector<FitResult> fits(static_cast<std::size_t>(count));
  parallelRows(count, threads,
               [&](int j) { fits[std::size_t(j)] = fitSSV(mesh, regions[std::size_t(j)], fit); });
  return fits;
}

Decomposition candidateOf(const char* name, const std::vector<FitResult>& fits,
                          std::vector<int> labels) {
  Decomposition c;
  c.name = name;
  for (const FitResult& f : fits) c.ssvs.push_back(f.ssv);
  c.triangleRegion = std::move(labels);
  return c;
}

/// kAuto / kSlabs: the candidate decompositions of machined parts (machined.h), scored by the
/// union error; replaces res's SSVs, regions and fits by the winner's. `res` holds the medial
/// result for kAuto and nothing for kSlabs.
void chooseMachined(const TriangleMesh& mesh, const ApproximateOptions& options,
                    ApproximateResult* res) {
  const int threads = options.medial.threads;
  const MachinedOptions& mo = options.machined;
  std::vector<Decomposition> cands;
  const bool autoMethod = options.method == RegionMethod::kAuto;
  if (autoMethod) cands.push_back(candidateOf("medial", res->fits, res->triangleRegion));
  int componentCount = 0;
  const std::vector<int> components = connectedComponents(mesh, &componentCount);
  const std::vector<FitResult> componentFits =
      fitRegions(mesh, components, componentCount, options.fit, threads);
  const int budget = options.medial.maxSSVs > 0 ? options.medial.maxSSVs : mo.maxSSVs;
  if (autoMethod) {
    cands.push_back(candidateOf("components", componentFits, components));
    std::vector<int> km = kMeansRegions(mesh, int(res->ssvs.size()), options.seed);
    const int kmCount = compactLabels(km);
    FitOptions line = options.fit;
    line.forceKind = static_cast<int>(SSVKind::kLine);
    cands.push_back(candidateOf("kmeans", fitRegions(mesh, km, kmCount, line, threads), km));
  }
  std::vector<Mat3> pcaFrames;
  for (const FitResult& f : componentFits) pcaFrames.push_back(f.axes);
  for (Decomposition& c : slabDecompositions(mesh, components, componentCount, pcaFrames,
                                             std::max(budget, componentCount)))
    cands.push_back(std::move(c));
  const UnionScorer scorer(mesh, mo.score);
  parallelRows(int(cands.size()), threads, [&](int i) {
    cands[std::size_t(i)].score = scorer.score(cands[std::size_t(i)].ssvs);
  });
  // kSlabs keeps only slab stacks (components' fits were only for their frames).
  int winner = pickDecomposition(cands, mesh.bounds().diagonal(), mo);
  // The k-means baseline at the winner's count too, when that differs from the medial count.
  if (autoMethod && cands[std::size_t(winner)].ssvs.size() != res->ssvs.size() &&
      cands[std::size_t(winner)].name != "components") {
    std::vector<int> km =
        kMeansRegions(mesh, int(cands[std::size_t(winner)].ssvs.size()), options.seed);
    const int kmCount = compactLabels(km);
    FitOptions line = options.fit;
    line.forceKind = static_cast<int>(SSVKind::kLine);
    Decomposition c = candidateOf("kmeans", fitRegions(mesh, km, kmCount, line, threads), km);
    c.score = scorer.score(c.ssvs);
    if (c.score.score < cands[std::size_t(winner)].score.score) {
      cands.push_back(std::move(c));
      winner = int(cands.size()) - 1;
    }
  }
  Decomposition& win = cands[std::size_t(winner)];
  int edits = 0;
  // The pool: the SSVs of the other kinds of candidate (medial, components, k-means).
  std::vector<SSV> pool;
  for (const Decomposition& c : cands)
    if (c.name != "slabs" && c.name != "sections" && &c != &win)
      pool.insert(pool.end(), c.ssvs.begin(), c.ssvs.end());
  if (mo.editMoves > 0)
    win.ssvs = editAgainstUnion(scorer, std::move(win.ssvs), pool, std::max(budget, componentCount),
                                &win.score, mo.editMoves, threads, &edits);
  win.ssvs = refineAgainstUnion(scorer, std::move(win.ssvs), &win.score, mo.refinePasses);
  int repairs = 0;  // SSVs the repair added or removed: an edit too
  if (mo.repairRounds > 0)
    win.ssvs = repairFarthest(scorer, std::move(win.ssvs), pool, std::max(budget, componentCount),
                              &win.score, mesh.bounds().diagonal(), mo.repairWeight,
                              mo.repairRounds, threads, &repairs);
  edits += repairs;
  if (edits > 0) {  // edited: regions from the nearest SSV
    win.triangleRegion.clear();
    win.name += "+edit";
  }
  res->decomposition = win.name;
  if (autoMethod && win.name == "medial") {
    res->ssvs = win.ssvs;  // the medial regions, fits and axis stay
    for (std::size_t j = 0; j < res->fits.size(); ++j) res->fits[j].ssv = win.ssvs[j];
    return;
  }
  if (win.triangleRegion.empty()) win.triangleRegion = nearestSSVRegions(mesh, win.ssvs);
  res->ssvs = win.ssvs;
  res->triangleRegion = win.triangleRegion;
  res->fits.clear();
  for (const SSV& s : win.ssvs) {
    FitResult f;
    f.ssv = s;
    res->fits.push_back(f);
  }
  res->medialAxis.reset();  // its labels are the medial regions'
}

}  // namespace

Result<ApproximateResult> approximate(const TriangleMesh& mesh, const ApproximateOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const std::clock_t cpuStart = std::clock();
  auto progress = [&](const char* fmt, auto... args) {
    if (!options.progress) return;
    // Elapsed wall time and process CPU time (all threads) since the call started.
    std::fprintf(stderr, "[ssv approximate %6.2fs wall %6.2fs cpu] ",
                 std::chrono::duration<double>(Clock::now() - start).count(),
                 double(std::clock() - cpuStart) / CLOCKS_PER_SEC);
    if constexpr (sizeof...(args) == 0) {
      std::fputs(fmt, stderr);  // no arguments: not a format (clang's -Wformat-security)
    } else {
      std::fprintf(stderr, fmt, args...);
    }
    std::fprintf(stderr, "\n");
  };
  if (mesh.triangles.empty()) return Result<ApproximateResult>::failure("mesh has no triangles");
  auto keepGoing = [&](const char* stage, double fraction) {
    return !options.onProgress || options.onProgress(stage, fraction);
  };
  const auto cancelled = [] { return Result<ApproximateResult>::failure(kCancelled); };
  if (!keepGoing("regions", 0.0)) return cancelled();

  std::vector<int> labels;
  int regionCount = 0;
  std::optional<io::MedialAxisData> medialAxis;
  // Medial points with region labels (kMedial, or kGiven with givenMedial): the fits' prior.
  std::vector<MedialPoint> medialPoints;
  switch (options.method) {
    case RegionMethod::kComponents:
      labels = connectedComponents(mesh, &regionCount);
      break;
    case RegionMethod::kGiven: {
      if (options.givenRegions.size() != mesh.triangles.size()) {
        return Result<ApproximateResult>::failure(
            "regions: " + std::to_string(options.givenRegions.size()) + " labels for " +
            std::to_string(mesh.triangles.size()) + " triangles");
      }
      labels = options.givenRegions;
      int maxLabel = -1;
      for (std::size_t t = 0; t < labels.size(); ++t) {
        if (labels[t] < 0) {
          return Result<ApproximateResult>::failure("regions: negative label " +
                                                    std::to_string(labels[t]) + " at triangle " +
                                                    std::to_string(t));
        }
        maxLabel = std::max(maxLabel, labels[t]);
      }
      // Map of the given labels to compacted ones, for the medial points.
      std::vector<int> relabel(static_cast<std::size_t>(maxLabel) + 1, -1);
      regionCount = 0;
      for (int& l : labels) {
        int& m = relabel[static_cast<std::size_t>(l)];
        if (m < 0) m = regionCount++;
        l = m;
      }
      for (MedialPoint p : options.givenMedial) {
        if (p.region < 0 || p.region > maxLabel || relabel[std::size_t(p.region)] < 0) continue;
        p.region = relabel[std::size_t(p.region)];
        medialPoints.push_back(p);
      }
      break;
    }
    case RegionMethod::kKMeans: {
      if (options.clusters < 1) {
        return Result<ApproximateResult>::failure("kmeans: clusters must be at least 1, got " +
                                                  std::to_string(options.clusters));
      }
      progress("k-means: %d clusters", options.clusters);
      labels = kMeansRegions(mesh, options.clusters, options.seed);
      regionCount = 0;
      for (int l : labels) regionCount = std::max(regionCount, l + 1);
      break;
    }
    case RegionMethod::kSlabs:  // no regions of its own: chooseMachined below
      labels.assign(mesh.triangles.size(), 0);
      regionCount = 1;
      break;
    case RegionMethod::kAuto:
    case RegionMethod::kMedial: {
      MedialSegmentationOptions mo = options.medial;
      mo.progress = mo.progress || options.progress;
      mo.stage = MedialStage::kFull;
      if (options.onProgress)  // the medial segmentation is the first 60 % of the run
        mo.onProgress = [&](const std::string& stage, double f) {
          return options.onProgress(stage, 0.6 * f);
        };
      Result<MedialSegmentationResult> seg = segmentMedial(mesh, mo);
      if (!seg.ok()) return Result<ApproximateResult>::failure(seg.error());
      labels = seg->segmentation.triangleRegion;
      regionCount = seg->segmentation.regionCount;
      if (labels.size() != mesh.triangles.size() || regionCount < 1) {
        return Result<ApproximateResult>::failure("medial segmentation returned no regions");
      }
      medialPoints = seg->segmentation.medial;
      io::MedialAxisData ma;
      for (const MedialPoint& p : seg->segmentation.medial) {
        ma.points.push_back(p.position);
        ma.radius.push_back(p.radius);
        ma.region.push_back(p.region);
      }
      medialAxis = std::move(ma);
      break;
    }
  }

  // Triangles per region, in triangle order.
  std::vector<std::vector<int>> regions(static_cast<std::size_t>(regionCount));
  for (std::size_t t = 0; t < labels.size(); ++t) {
    regions[static_cast<std::size_t>(labels[t])].push_back(static_cast<int>(t));
  }

  ApproximateResult res;
  res.triangleRegion = labels;
  res.medialAxis = std::move(medialAxis);
  FitOptions fit = options.fit;
  // The baseline is "one PCA capsule per cluster" with the same fitting.
  if (options.method == RegionMethod::kKMeans && fit.forceKind < 0) {
    fit.forceKind = static_cast<int>(SSVKind::kLine);
  }
  // Each region's medial balls (its prior; empty for the other methods).
  std::vector<MedialBalls> balls(static_cast<std::size_t>(regionCount));
  for (const MedialPoint& p : medialPoints) {
    if (p.region < 0 || p.region >= regionCount) continue;
    balls[std::size_t(p.region)].centers.push_back(p.position);
    balls[std::size_t(p.region)].radii.push_back(p.radius);
  }
  progress("fitting %d region(s)", regionCount);
  if (!keepGoing("fitting", 0.6)) return cancelled();
  // Regions are fitted in parallel; every fit is a pure function of its inputs, so the output
  // does not depend on the thread count.
  res.fits.resize(static_cast<std::size_t>(regionCount));
  const bool medialThreads =
      options.method == RegionMethod::kMedial || options.method == RegionMethod::kAuto;
  const int threads = medialThreads ? options.medial.threads : 0;
  {
    // One task per fit: a region with a medial prior is two independent fits (with and
    // without the prior, fitComparesMedial), combined afterwards. Larger regions first, so
    // that the biggest fits do not start last.
    struct Task {
      int region;
      bool prior;  // the fit with the medial prior (or the only fit)
    };
    std::vector<Task> tasks;
    std::vector<char> split(static_cast<std::size_t>(regionCount), 0);
    for (int j = 0; j < regionCount; ++j) {
      split[std::size_t(j)] = fitComparesMedial(balls[std::size_t(j)], fit) ? 1 : 0;
      tasks.push_back({j, true});
      if (split[std::size_t(j)]) tasks.push_back({j, false});
    }
    std::stable_sort(tasks.begin(), tasks.end(), [&](const Task& a, const Task& b) {
      return regions[std::size_t(a.region)].size() > regions[std::size_t(b.region)].size();
    });
    FitOptions inner = fit;
    inner.medialTolerance = std::numeric_limits<double>::infinity();
    std::vector<FitResult> without(static_cast<std::size_t>(regionCount));
    parallelRows(int(tasks.size()), threads, [&](int i) {
      const Task& t = tasks[std::size_t(i)];
      const std::size_t j = std::size_t(t.region);
      if (!split[j]) {
        res.fits[j] = fitSSV(mesh, regions[j], balls[j], fit);
      } else if (t.prior) {
        res.fits[j] = fitSSV(mesh, regions[j], balls[j], inner);
      } else {
        without[j] = fitSSV(mesh, regions[j], MedialBalls{}, inner);
      }
    });
    for (int j = 0; j < regionCount; ++j)
      if (split[std::size_t(j)])
        res.fits[std::size_t(j)] = chooseMedialFit(std::move(res.fits[std::size_t(j)]),
                                                   std::move(without[std::size_t(j)]), fit);
  }
  for (const FitResult& f : res.fits) res.ssvs.push_back(f.ssv);
  res.decomposition = methodName(options.method);
  if (options.method == RegionMethod::kAuto) {
    res.planarFraction = planarPatchFraction(mesh);
    if (res.planarFraction >= options.machined.minPlanarFraction) {
      progress("machined part (planar fraction %.2f): scoring candidate decompositions",
               res.planarFraction);
      if (!keepGoing("machined candidates", 0.7)) return cancelled();
      chooseMachined(mesh, options, &res);
      progress("kept %s: %d SSVs", res.decomposition.c_str(), int(res.ssvs.size()));
    } else {
      res.decomposition = "medial";
    }
  } else if (options.method == RegionMethod::kSlabs) {
    progress("scoring slab stacks");
    if (!keepGoing("machined candidates", 0.7)) return cancelled();
    chooseMachined(mesh, options, &res);
  }
  progress("error (%d samples per SSV)", options.error.samplesPerSSV);
  if (!keepGoing("error", 0.85)) return cancelled();
  res.error = computeError(mesh, res.ssvs, res.triangleRegion, options.error);
  progress("done");
  if (!keepGoing("done", 1.0)) return cancelled();
  res.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return res;
}

}  // namespace ssv::approx
