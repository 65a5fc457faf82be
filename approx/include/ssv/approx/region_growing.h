#pragma once
/// \file
/// Region growing and region merging on the medial axis (Kim et al. §4.2). A region is a set of
/// medial points that is almost planar / linear, i.e. close to the medial axis of one SSV.
/// Every threshold is relative to the mesh's bounding-box diagonal D (α is a fraction).

#include <vector>

#include "ssv/approx/medial_axis.h"

namespace ssv::approx {

struct RegionGrowingOptions {
  /// ε: bound on MSE(R′), expressed as the RMS distance of the region's medial points to their
  /// least-squares plane P′ (√λ₃ of the covariance), / D. Default 0.012.
  double epsilon = 0.012;
  /// γ: bound on d(x′, P′), the distance of the candidate point to P′, / D. Default 0.025.
  double gamma = 0.025;
  /// α: bound on A_r(BR′), the uncovered fraction of the bounding rectangle BR′ of R′
  /// projected on P′ (axes = first two eigenvectors). Default 0.45.
  double alpha = 0.45;
  /// β: bound on ME(R′_sph), the mean deviation of the region's medial balls from the balls of
  /// the single SSV approximating them, / D. See RegionMoments::ballError. Default 0.02.
  double beta = 0.02;
  /// Raster cell of the covered-area estimate of A_r, in grid cells. Default 1.5 (projected
  /// lattice points of a 1–3 cells thick medial sheet cover every raster cell of this size).
  double rasterCell = 1.5;
  /// Allowance for the discretisation, in grid cells h, added to the ε and β bounds: the
  /// discrete medial axis is 1–3 cells thick, which alone gives an RMS spread of ≈ 0.7 h
  /// in position and radius. Default 1.0.
  double cellAllowance = 1.0;
  /// Run the region merging pass after growing. Default true.
  bool merge = true;
};

/// Incremental moments of a set of medial balls (centres x_i, radii r_i): n, Σx, Σxxᵀ, Σr,
/// Σr² (fast plane detection, Poppinga et al. 2008 / Hähnel et al. 2003). Positions are taken
/// relative to `origin` to limit cancellation.
struct RegionMoments {
  Vec3 origin = Vec3::Zero();
  double n = 0.0;
  Vec3 sum = Vec3::Zero();
  Mat3 sumOuter = Mat3::Zero();
  double sumR = 0.0, sumR2 = 0.0;

  void add(const Vec3& x, double r);
  void add(const RegionMoments& o);  ///< union of disjoint sets (origins may differ)
  Vec3 mean() const;
  Mat3 covariance() const;
  /// Eigen-decomposition of the covariance: eigenvalues descending in `values`, unit
  /// eigenvectors in the columns of `vectors` (column 2 = normal of P′).
  void principalAxes(Vec3* values, Mat3* vectors) const;
  /// MSE(R′) as an RMS distance: √λ₃ (the mean squared distance to the best plane is λ₃).
  double planeRms() const;
  /// ME(R′_sph): the SSV approximating the region's balls has its core in P′ (the region's
  /// projection) and radius r̂ = mean r_i (eq. (1) applied to the balls). Replacing ball i by
  /// the SSV ball at its projection moves its surface by at most |n·(x_i − μ)| + |r_i − r̂|;
  /// ME is the RMS form of the mean of that bound: √λ₃ + std(r).
  double ballError() const;
};

/// The three shape measures of a point set, computed from scratch (merging, tests).
struct RegionMeasures {
  double planeRms = 0.0;   ///< √λ₃, mesh units
  double uncovered = 0.0;  ///< A_r(BR′) ∈ [0,1]
  double ballError = 0.0;  ///< ME, mesh units
};

/// A_r of `points` (indices into ma) in the frame (mean, e1, e2) of their own PCA, with a
/// raster of `rasterCell` × h.
double uncoveredFraction(const MedialAxis& ma, const std::vector<int>& points, double rasterCell);
RegionMeasures measureRegion(const MedialAxis& ma, const std::vector<int>& points,
                             double rasterCell);

struct RegionGrowingResult {
  std::vector<int> region;  ///< per medial point, 0..regionCount−1
  int regionCount = 0;
  int grownCount = 0;       ///< regions before merging
};

/// §4.2 region growing: seeds in decreasing medial-ball radius (ties: lower index); a region
/// takes candidates from its FIFO neighbour list L_N while MSE(R′) < ε, d(x′,P′) < γ,
/// A_r(BR′) < α and ME(R′_sph) < β (ε and β each plus cellAllowance·h), inserting the accepted point's neighbours into L_N; then
/// (options.merge) mergeRegions. `diagonal` = D of the mesh.
RegionGrowingResult growRegions(const MedialAxis& ma, double diagonal,
                                const RegionGrowingOptions& options = {});

/// §4.2 region merging: neighbouring regions (26-adjacent medial points) merge when the union
/// satisfies the MSE, A_r and ME bounds; cheapest first (smallest max of the three
/// measure/threshold ratios; ties by labels), repeated until no pair qualifies. Relabels
/// `region` to 0..count−1 in order of first point; returns count.
int mergeRegions(const MedialAxis& ma, double diagonal, const RegionGrowingOptions& options,
                 std::vector<int>& region);

}  // namespace ssv::approx
