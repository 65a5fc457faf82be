#pragma once
/// \file
/// Enclosing fits: the SSVs' union grown until it covers the whole mesh surface (every point of
/// every triangle), for motion planners that need a conservative collision shape.

#include <vector>

#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

struct EncloseOptions {
  /// A (sub)triangle whose longest edge exceeds this fraction of the bbox diagonal is split in
  /// four before an SSV is grown over it whole (a smaller piece costs less volume).
  double splitEdge = 2e-4;
  int maxDepth = 12;  ///< subdivision levels at most per triangle
  /// Extra radius added to every grown SSV, as a fraction of the diagonal (rounding headroom).
  double margin = 1e-9;
  /// SSVs that may be added over parts of the mesh far outside the input's union (a new small
  /// SSV over a bump costs less volume than growing a large SSV's whole surface out to it);
  /// −1 = as many as the input has, 0 = radii only. Default −1.
  int maxAdded = -1;
  /// Volumes tried per SSV when its core moves to the smallest SSV holding the pieces only it
  /// holds (a pattern search); 0 = cores fixed. Default 150.
  int moveEvaluations = 150;
  int movePasses = 2;  ///< rounds of moving every core, then shrinking the radii. Default 2.
  /// A triangle is far outside when a corner or its centroid lies farther than this fraction
  /// of the diagonal outside every SSV (the input's at their radii, added ones as enclosed).
  /// Default 0.005.
  double farOutside = 0.005;
  /// … and deeper than this share of the growth the enclosure gave the SSV nearest there (the
  /// parts that set the grown radii). Default 0.5.
  double forcingShare = 0.5;
  int rounds = 4;  ///< rounds of adding SSVs at most (each over the far parts left). Default 4.
  int addPerRound = 8;  ///< clusters fitted per round at most (largest first). Default 8.
  /// Cells along the longest axis of the grid on which the union's volumes are compared (the
  /// enclosed union contains the mesh, so a smaller union is a higher IoU). Default 64.
  int volumeGrid = 64;
};

struct EncloseResult {
  /// The union contains every mesh triangle: the input's SSVs (same order and kinds; radii
  /// grown, cores moved when moveEvaluations > 0), then the `added` ones.
  std::vector<SSV> ssvs;
  int grown = 0;             ///< input SSVs whose radius grew
  int added = 0;             ///< SSVs added after the input's (ssvs.size() − input size)
  double volumeAdded = 0.0;  ///< Σ of the growth steps' volume increases (before shrinking)
  /// The check after growing: max(0, min_j sd_j(x)) over every triangle's corners, edge
  /// midpoints and centroid (mesh units; 0 up to rounding).
  double worstUncovered = 0.0;
};

/// Grows radii until every triangle of `mesh` lies in the union of the SSVs: each triangle (or,
/// when no SSV holds it whole, each piece of its 4-way subdivision down to splitEdge) must have
/// all its corners inside one SSV — SSVs are convex, so that SSV then contains the whole piece;
/// when none does, the SSV whose radius needs the smallest volume increase to hold the corners
/// is grown to (the corners' largest core distance + margin). Triangles in index order, pieces
/// depth first. Then each radius, largest SSV first, shrinks to the least that still holds the
/// pieces no other SSV holds (growth that later growth made redundant is taken back; never
/// below min(its radius, 1e-3 · diagonal)). Then, movePasses times, each core (largest SSV
/// first) moves to where the least radius holding the pieces only it holds gives the smallest
/// SSV, and the radii shrink again: every piece stays inside an SSV throughout.
///
/// Then, while maxAdded allows (at most `rounds` rounds): the triangles far outside
/// (farOutside, forcingShare) are clustered by shared vertices, the addPerRound clusters with
/// the largest Σ area · depth get one SSV each (fitSSV, type by PCA), and the enclosure above
/// is redone from the input's SSVs with them; the batch is kept when the union's volume (cells
/// of a volumeGrid grid over the first enclosure's bounds) falls, each new SSV then dropped
/// again when the union is no larger without it; else each one alone is kept when it lowers
/// the volume. Deterministic. Requires ssvs non-empty.
EncloseResult encloseMesh(const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                          const EncloseOptions& options = {});

}  // namespace ssv::approx
