// The approximation pipeline: regions (components / given / k-means / medial) → one SSV per
// region (fitSSV) → (kAuto, kSlabs) the automatic stage (auto_method.h) → error (computeError).
#include "ssv/approx/approximate.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "parallel_invoke.h"
#include "ssv/approx/parallel.h"
#include "ssv/approx/sheets.h"
#include "ssv/approx/triangle_bvh.h"
#include "ssv/approx/union_score.h"
#include "ssv/geometry/closest_point.h"

namespace ssv::approx {

const char* methodName(RegionMethod m) {
  switch (m) {
    case RegionMethod::kComponents:
      return "components";
    case RegionMethod::kGiven:
      return "given";
    case RegionMethod::kMedial:
      return "medial";
    case RegionMethod::kKMeans:
      return "kmeans";
    case RegionMethod::kAuto:
      return "auto";
    case RegionMethod::kSlabs:
      return "slabs";
  }
  return "?";
}

namespace {

/// Stage progress on stderr (when enabled), prefixed by the wall and process CPU time (all
/// threads) since construction. Never part of any output file.
class StageLog {
 public:
  explicit StageLog(bool enabled) : enabled_(enabled) {}
  template <typename... Args>
  void operator()(const char* fmt, Args... args) const {
    if (!enabled_) return;
    std::fprintf(stderr, "[ssv approximate %6.2fs wall %6.2fs cpu] ",
                 std::chrono::duration<double>(Clock::now() - start_).count(),
                 double(std::clock() - cpuStart_) / CLOCKS_PER_SEC);
    if constexpr (sizeof...(args) == 0) {
      std::fputs(fmt, stderr);  // no arguments: not a format (clang's -Wformat-security)
    } else {
      std::fprintf(stderr, fmt, args...);
    }
    std::fprintf(stderr, "\n");
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  Clock::time_point start_ = Clock::now();
  std::clock_t cpuStart_ = std::clock();
};

/// A TriangleBvh of one mesh, built on first use and shared by the stages that measure
/// distances to that mesh (the refinement, its union score, the error); the tree, and so every
/// answer, is the same as each stage's own would be. prefetch() builds it in a TBB task while
/// the caller goes on, so a worker that the early stages' serial steps leave idle builds it.
class SharedMeshBvh {
 public:
  SharedMeshBvh(const TriangleMesh& mesh, int threads) : mesh_(mesh), threads_(threads) {}
  SharedMeshBvh(const SharedMeshBvh&) = delete;
  SharedMeshBvh& operator=(const SharedMeshBvh&) = delete;
  ~SharedMeshBvh() {
    if (!pending_) return;
    try {
      pending_->wait();
    } catch (...) {  // a build nobody asked for: its failure has no one to go to
    }
  }
  /// Starts the build in the background; nothing with one worker or a mesh of more than
  /// kPrefetchTriangles triangles (get() builds it then).
  void prefetch() {
    if (bvh_ || pending_ || !detail::mayRunBeside(threads_) ||
        mesh_.numTriangles() > kPrefetchTriangles)
      return;
    pending_.emplace();
    pending_->run([this] { bvh_ = std::make_shared<const TriangleBvh>(mesh_, threads_); });
  }
  const std::shared_ptr<const TriangleBvh>& get() {
    if (pending_) {
      pending_->wait();  // rethrows what the build threw
      pending_.reset();
    }
    if (!bvh_) bvh_ = std::make_shared<const TriangleBvh>(mesh_, threads_);
    return bvh_;
  }

 private:
  // The build holds about 250 bytes per triangle beside what the early stages hold: above this
  // size the memory it adds at the peak outweighs the idle worker time it fills.
  static constexpr int kPrefetchTriangles = 250'000;
  const TriangleMesh& mesh_;
  int threads_;
  std::shared_ptr<const TriangleBvh> bvh_;
  std::optional<tbb::task_group> pending_;
};

/// The regions of the first stage: one label per triangle in 0..count−1, and the medial points
/// that are the fits' prior (kMedial / kAuto, or kGiven with givenMedial).
struct Regions {
  std::vector<int> labels;
  int count = 0;
  std::vector<MedialPoint> medialPoints;     ///< region labels in 0..count−1
  std::optional<MedialAxisData> medialAxis;  ///< kMedial / kAuto: for the file's "medial_axis"
};

/// kGiven: the caller's labels compacted in order of first appearance, with the given medial
/// points relabelled to match (points of absent labels dropped).
Result<Regions> givenRegions(const TriangleMesh& mesh, const ApproximateOptions& options) {
  if (options.givenRegions.size() != mesh.triangles.size()) {
    return Result<Regions>::failure("regions: " + std::to_string(options.givenRegions.size()) +
                                    " labels for " + std::to_string(mesh.triangles.size()) +
                                    " triangles");
  }
  Regions r;
  r.labels = options.givenRegions;
  int maxLabel = -1;
  for (std::size_t t = 0; t < r.labels.size(); ++t) {
    if (r.labels[t] < 0) {
      return Result<Regions>::failure("regions: negative label " + std::to_string(r.labels[t]) +
                                      " at triangle " + std::to_string(t));
    }
    maxLabel = std::max(maxLabel, r.labels[t]);
  }
  std::vector<int> relabel(static_cast<std::size_t>(maxLabel) + 1, -1);
  for (int& l : r.labels) {
    int& m = relabel[static_cast<std::size_t>(l)];
    if (m < 0) m = r.count++;
    l = m;
  }
  for (MedialPoint p : options.givenMedial) {
    if (p.region < 0 || p.region > maxLabel || relabel[std::size_t(p.region)] < 0) continue;
    p.region = relabel[std::size_t(p.region)];
    r.medialPoints.push_back(p);
  }
  return r;
}

/// kMedial / kAuto: the medial-axis segmentation (§4) and its labelled medial points.
Result<Regions> medialRegions(const TriangleMesh& mesh, const ApproximateOptions& options,
                              const MeshSolid& solid) {
  MedialSegmentationOptions mo = options.medial;
  mo.progress = mo.progress || options.progress;
  mo.stage = MedialStage::kFull;
  if (options.onProgress)  // the medial segmentation is the first 60 % of the run
    mo.onProgress = [&](const std::string& stage, double f) {
      return options.onProgress(stage, 0.6 * f);
    };
  Result<MedialSegmentationResult> seg = segmentMedial(mesh, mo, &solid);
  if (!seg.ok()) return Result<Regions>::failure(seg.error());
  Regions r;
  r.labels = seg->segmentation.triangleRegion;
  r.count = seg->segmentation.regionCount;
  if (r.labels.size() != mesh.triangles.size() || r.count < 1)
    return Result<Regions>::failure("medial segmentation returned no regions");
  r.medialPoints = seg->segmentation.medial;
  MedialAxisData ma;
  for (const MedialPoint& p : seg->segmentation.medial) {
    ma.points.push_back(p.position);
    ma.radius.push_back(p.radius);
    ma.region.push_back(p.region);
  }
  r.medialAxis = std::move(ma);
  return r;
}

/// Stage 1: the regions of `options.method` (kSlabs: one region, replaced by the auto stage).
Result<Regions> segmentRegions(const TriangleMesh& mesh, const ApproximateOptions& options,
                               const MeshSolid& solid, const StageLog& log) {
  Regions r;
  switch (options.method) {
    case RegionMethod::kComponents:
      r.labels = connectedComponents(mesh, &r.count);
      return r;
    case RegionMethod::kGiven:
      return givenRegions(mesh, options);
    case RegionMethod::kKMeans:
      if (options.clusters < 1) {
        return Result<Regions>::failure("kmeans: clusters must be at least 1, got " +
                                        std::to_string(options.clusters));
      }
      log("k-means: %d clusters", options.clusters);
      r.labels = kMeansRegions(mesh, options.clusters, options.seed);
      for (int l : r.labels) r.count = std::max(r.count, l + 1);
      return r;
    case RegionMethod::kSlabs:
      r.labels.assign(mesh.triangles.size(), 0);
      r.count = 1;
      return r;
    case RegionMethod::kAuto:
    case RegionMethod::kMedial:
      return medialRegions(mesh, options, solid);
  }
  return r;
}

/// Stage 2: one SSV per region (fitSSV), region j's medial points its prior. Regions are fitted
/// in parallel, one task per fit: a region with a medial prior is two independent fits (with
/// and without the prior, fitComparesMedial), combined afterwards; larger regions first, so the
/// biggest fits do not start last. Every fit is a pure function of its inputs: the result does
/// not depend on `threads`.
std::vector<FitResult> fitAllRegions(const TriangleMesh& mesh, const Regions& r,
                                     const FitOptions& fit, int threads) {
  const int n = r.count;
  std::vector<std::vector<int>> regions(static_cast<std::size_t>(n));
  for (std::size_t t = 0; t < r.labels.size(); ++t)
    regions[static_cast<std::size_t>(r.labels[t])].push_back(static_cast<int>(t));
  std::vector<MedialBalls> balls(static_cast<std::size_t>(n));
  for (const MedialPoint& p : r.medialPoints) {
    if (p.region < 0 || p.region >= n) continue;
    balls[std::size_t(p.region)].centers.push_back(p.position);
    balls[std::size_t(p.region)].radii.push_back(p.radius);
  }
  struct Task {
    int region;
    bool prior;  // the fit with the medial prior (or the only fit)
  };
  std::vector<Task> tasks;
  std::vector<char> split(static_cast<std::size_t>(n), 0);
  for (int j = 0; j < n; ++j) {
    split[std::size_t(j)] = fitComparesMedial(balls[std::size_t(j)], fit) ? 1 : 0;
    tasks.push_back({j, true});
    if (split[std::size_t(j)]) tasks.push_back({j, false});
  }
  std::stable_sort(tasks.begin(), tasks.end(), [&](const Task& a, const Task& b) {
    return regions[std::size_t(a.region)].size() > regions[std::size_t(b.region)].size();
  });
  FitOptions inner = fit;
  inner.medialTolerance = std::numeric_limits<double>::infinity();
  std::vector<FitResult> fits(static_cast<std::size_t>(n)), without(static_cast<std::size_t>(n));
  parallelRows(int(tasks.size()), threads, [&](int i) {
    const Task& t = tasks[std::size_t(i)];
    const std::size_t j = std::size_t(t.region);
    if (!split[j])
      fits[j] = fitSSV(mesh, regions[j], balls[j], fit);
    else if (t.prior)
      fits[j] = fitSSV(mesh, regions[j], balls[j], inner);
    else
      without[j] = fitSSV(mesh, regions[j], MedialBalls{}, inner);
  });
  for (int j = 0; j < n; ++j)
    if (split[std::size_t(j)])
      fits[std::size_t(j)] =
          chooseMedialFit(std::move(fits[std::size_t(j)]), std::move(without[std::size_t(j)]), fit);
  return fits;
}

/// Stage 3 (kAuto, kSlabs): the automatic stage on the fitted regions, with the slab and
/// section stacks when `stacks` (a machined part, kSlabs); replaces res's SSVs, regions and
/// fits by the kept decomposition's (the medial axis goes unless the medial regions are kept).
void runAutoStage(const TriangleMesh& mesh, const ApproximateOptions& options, SharedMeshBvh& bvh,
                  const MeshSolid& solid, bool stacks, ApproximateResult* res) {
  AutoMethodInput in;
  in.stacks = stacks;
  in.diagonal = mesh.bounds().diagonal();
  in.components = connectedComponents(mesh, &in.componentCount);
  if (options.method == RegionMethod::kAuto) {
    in.medialFits = res->fits;
    in.medialRegions = res->triangleRegion;
  }
  in.budget = options.medial.maxSSVs > 0 ? options.medial.maxSSVs : options.autoMethod.maxSSVs;
  in.fit = options.fit;
  in.seed = options.seed;
  in.threads = options.medial.threads;
  in.bvh = bvh.get();
  in.solid = &solid;
  AutoMethodResult kept = chooseDecomposition(mesh, in, options.autoMethod);
  res->decomposition = kept.name;
  res->ssvs = kept.ssvs;
  if (kept.medialRegionsKept) {
    for (std::size_t j = 0; j < res->fits.size(); ++j) res->fits[j].ssv = kept.ssvs[j];
    return;
  }
  res->triangleRegion = std::move(kept.triangleRegion);
  res->fits.clear();
  for (const SSV& s : kept.ssvs) {
    FitResult f;
    f.ssv = s;
    res->fits.push_back(f);
  }
  res->medialAxis.reset();  // its labels are the medial regions'
}

/// The fits' SSVs follow res->ssvs (after the refinement or the enclosure moved them).
void syncFitsToSSVs(ApproximateResult* res) {
  if (res->fits.size() == res->ssvs.size())
    for (std::size_t j = 0; j < res->ssvs.size(); ++j) res->fits[j].ssv = res->ssvs[j];
}

/// Stage 4: the joint refinement of `res`'s SSVs against `mesh`, kept when it lowers the union
/// score (with `enclose`, kept whenever it took a step: it leans towards covering).
void refineStage(const TriangleMesh& mesh, const ApproximateOptions& options, SharedMeshBvh& bvh,
                 const MeshSolid& solid, ApproximateResult* res) {
  if (!options.refine.enabled || res->ssvs.empty()) return;
  RefineOptions ro = options.refine;
  if (ro.threads == 0) ro.threads = options.medial.threads;
  if (options.enclose)
    ro.uncoveredWeight = std::max(ro.uncoveredWeight, options.encloseUncoveredWeight);
  RefineResult refined = refineJointly(mesh, res->ssvs, ro, bvh.get().get(), &solid);
  bool keep = refined.iterations > 0;
  if (keep && !options.enclose) {
    const UnionScorer scorer(mesh, {}, bvh.get(), &solid);
    keep = scorer.score(refined.ssvs).score < scorer.score(res->ssvs).score;
  }
  if (!keep) return;
  res->ssvs = std::move(refined.ssvs);
  res->refined = true;
  res->refineSteps = refined.iterations;
  syncFitsToSSVs(res);
}

/// Stage 5 (ApproximateOptions::enclose): the SSVs grown (and SSVs added) until their union
/// covers `mesh`.
void encloseStage(const TriangleMesh& mesh, const ApproximateOptions& options,
                  ApproximateResult* res) {
  if (!options.enclose || res->ssvs.empty()) return;
  EncloseResult e = encloseMesh(mesh, res->ssvs, options.enclosure);
  res->ssvs = std::move(e.ssvs);
  res->enclosed = true;
  res->enclosureGrown = e.grown;
  res->enclosureAdded = e.added;
  res->enclosureWorst = e.worstUncovered;
  if (res->fits.size() + std::size_t(e.added) == res->ssvs.size())
    for (std::size_t j = res->fits.size(); j < res->ssvs.size(); ++j) {
      FitResult f;  // an added SSV: fitted to a far part, no region of its own
      f.ssv = res->ssvs[j];
      res->fits.push_back(f);
    }
  syncFitsToSSVs(res);
}

/// Whether stages 1–4 measure distances to the mesh (the refinement, the automatic stage).
bool pipelineNeedsBvh(const ApproximateOptions& options) {
  return options.refine.enabled || options.method == RegionMethod::kAuto ||
         options.method == RegionMethod::kSlabs;
}

/// Stages 1–4 on `mesh` (regions, fits, the automatic stage, the refinement): everything but
/// the sheets, the enclosure and the error.
Result<ApproximateResult> approximateRegions(const TriangleMesh& mesh,
                                             const ApproximateOptions& options, const StageLog& log,
                                             SharedMeshBvh& bvh, const MeshSolid& solid) {
  const auto keepGoing = [&](const char* stage, double fraction) {
    return !options.onProgress || options.onProgress(stage, fraction);
  };
  const auto cancelled = [] { return Result<ApproximateResult>::failure(kCancelled); };
  if (!keepGoing("regions", 0.0)) return cancelled();
  Result<Regions> regions = segmentRegions(mesh, options, solid, log);
  if (!regions) return Result<ApproximateResult>::failure(regions.error());
  ApproximateResult res;
  res.triangleRegion = regions->labels;
  res.medialAxis = std::move(regions->medialAxis);
  FitOptions fit = options.fit;
  // The baseline is "one PCA capsule per cluster" with the same fitting.
  if (options.method == RegionMethod::kKMeans && fit.forceKind < 0)
    fit.forceKind = static_cast<int>(SSVKind::kLine);
  log("fitting %d region(s)", regions->count);
  if (!keepGoing("fitting", 0.6)) return cancelled();
  const bool medialThreads =
      options.method == RegionMethod::kMedial || options.method == RegionMethod::kAuto;
  res.fits = fitAllRegions(mesh, *regions, fit, medialThreads ? options.medial.threads : 0);
  for (const FitResult& f : res.fits) res.ssvs.push_back(f.ssv);
  res.decomposition = methodName(options.method);
  if (options.method == RegionMethod::kAuto) {
    res.planarFraction = planarPatchFraction(mesh);
    const bool machined = res.planarFraction >= options.autoMethod.minPlanarFraction;
    if (machined || options.autoMethod.organic) {
      log("%s part (planar fraction %.2f): scoring candidate decompositions",
          machined ? "machined" : "organic", res.planarFraction);
      if (!keepGoing("machined candidates", 0.7)) return cancelled();
      runAutoStage(mesh, options, bvh, solid, machined, &res);
      log("kept %s: %d SSVs", res.decomposition.c_str(), int(res.ssvs.size()));
    } else {
      res.decomposition = "medial";
    }
  } else if (options.method == RegionMethod::kSlabs) {
    log("scoring slab stacks");
    if (!keepGoing("machined candidates", 0.7)) return cancelled();
    runAutoStage(mesh, options, bvh, solid, true, &res);
  }
  if (options.refine.enabled) {
    if (!keepGoing("refinement", 0.8)) return cancelled();
    log("joint refinement of %d SSVs", int(res.ssvs.size()));
    refineStage(mesh, options, bvh, solid, &res);
    log("refinement %s (%d steps)", res.refined ? "kept" : "not kept", res.refineSteps);
  }
  return res;
}

/// The triangles `tris` of `mesh` as a mesh of their own (vertices renumbered in order of use).
TriangleMesh subMeshOfTriangles(const TriangleMesh& mesh, const std::vector<int>& tris) {
  TriangleMesh sub;
  std::vector<int> index(mesh.vertices.size(), -1);
  for (int t : tris) {
    std::array<int, 3> f = mesh.triangles[std::size_t(t)];
    for (int& v : f) {
      int& m = index[std::size_t(v)];
      if (m < 0) {
        m = sub.numVertices();
        sub.vertices.push_back(mesh.vertices[std::size_t(v)]);
      }
      v = m;
    }
    sub.triangles.push_back(f);
  }
  return sub;
}

/// The triangles of `tris` not already covered by `ssvs`: a triangle whose corners and centroid
/// all lie within `tolerance` of one SSV (signed distance ≤ tolerance) goes to the SSV nearest
/// its centroid (`region`) and is dropped from the list.
std::vector<int> sheetsNotCovered(const TriangleMesh& mesh, const std::vector<int>& tris,
                                  const std::vector<SSV>& ssvs, double tolerance,
                                  std::vector<int>* region) {
  std::vector<int> left;
  for (int t : tris) {
    const auto& f = mesh.triangles[std::size_t(t)];
    const Vec3 pts[4] = {mesh.triangleCentroid(t), mesh.vertices[std::size_t(f[0])],
                         mesh.vertices[std::size_t(f[1])], mesh.vertices[std::size_t(f[2])]};
    int best = -1;
    double bestD = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < ssvs.size(); ++j) {
      double worst = -std::numeric_limits<double>::infinity();
      for (const Vec3& p : pts) worst = std::max(worst, signedDistance(ssvs[j], p));
      if (worst <= tolerance && signedDistance(ssvs[j], pts[0]) < bestD) {
        bestD = signedDistance(ssvs[j], pts[0]);
        best = int(j);
      }
    }
    if (best < 0)
      left.push_back(t);
    else
      (*region)[std::size_t(t)] = best;
  }
  return left;
}

/// A mesh with sheets (sheets.h): the pipeline on the other triangles (when any is not
/// degenerate and the pipeline has regions for them), then thin SSVs on the sheet triangles
/// those SSVs do not already cover (sheetsNotCovered; all triangles when there are none),
/// appended after the solid's SSVs.
Result<ApproximateResult> approximateWithSheets(const TriangleMesh& mesh,
                                                const ApproximateOptions& options,
                                                const std::vector<char>& sheet,
                                                const StageLog& log) {
  std::vector<int> sheetTris, solidTris;
  bool solidHasArea = false;
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    (sheet[std::size_t(t)] ? sheetTris : solidTris).push_back(t);
    if (!sheet[std::size_t(t)] && mesh.triangleArea(t) > 0.0) solidHasArea = true;
  }
  ApproximateResult res;
  res.triangleRegion.assign(mesh.triangles.size(), 0);
  res.decomposition = "sheets";
  if (solidHasArea) {
    log("%d sheet triangle(s); the pipeline on the other %d", int(sheetTris.size()),
        int(solidTris.size()));
    const TriangleMesh solidMesh = subMeshOfTriangles(mesh, solidTris);
    SharedMeshBvh solidBvh(solidMesh, options.medial.threads);
    if (pipelineNeedsBvh(options)) solidBvh.prefetch();
    const MeshSolid solidOfMesh(solidMesh);
    Result<ApproximateResult> solid =
        approximateRegions(solidMesh, options, log, solidBvh, solidOfMesh);
    if (!solid && solid.error() == kCancelled) return solid;
    if (solid) {
      res = std::move(*solid);
      std::vector<int> labels(mesh.triangles.size(), 0);
      for (std::size_t i = 0; i < solidTris.size(); ++i)
        labels[std::size_t(solidTris[i])] = res.triangleRegion[i];
      res.triangleRegion = std::move(labels);
      res.decomposition += "+sheets";
    } else {
      log("no solid regions (%s): all triangles as sheets", solid.error().c_str());
    }
  }
  if (res.ssvs.empty()) {  // no solid part: every triangle is covered as a sheet
    sheetTris.clear();
    for (int t = 0; t < mesh.numTriangles(); ++t) sheetTris.push_back(t);
  } else {
    sheetTris = sheetsNotCovered(mesh, sheetTris, res.ssvs,
                                 resolvedMinThickness(mesh, options.sheets), &res.triangleRegion);
  }
  std::vector<int> labels;
  const std::vector<SSV> thin = fitSheets(mesh, sheetTris, options.sheets, &labels);
  log("sheets: %d SSV(s) over %d triangle(s)", int(thin.size()), int(sheetTris.size()));
  const int offset = int(res.ssvs.size());
  for (std::size_t i = 0; i < sheetTris.size(); ++i)
    res.triangleRegion[std::size_t(sheetTris[i])] = offset + labels[i];
  for (const SSV& s : thin) {
    res.ssvs.push_back(s);
    FitResult f;
    f.ssv = s;
    res.fits.push_back(f);
  }
  return res;
}

}  // namespace

namespace {

Result<ApproximateResult> approximateInArena(const TriangleMesh& mesh,
                                             const ApproximateOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const StageLog log(options.progress);
  if (mesh.triangles.empty()) return Result<ApproximateResult>::failure("mesh has no triangles");
  // The mesh's BVH and solid (closedness, a soup's winding number), each made once for the
  // stages that need them (the tree from the start, beside the solid's serial steps); with
  // sheets the pipeline runs on the other triangles, which have their own solid and tree, and
  // this solid goes before it.
  SharedMeshBvh bvh(mesh, options.medial.threads);
  const bool errorNeedsBvh = options.error.computeHausdorff || options.error.computeUnion;
  if (errorNeedsBvh) bvh.prefetch();
  std::optional<MeshSolid> solid(std::in_place, mesh);
  const std::vector<char> sheet =
      options.coverSheets ? sheetTriangles(*solid, options.sheets) : std::vector<char>{};
  const bool anySheet = std::find(sheet.begin(), sheet.end(), char(1)) != sheet.end();
  if (anySheet) solid.reset();
  if (!anySheet && pipelineNeedsBvh(options)) bvh.prefetch();
  Result<ApproximateResult> res = anySheet ? approximateWithSheets(mesh, options, sheet, log)
                                           : approximateRegions(mesh, options, log, bvh, *solid);
  if (!res) return res;
  const auto keepGoing = [&](const char* stage, double fraction) {
    return !options.onProgress || options.onProgress(stage, fraction);
  };
  if (options.enclose) {
    if (!keepGoing("enclosure", 0.82)) return Result<ApproximateResult>::failure(kCancelled);
    log("enclosure of the mesh by %d SSVs", int(res->ssvs.size()));
    encloseStage(mesh, options, &*res);
  }
  log("error (%d samples per SSV)", options.error.samplesPerSSV);
  if (!keepGoing("error", 0.85)) return Result<ApproximateResult>::failure(kCancelled);
  res->error = computeError(mesh, res->ssvs, res->triangleRegion, options.error,
                            errorNeedsBvh ? bvh.get().get() : nullptr);
  log("done");
  if (!keepGoing("done", 1.0)) return Result<ApproximateResult>::failure(kCancelled);
  res->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace

Result<ApproximateResult> approximate(const TriangleMesh& mesh, const ApproximateOptions& options) {
  // Fewer workers than the calling thread's arena has: the whole run in an arena of that many,
  // so that every stage, also those that take all the arena's workers, keeps to the budget.
  const int threads = options.medial.threads;
  if (threads > 0 && threads < tbb::this_task_arena::max_concurrency()) {
    tbb::task_arena arena(threads);
    return arena.execute([&] { return approximateInArena(mesh, options); });
  }
  return approximateInArena(mesh, options);
}

}  // namespace ssv::approx
