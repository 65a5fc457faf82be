// Simplified medial axis by separation angle (medial_axis.cpp).
#include "ssv/approx/medial_axis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ssv/geometry/mesh_primitives.h"

namespace ssv::approx {
namespace {

DistanceField fieldOf(const TriangleMesh& m, int grid) {
  DistanceFieldOptions o;
  o.grid = grid;
  return computeDistanceField(m, o);
}

TEST(MedialAxis, SlabAxisIsTheMidPlane) {
  const TriangleMesh m = makeRoundedSlab(2.0, 1.5, 0.25, 24);
  const DistanceField f = fieldOf(m, 48);
  const MedialAxis ma = computeMedialAxis(f);
  ASSERT_GT(ma.size(), 100);
  const double h = f.grid.cellSize;
  int full = 0;
  for (int i = 0; i < ma.size(); ++i) {
    EXPECT_LT(std::abs(ma.points[std::size_t(i)].z()), 1.6 * h);
    // Beyond the rectangle's rim (up to ~2 cells diagonally) the balls shrink.
    EXPECT_GT(ma.radius[std::size_t(i)], 0.25 - 3.0 * h);
    full += ma.radius[std::size_t(i)] > 0.25 - h;
    EXPECT_LT(ma.radius[std::size_t(i)], 0.25 + 1e-9);
    EXPECT_GE(ma.separationDeg[std::size_t(i)], 60.0);
  }
  EXPECT_GT(full, ma.size() * 3 / 4);
}

TEST(MedialAxis, NoNoiseNextToAFlatFace) {
  // A box's medial axis has no points near the middle of its faces.
  const TriangleMesh m = makeBox(Vec3::Zero(), Vec3(1.0, 0.6, 0.4));
  const DistanceField f = fieldOf(m, 40);
  const MedialAxis ma = computeMedialAxis(f);
  for (int i = 0; i < ma.size(); ++i) {
    const Vec3& p = ma.points[std::size_t(i)];
    const bool nearTopCentre = std::abs(p.x()) < 0.3 && std::abs(p.y()) < 0.1 && p.z() > 0.25;
    EXPECT_FALSE(nearTopCentre) << p.transpose();
  }
}

TEST(MedialAxis, LargerAngleGivesASubset) {
  const TriangleMesh m = makeDumbbell(0.5, 0.2, 1.0, 24);
  const DistanceField f = fieldOf(m, 40);
  MedialAxisOptions o;
  int prev = 1 << 30;
  std::vector<std::int64_t> prevCells;
  for (double theta : {30.0, 60.0, 100.0, 140.0}) {
    o.separationAngleDeg = theta;
    const MedialAxis ma = computeMedialAxis(f, o);
    EXPECT_LE(ma.size(), prev) << theta;
    if (!prevCells.empty()) {
      EXPECT_TRUE(std::includes(prevCells.begin(), prevCells.end(), ma.cell.begin(), ma.cell.end()));
    }
    prev = ma.size();
    prevCells = ma.cell;
  }
  EXPECT_GT(prev, 0);
}

TEST(MedialAxis, AdjacencyIsSymmetric26Neighbourhood) {
  const TriangleMesh m = makeCapsule(Vec3(-1, 0, 0), Vec3(1, 0, 0), 0.3, 24, 6);
  const MedialAxis ma = computeMedialAxis(fieldOf(m, 40));
  ASSERT_GT(ma.size(), 10);
  for (int i = 0; i < ma.size(); ++i)
    for (int j : ma.neighbors[std::size_t(i)]) {
      const Vec3 d = (ma.points[std::size_t(i)] - ma.points[std::size_t(j)]) / ma.grid.cellSize;
      EXPECT_LE(d.cwiseAbs().maxCoeff(), 1.0 + 1e-9);
      const auto& back = ma.neighbors[std::size_t(j)];
      EXPECT_TRUE(std::binary_search(back.begin(), back.end(), i));
    }
}

}  // namespace
}  // namespace ssv::approx
