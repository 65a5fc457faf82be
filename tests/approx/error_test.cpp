// Tests for computeError: hand-computed ε₁, ε₂, ε, Hausdorff and IoU cases.
#include "ssv/approx/error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ssv/geometry/mesh_primitives.h"

namespace ssv::approx {
namespace {

TEST(ComputeError, ExactSphereHasOnlyTessellationError) {
  const double R = 1.5;
  const TriangleMesh mesh = makeIcosphere(Vec3(0.5, 0, -1), R, 4);
  const std::vector<int> regions(mesh.triangles.size(), 0);
  const io::ApproximationError e = computeError(mesh, {PointSSV{Vec3(0.5, 0, -1), R}}, regions);
  // Every vertex lies on the sphere: ε₁ is zero up to rounding.
  EXPECT_LT(e.epsilon1, 1e-12);
  // A surface point is at most the circumradius ρ = e/√3 of its triangle (e = longest edge)
  // from a vertex (plus the tiny bulge), so ε₂ < ρ; the sphere bulges at most the sagitta
  // R − √(R² − ρ²) beyond the triangles, which bounds the Hausdorff distance.
  double maxEdge = 0.0;
  for (const auto& f : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      maxEdge = std::max(maxEdge, (mesh.vertices[static_cast<std::size_t>(f[static_cast<std::size_t>(k)])] -
                                   mesh.vertices[static_cast<std::size_t>(f[static_cast<std::size_t>((k + 1) % 3)])])
                                      .norm());
    }
  }
  const double rho = maxEdge / std::sqrt(3.0);
  EXPECT_GT(e.epsilon2, 0.0);
  EXPECT_LT(e.epsilon2, rho);
  EXPECT_DOUBLE_EQ(e.epsilon, 0.5 * (e.epsilon1 + e.epsilon2));
  EXPECT_GT(e.hausdorff, 0.0);
  EXPECT_LT(e.hausdorff, (R - std::sqrt(R * R - rho * rho)) * 1.01);
  EXPECT_NEAR(e.bboxDiagonal, 2.0 * R * std::sqrt(3.0), 1e-3);
  EXPECT_FALSE(e.iou.has_value());
}

TEST(ComputeError, LargerRadiusShiftsEpsilonOneExactly) {
  const double R = 1.0, delta = 0.05;
  const TriangleMesh mesh = makeIcosphere(Vec3::Zero(), R, 3);
  const std::vector<int> regions(mesh.triangles.size(), 0);
  const io::ApproximationError e = computeError(mesh, {PointSSV{Vec3::Zero(), R + delta}}, regions);
  EXPECT_NEAR(e.epsilon1, delta, 1e-12);
  // Every sample is ≥ δ from every vertex, and the vertices are δ inside the SSV.
  EXPECT_GE(e.epsilon2, delta - 1e-12);
  EXPECT_GE(e.hausdorff, delta - 1e-12);
  EXPECT_LT(e.hausdorff, delta + 0.01);
}

TEST(ComputeError, ShiftedCentreGivesHalfTheShift) {
  // Vertices uniform on the unit sphere, SSV centre moved by δ: |d − R| ≈ δ|cos θ|, whose
  // mean over the sphere is δ/2.
  const double delta = 0.02;
  const TriangleMesh mesh = makeIcosphere(Vec3::Zero(), 1.0, 4);
  const std::vector<int> regions(mesh.triangles.size(), 0);
  const io::ApproximationError e =
      computeError(mesh, {PointSSV{Vec3(delta, 0, 0), 1.0}}, regions);
  EXPECT_NEAR(e.epsilon1, 0.5 * delta, 0.03 * delta);
  EXPECT_NEAR(e.hausdorff, delta, 0.2 * delta);
}

TEST(ComputeError, PointCoreInBoxIsHandComputed) {
  // Zero-radius PSS at the centre of a box with half extents 1: every vertex is √3 away, every
  // sample sits at the centre (√3 from the nearest vertex, 1 from the surface).
  const TriangleMesh box = makeBox(Vec3::Zero(), Vec3::Ones());
  const std::vector<int> regions(box.triangles.size(), 0);
  const io::ApproximationError e = computeError(box, {PointSSV{Vec3::Zero(), 0.0}}, regions);
  EXPECT_NEAR(e.epsilon1, std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(e.epsilon2, std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(e.epsilon, std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(e.hausdorff, std::sqrt(3.0), 1e-12);
}

TEST(ComputeError, EpsilonTwoUsesTheRegionsOwnVertices) {
  const TriangleMesh a = makeBox(Vec3(0, 0, 0), Vec3::Ones());
  const TriangleMesh b = makeBox(Vec3(10, 0, 0), Vec3::Ones());
  const TriangleMesh both = concatenate(a, b);
  const std::vector<SSV> ssvs = {PointSSV{Vec3(0, 0, 0), 0.0}, PointSSV{Vec3(10, 0, 0), 0.0}};
  std::vector<int> regions(both.triangles.size(), 0);
  for (int t = a.numTriangles(); t < both.numTriangles(); ++t) regions[static_cast<std::size_t>(t)] = 1;
  const io::ApproximationError good = computeError(both, ssvs, regions);
  EXPECT_NEAR(good.epsilon2, std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(good.epsilon1, std::sqrt(3.0), 1e-12);
  // Swapping the assignment: each SSV is now measured against the far box.
  std::vector<int> swapped = regions;
  for (int& r : swapped) r = 1 - r;
  const io::ApproximationError bad = computeError(both, ssvs, swapped);
  const double far = std::sqrt(81.0 + 2.0);  // centre (0,0,0) to nearest vertex (9,±1,±1)
  EXPECT_NEAR(bad.epsilon2, far, 1e-12);
  // Hausdorff compares with the union of all SSVs, so it does not depend on the assignment.
  EXPECT_NEAR(bad.hausdorff, good.hausdorff, 1e-12);
}

TEST(ComputeError, DeterministicAndSampleCountsScale) {
  const TriangleMesh mesh = makeCapsule(Vec3(0, 0, 0), Vec3(0, 0, 2), 0.5, 24, 6);
  const std::vector<int> regions(mesh.triangles.size(), 0);
  const SSV s = LineSSV{Vec3(0, 0, 0.1), Vec3(0, 0, 1.9), 0.5};
  const io::ApproximationError e1 = computeError(mesh, {s}, regions);
  const io::ApproximationError e2 = computeError(mesh, {s}, regions);
  EXPECT_EQ(e1.epsilon2, e2.epsilon2);
  EXPECT_EQ(e1.hausdorff, e2.hausdorff);
  ErrorOptions other;
  other.seed = 7;
  const io::ApproximationError e3 = computeError(mesh, {s}, regions, other);
  EXPECT_NE(e1.epsilon2, e3.epsilon2);  // different samples ...
  EXPECT_NEAR(e1.epsilon2, e3.epsilon2, 0.1 * e1.epsilon2);  // ... same estimate
  EXPECT_EQ(e1.epsilon1, e3.epsilon1);
}

TEST(ComputeError, IoUOfExactSphereIsNearOne) {
  const TriangleMesh mesh = makeIcosphere(Vec3::Zero(), 1.0, 4);
  const std::vector<int> regions(mesh.triangles.size(), 0);
  ErrorOptions opt;
  opt.computeIoU = true;
  opt.iouGrid = 48;
  const io::ApproximationError e = computeError(mesh, {PointSSV{Vec3::Zero(), 1.0}}, regions, opt);
  ASSERT_TRUE(e.iou.has_value());
  EXPECT_GT(*e.iou, 0.97);
  const io::ApproximationError half =
      computeError(mesh, {PointSSV{Vec3::Zero(), std::cbrt(0.5)}}, regions, opt);
  EXPECT_NEAR(*half.iou, 0.5, 0.03);  // half the volume, nested
}

}  // namespace
}  // namespace ssv::approx
