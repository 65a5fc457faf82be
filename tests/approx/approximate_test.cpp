// Tests for approximate(): region methods and the end-to-end pipeline on analytic meshes.
#include "ssv/approx/approximate.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cstdio>
#include <string>
#include <vector>

#include "cgal_mesh.h"
#include "ssv/geometry/mesh_primitives.h"

namespace ssv::approx {
namespace {

TEST(ConnectedComponents, LabelsInOrderOfFirstTriangle) {
  const TriangleMesh a = makeBox(Vec3(0, 0, 0), Vec3::Ones());
  const TriangleMesh b = makeIcosphere(Vec3(5, 0, 0), 1.0, 1);
  const TriangleMesh c = makeBox(Vec3(9, 0, 0), Vec3::Ones());
  const TriangleMesh all = concatenate(concatenate(a, b), c);
  int count = 0;
  const std::vector<int> labels = connectedComponents(all, &count);
  EXPECT_EQ(count, 3);
  for (int t = 0; t < all.numTriangles(); ++t) {
    const int expected = t < a.numTriangles() ? 0 : t < a.numTriangles() + b.numTriangles() ? 1 : 2;
    EXPECT_EQ(labels[static_cast<std::size_t>(t)], expected);
  }
  // Triangles touching only at a vertex are separate components (edges define adjacency).
  TriangleMesh bow;
  bow.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0)};
  bow.triangles = {{0, 1, 2}, {0, 3, 4}};
  EXPECT_EQ(connectedComponents(bow), (std::vector<int>{0, 1}));
}

TEST(CompactLabels, FirstAppearanceOrder) {
  std::vector<int> l = {7, 7, 3, 1000000, 3, 0};
  EXPECT_EQ(compactLabels(l), 4);
  EXPECT_EQ(l, (std::vector<int>{0, 0, 1, 2, 1, 3}));
}

TEST(Approximate, TwoDisjointCapsulesGiveTwoLSS) {
  const TriangleMesh a = makeCapsule(Vec3(0, 0, 0), Vec3(3, 0, 0), 0.4, 32, 8);
  const TriangleMesh b = makeCapsule(Vec3(0, 3, 0), Vec3(0, 3, 2.5), 0.3, 32, 8);
  const TriangleMesh mesh = concatenate(a, b);
  ApproximateOptions opt;
  EXPECT_EQ(opt.method,
            RegionMethod::kAuto);  // the paper's method, or what the union error prefers
  opt.method = RegionMethod::kComponents;
  const Result<ApproximateResult> r = approximate(mesh, opt);
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(r->ssvs.size(), 2u);
  EXPECT_EQ(kindOf(r->ssvs[0]), SSVKind::kLine);
  EXPECT_EQ(kindOf(r->ssvs[1]), SSVKind::kLine);
  EXPECT_NEAR(radiusOf(r->ssvs[0]), 0.4, 0.004);
  EXPECT_NEAR(radiusOf(r->ssvs[1]), 0.3, 0.003);
  EXPECT_NEAR(std::get<LineSSV>(r->ssvs[0]).length(), 3.0, 0.06);
  EXPECT_NEAR(std::get<LineSSV>(r->ssvs[1]).length(), 2.5, 0.05);
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    EXPECT_EQ(r->triangleRegion[static_cast<std::size_t>(t)], t < a.numTriangles() ? 0 : 1);
  }
  EXPECT_LT(r->error.epsilon / r->error.bboxDiagonal, 0.005);
  EXPECT_GT(r->error.hausdorff, 0.0);
}

TEST(Approximate, GivenRegionsAreValidatedAndCompacted) {
  const TriangleMesh mesh = makeCapsule(Vec3(0, 0, 0), Vec3(0, 0, 4), 0.5, 24, 6);
  ApproximateOptions opt;
  opt.method = RegionMethod::kGiven;
  opt.givenRegions.assign(mesh.triangles.size() - 1, 0);
  const Result<ApproximateResult> bad = approximate(mesh, opt);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("labels for"), std::string::npos);

  opt.givenRegions.assign(mesh.triangles.size(), 5);
  opt.givenRegions[3] = -1;
  ASSERT_FALSE(approximate(mesh, opt).ok());

  // Split at z = 2 with labels 9 (top, appearing first or not) and 4.
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    opt.givenRegions[static_cast<std::size_t>(t)] = mesh.triangleCentroid(t).z() > 2.0 ? 9 : 4;
  }
  const Result<ApproximateResult> r = approximate(mesh, opt);
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(r->ssvs.size(), 2u);
  const int first = opt.givenRegions[0];
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    EXPECT_EQ(r->triangleRegion[static_cast<std::size_t>(t)],
              opt.givenRegions[static_cast<std::size_t>(t)] == first ? 0 : 1);
  }
  EXPECT_LT(r->error.epsilon / r->error.bboxDiagonal, 0.01);
}

TEST(Approximate, KMeansGivesCapsulesPerCluster) {
  const TriangleMesh mesh = makeTorus(1.0, 0.25, 48, 16);
  ApproximateOptions opt;
  opt.method = RegionMethod::kKMeans;
  opt.clusters = 8;
  const Result<ApproximateResult> r = approximate(mesh, opt);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->ssvs.size(), 8u);
  for (const SSV& s : r->ssvs) EXPECT_EQ(kindOf(s), SSVKind::kLine);
  EXPECT_LT(r->error.epsilon / r->error.bboxDiagonal, 0.05);
  // Same input, same output.
  const Result<ApproximateResult> r2 = approximate(mesh, opt);
  ASSERT_TRUE(r2.ok());
  EXPECT_EQ(r->triangleRegion, r2->triangleRegion);
  EXPECT_EQ(r->error.epsilon, r2->error.epsilon);
  opt.clusters = 0;
  EXPECT_FALSE(approximate(mesh, opt).ok());
}

TEST(Approximate, MedialMethodFillsMedialAxis) {
  const TriangleMesh mesh = makeCapsule(Vec3(0, 0, 0), Vec3(0, 0, 3), 0.5, 32, 8);
  ApproximateOptions opt;
  opt.method = RegionMethod::kMedial;
  opt.medial.grid = 48;
  const Result<ApproximateResult> r = approximate(mesh, opt);
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_GE(r->ssvs.size(), 1u);
  ASSERT_TRUE(r->medialAxis.has_value());
  EXPECT_FALSE(r->medialAxis->points.empty());
  ASSERT_EQ(r->medialAxis->points.size(), r->medialAxis->region.size());
  for (int g : r->medialAxis->region) {
    EXPECT_GE(g, -1);
    EXPECT_LT(g, static_cast<int>(r->ssvs.size()));
  }
  for (int l : r->triangleRegion) EXPECT_LT(l, static_cast<int>(r->ssvs.size()));
}

// --threads 1 (a batch job, a Dask worker) keeps the whole run on one worker: the stages run in
// an arena of that size, whatever count they ask for themselves; the SSVs are the same.
TEST(Approximate, ThreadBudgetHoldsForTheWholeRun) {
  const TriangleMesh mesh = makeCapsule(Vec3(0, 0, 0), Vec3(0, 0, 3), 0.5, 32, 8);
  ApproximateOptions opt;
  opt.medial.grid = 48;
  std::vector<int> seen;
  opt.onProgress = [&](const std::string&, double) {
    seen.push_back(tbb::this_task_arena::max_concurrency());
    return true;
  };
  opt.medial.threads = 1;
  const Result<ApproximateResult> one = approximate(mesh, opt);
  ASSERT_TRUE(one.ok()) << one.error();
  ASSERT_FALSE(seen.empty());
  for (int c : seen) EXPECT_EQ(c, 1);
  opt.medial.threads = 0;
  const Result<ApproximateResult> all = approximate(mesh, opt);
  ASSERT_TRUE(all.ok()) << all.error();
  ASSERT_EQ(one->ssvs.size(), all->ssvs.size());
  for (std::size_t j = 0; j < one->ssvs.size(); ++j) {
    ASSERT_EQ(one->ssvs[j].index(), all->ssvs[j].index());
    const SSV& a = one->ssvs[j];
    const SSV& b = all->ssvs[j];
    EXPECT_EQ(radiusOf(a), radiusOf(b)) << j;
    if (const auto* p = std::get_if<PointSSV>(&a)) {
      EXPECT_EQ(p->center, std::get<PointSSV>(b).center);
    }
    if (const auto* l = std::get_if<LineSSV>(&a)) {
      EXPECT_EQ(l->a, std::get<LineSSV>(b).a);
      EXPECT_EQ(l->b, std::get<LineSSV>(b).b);
    }
    if (const auto* q = std::get_if<RectSSV>(&a)) {
      EXPECT_EQ(q->origin, std::get<RectSSV>(b).origin);
      EXPECT_EQ(q->edge0, std::get<RectSSV>(b).edge0);
      EXPECT_EQ(q->edge1, std::get<RectSSV>(b).edge1);
    }
  }
}

TEST(Approximate, EmptyMeshFails) { EXPECT_FALSE(approximate(TriangleMesh{}, {}).ok()); }

}  // namespace
}  // namespace ssv::approx

namespace ssv::approx {
namespace {

// Real CGAL demo meshes at the default (balanced, grid 128) with the IoU on a coarser 48-cell
// grid to stay fast; skipped when data/meshes is missing (examples/scripts/setup.sh unpacks it).
// The bounds are regression bounds a little looser than the values measured at the time of
// writing (IoU on this test's 48-cell grid); the project's targets (ε/diag ≤ 1.5 %, IoU ≥ 0.7 on
// all eight) are met by six of the eight (not hand: ε; not fandisk: ε and IoU), so they are
// not what is asserted here except the SSV count 3–20.
struct MeshCase {
  const char* file;
  double maxEps;  // ε/diag
  double minIoU;
};

TEST(ApproximateRealMeshes, MedialDefaultOnCgalMeshes) {
  const std::string dir = test::cgalMeshDir();
  const MeshCase cases[] = {{"armadillo.off", 0.011, 0.76},
                            {"bunny00.off", 0.016, 0.80},
                            {"dino.off", 0.012, 0.67},
                            {"homer.off", 0.011, 0.79},
                            {"elephant.off", 0.014, 0.70},
                            {"hand.off", 0.026, 0.74},
                            {"femur.off", 0.015, 0.68},
                            {"fandisk.off", 0.023, 0.53},
                            // multi-component / genus > 0: must work and give a sensible count
                            {"knot1.off", 0.05, 0.3},
                            {"couplingdown.off", 0.05, 0.3},
                            {"double-torus-example.off", 0.05, 0.3}};
  int ran = 0;
  for (const MeshCase& c : cases) {
#ifdef SSV_SANITIZED
    // Under ASan/UBSan (~15x slower) the smaller meshes only: the release run checks them all.
    const std::string f = c.file;
    if (f != "elephant.off" && f != "knot1.off" && f != "double-torus-example.off") continue;
#endif
    const std::optional<TriangleMesh> mesh = test::preparedCgalMesh(c.file);
    if (!mesh) continue;
    ApproximateOptions opt;  // default: medial, balanced
    opt.error.computeIoU = true;
    opt.error.iouGrid = 48;
    opt.error.samplesPerSSV = 500;
    const Result<ApproximateResult> r = approximate(*mesh, opt);
    ASSERT_TRUE(r.ok()) << c.file << ": " << r.error();
    ++ran;
    const double eps = r->error.epsilon / r->error.bboxDiagonal;
    EXPECT_GE(r->ssvs.size(), 3u) << c.file;
    EXPECT_LE(r->ssvs.size(), 20u) << c.file;
    EXPECT_LE(eps, c.maxEps) << c.file;
    ASSERT_TRUE(r->error.iou.has_value());
    EXPECT_GE(*r->error.iou, c.minIoU) << c.file;
    std::printf("%s: %zu SSVs, eps/diag %.3f %%, IoU(48) %.3f\n", c.file, r->ssvs.size(),
                100.0 * eps, *r->error.iou);
  }
  if (ran == 0) GTEST_SKIP() << "no meshes in " << dir;
}

}  // namespace
}  // namespace ssv::approx

namespace ssv::approx {
namespace {

// AutoMethodOptions::organic on bunny00: the medial result edited by additions only (k-means
// SSVs), which lowers the union error and does not lower the IoU much (the tables of
// docs/scripts/approx_table.py: union ε 0.687 → 0.668 %, IoU 0.878 → 0.880).
TEST(ApproximateRealMeshes, OrganicEditAddsSSVsAndLowersTheUnionError) {
  const std::optional<TriangleMesh> mesh = test::preparedCgalMesh("bunny00.off");
  if (!mesh) GTEST_SKIP() << "no bunny00.off in " << test::cgalMeshDir();
  ApproximateOptions off;
  off.error.computeIoU = true;
  off.error.iouGrid = 48;
  ApproximateOptions on = off;
  on.autoMethod.organic = true;
  const Result<ApproximateResult> a = approximate(*mesh, off), b = approximate(*mesh, on);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->decomposition, "medial");
  EXPECT_EQ(b->decomposition, "medial+edit");
  EXPECT_GT(b->ssvs.size(), a->ssvs.size());
  EXPECT_LE(b->ssvs.size(), 20u);
  ASSERT_TRUE(a->error.unionError && b->error.unionError);
  EXPECT_LT(b->error.unionError->epsilon, a->error.unionError->epsilon);
  EXPECT_GT(*b->error.iou, *a->error.iou - 0.01);
  std::printf(
      "bunny00 organic edit: %zu -> %zu SSVs, union eps/diag %.3f -> %.3f %%, IoU(48) "
      "%.3f -> %.3f\n",
      a->ssvs.size(), b->ssvs.size(), 100.0 * a->error.unionError->epsilon / a->error.bboxDiagonal,
      100.0 * b->error.unionError->epsilon / b->error.bboxDiagonal, *a->error.iou, *b->error.iou);
}

}  // namespace
}  // namespace ssv::approx
