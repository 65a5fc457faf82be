// Tests for the machined-part candidates: inscribed SSVs, slab stacks, planar patches, the
// union scorer and the automatic choice.
#include "ssv/approx/machined.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "ssv/approx/approximate.h"
#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/mesh_primitives.h"

namespace ssv::approx {
namespace {

std::vector<int> allTriangles(const TriangleMesh& mesh) {
  std::vector<int> t(mesh.triangles.size());
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = int(i);
  return t;
}

/// Midpoint subdivision, `levels` times (each triangle into four, shared edge midpoints, so the
/// mesh stays closed); flat faces stay flat.
TriangleMesh subdivide(TriangleMesh mesh, int levels) {
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const std::pair<int, int> key(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      mesh.vertices.push_back(0.5 *
                              (mesh.vertices[std::size_t(a)] + mesh.vertices[std::size_t(b)]));
      return mid[key] = mesh.numVertices() - 1;
    };
    std::vector<std::array<int, 3>> out;
    for (const auto& t : mesh.triangles) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      out.push_back({t[0], ab, ca});
      out.push_back({ab, t[1], bc});
      out.push_back({ca, bc, t[2]});
      out.push_back({ab, bc, ca});
    }
    mesh.triangles = std::move(out);
  }
  return mesh;
}

TEST(InscribedSSV, TouchesAllSixFacesOfTheBox) {
  const Vec3 c(1, 2, 3), h(2.0, 0.5, 1.0);
  const SSV s = inscribedSSV(c, Mat3::Identity(), h);
  ASSERT_EQ(kindOf(s), SSVKind::kRect);
  EXPECT_DOUBLE_EQ(radiusOf(s), 0.5);  // half the smallest side
  // The face centres lie on the SSV's surface, the box corners outside it.
  for (int a = 0; a < 3; ++a)
    for (double sg : {-1.0, 1.0}) {
      Vec3 p = c;
      p[a] += sg * h[a];
      EXPECT_NEAR(signedDistance(s, p), 0.0, 1e-12) << a << " " << sg;
    }
  EXPECT_GT(signedDistance(s, c + h), 0.0);
  // A cube is a sphere, a square rod a capsule.
  EXPECT_EQ(kindOf(inscribedSSV(c, Mat3::Identity(), Vec3(1, 1, 1))), SSVKind::kPoint);
  const SSV rod = inscribedSSV(c, Mat3::Identity(), Vec3(0.2, 3, 0.2));
  ASSERT_EQ(kindOf(rod), SSVKind::kLine);
  EXPECT_NEAR(std::get<LineSSV>(rod).length(), 2 * (3 - 0.2), 1e-12);
}

TEST(SlabStack, BoxBecomesSlabsThatFillIt) {
  // Box 2 × 2 × 1 in four slabs across z: each slab 2 × 2 × 0.25, an RSS of radius 0.125 on a
  // 1.75 × 1.75 core at the slab's mid-plane.
  const TriangleMesh box = makeBox(Vec3::Zero(), Vec3(1, 1, 0.5));
  const std::vector<SSV> s = slabStack(box, allTriangles(box), Mat3::Identity(), 2, 4);
  ASSERT_EQ(s.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    ASSERT_EQ(kindOf(s[std::size_t(i)]), SSVKind::kRect);
    const RectSSV& r = std::get<RectSSV>(s[std::size_t(i)]);
    EXPECT_NEAR(r.radius, 0.125, 1e-12);
    EXPECT_NEAR(r.edge0.norm(), 1.75, 1e-12);
    EXPECT_NEAR(r.edge1.norm(), 1.75, 1e-12);
    EXPECT_NEAR((r.origin + 0.5 * (r.edge0 + r.edge1)).z(), -0.5 + 0.125 + 0.25 * i, 1e-12);
  }
}

TEST(DominantFrame, BoxAxesFromItsFaces) {
  // A box rotated about z by 30°: its largest faces (normal ±z) first, then x' (4 × 1 faces).
  TriangleMesh box = makeBox(Vec3::Zero(), Vec3(2, 1, 0.25));
  const double a = kPi / 6;
  Mat3 R;
  R << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  for (Vec3& v : box.vertices) v = R * v;
  const Mat3 f = dominantFrame(box, allTriangles(box), Mat3::Identity());
  EXPECT_NEAR(std::abs(f.col(0).dot(Vec3::UnitZ())), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(f.col(1).dot(R.col(1))), 1.0, 1e-12);  // the 4 × 0.5 faces have normal y'
  EXPECT_NEAR(f.determinant(), 1.0, 1e-12);
}

TEST(PlanarPatchFraction, BoxIsPlanarSphereIsNot) {
  EXPECT_DOUBLE_EQ(planarPatchFraction(makeBox(Vec3::Zero(), Vec3(1, 2, 3))), 1.0);
  EXPECT_LT(planarPatchFraction(makeIcosphere(Vec3::Zero(), 1.0, 4)), 0.01);
}

TEST(UnionScorer, ExactFillScoresBetterThanASphere) {
  const TriangleMesh box = makeBox(Vec3::Zero(), Vec3(1, 1, 0.5));
  const UnionScorer scorer(box);
  const UnionScore slabs = scorer.score(slabStack(box, allTriangles(box), Mat3::Identity(), 2, 8));
  const UnionScore ball = scorer.score({PointSSV{Vec3::Zero(), 1.0}});
  // Eight slabs of radius r = 1/16: the box's 8 vertices (its corners) are all (√3 − 1)r from
  // the union; the union's samples lie on the flat top and bottom (distance 0) or on the side
  // scallops (at most r, mean 0.36r); the slabs' faces pressed together (up to 0.5 deep) must
  // not count. So ½·corner < ε < ½(corner + r/2).
  const double r = 1.0 / 16, corner = (std::sqrt(3.0) - 1.0) * r;
  EXPECT_GT(slabs.epsilon, 0.5 * corner);
  EXPECT_LT(slabs.epsilon, 0.5 * (corner + 0.5 * r));
  EXPECT_GT(slabs.iou, 0.9);
  EXPECT_LT(slabs.score, ball.score);
  EXPECT_LT(ball.iou, 0.7);
  // Deterministic.
  EXPECT_EQ(scorer.score({PointSSV{Vec3::Zero(), 1.0}}).score, ball.score);
}

TEST(ChooseCandidate, FewestGoodElseLowestScore) {
  MachinedOptions o;
  std::vector<Decomposition> c(3);
  c[0].ssvs.assign(10, PointSSV{});
  c[0].score = {0.001, 0.95, 0.0025};
  c[1].ssvs.assign(4, PointSSV{});
  c[1].score = {0.005, 0.92, 0.0074};
  c[2].ssvs.assign(2, PointSSV{});
  c[2].score = {0.02, 0.5, 0.035};
  EXPECT_EQ(pickDecomposition(c, 1.0, o), 1);  // good and fewer than 0
  c[1].score.iou = 0.85;                       // no longer good: the lowest score
  EXPECT_EQ(pickDecomposition(c, 1.0, o), 0);
}

TEST(ApproximateAuto, BoxGetsSlabsSphereStaysMedial) {
  const TriangleMesh box = subdivide(makeBox(Vec3::Zero(), Vec3(1, 0.6, 0.4)), 3);
  ApproximateOptions opt;
  opt.error.computeIoU = true;
  opt.error.iouGrid = 48;
  const Result<ApproximateResult> r = approximate(box, opt);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->decomposition, "slabs");
  EXPECT_NEAR(r->planarFraction, 1.0, 1e-12);
  EXPECT_LE(r->ssvs.size(), 20u);  // the budget (MachinedOptions::maxSSVs)
  ASSERT_TRUE(r->error.unionError.has_value());
  EXPECT_LT(r->error.unionError->epsilon / r->error.bboxDiagonal, 0.01);
  EXPECT_GT(*r->error.iou, 0.85);
  ASSERT_EQ(r->triangleRegion.size(), box.triangles.size());
  // A smooth shape never enters the candidates: the paper's pipeline as with kMedial.
  const TriangleMesh ball = makeIcosphere(Vec3::Zero(), 1.0, 3);
  const Result<ApproximateResult> a = approximate(ball, ApproximateOptions{});
  ApproximateOptions medial;
  medial.method = RegionMethod::kMedial;
  const Result<ApproximateResult> m = approximate(ball, medial);
  ASSERT_TRUE(a.ok() && m.ok());
  EXPECT_EQ(a->decomposition, "medial");
  ASSERT_EQ(a->ssvs.size(), m->ssvs.size());
  EXPECT_EQ(a->error.epsilon, m->error.epsilon);
}

}  // namespace
}  // namespace ssv::approx
