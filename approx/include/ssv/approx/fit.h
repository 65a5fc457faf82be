#pragma once
/// \file
/// Fitting one SSV to a surface region (Kim et al. §3.1): PCA of the region picks the SSV type
/// by how many eigenvalues are similar (one distinct → PSS... as PQP/Larsen et al.), the core is
/// placed on the principal axes, and the radius solves eq. (1): argmin_r Σ(d_i − r)² over the
/// region's vertices, i.e. r = mean d_i for a fixed core.

#include <vector>

#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

struct FitOptions {
  /// Two PCA standard deviations are "similar" when the smaller is at least this fraction of
  /// the larger. Default 0.5.
  double similarityRatio = 0.5;
  /// Force a type instead of choosing by PCA (−1 = choose).
  int forceKind = -1;
  /// Optimise the core's extent (segment length, rectangle size) to minimise the region error.
  bool optimizeExtent = true;
};

struct FitResult {
  SSV ssv;
  double epsilon1 = 0.0;  ///< mean |d_i − r| over the region's vertices
  Vec3 eigenvalues = Vec3::Zero();  ///< PCA variances, descending
};

/// Fits one SSV to the triangles `region` (indices into mesh.triangles; empty = whole mesh).
FitResult fitSSV(const TriangleMesh& mesh, const std::vector<int>& region,
                 const FitOptions& options = {});

}  // namespace ssv::approx
