#pragma once
/// \file
/// Fitting one SSV to a surface region (Kim et al. §3.1): PCA of the region picks the SSV type
/// by how many eigenvalues are similar (one distinct → PSS... as PQP/Larsen et al.), the core is
/// placed on the principal axes, and the radius solves eq. (1): argmin_r Σ(d_i − r)² over the
/// region's vertices, i.e. r = mean d_i for a fixed core.
///
/// Method (fitSSV):
///  1. PCA, area-weighted over the region's triangles: mean and covariance of the uniform
///     distribution on the surface (closed form per triangle, Gottschalk's OBB-tree moments),
///     so that uneven tessellation does not bias the axes as raw vertex PCA does. A region of
///     zero area falls back to vertex PCA. Axes u1, u2, u3 by decreasing variance, signs fixed
///     deterministically (largest |component| positive, u3 = u1 × u2).
///  2. Type: with standard deviations σ1 ≥ σ2 ≥ σ3, "similar" means σ_small ≥ similarityRatio ·
///     σ_large. The lengths fall into groups of similar ones: one group (σ3 ~ σ1) → PSS;
///     one long and two similar short (σ3 ~ σ2, σ2 ≁ σ1) → LSS; otherwise (two similar long and
///     one short — a slab — or three distinct lengths) → RSS. A chain σ1 ~ σ2 ~ σ3 with σ3 ≁ σ1
///     goes to the closer pair. When some ratio lies within `ambiguityBand` of the threshold
///     (ρ·band ≤ ratio ≤ ρ/band) and `tryAllWhenAmbiguous` is set, all three types are fitted
///     and the one with the lowest objective wins, where a more complex type (PSS < LSS < RSS)
///     must beat a simpler one by more than `complexityMargin` (relative; `rectOverLineMargin`
///     for a narrow RSS against an LSS): the richer families contain the poorer ones, so without a
///     margin RSS would always win by a hair.
///  3. Core on the principal axes through the mean, with free parameters
///     PSS: centre (3); LSS: endpoints t0, t1 along u1 and the axis offset along u2, u3 (4);
///     RSS: extents [s0,s1] along u1, [t0,t1] along u2 and the offset along the normal u3 (5).
///     For every candidate core the radius is re-solved in closed form by eq. (1) (r = mean of
///     the vertex–core distances), and the objective is the region's own error
///         J = ½(ε₁ + ε₂),  ε₁ = mean_i |d_i − r|  (eq. 3 restricted to the region),
///         ε₂ = area-weighted mean over a fixed stratified sample of the SSV surface of the
///              distance to the nearest region vertex (eq. 4 restricted to the region).
///     ε₂ is what stops a core from growing where there are no vertices (ε₁ alone is flat
///     there). The sample is a deterministic function of the SSV (grids on the cylinder / slab
///     faces, a Fibonacci sphere on the caps) so J is continuous in the parameters. J is
///     minimised by Nelder–Mead (deterministic, two restarts from the best vertex) starting from
///     the bounding extents shrunk by the PCA thickness. Large regions use a strided subset of
///     at most `maxObjectiveVertices` vertices inside the loop; the final radius and ε₁ use all
///     vertices.
///  Medial prior (fitSSV with MedialBalls, used by the medial pipeline): the region is the
///  surface part around a piece of the medial axis (§4), so the SSV's core should lie on that
///  piece. Then the frame is the PCA of the medial centres (weighted by ball radius), the type
///  is chosen from the extents of the swept shape (medial extent + 2·mean ball radius per axis,
///  as the σ of a uniform segment of that length, same rules as above), the core starts at the
///  medial extents and Nelder–Mead keeps every core parameter inside the box of the medial
///  centres (in that frame), so the optimiser cannot slide the core onto the surface (a thin
///  surface-hugging SSV leaves the volume empty). The radius is still eq. (1) over the
///  region's vertices and the objective is still J. The surface-only fit is computed as well
///  and replaces the medial one when the latter's J is more than `medialTolerance` worse (the
///  region's medial points then do not describe its surface; e.g. pieces absorbed by the
///  surface clean-up), unless it is much thinner (`medialMinRadiusRatio`: a shell on the
///  surface). The core's offsets across it (PSS centre, RSS normal offset; not an LSS's axis)
///  stay near the medial centres' weighted mean (`medialCoreBand`).
///  Everything is deterministic (fixed iteration order, no randomness).

#include <vector>

#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

struct FitOptions {
  /// Two PCA standard deviations are "similar" when the smaller is at least this fraction of
  /// the larger. Default 0.5.
  double similarityRatio = 0.5;
  /// Force a type instead of choosing by PCA (−1 = choose; else static_cast<int>(SSVKind)).
  int forceKind = -1;
  /// Optimise the core's extent (segment length, rectangle size) to minimise the region error.
  /// When false the core spans the PCA extents shrunk by the PCA thickness (the start point).
  bool optimizeExtent = true;
  /// When a PCA ratio is near the threshold, fit all three types and keep the best (see file doc).
  bool tryAllWhenAmbiguous = true;
  /// Ratios in [ρ·band, ρ/band] count as ambiguous. Default 0.75.
  double ambiguityBand = 0.75;
  /// Relative improvement of J a more complex type needs over a simpler one. Default 5 %.
  double complexityMargin = 0.05;
  /// Relative improvement of J a narrow RSS (short edge below its radius) needs over an LSS
  /// (replaces complexityMargin for that pair). Larger because a bent tube (e.g. an arc of a
  /// torus) is fitted a little better by a narrow rectangle lying in the plane of the bend
  /// than by a capsule — by 5–9 % on the 45° arcs of the R = 1, r = 0.25 torus — yet is a
  /// capsule. Wider rectangles keep complexityMargin. Default 15 %.
  double rectOverLineMargin = 0.15;
  /// Vertices used inside the optimisation loop (strided subset of larger regions). Default 1000
  /// (3000 vertices and 400 evaluations gave the same ε/diag to within 0.003 % of the diagonal
  /// on the eight meshes of the README table, at twice the fitting time).
  int maxObjectiveVertices = 1000;
  /// Nelder–Mead objective evaluations per type (all restarts together). Default 200.
  int maxEvaluations = 200;
  /// Vertices in the nearest-vertex tree of ε₂ inside the loop (strided subset). Default 1000.
  int maxTreeVertices = 1000;
  /// Use the medial prior when medial balls are given (see file doc). Default true.
  bool useMedial = true;
  /// With the medial prior, the surface-only fit is computed too and wins when the medial
  /// fit's J exceeds it by more than this fraction (∞ = always the medial fit). Default 0.3.
  double medialTolerance = 0.3;
  /// ... except when the surface-only fit's radius is below this fraction of the medial fit's:
  /// then it is a shell on the region's surface (a flat RSS on one face of a block), which
  /// eq. (1) and ε favour but which holds none of the volume. 0 = off. Default 0.5.
  double medialMinRadiusRatio = 0.5;
  /// With the medial prior, a PSS centre and an RSS's offset along its normal stay within this
  /// many (radius-weighted) standard deviations of the medial centres about their mean, inside
  /// their box (the medial sheets of a block reach its convex edges, and a core slid there hugs
  /// one face); extents along the core keep the whole box. 0 = the whole box. Default 1.
  /// LSS axes are not banded: the rings of the tori50 stack depend on millimetres of their fit
  /// (with the band, every tested tori50 seed fell over); two crossing capsules come out as two
  /// LSS through the merging's capsule tolerance instead (MedialSegmentationOptions::mergeIncrease).
  double medialCoreBand = 1.0;
};

/// Medial balls supporting a region (centres and radii, mesh units): the medial points its
/// triangles map to (Kim et al. §4.2 mapping). radii.size() == centers.size().
struct MedialBalls {
  std::vector<Vec3> centers;
  std::vector<double> radii;
};

struct FitResult {
  SSV ssv;
  double epsilon1 = 0.0;  ///< mean |d_i − r| over the region's vertices
  Vec3 eigenvalues = Vec3::Zero();  ///< PCA variances, descending
  Mat3 axes = Mat3::Identity();     ///< frame axes u1, u2, u3 as columns (medial PCA with the prior)
  Vec3 mean = Vec3::Zero();         ///< area-weighted centroid of the region
  double objective = 0.0;  ///< J = ½(ε₁ + ε₂) of the chosen SSV (ε₂ from the stratified sample)
  SSVKind pcaKind = SSVKind::kPoint;  ///< the type PCA alone chose
  bool ambiguous = false;             ///< PCA ratios near the threshold (all types were tried)
  int evaluations = 0;                ///< objective evaluations spent
  bool medialPrior = false;           ///< the medial prior set frame, type and core bounds
};

/// Fits one SSV to the triangles `region` (indices into mesh.triangles; empty = whole mesh).
/// Coordinates in the mesh's units; the region's vertices are the distinct vertices of its
/// triangles.
FitResult fitSSV(const TriangleMesh& mesh, const std::vector<int>& region,
                 const FitOptions& options = {});

/// As above with the region's medial balls as prior (file doc); empty `medial` = no prior.
FitResult fitSSV(const TriangleMesh& mesh, const std::vector<int>& region,
                 const MedialBalls& medial, const FitOptions& options = {});

/// Whether fitSSV(mesh, region, medial, options) is the comparison of two fits (medial prior
/// given and used, finite medialTolerance): then it equals chooseMedialFit(fitSSV(mesh, region,
/// medial, o), fitSSV(mesh, region, {}, o), options) with o = options but an infinite
/// medialTolerance, and the two fits can run in parallel.
bool fitComparesMedial(const MedialBalls& medial, const FitOptions& options);

/// The medial fit unless its J exceeds the surface-only fit's by more than
/// options.medialTolerance (evaluations summed in both).
FitResult chooseMedialFit(FitResult withPrior, FitResult without, const FitOptions& options);

/// The type PCA picks for standard deviations σ (descending) under `similarityRatio`
/// (rules in the file doc). `*ambiguous` (optional) says whether a ratio is within `band`.
SSVKind chooseKindByPCA(const Vec3& sigma, double similarityRatio, double band = 0.75,
                        bool* ambiguous = nullptr);

/// Radius by eq. (1) for the given core: mean distance of `points` to the core (0 if empty).
double fitRadius(const SSV& core, const std::vector<Vec3>& points);

}  // namespace ssv::approx
