#pragma once
/// \file
/// The approximation pipeline: mesh → regions → one SSV per region → error.

#include <string>
#include <vector>

#include "ssv/approx/error.h"
#include "ssv/approx/fit.h"
#include "ssv/geometry/triangle_mesh.h"
#include "ssv/io/ssv_json.h"

namespace ssv::approx {

enum class RegionMethod {
  kComponents,  ///< one region per connected component
  kGiven,       ///< regions supplied by the caller (--regions)
  kMedial,      ///< medial-axis region growing (Kim et al. §4), the default once available
  kKMeans,      ///< baseline: k-means of vertices
};

struct ApproximateOptions {
  RegionMethod method = RegionMethod::kComponents;
  std::vector<int> givenRegions;  ///< for kGiven: one label per triangle
  FitOptions fit;
  ErrorOptions error;
  bool progress = false;  ///< print stage progress on stderr
};

struct ApproximateResult {
  std::vector<SSV> ssvs;
  std::vector<int> triangleRegion;  ///< index into ssvs per triangle
  io::ApproximationError error;
  double seconds = 0.0;
};

/// Runs the pipeline on a prepared (closed, oriented) mesh.
Result<ApproximateResult> approximate(const TriangleMesh& mesh, const ApproximateOptions& options);

/// Connected components through shared edges: label per triangle, labels 0..n−1 ordered by
/// first triangle.
std::vector<int> connectedComponents(const TriangleMesh& mesh, int* count = nullptr);

}  // namespace ssv::approx
