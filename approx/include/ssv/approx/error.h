#pragma once
/// \file
/// Approximation error of a set of SSVs against a mesh (Kim et al. eqs. 2–4), two-sided
/// Hausdorff distance and (optionally) volume IoU.

#include <vector>

#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"
#include "ssv/io/ssv_json.h"

namespace ssv::approx {

struct ErrorOptions {
  /// Surface samples per SSV for ε₂ and Hausdorff, scaled by area; at least minSamples each.
  int samplesPerSSV = 2000;
  int minSamples = 64;
  std::uint64_t seed = 1;
  bool computeIoU = false;
  int iouGrid = 96;  ///< voxels along the longest bbox axis for the IoU
};

/// `triangleRegion[t]` = index of the SSV approximating triangle t. A vertex belongs to the
/// region(s) of its triangles (counted once per region, as O_j in eq. 3).
io::ApproximationError computeError(const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                                    const std::vector<int>& triangleRegion,
                                    const ErrorOptions& options = {});

}  // namespace ssv::approx
