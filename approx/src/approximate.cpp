// The approximation pipeline: regions (components / given / k-means / medial) → one SSV per
// region (fitSSV) → error (computeError).
#include "ssv/approx/approximate.h"

#include <chrono>
#include <cstdio>
#include <string>

namespace ssv::approx {

const char* methodName(RegionMethod m) {
  switch (m) {
    case RegionMethod::kComponents: return "components";
    case RegionMethod::kGiven: return "given";
    case RegionMethod::kMedial: return "medial";
    case RegionMethod::kKMeans: return "kmeans";
  }
  return "?";
}

Result<ApproximateResult> approximate(const TriangleMesh& mesh, const ApproximateOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto progress = [&](const char* fmt, auto... args) {
    if (!options.progress) return;
    std::fprintf(stderr, "[ssv approximate] ");
    std::fprintf(stderr, fmt, args...);
    std::fprintf(stderr, "\n");
  };
  if (mesh.triangles.empty()) return Result<ApproximateResult>::failure("mesh has no triangles");

  std::vector<int> labels;
  int regionCount = 0;
  std::optional<io::MedialAxisData> medialAxis;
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
      for (std::size_t t = 0; t < labels.size(); ++t) {
        if (labels[t] < 0) {
          return Result<ApproximateResult>::failure("regions: negative label " +
                                                    std::to_string(labels[t]) + " at triangle " +
                                                    std::to_string(t));
        }
      }
      regionCount = compactLabels(labels);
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
    case RegionMethod::kMedial: {
      MedialSegmentationOptions mo = options.medial;
      mo.progress = mo.progress || options.progress;
      mo.stage = MedialStage::kFull;
      Result<MedialSegmentationResult> seg = segmentMedial(mesh, mo);
      if (!seg.ok()) return Result<ApproximateResult>::failure(seg.error());
      labels = seg->segmentation.triangleRegion;
      regionCount = seg->segmentation.regionCount;
      if (labels.size() != mesh.triangles.size() || regionCount < 1) {
        return Result<ApproximateResult>::failure("medial segmentation returned no regions");
      }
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
  progress("fitting %d region(s)", regionCount);
  for (int j = 0; j < regionCount; ++j) {
    res.fits.push_back(fitSSV(mesh, regions[static_cast<std::size_t>(j)], fit));
    res.ssvs.push_back(res.fits.back().ssv);
    if (options.progress && regionCount >= 20 && (j + 1) % 10 == 0) {
      progress("fitted %d/%d", j + 1, regionCount);
    }
  }
  progress("error (%d samples per SSV)", options.error.samplesPerSSV);
  res.error = computeError(mesh, res.ssvs, res.triangleRegion, options.error);
  res.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return res;
}

}  // namespace ssv::approx
