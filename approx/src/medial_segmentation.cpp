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
#include <optional>
#include <numbers>
#include <queue>
#include <set>
#include <tuple>

#include "parallel_invoke.h"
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
void logStage(bool on, const char* fmt, ...) {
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

}  // namespace

namespace {

/// The surface regions of a non-empty medial axis: region growing (§4.2), each triangle to its
/// medial point (res.triangleMedial, remapped by `cutClass` when cuts come first), the surface
/// clean-up and (with a cap or mergeByError) the merging by the fits; compacted labels, one per
/// triangle (nullopt when the progress callback cancels). `medialGrown` receives the grown
/// region of every medial point.
std::optional<std::vector<int>> surfaceRegions(const TriangleMesh& mesh, const DistanceField& field,
                                const std::vector<int>& cutClass,
                                const MedialSegmentationOptions& options, double diag,
                                MedialSegmentationResult& res, std::vector<int>& medialGrown) {
  const bool talk = options.progress;
  const MedialAxis& ma = res.medialAxis;
  std::vector<int> labels;
  // The growing (serial, on the medial axis) beside the triangle mapping (parallel, on the
  // mesh and the field): independent steps.
  RegionGrowingResult grown;
  detail::parallelInvoke(
      options.threads, [&] { grown = growRegions(ma, diag, options.growing); },
      [&] { res.triangleMedial = mapTrianglesToMedial(mesh, field, ma); });
  res.grownRegions = grown.grownCount;
  res.mergedRegions = grown.regionCount;
  logStage(talk, "region growing: %d regions, %d after merging", grown.grownCount,
           grown.regionCount);
  if (!keepGoing(options, "triangle mapping", 0.7)) return std::nullopt;
  if (!cutClass.empty())
    remapTrianglesByCuts(options.preGrowthCuts, ma, cutClass, &res.triangleMedial);
  logStage(talk, "mapped %d triangles to medial points", mesh.numTriangles());
  labels.resize(mesh.triangles.size());
  for (std::size_t t = 0; t < labels.size(); ++t)
    labels[t] = grown.region[std::size_t(res.triangleMedial[t])];
  medialGrown = grown.region;  // labels medial points that own no triangle
  res.mappedRegions =
      cleanSurfaceRegions(mesh, labels, options.minRegionArea, options.smoothingPasses);
  logStage(talk, "mapping: %d surface regions", res.mappedRegions);
  if (!keepGoing(options, "merging", 0.8)) return std::nullopt;
  const int cap = options.maxSSVs > 0 ? options.maxSSVs : options.levelMaxSSVs;
  if ((cap > 0 && res.mappedRegions > cap) || options.mergeByError) {
    const double increase =
        options.mergeByError ? std::max(0.0, options.mergeIncrease) * diag : -1.0;
    const int n = reduceRegions(mesh, labels, cap, increase, options.fit, ma, res.triangleMedial,
                                options.threads);
    logStage(talk, "merging (at most %d, by error %s): %d -> %d regions", cap,
             options.mergeByError ? "on" : "off", res.mappedRegions, n);
  }
  compactLabels(labels);
  return labels;
}

/// Medial labels (into res.medialRegion): majority over owned triangles; else majority of the
/// grown region's triangles; else propagated from labelled neighbours (BFS in index order).
/// Returns per medial point the label histogram of the triangles it owns.
std::vector<std::map<int, int>> labelMedialPoints(const std::vector<int>& labels,
                                                  const std::vector<int>& medialGrown,
                                                  MedialSegmentationResult& res) {
  const MedialAxis& ma = res.medialAxis;
  const int M = ma.size();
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
  return owned;
}

/// §5.3: a medial point whose ball touches triangles of k > 1 regions is duplicated, one copy
/// per region; every copy of a point is adjacent to every copy of its neighbours.
void duplicateSharedMedialPoints(const MedialAxis& ma, const std::vector<std::map<int, int>>& owned,
                                 const std::vector<int>& medialRegion, Segmentation& seg) {
  const int M = ma.size();
  std::vector<int> firstCopy(static_cast<std::size_t>(M) + 1, 0);
  for (int m = 0; m < M; ++m) {
    const auto& h = owned[std::size_t(m)];
    firstCopy[std::size_t(m) + 1] = firstCopy[std::size_t(m)] + std::max<int>(1, int(h.size()));
    if (h.size() <= 1) {
      seg.medial.push_back(
          {ma.points[std::size_t(m)], ma.radius[std::size_t(m)], medialRegion[std::size_t(m)]});
    } else {
      for (const auto& kv : h)
        seg.medial.push_back({ma.points[std::size_t(m)], ma.radius[std::size_t(m)], kv.first});
    }
  }
  seg.medialNeighbors.assign(seg.medial.size(), {});
  for (int m = 0; m < M; ++m)
    for (int c = firstCopy[std::size_t(m)]; c < firstCopy[std::size_t(m) + 1]; ++c)
      for (int q : ma.neighbors[std::size_t(m)])
        for (int d = firstCopy[std::size_t(q)]; d < firstCopy[std::size_t(q) + 1]; ++d)
          seg.medialNeighbors[std::size_t(c)].push_back(d);
}

}  // namespace

Result<MedialSegmentationResult> segmentMedial(const TriangleMesh& mesh,
                                               const MedialSegmentationOptions& options,
                                               const MeshSolid* solid) {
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
  logStage(talk, "distance field: grid %d", options.grid);
  const DistanceField field = computeDistanceField(mesh, fo, solid);
  res.interiorCells = field.interiorCount();
  logStage(talk, "distance field: %dx%dx%d cells, %d interior", field.grid.nx, field.grid.ny,
           field.grid.nz, res.interiorCells);

  if (!keepGoing(options, "medial axis", 0.4)) return R::failure(kCancelled);
  MedialAxisOptions mo;
  mo.separationAngleDeg = options.separationAngleDeg;
  mo.threads = options.threads;
  res.medialAxis = computeMedialAxis(field, mo);
  std::vector<int> cutClass;  // §5.3 cuts before growing (sketch_cut.cpp)
  if (!options.preGrowthCuts.empty()) cutClass = separateMedialByCuts(options.preGrowthCuts, &res.medialAxis);
  const MedialAxis& ma = res.medialAxis;
  logStage(talk, "medial axis: %d points (separation angle >= %g deg)", ma.size(),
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
    logStage(talk, "no medial points (mesh too thin for the grid): one region per component");
    int n = 0;
    labels = connectedComponents(mesh, &n);
    res.triangleMedial.assign(mesh.triangles.size(), -1);
  } else {
    std::vector<int> medialGrown;
    std::optional<std::vector<int>> surface =
        surfaceRegions(mesh, field, cutClass, options, diag, res, medialGrown);
    if (!surface) return R::failure(kCancelled);
    labels = std::move(*surface);
    const std::vector<std::map<int, int>> owned = labelMedialPoints(labels, medialGrown, res);
    duplicateSharedMedialPoints(ma, owned, res.medialRegion, seg);
  }
  seg.triangleRegion = labels;
  seg.regionCount = 0;
  for (int l : labels) seg.regionCount = std::max(seg.regionCount, l + 1);
  logStage(talk, "segmentation: %d regions, %zu medial points (with duplicates)", seg.regionCount,
           seg.medial.size());
  return res;
}

}  // namespace ssv::approx
