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
  const approx::ApproximationError e = computeError(mesh, {PointSSV{Vec3(0.5, 0, -1), R}}, regions);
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
  const approx::ApproximationError e =
      computeError(mesh, {PointSSV{Vec3::Zero(), R + delta}}, regions);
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
  const approx::ApproximationError e =
      computeError(mesh, {PointSSV{Vec3(delta, 0, 0), 1.0}}, regions);
  EXPECT_NEAR(e.epsilon1, 0.5 * delta, 0.03 * delta);
  EXPECT_NEAR(e.hausdorff, delta, 0.2 * delta);
}

TEST(ComputeError, PointCoreInBoxIsHandComputed) {
  // Zero-radius PSS at the centre of a box with half extents 1: every vertex is √3 away, every
  // sample sits at the centre (√3 from the nearest vertex, 1 from the surface).
  const TriangleMesh box = makeBox(Vec3::Zero(), Vec3::Ones());
  const std::vector<int> regions(box.triangles.size(), 0);
  const approx::ApproximationError e = computeError(box, {PointSSV{Vec3::Zero(), 0.0}}, regions);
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
  const approx::ApproximationError good = computeError(both, ssvs, regions);
  EXPECT_NEAR(good.epsilon2, std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(good.epsilon1, std::sqrt(3.0), 1e-12);
  // Swapping the assignment: each SSV is now measured against the far box.
  std::vector<int> swapped = regions;
  for (int& r : swapped) r = 1 - r;
  const approx::ApproximationError bad = computeError(both, ssvs, swapped);
  const double far = std::sqrt(81.0 + 2.0);  // centre (0,0,0) to nearest vertex (9,±1,±1)
  EXPECT_NEAR(bad.epsilon2, far, 1e-12);
  // Hausdorff compares with the union of all SSVs, so it does not depend on the assignment.
  EXPECT_NEAR(bad.hausdorff, good.hausdorff, 1e-12);
}

TEST(ComputeError, DeterministicAndSampleCountsScale) {
  const TriangleMesh mesh = makeCapsule(Vec3(0, 0, 0), Vec3(0, 0, 2), 0.5, 24, 6);
  const std::vector<int> regions(mesh.triangles.size(), 0);
  const SSV s = LineSSV{Vec3(0, 0, 0.1), Vec3(0, 0, 1.9), 0.5};
  const approx::ApproximationError e1 = computeError(mesh, {s}, regions);
  const approx::ApproximationError e2 = computeError(mesh, {s}, regions);
  EXPECT_EQ(e1.epsilon2, e2.epsilon2);
  EXPECT_EQ(e1.hausdorff, e2.hausdorff);
  ErrorOptions other;
  other.seed = 7;
  const approx::ApproximationError e3 = computeError(mesh, {s}, regions, other);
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
  const approx::ApproximationError e =
      computeError(mesh, {PointSSV{Vec3::Zero(), 1.0}}, regions, opt);
  ASSERT_TRUE(e.iou.has_value());
  EXPECT_GT(*e.iou, 0.97);
  const approx::ApproximationError half =
      computeError(mesh, {PointSSV{Vec3::Zero(), std::cbrt(0.5)}}, regions, opt);
  EXPECT_NEAR(*half.iou, 0.5, 0.03);  // half the volume, nested
}

TEST(UnionError, SphereSsvOnSphereMeshIsTessellationOnly) {
  const double R = 1.0, delta = 0.05;
  const TriangleMesh mesh = makeIcosphere(Vec3::Zero(), R, 4);
  const std::vector<int> regions(mesh.triangles.size(), 0);
  ErrorOptions opt;
  opt.samplesPerSSV = opt.unionSamples = 20000;
  const approx::ApproximationError e =
      computeError(mesh, {PointSSV{Vec3::Zero(), R}}, regions, opt);
  ASSERT_TRUE(e.unionError.has_value());
  // The vertices lie on the sphere; a sphere point is at most the sagitta of the largest
  // triangle outside the mesh (circumradius ρ < the longest edge / √3 ≈ 0.04 at level 4).
  EXPECT_LT(e.unionError->meshToSsv, 1e-12);
  EXPECT_GT(e.unionError->ssvToMesh, 0.0);
  EXPECT_LT(e.unionError->ssvToMesh, R - std::sqrt(R * R - 0.05 * 0.05));
  EXPECT_NEAR(e.unionError->epsilon, 0.5 * e.unionError->ssvToMesh, 1e-12);
  EXPECT_EQ(e.unionError->hausdorff, e.hausdorff);
  // A radius δ larger: every vertex is exactly δ inside, every sample δ (plus the bulge) out.
  const approx::ApproximationError big =
      computeError(mesh, {PointSSV{Vec3::Zero(), R + delta}}, regions, opt);
  EXPECT_NEAR(big.unionError->meshToSsv, delta, 1e-12);
  EXPECT_GE(big.unionError->ssvToMesh, delta - 1e-12);
  EXPECT_LT(big.unionError->ssvToMesh, delta + 0.002);
}

TEST(UnionError, BuriedPartsOfOverlappingCapsulesDoNotCount) {
  // Two capsules whose union is exactly the meshed capsule: each one's inner cap lies inside
  // the other and must not count. Counted, those caps (a fifth of the surface, up to r deep)
  // would add ~0.03 to the mean.
  const double r = 0.5;
  const TriangleMesh mesh = makeCapsule(Vec3(0, 0, 0), Vec3(0, 0, 2), r, 48, 12);
  const std::vector<int> regions(mesh.triangles.size(), 0);
  const std::vector<SSV> two = {LineSSV{Vec3(0, 0, 0), Vec3(0, 0, 1.2), r},
                                LineSSV{Vec3(0, 0, 0.8), Vec3(0, 0, 2), r}};
  const approx::ApproximationError e = computeError(mesh, two, regions);
  ASSERT_TRUE(e.unionError.has_value());
  const double sagitta = r * (1.0 - std::cos(kPi / 48));  // 0.0011: bulge between vertices
  EXPECT_LT(e.unionError->ssvToMesh, 2.0 * sagitta);
  EXPECT_LT(e.unionError->meshToSsv, 1e-9);  // the vertices lie on the union's surface
  EXPECT_LT(e.unionError->hausdorff, 3.0 * sagitta);
  // The paper's ε₂ counts every sample of each SSV, buried ones included.
  EXPECT_GT(e.epsilon2, 0.02);
}

TEST(UnionError, RssInsideABoxIsHandComputed) {
  // Box [−1,1]²×[−0.2,0.2]; RSS of radius 0.2 on the core [−0.8,0.8]² at z = 0: flat faces
  // on the box faces, half-cylinders and corner spheres rounding the box's edges.
  const double r = 0.2, c = 0.8;
  const TriangleMesh box = makeBox(Vec3::Zero(), Vec3(1, 1, r));
  const std::vector<int> regions(box.triangles.size(), 0);
  const SSV rss = RectSSV{Vec3(-c, -c, 0), Vec3(2 * c, 0, 0), Vec3(0, 2 * c, 0), r};
  ErrorOptions opt;
  opt.samplesPerSSV = opt.unionSamples = 400000;
  const approx::ApproximationError e = computeError(box, {rss}, regions, opt);
  ASSERT_TRUE(e.unionError.has_value());
  // The 8 box corners: distance √(0.2²·3) − r to the RSS.
  const double corner = std::sqrt(3 * r * r) - r;
  EXPECT_NEAR(e.unionError->meshToSsv, corner, 1e-12);
  EXPECT_NEAR(e.unionError->hausdorff, corner, 1e-12);
  // Samples: flat parts at distance 0; a half-cylinder point at angle θ from the face normal
  // is r·min(1 − sin θ, 1 − |cos θ|) from the box, mean r(1 − 2√2/π); a corner sphere point
  // with normal n is r(1 − max|n_i|) away, the mean of max|n_i| over the sphere by quadrature.
  const double flat = 2 * (2 * c) * (2 * c), cyl = 4 * (2 * c) * kPi * r, sph = 4 * kPi * r * r;
  const double cylMean = r * (1.0 - 2.0 * std::sqrt(2.0) / kPi);
  double maxN = 0.0, weight = 0.0;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    const double th = kPi * (i + 0.5) / n;
    for (int k = 0; k < 2 * n; ++k) {
      const double ph = kPi * (k + 0.5) / n;
      const Vec3 u(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      maxN += std::sin(th) * u.cwiseAbs().maxCoeff();
      weight += std::sin(th);
    }
  }
  const double sphMean = r * (1.0 - maxN / weight);
  const double expected = (cyl * cylMean + sph * sphMean) / (flat + cyl + sph);
  EXPECT_NEAR(e.unionError->ssvToMesh, expected, 0.01 * expected);
  EXPECT_NEAR(e.unionError->epsilon, 0.5 * (corner + expected), 0.01 * expected);
}

TEST(UnionError, SsvToMeshIsAnAreaMeanWhateverTheSampleBudget) {
  // Two spheres far apart, each meshed and each covered by a sphere SSV a little larger: the
  // big one 0.1 out everywhere, the small one 0.02. The area mean over the union's surface is
  // the areas' weighted mean; a small sample budget (a few samples on the small SSV, floored by
  // at least one on the small SSV) must not give the small SSV more weight than its area.
  const double R = 1.0, r = 0.1, dBig = 0.1, dSmall = 0.02;
  TriangleMesh mesh = makeIcosphere(Vec3::Zero(), R, 5);
  const TriangleMesh small = makeIcosphere(Vec3(5, 0, 0), r, 3);
  const int offset = mesh.numVertices();
  mesh.vertices.insert(mesh.vertices.end(), small.vertices.begin(), small.vertices.end());
  for (auto f : small.triangles) {
    for (int& v : f) v += offset;
    mesh.triangles.push_back(f);
  }
  const std::vector<int> regions(mesh.triangles.size(), 0);
  const std::vector<SSV> ssvs = {PointSSV{Vec3::Zero(), R + dBig},
                                 PointSSV{Vec3(5, 0, 0), r + dSmall}};
  const double aBig = (R + dBig) * (R + dBig), aSmall = (r + dSmall) * (r + dSmall);
  const double areaMean = (aBig * dBig + aSmall * dSmall) / (aBig + aSmall);  // 0.0990
  for (int budget : {40, 400, 40000}) {
    ErrorOptions opt;
    opt.unionSamples = budget;
    const approx::ApproximationError e = computeError(mesh, ssvs, regions, opt);
    ASSERT_TRUE(e.unionError.has_value());
    // The tessellation adds at most the big icosphere's sagitta (< 0.001 at level 5).
    EXPECT_GT(e.unionError->ssvToMesh, areaMean - 1e-4) << budget;
    EXPECT_LT(e.unionError->ssvToMesh, areaMean + 1e-3) << budget;
    EXPECT_GE(e.unionError->samples, budget - 1) << budget;  // all on ∂U (rounding per SSV)
    EXPECT_LE(e.unionError->samples, budget + 1) << budget;
    const double area = 4.0 * kPi * (aBig + aSmall);
    EXPECT_NEAR(e.unionError->exposedArea, area, 1e-9 * area) << budget;  // nothing buried
  }
}

}  // namespace
}  // namespace ssv::approx
