// Tests for fitSSV (Kim et al. §3.1): type selection by PCA, eq. (1) radius, and extents
// chosen to minimise the region error, on analytic meshes whose true SSV is known.
#include "ssv/approx/fit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ssv/approx/error.h"
#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/mesh_primitives.h"

namespace ssv::approx {
namespace {

double relativeError(const TriangleMesh& mesh, const SSV& s) {
  const std::vector<int> regions(mesh.triangles.size(), 0);
  const approx::ApproximationError e = computeError(mesh, {s}, regions);
  return e.epsilon / e.bboxDiagonal;
}

TEST(ChooseKindByPCA, GroupsOfSimilarLengths) {
  EXPECT_EQ(chooseKindByPCA(Vec3(1, 1, 1), 0.5), SSVKind::kPoint);
  EXPECT_EQ(chooseKindByPCA(Vec3(1, 0.8, 0.6), 0.5), SSVKind::kPoint);
  EXPECT_EQ(chooseKindByPCA(Vec3(1, 0.2, 0.2), 0.5), SSVKind::kLine);   // capsule
  EXPECT_EQ(chooseKindByPCA(Vec3(1, 0.9, 0.1), 0.5), SSVKind::kRect);   // slab
  EXPECT_EQ(chooseKindByPCA(Vec3(1, 0.3, 0.05), 0.5), SSVKind::kRect);  // three distinct
  // Chain 1 ~ 2 ~ 3 but 1 ≁ 3: the closer pair decides.
  EXPECT_EQ(chooseKindByPCA(Vec3(1, 0.55, 0.4), 0.5), SSVKind::kLine);
  EXPECT_EQ(chooseKindByPCA(Vec3(1, 0.9, 0.45), 0.5), SSVKind::kRect);
  // The ratio is an option: a stricter ratio splits a mildly elongated blob into an LSS.
  EXPECT_EQ(chooseKindByPCA(Vec3(1, 0.6, 0.6), 0.5), SSVKind::kPoint);
  EXPECT_EQ(chooseKindByPCA(Vec3(1, 0.6, 0.6), 0.8), SSVKind::kLine);
  bool amb = true;
  chooseKindByPCA(Vec3(1, 0.1, 0.1), 0.5, 0.75, &amb);
  EXPECT_FALSE(amb);
  chooseKindByPCA(Vec3(1, 0.45, 0.45), 0.5, 0.75, &amb);
  EXPECT_TRUE(amb);
}

TEST(FitRadius, IsMeanDistanceToCore) {
  const SSV core = LineSSV{Vec3(0, 0, 0), Vec3(2, 0, 0), 0.0};
  // Distances 1 (beside the segment), 2 (beyond b), 3 (beside): mean 2.
  const std::vector<Vec3> pts = {Vec3(1, 1, 0), Vec3(4, 0, 0), Vec3(0.5, 0, -3)};
  EXPECT_DOUBLE_EQ(fitRadius(core, pts), 2.0);
  EXPECT_DOUBLE_EQ(fitRadius(core, {}), 0.0);
}

TEST(FitSSV, IcosphereGivesPSSWithTrueRadius) {
  const Vec3 c(1.0, -2.0, 3.0);
  const double R = 2.0;
  const TriangleMesh mesh = makeIcosphere(c, R, 4);
  const FitResult f = fitSSV(mesh, {});
  ASSERT_EQ(kindOf(f.ssv), SSVKind::kPoint);
  const auto& p = std::get<PointSSV>(f.ssv);
  EXPECT_NEAR(p.radius, R, 0.005 * R);
  EXPECT_LT((p.center - c).norm(), 0.005 * R);
  EXPECT_LT(f.epsilon1, 0.005 * R);
  EXPECT_LT(relativeError(mesh, f.ssv), 0.005);
}

TEST(FitSSV, CapsuleGivesLSSWithTrueEndpointsAndRadius) {
  const Vec3 a(-1.0, 0.5, 0.0);
  const Vec3 b(2.0, 1.5, 1.0);
  const double r = 0.5;
  const TriangleMesh mesh = makeCapsule(a, b, r, 48, 12);
  const FitResult f = fitSSV(mesh, {});
  ASSERT_EQ(kindOf(f.ssv), SSVKind::kLine);
  const auto& l = std::get<LineSSV>(f.ssv);
  const double L = (b - a).norm();
  const bool sameOrder = (l.a - a).norm() < (l.a - b).norm();
  const Vec3 fa = sameOrder ? l.a : l.b;
  const Vec3 fb = sameOrder ? l.b : l.a;
  EXPECT_LT((fa - a).norm(), 0.02 * L);
  EXPECT_LT((fb - b).norm(), 0.02 * L);
  EXPECT_NEAR(l.radius, r, 0.01 * r);
  EXPECT_LT(relativeError(mesh, f.ssv), 0.005);
}

TEST(FitSSV, RoundedSlabGivesRSSWithTrueRectangle) {
  const double sx = 3.0, sy = 2.0, r = 0.3;
  const TriangleMesh mesh = makeRoundedSlab(sx, sy, r, 32);
  const FitResult f = fitSSV(mesh, {});
  ASSERT_EQ(kindOf(f.ssv), SSVKind::kRect);
  const auto& q = std::get<RectSSV>(f.ssv);
  const double l0 = q.edge0.norm();
  const double l1 = q.edge1.norm();
  EXPECT_NEAR(std::max(l0, l1), sx, 0.03 * sx);
  EXPECT_NEAR(std::min(l0, l1), sy, 0.03 * sy);
  EXPECT_NEAR(std::abs(q.normal().z()), 1.0, 1e-6);
  EXPECT_LT(q.center().norm(), 0.01 * sx);
  EXPECT_NEAR(q.radius, r, 0.02 * r);
  EXPECT_LT(relativeError(mesh, f.ssv), 0.005);
}

TEST(FitSSV, OptimisedExtentBeatsBoundingExtent) {
  // A capsule whose PCA start (bounding extent shrunk by the thickness) is already close:
  // optimisation must not make the objective worse, and must improve it on a cylinder, where
  // the bounding start is too long.
  const TriangleMesh cyl = makeCylinder(Vec3(0, 0, 0), Vec3(0, 0, 3), 0.4, 32);
  FitOptions fixed;
  fixed.optimizeExtent = false;
  fixed.forceKind = static_cast<int>(SSVKind::kLine);
  FitOptions opt = fixed;
  opt.optimizeExtent = true;
  const FitResult f0 = fitSSV(cyl, {}, fixed);
  const FitResult f1 = fitSSV(cyl, {}, opt);
  EXPECT_LT(f1.objective, 0.95 * f0.objective);
  EXPECT_LT(relativeError(cyl, f1.ssv), relativeError(cyl, f0.ssv));
}

TEST(FitSSV, ForcedKindAndRegionSubset) {
  const TriangleMesh sphere = makeIcosphere(Vec3(5, 0, 0), 1.0, 3);
  const TriangleMesh capsule = makeCapsule(Vec3(0, 0, 0), Vec3(0, 0, 3), 0.3, 32, 8);
  const TriangleMesh both = concatenate(capsule, sphere);
  std::vector<int> sphereTris;
  for (int t = capsule.numTriangles(); t < both.numTriangles(); ++t) sphereTris.push_back(t);
  const FitResult fs = fitSSV(both, sphereTris);
  ASSERT_EQ(kindOf(fs.ssv), SSVKind::kPoint);
  EXPECT_NEAR(std::get<PointSSV>(fs.ssv).radius, 1.0, 0.005);
  EXPECT_LT((std::get<PointSSV>(fs.ssv).center - Vec3(5, 0, 0)).norm(), 0.005);

  FitOptions forced;
  forced.forceKind = static_cast<int>(SSVKind::kRect);
  const FitResult fr = fitSSV(capsule, {}, forced);
  EXPECT_EQ(kindOf(fr.ssv), SSVKind::kRect);
  // An RSS fitted to a capsule degenerates towards its segment: thin rectangle.
  const auto& q = std::get<RectSSV>(fr.ssv);
  EXPECT_LT(std::min(q.edge0.norm(), q.edge1.norm()), 0.1);
}

TEST(FitSSV, DeterministicBitForBit) {
  const TriangleMesh mesh = makeDumbbell(0.6, 0.2, 1.5, 24);
  const FitResult a = fitSSV(mesh, {});
  const FitResult b = fitSSV(mesh, {});
  ASSERT_EQ(kindOf(a.ssv), kindOf(b.ssv));
  EXPECT_EQ(radiusOf(a.ssv), radiusOf(b.ssv));
  EXPECT_EQ(closestPointOnCore(a.ssv, Vec3(0.3, 0.2, 0.1)),
            closestPointOnCore(b.ssv, Vec3(0.3, 0.2, 0.1)));
  EXPECT_EQ(a.objective, b.objective);
}

TEST(FitSSV, RadiusSatisfiesEquationOne) {
  // For the returned core, r must be the least-squares optimum: mean of the distances.
  const TriangleMesh mesh = makeTorus(1.0, 0.25, 40, 16);
  const FitResult f = fitSSV(mesh, {});
  std::vector<Vec3> pts(mesh.vertices.begin(), mesh.vertices.end());
  EXPECT_NEAR(radiusOf(f.ssv), fitRadius(f.ssv, pts), 1e-12);
  // A torus is a flat ring: PCA says two similar long axes and one short → RSS.
  EXPECT_EQ(kindOf(f.ssv), SSVKind::kRect);
}

// One face of a thick plate with the plate's medial balls (its mid-plane rectangle, radius =
// half the thickness): the SSV must be the plate, not a zero-thickness RSS on the face. The
// surface-only fit (a flat RSS, J ≈ 0) beats the plate on ε, which is blind to the empty
// volume; medialMinRadiusRatio rejects such shells.
TEST(FitSSV, MedialPriorKeepsTheVolumeOfAOneSidedRegion) {
  const double sx = 2.0, sy = 1.4, r = 0.2;
  const TriangleMesh mesh = makeRoundedSlab(sx, sy, r, 24);
  std::vector<int> top;
  for (int t = 0; t < mesh.numTriangles(); ++t)
    if (mesh.triangleNormal(t).normalized().z() > 0.99) top.push_back(t);
  ASSERT_GT(top.size(), 10u);
  MedialBalls balls;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j) {
      balls.centers.emplace_back(sx * (i / 10.0 - 0.5), sy * (j / 10.0 - 0.5), 0.0);
      balls.radii.push_back(r);
    }
  const FitResult f = fitSSV(mesh, top, balls);
  ASSERT_EQ(kindOf(f.ssv), SSVKind::kRect);
  EXPECT_TRUE(f.medialPrior);
  EXPECT_NEAR(radiusOf(f.ssv), r, 0.1 * r);
  EXPECT_NEAR(std::get<RectSSV>(f.ssv).center().z(), 0.0, 0.02);
  // Without the rule the shell wins.
  FitOptions o;
  o.medialMinRadiusRatio = 0.0;
  const FitResult shell = fitSSV(mesh, top, balls, o);
  EXPECT_LT(radiusOf(shell.ssv), 0.25 * r);
}

}  // namespace
}  // namespace ssv::approx
