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
};

struct EncloseResult {
  std::vector<SSV> ssvs;     ///< radii grown so that the union contains every mesh triangle
  int grown = 0;             ///< SSVs whose radius grew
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
/// below min(its radius, 1e-3 · diagonal)). Cores are unchanged; deterministic. Requires ssvs
/// non-empty.
EncloseResult encloseMesh(const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                          const EncloseOptions& options = {});

}  // namespace ssv::approx
