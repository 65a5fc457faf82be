#pragma once
/// \file
/// A segmentation of a mesh into regions, with the medial axis points that support each region
/// (Kim et al. §4–5). Produced by medial-axis region growing and edited by sketch cut / merge.

#include <vector>

#include "ssv/geometry/types.h"

namespace ssv::approx {

/// A point of the (simplified, discrete) medial axis.
struct MedialPoint {
  Vec3 position = Vec3::Zero();  ///< cell centre, mesh units
  double radius = 0.0;           ///< medial-ball radius = distance to the surface
  int region = -1;               ///< region label, −1 = unassigned
};

/// Labelled medial points as parallel arrays (the `.ssv.json` "medial_axis" object).
struct MedialAxisData {
  std::vector<Vec3> points;    ///< mesh units
  std::vector<double> radius;  ///< medial-ball radius per point
  std::vector<int> region;     ///< SSV index per point, −1 = unassigned
};

struct Segmentation {
  std::vector<int> triangleRegion;  ///< region label per triangle, 0..regionCount−1
  int regionCount = 0;
  std::vector<MedialPoint> medial;               ///< medial points (duplicates allowed, §5.3)
  std::vector<std::vector<int>> medialNeighbors;  ///< 26-neighbour adjacency into `medial`
};

}  // namespace ssv::approx
