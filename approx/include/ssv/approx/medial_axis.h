#pragma once
/// \file
/// Simplified discrete medial axis from the distance field by the separation angle S_θ
/// (Foskey, Lin, Manocha 2003, "Efficient computation of a simplified medial axis"; Kim et al.
/// §4.1, Fig. 3: a larger θ gives a sparser, stabler axis).

#include <cstdint>
#include <vector>

#include "ssv/approx/distance_field.h"

namespace ssv::approx {

struct MedialAxisOptions {
  /// θ in degrees: a cell is medial when its separation angle S_θ ≥ θ. Default 60°.
  double separationAngleDeg = 60.0;
  /// Worker threads (0 = hardware concurrency). The result does not depend on it.
  int threads = 0;
};

/// The medial points (cells of the distance-field grid) with their medial balls.
struct MedialAxis {
  GridSpec grid;
  std::vector<Vec3> points;            ///< cell centres, mesh units
  std::vector<double> radius;          ///< medial-ball radius = distance to the surface
  std::vector<Vec3> closestPoint;      ///< the cell's closest surface point
  std::vector<std::int32_t> closestTriangle;
  std::vector<double> separationDeg;   ///< S_θ of the cell, degrees
  std::vector<std::int64_t> cell;      ///< linear grid cell index (increasing)
  std::vector<std::vector<int>> neighbors;  ///< 26-neighbour adjacency among medial points

  int size() const { return int(points.size()); }
};

/// Separation angle of every interior cell, in degrees (0 when no interior neighbour).
/// For cell c with centre x_c and closest point q_c and each interior 26-neighbour n, the pair
/// angle is ∠(q_c − x_c, q_n − x_c), the angle seen from x_c between the two closest points
/// (Foskey et al.'s S_θ with the neighbours' closest points as the second feature). A pair only
/// counts as far as the feature directions also diverge: the pair value is
/// min(∠(q_c − x_c, q_n − x_c), ∠(q_c − x_c, q_n − x_n)). The second term is ≈ 0 next to a
/// smooth surface, where the first term alone reaches 60° for cells closer than 0.8 h to the
/// surface; it is ≈ the first term across the medial axis. S_θ(c) = max over neighbours.
std::vector<double> separationAngles(const DistanceField& field, int threads = 0);

/// Cells with S_θ ≥ θ, in increasing cell order, with radii and 26-neighbour adjacency.
MedialAxis computeMedialAxis(const DistanceField& field, const MedialAxisOptions& options = {});

}  // namespace ssv::approx
