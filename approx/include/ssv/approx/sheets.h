#pragma once
/// \file
/// Sheets: the parts of a triangle soup that enclose no volume (a leaf, a flag, a plane, a quad,
/// a one-sided wall) or enclose one thinner than a minimum thickness. They are found by the
/// generalized winding number (winding_number.h) on both sides of each triangle and covered by
/// thin SSVs (rectangles, or capsules and spheres where a part is that narrow) whose radius is
/// at least half the minimum thickness.

#include <vector>

#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

/// The default minimum thickness as a fraction of the bounding-box diagonal.
inline constexpr double kDefaultMinThicknessFraction = 0.005;

struct SheetOptions {
  /// Minimum thickness of the solid, mesh units: a triangle with no solid within half of it on
  /// either side is a sheet, and every sheet SSV is at least this thick (radius ≥ half of it).
  /// ≤ 0: kDefaultMinThicknessFraction times the bounding-box diagonal.
  double minThickness = 0.0;
  /// A sheet part is one SSV when its core rectangle is at least this much covered by the
  /// part's triangles (projected area / rectangle area, default 0.45: one triangle fills half its
  /// rectangle) and its vertices spread off the rectangle's plane by at most maxSpread minimum
  /// thicknesses (default 4: radius at most twice the minimum thickness); otherwise it is split in
  /// two.
  double minFill = 0.45;
  double maxSpread = 4.0;
  /// Most sheet SSVs (default 128): parts are split worst first while below it; more connected
  /// sheet pieces than this are grouped into this many by k-means of their vertices.
  int maxSSVs = 128;
  /// A connected piece (through shared vertices) whose vector area |Σ area · unit normal| (0
  /// for a closed surface, the area of the opening for an open one) is at least this fraction
  /// of its area is a sheet as a whole: a cup, a bowl, a box without a lid (default 0.15).
  double openRatio = 0.15;
};

/// The minimum thickness `options` means for `mesh` (mesh units, > 0 for a non-empty mesh).
double resolvedMinThickness(const TriangleMesh& mesh, const SheetOptions& options);

/// Per triangle: 1 when it is a sheet, i.e. its piece is wide open (SheetOptions::openRatio),
/// or the winding-number solid (|w| ≥ ½) contains neither point at half the minimum thickness
/// off its centroid along its normal; 0 otherwise (degenerate triangles: 0). All 0 for a
/// closed, consistently oriented mesh (isClosedConsistent), whose solid is the enclosed volume.
/// Deterministic.
std::vector<char> sheetTriangles(const TriangleMesh& mesh, const SheetOptions& options);

class MeshSolid;

/// sheetTriangles of solid.mesh() (the same triangles), with the solid's shared state.
std::vector<char> sheetTriangles(const MeshSolid& solid, const SheetOptions& options);

/// Thin SSVs covering `triangles` (indices into mesh.triangles, non-degenerate): every point of
/// those triangles lies inside one of them (each SSV contains the convex hull of its part's
/// vertices), and each has radius ≥ half the minimum thickness. `labels` (if given) gets, per
/// entry of `triangles`, the index of its SSV. Deterministic; empty `triangles`: no SSVs.
std::vector<SSV> fitSheets(const TriangleMesh& mesh, const std::vector<int>& triangles,
                           const SheetOptions& options, std::vector<int>* labels = nullptr);

}  // namespace ssv::approx
