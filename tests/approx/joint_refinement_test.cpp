// The joint refinement (refineJointly) recovers known shapes from perturbed starts and is the
// same for every thread count; the enclosure (encloseMesh, approximate with enclose) covers
// every vertex and a dense surface sample, checked with an independent point-to-SSV distance.
#include "ssv/approx/joint_refinement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "cgal_mesh.h"
#include "ssv/approx/approximate.h"
#include "ssv/approx/error.h"
#include "ssv/approx/triangle_bvh.h"
#include "ssv/approx/union_score.h"
#include "ssv/approx/voxelize.h"
#include "ssv/geometry/mesh_primitives.h"

namespace ssv::approx {
namespace {

/// Distance from x to the surface of s (negative inside), written out from the definitions
/// (not ssv::signedDistance): clamped projections onto the segment / rectangle.
double independentSignedDistance(const SSV& s, const Vec3& x) {
  Vec3 c;
  double r;
  if (const auto* p = std::get_if<PointSSV>(&s)) {
    c = p->center;
    r = p->radius;
  } else if (const auto* l = std::get_if<LineSSV>(&s)) {
    const Vec3 d = l->b - l->a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0 ? std::clamp((x - l->a).dot(d) / len2, 0.0, 1.0) : 0.0;
    c = l->a + t * d;
    r = l->radius;
  } else {
    const RectSSV& q = std::get<RectSSV>(s);
    const double a2 = q.edge0.squaredNorm(), b2 = q.edge1.squaredNorm();
    const double u = a2 > 0 ? std::clamp((x - q.origin).dot(q.edge0) / a2, 0.0, 1.0) : 0.0;
    const double v = b2 > 0 ? std::clamp((x - q.origin).dot(q.edge1) / b2, 0.0, 1.0) : 0.0;
    c = q.origin + u * q.edge0 + v * q.edge1;
    r = q.radius;
  }
  return (x - c).norm() - r;
}

/// The largest distance outside the union over the mesh vertices and `samples` area-uniform
/// points of its triangles (std::mt19937_64, independent of the toolkit's sampler).
double worstUncovered(const TriangleMesh& mesh, const std::vector<SSV>& ssvs, int samples) {
  auto outside = [&](const Vec3& x) {
    double best = 1e300;
    for (const SSV& s : ssvs) best = std::min(best, independentSignedDistance(s, x));
    return std::max(0.0, best);
  };
  double worst = 0.0;
  for (const Vec3& v : mesh.vertices) worst = std::max(worst, outside(v));
  std::vector<double> cumulative;
  double total = 0.0;
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const auto& tri = mesh.triangles[std::size_t(t)];
    const Vec3 &a = mesh.vertices[std::size_t(tri[0])], &b = mesh.vertices[std::size_t(tri[1])],
               &c = mesh.vertices[std::size_t(tri[2])];
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative.push_back(total);
  }
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int i = 0; i < samples; ++i) {
    const std::size_t t =
        std::size_t(std::lower_bound(cumulative.begin(), cumulative.end(), u01(rng) * total) -
                    cumulative.begin());
    const auto& tri = mesh.triangles[std::min(t, cumulative.size() - 1)];
    double s = u01(rng), w = u01(rng);
    if (s + w > 1.0) {
      s = 1.0 - s;
      w = 1.0 - w;
    }
    const Vec3& a = mesh.vertices[std::size_t(tri[0])];
    worst = std::max(worst, outside(a + s * (mesh.vertices[std::size_t(tri[1])] - a) +
                                    w * (mesh.vertices[std::size_t(tri[2])] - a)));
  }
  return worst;
}

TEST(JointRefinement, RecoversASphereFromAnOffsetStart) {
  const TriangleMesh mesh = makeIcosphere(Vec3::Zero(), 1.0, 3);
  const std::vector<SSV> start = {PointSSV{Vec3(0.2, -0.1, 0.05), 0.7}};
  const RefineResult r = refineJointly(mesh, start, {});
  ASSERT_EQ(r.ssvs.size(), 1u);
  const PointSSV& p = std::get<PointSSV>(r.ssvs[0]);
  EXPECT_LT(p.center.norm(), 0.02);
  EXPECT_NEAR(p.radius, 1.0, 0.02);
  EXPECT_GT(r.iterations, 0);
  EXPECT_LT(r.objectiveAfter, 0.01 * r.objectiveBefore);
}

TEST(JointRefinement, RecoversACapsuleAndASlab) {
  const TriangleMesh capsule = makeCapsule(Vec3(-1, 0, 0), Vec3(1, 0, 0), 0.4, 24, 6);
  const RefineResult c =
      refineJointly(capsule, {LineSSV{Vec3(-0.7, 0.1, 0), Vec3(0.8, -0.1, 0.1), 0.3}}, {});
  const LineSSV& l = std::get<LineSSV>(c.ssvs[0]);
  EXPECT_NEAR(l.radius, 0.4, 0.02);
  EXPECT_LT(std::min((l.a - Vec3(-1, 0, 0)).norm(), (l.b - Vec3(-1, 0, 0)).norm()), 0.05);
  EXPECT_LT(std::min((l.a - Vec3(1, 0, 0)).norm(), (l.b - Vec3(1, 0, 0)).norm()), 0.05);

  // A slab from a tilted, too thick, too small start: the frame and the centre are recovered and
  // the radius moves towards the true one (the extents can stop short in a local minimum).
  const TriangleMesh slab = makeRoundedSlab(2.0, 1.0, 0.2, 16);  // centred, z = 0
  const RectSSV tilted{Vec3(-0.8, -0.4, 0.05), Vec3(1.6, 0.0, 0.1), Vec3(0.0, 0.8, 0.0), 0.3};
  const RefineResult s = refineJointly(slab, {tilted}, {});
  const RectSSV& q = std::get<RectSSV>(s.ssvs[0]);
  EXPECT_LT(s.objectiveAfter, 0.5 * s.objectiveBefore);
  EXPECT_LT(std::abs(q.radius - 0.2), 0.1);
  EXPECT_GT(std::abs(q.normal().z()), 0.999);
  EXPECT_LT(q.center().norm(), 0.02);
}

TEST(JointRefinement, SameForEveryThreadCount) {
  const TriangleMesh mesh = makeDumbbell(0.5, 0.2, 2.0, 24);
  const std::vector<SSV> start = {PointSSV{Vec3(-1.0, 0.1, 0), 0.4},
                                  PointSSV{Vec3(1.1, 0, 0), 0.45},
                                  LineSSV{Vec3(-0.8, 0, 0), Vec3(0.8, 0, 0.05), 0.15}};
  RefineOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const RefineResult a = refineJointly(mesh, start, one), b = refineJointly(mesh, start, two);
  ASSERT_EQ(a.ssvs.size(), b.ssvs.size());
  EXPECT_EQ(a.objectiveAfter, b.objectiveAfter);
  for (std::size_t j = 0; j < a.ssvs.size(); ++j)
    EXPECT_EQ(radiusOf(a.ssvs[j]), radiusOf(b.ssvs[j]));
  EXPECT_LT(a.objectiveAfter, a.objectiveBefore);
}

// The pipeline builds one TriangleBvh per mesh for the refinement, its union score and the
// error: each must give exactly what it gives with a tree of its own.
TEST(JointRefinement, SharedBvhGivesTheSameResults) {
  const TriangleMesh mesh = makeDumbbell(0.5, 0.2, 2.0, 24);
  const std::vector<SSV> start = {PointSSV{Vec3(-1.0, 0.1, 0), 0.4},
                                  PointSSV{Vec3(1.1, 0, 0), 0.45},
                                  LineSSV{Vec3(-0.8, 0, 0), Vec3(0.8, 0, 0.05), 0.15}};
  const auto bvh = std::make_shared<const TriangleBvh>(mesh, 1);
  const RefineResult own = refineJointly(mesh, start, {});
  const RefineResult shared = refineJointly(mesh, start, {}, bvh.get());
  ASSERT_GT(own.iterations, 0);
  EXPECT_EQ(shared.iterations, own.iterations);
  EXPECT_EQ(shared.objectiveAfter, own.objectiveAfter);
  const UnionScore a = UnionScorer(mesh).score(own.ssvs);
  const UnionScore b = UnionScorer(mesh, {}, bvh).score(own.ssvs);
  EXPECT_EQ(a.score, b.score);
  EXPECT_EQ(a.hausdorff, b.hausdorff);
  std::vector<int> region(mesh.triangles.size(), 0);
  for (std::size_t t = 0; t < region.size(); ++t)
    region[t] = mesh.triangleCentroid(int(t)).x() < -0.5
                    ? 0
                    : (mesh.triangleCentroid(int(t)).x() > 0.5 ? 1 : 2);
  const ApproximationError e = computeError(mesh, own.ssvs, region);
  const ApproximationError f = computeError(mesh, own.ssvs, region, {}, bvh.get());
  ASSERT_TRUE(e.unionError.has_value() && f.unionError.has_value());
  EXPECT_GT(e.hausdorff, 0.0);
  EXPECT_EQ(f.hausdorff, e.hausdorff);
  EXPECT_EQ(f.unionError->epsilon, e.unionError->epsilon);
  EXPECT_EQ(f.epsilon, e.epsilon);
}

TEST(JointRefinement, EncloseCoversABoxWithSmallSpheres) {
  const TriangleMesh box = makeBox(Vec3::Zero(), Vec3(1.0, 0.5, 0.25));
  const std::vector<SSV> start = {PointSSV{Vec3(-0.5, 0, 0), 0.3}, PointSSV{Vec3(0.5, 0, 0), 0.3}};
  EncloseOptions radiiOnly;
  radiiOnly.maxAdded = 0;
  radiiOnly.moveEvaluations = 0;
  const EncloseResult e = encloseMesh(box, start, radiiOnly);
  const double diag = box.bounds().diagonal();
  EXPECT_LE(worstUncovered(box, e.ssvs, 200000), 1e-6 * diag);
  EXPECT_EQ(e.grown, 2);
  EXPECT_LE(worstUncovered(box, encloseMesh(box, start).ssvs, 200000), 1e-6 * diag);
  EXPECT_GT(worstUncovered(box, start, 20000), 0.1);  // the start does not cover it
}

// A far bump (a second small box beside a large one): growing the one capsule out to it costs
// its whole surface times the growth; the enclosure adds a small SSV over the bump instead, and
// still covers everything.
TEST(JointRefinement, EncloseAddsAnSsvOverAFarBump) {
  TriangleMesh mesh = makeBox(Vec3::Zero(), Vec3(1.0, 0.5, 0.5));
  const TriangleMesh bump = makeBox(Vec3(2.5, 0.0, 0.0), Vec3(0.1, 0.1, 0.1));
  const int offset = int(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), bump.vertices.begin(), bump.vertices.end());
  for (auto t : bump.triangles) {
    for (int& v : t) v += offset;
    mesh.triangles.push_back(t);
  }
  // The capsule holds the large box (its corners are 0.81 from the core), not the bump.
  const std::vector<SSV> start = {LineSSV{Vec3(-0.6, 0, 0), Vec3(0.6, 0, 0), 0.85}};
  EncloseOptions radiiOnly;
  radiiOnly.maxAdded = 0;
  radiiOnly.moveEvaluations = 0;
  const EncloseResult grown = encloseMesh(mesh, start, radiiOnly);
  const EncloseResult added = encloseMesh(mesh, start);
  const double diag = mesh.bounds().diagonal();
  EXPECT_EQ(grown.added, 0);
  ASSERT_EQ(grown.ssvs.size(), 1u);
  EXPECT_EQ(std::get<LineSSV>(grown.ssvs[0]).a, Vec3(-0.6, 0, 0));  // radii only: core fixed
  EXPECT_GE(added.added, 1);
  ASSERT_EQ(added.ssvs.size(), start.size() + std::size_t(added.added));
  EXPECT_TRUE(std::holds_alternative<LineSSV>(added.ssvs[0]));  // the input's kinds kept
  EXPECT_LE(worstUncovered(mesh, grown.ssvs, 100000), 1e-6 * diag);
  EXPECT_LE(worstUncovered(mesh, added.ssvs, 100000), 1e-6 * diag);
  const double iouGrown = volumeIoU(mesh, grown.ssvs, 96),
               iouAdded = volumeIoU(mesh, added.ssvs, 96);
  std::printf("radii only: IoU %.3f; %d added: IoU %.3f\n", iouGrown, added.added, iouAdded);
  EXPECT_GT(iouAdded, iouGrown + 0.1);
}

// The enclosure on CGAL meshes (organic and machined), through the pipeline.
TEST(JointRefinement, EncloseHoldsOnCgalMeshes) {
  const std::string dir = test::cgalMeshDir();
  const char* files[] = {"femur.off", "elephant.off", "anchor.off", "cube-meshed.off",
                         "handle.off"};
  int ran = 0;
  for (const char* file : files) {
#ifdef SSV_SANITIZED
    if (std::string(file) != "femur.off") continue;
#endif
    const std::optional<TriangleMesh> mesh = test::preparedCgalMesh(file);
    if (!mesh) continue;
    ApproximateOptions o;
    o.enclose = true;
    o.error.computeIoU = true;
    const Result<ApproximateResult> r = approximate(*mesh, o);
    ASSERT_TRUE(r.ok()) << file << ": " << r.error();
    ++ran;
    const double diag = r->error.bboxDiagonal;
    const double worst = worstUncovered(*mesh, r->ssvs, 300000);
    std::printf("%s: %zu SSVs, worst uncovered %.3g of diag, IoU %.3f, outside %.3f\n", file,
                r->ssvs.size(), worst / diag, *r->error.iou, *r->error.outsideFraction);
    EXPECT_TRUE(r->enclosed) << file;
    EXPECT_LE(worst, 1e-6 * diag) << file;
    EXPECT_GT(*r->error.iou, 0.3) << file;
  }
  if (ran == 0) GTEST_SKIP() << "no meshes in " << dir;
}

}  // namespace
}  // namespace ssv::approx
