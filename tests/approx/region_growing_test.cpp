// Region growing / merging constraints on the medial axis (region_growing.cpp,
// region_merging.cpp).
#include "ssv/approx/region_growing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ssv/geometry/mesh_primitives.h"
#include "ssv/geometry/random.h"

namespace ssv::approx {
namespace {

TEST(RegionMoments, IncrementalMatchesDirect) {
  Rng rng(11);
  RegionMoments a, b, u;
  std::vector<Vec3> pts;
  for (int i = 0; i < 50; ++i) {
    const Vec3 x(rng.uniform(-1, 1) + 100, 2 * rng.uniform(-1, 1), 0.1 * rng.uniform(-1, 1));
    pts.push_back(x);
    (i < 20 ? a : b).add(x, 1.0 + 0.01 * i);
    u.add(x, 1.0 + 0.01 * i);
  }
  a.add(b);
  Vec3 mean = Vec3::Zero();
  for (const Vec3& x : pts) mean += x / 50.0;
  Mat3 cov = Mat3::Zero();
  for (const Vec3& x : pts) cov += (x - mean) * (x - mean).transpose() / 50.0;
  EXPECT_TRUE(a.mean().isApprox(mean, 1e-12));
  EXPECT_TRUE(a.covariance().isApprox(cov, 1e-9));
  EXPECT_TRUE(u.covariance().isApprox(cov, 1e-9));
  Vec3 values;
  Mat3 axes;
  a.principalAxes(&values, &axes);
  EXPECT_NEAR(a.planeRms(), std::sqrt(values[2]), 1e-12);
  EXPECT_GE(values[0], values[1]);
  EXPECT_GE(values[1], values[2]);
  EXPECT_GT(std::abs(axes.col(2).z()), 0.9);  // the thin axis is z
}

MedialAxis gridPoints(const std::vector<Vec3>& pts, double h) {
  MedialAxis ma;
  ma.grid.cellSize = h;
  ma.points = pts;
  ma.radius.assign(pts.size(), 1.0);
  ma.neighbors.assign(pts.size(), {});
  return ma;
}

TEST(RegionGrowing, UncoveredFractionOfSquareVersusL) {
  std::vector<Vec3> square, ell;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      square.emplace_back(i, j, 0);
      if (i < 4 || j < 4) ell.emplace_back(i, j, 0);
    }
  const MedialAxis sq = gridPoints(square, 1.0), el = gridPoints(ell, 1.0);
  std::vector<int> all(square.size()), allL(ell.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = int(i);
  for (std::size_t i = 0; i < allL.size(); ++i) allL[i] = int(i);
  EXPECT_LT(uncoveredFraction(sq, all, 1.0), 0.1);
  EXPECT_GT(uncoveredFraction(el, allL, 1.0), 0.4);
}

MedialAxis axisOf(const TriangleMesh& m, int grid) {
  DistanceFieldOptions o;
  o.grid = grid;
  return computeMedialAxis(computeDistanceField(m, o));
}

TEST(RegionGrowing, CapsuleAxisIsOneRegion) {
  const TriangleMesh m = makeCapsule(Vec3(-1, 0, 0), Vec3(1, 0, 0), 0.35, 24, 6);
  const MedialAxis ma = axisOf(m, 48);
  const RegionGrowingResult r = growRegions(ma, m.bounds().diagonal());
  // Every medial point labelled; the big region holds nearly everything.
  std::vector<int> count(std::size_t(r.regionCount), 0);
  for (int l : r.region) {
    ASSERT_GE(l, 0);
    ++count[std::size_t(l)];
  }
  EXPECT_GE(*std::max_element(count.begin(), count.end()), int(0.9 * ma.size()));
}

TEST(RegionGrowing, BentTubeSplitsByUncoveredArea) {
  // An L of two capsules: one region cannot cover both legs (A_r of the L > α).
  const TriangleMesh m = concatenate(makeCapsule(Vec3(0, 0, 0), Vec3(2, 0, 0), 0.2, 24, 6),
                                     makeCapsule(Vec3(0, 0, 0), Vec3(0, 2, 0), 0.2, 24, 6));
  const MedialAxis ma = axisOf(m, 48);
  const RegionGrowingResult r = growRegions(ma, m.bounds().diagonal());
  EXPECT_GE(r.regionCount, 2);
  for (int reg = 0; reg < r.regionCount; ++reg) {
    std::vector<int> pts;
    for (int i = 0; i < ma.size(); ++i)
      if (r.region[std::size_t(i)] == reg) pts.push_back(i);
    RegionGrowingOptions o;
    EXPECT_LT(uncoveredFraction(ma, pts, o.rasterCell), o.alpha + 0.15);
  }
}

TEST(RegionGrowing, TighterBetaGivesMoreRegionsOnATaperedShape) {
  const TriangleMesh m = makeDumbbell(0.5, 0.2, 1.0, 24);
  const MedialAxis ma = axisOf(m, 40);
  RegionGrowingOptions loose, tight;
  loose.beta = 0.05;
  tight.beta = 0.005;
  tight.cellAllowance = 0.0;
  const double d = m.bounds().diagonal();
  EXPECT_GE(growRegions(ma, d, tight).regionCount, growRegions(ma, d, loose).regionCount);
}

}  // namespace
}  // namespace ssv::approx
