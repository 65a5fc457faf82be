// Tests for the machined-part candidates: inscribed SSVs, slab stacks, planar patches, the
// union scorer and the automatic choice.
#include "ssv/approx/auto_method.h"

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

// Neighbouring facets of a fine sphere or torus differ by less than the 1° tolerance: the
// patches must still not chain across the whole surface.
TEST(PlanarPatchFraction, FineTessellationIsNotPlanar) {
  EXPECT_LT(planarPatchFraction(makeIcosphere(Vec3::Zero(), 1.0, 7)), 0.01);  // ~0.5° facets
  EXPECT_LT(planarPatchFraction(makeTorus(1.2, 0.3, 400, 420)), 0.01);
  // A fine torus beside a box: the box's faces are planar, the torus is not.
  TriangleMesh m = makeTorus(1.2, 0.3, 400, 420);
  const TriangleMesh box = makeBox(Vec3(5, 0, 0), Vec3(1, 1, 1));
  const int offset = m.numVertices();
  m.vertices.insert(m.vertices.end(), box.vertices.begin(), box.vertices.end());
  for (auto f : box.triangles) m.triangles.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
  double boxArea = 0.0, all = 0.0;
  for (int t = 0; t < m.numTriangles(); ++t) {
    all += m.triangleArea(t);
    if (t >= m.numTriangles() - box.numTriangles()) boxArea += m.triangleArea(t);
  }
  EXPECT_NEAR(planarPatchFraction(m), boxArea / all, 0.01);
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

/// `a` and `b` as one mesh (two components).
TriangleMesh joined(TriangleMesh a, const TriangleMesh& b) {
  const int base = a.numVertices();
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const auto& t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  return a;
}

/// A washer: the annulus inner ≤ ρ ≤ outer, 0 ≤ z ≤ height (a surface of revolution).
TriangleMesh makeWasher(double inner, double outer, double height, int segments) {
  return makeSurfaceOfRevolution({{inner, 0.0}, {outer, 0.0}, {outer, height}, {inner, height}},
                                 segments);
}

TEST(SectionVolume, WasherSlabsGoAroundTheHole) {
  // Four slabs across x of the washer 1 ≤ ρ ≤ 2, 0 ≤ z ≤ 0.5: the outer two (1 ≤ |x| ≤ 2) have
  // one solid section each, the middle two (|x| ≤ 1) a section in two pieces, one each side of
  // the hole, so six SSVs with the hole left empty. A section cell of a middle slab is occupied
  // when inside in half its layers: |y| ≥ √(1 − 0.5²) = 0.866, less half a cell (4/64 wide), so
  // the middle pieces keep 0.8 from the hole's point (−0.5, 0, 0.25), in the middle of slab 1.
  // slabStack's middle slabs run across the hole.
  const TriangleMesh washer = makeWasher(1.0, 2.0, 0.5, 64);
  const SectionVolume volume(washer, allTriangles(washer), Mat3::Identity(), 64);
  ASSERT_GT(volume.insideCount(), 0);
  const std::vector<SSV> s = volume.sectionSlabs(0, 4, 2);
  ASSERT_EQ(s.size(), 6u);
  const Vec3 hole(-0.5, 0.0, 0.25);
  for (const SSV& x : s) {
    EXPECT_GT(signedDistance(x, hole), 0.45);  // 0.5 to the outer slabs (|x| ≥ 1), 0.8 to the rest
    EXPECT_NEAR(radiusOf(x), 0.25, 1e-12);     // half the washer's height: plates in x, y
  }
  const std::vector<SSV> filled = slabStack(washer, allTriangles(washer), Mat3::Identity(), 0, 4);
  ASSERT_EQ(filled.size(), 4u);
  EXPECT_LT(signedDistance(filled[1], hole), 0.0);
  // With the hole empty the union is closer (ε) and overlaps the ring better (IoU; a union
  // that fills the hole has IoU ≤ |annulus| / |disk| = 3/4).
  const UnionScorer scorer(washer);
  const UnionScore around = scorer.score(s), across = scorer.score(filled);
  EXPECT_GT(around.iou, across.iou + 0.1);
  EXPECT_LT(around.score, across.score);
  // A single slab across z: the strips go around the hole too.
  for (const SSV& x : volume.sectionSlabs(2, 1, 8)) EXPECT_GT(signedDistance(x, hole), 0.0);
}

TEST(SectionVolume, TwoBlocksAreTwoRectangles) {
  // Two boxes 1 × 1 × 0.5 side by side with a gap of 1 along x: one slab across z gives one
  // rectangle per block (the gap is empty), each touching its block's top and bottom.
  const TriangleMesh two = joined(makeBox(Vec3(-1, 0, 0), Vec3(0.5, 0.5, 0.25)),
                                  makeBox(Vec3(1, 0, 0), Vec3(0.5, 0.5, 0.25)));
  const SectionVolume volume(two, allTriangles(two), Mat3::Identity(), 48);
  const std::vector<SSV> s = volume.sectionSlabs(2, 1, 4);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_GT(signedDistance(s[0], Vec3::Zero()), 0.0);
  EXPECT_GT(signedDistance(s[1], Vec3::Zero()), 0.0);
  for (const SSV& x : s) {
    ASSERT_EQ(kindOf(x), SSVKind::kRect);
    EXPECT_NEAR(radiusOf(x), 0.25, 1e-12);
    // The cell rectangle is clipped to the part's box, so it spans a block within a cell.
    const RectSSV& r = std::get<RectSSV>(x);
    EXPECT_NEAR(r.edge0.norm() + 2 * r.radius, 1.0, 3.0 / 48);
    EXPECT_NEAR(r.edge1.norm() + 2 * r.radius, 1.0, 3.0 / 48);
  }
}

TEST(UnionScorer, HausdorffIsTheFarthestPoint) {
  // A unit sphere against the box ±(1, 1, 0.5): the farthest points are the box corners, at
  // √2.25 − 1 from the sphere (none of the sphere lies farther than 0.5 from the box).
  const TriangleMesh box = subdivide(makeBox(Vec3::Zero(), Vec3(1, 1, 0.5)), 2);
  UnionScoreOptions plain;
  plain.hausdorffWeight = 0.0;
  const UnionScore s = UnionScorer(box, plain).score({PointSSV{Vec3::Zero(), 1.0}});
  EXPECT_NEAR(s.hausdorff, std::sqrt(2.25) - 1.0, 1e-9);
  UnionScoreOptions weighted = plain;
  weighted.hausdorffWeight = 0.5;
  const UnionScore w = UnionScorer(box, weighted).score({PointSSV{Vec3::Zero(), 1.0}});
  EXPECT_NEAR(w.score - s.score, 0.5 * s.hausdorff / box.bounds().diagonal(), 1e-12);
}

TEST(UnionScorer, FarthestPointNamesItsSide) {
  // The box ±(1, 1, 0.5): a unit ball misses the corners by 0.5 (a mesh vertex is farthest); a
  // thin capsule up the z axis to z = 1.3 sticks out of the top face by 0.8 (its own sample is
  // farthest; the ball's part above the face, 0.5, is nearer).
  const TriangleMesh box = subdivide(makeBox(Vec3::Zero(), Vec3(1, 1, 0.5)), 2);
  const UnionScorer scorer(box);
  const UnionScore inside = scorer.score({PointSSV{Vec3::Zero(), 1.0}});
  EXPECT_EQ(inside.farthestSSV, -1);
  EXPECT_NEAR(inside.farthestPoint.cwiseAbs().x(), 1.0, 1e-12);
  EXPECT_NEAR(inside.farthestPoint.cwiseAbs().y(), 1.0, 1e-12);
  EXPECT_NEAR(inside.farthestPoint.cwiseAbs().z(), 0.5, 1e-12);
  const UnionScore out =
      scorer.score({PointSSV{Vec3::Zero(), 1.0}, LineSSV{Vec3::Zero(), Vec3(0, 0, 1.2), 0.1}});
  EXPECT_EQ(out.farthestSSV, 1);
  EXPECT_NEAR(out.hausdorff, 0.8, 0.02);
  EXPECT_GT(out.farthestPoint.z(), 1.28);
}

TEST(TrimmedSSV, MovesTheEndNearerThePoint) {
  const LineSSV l{Vec3::Zero(), Vec3(2, 0, 0), 0.3};
  const LineSSV b = std::get<LineSSV>(trimmedSSV(l, 0, Vec3(1.8, 1, 0), 0.5));
  EXPECT_TRUE(b.a.isApprox(l.a) && b.b.isApprox(Vec3(1, 0, 0)))
      << b.a.transpose() << " " << b.b.transpose();
  const LineSSV a = std::get<LineSSV>(trimmedSSV(l, 0, Vec3(-1, 0, 0), 0.5));
  EXPECT_TRUE(a.a.isApprox(Vec3(1, 0, 0)) && a.b.isApprox(l.b));
  EXPECT_DOUBLE_EQ(a.radius, 0.3);
  const RectSSV r{Vec3::Zero(), Vec3(2, 0, 0), Vec3(0, 1, 0), 0.2};
  const RectSSV r0 = std::get<RectSSV>(trimmedSSV(r, 0, Vec3(0, 0.5, 0), 0.75));
  EXPECT_TRUE(r0.origin.isApprox(Vec3(0.5, 0, 0)) && r0.edge0.isApprox(Vec3(1.5, 0, 0)) &&
              r0.edge1.isApprox(r.edge1));
  const RectSSV r1 = std::get<RectSSV>(trimmedSSV(r, 1, Vec3(1, 1, 0), 1.5));
  EXPECT_TRUE(r1.origin.isZero() && r1.edge0.isApprox(r.edge0) &&
              r1.edge1.isApprox(Vec3(0, 1.5, 0)));
  // A PSS, and a line's missing second axis: unchanged.
  EXPECT_EQ(
      std::get<PointSSV>(trimmedSSV(PointSSV{Vec3::Ones(), 1.0}, 0, Vec3::Zero(), 0.5)).center,
      Vec3::Ones());
  EXPECT_TRUE(std::get<LineSSV>(trimmedSSV(l, 1, Vec3(1.8, 1, 0), 0.5)).b.isApprox(l.b));
}

TEST(RepairFarthest, TrimsWhatSticksOutAndFillsWhatIsMissing) {
  // The box ±(1, 0.5, 0.5) and a capsule of radius 0.5 along x whose +x cap reaches x = 1.8,
  // 0.8 beyond the face: the repair trims that end (the far point moves to the box's corners).
  const TriangleMesh box = subdivide(makeBox(Vec3::Zero(), Vec3(1, 0.5, 0.5)), 2);
  const UnionScorer scorer(box);
  const double diag = box.bounds().diagonal();
  const std::vector<SSV> start = {LineSSV{Vec3(-0.5, 0, 0), Vec3(1.3, 0, 0), 0.5}};
  std::vector<SSV> first;
  for (int threads : {1, 2}) {
    UnionScore score = scorer.score(start);
    ASSERT_EQ(score.farthestSSV, 0);
    const double before = score.score + 0.2 * score.hausdorff / diag;
    int moves = -1;
    const std::vector<SSV> out =
        repairFarthest(scorer, start, {}, 1, &score, diag, 0.2, 12, threads, &moves);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(moves, 0);  // changed in place
    EXPECT_LT(score.hausdorff, 0.45);
    EXPECT_LT(score.score + 0.2 * score.hausdorff / diag, before);
    EXPECT_EQ(score.score, scorer.score(out).score);
    const LineSSV& l = std::get<LineSSV>(out[0]);
    EXPECT_LT(std::max(l.a.x(), l.b.x()) + l.radius, 1.3);
    if (first.empty()) {
      first = out;
    } else {
      EXPECT_EQ(std::get<LineSSV>(first[0]).b, l.b);  // the same for any thread count
    }
  }
  // Two cubes, the right one uncovered: the pool's ball nearest its farthest vertex is added
  // (within the budget).
  const TriangleMesh two = joined(subdivide(makeBox(Vec3(-2, 0, 0), Vec3(0.5, 0.5, 0.5)), 2),
                                  subdivide(makeBox(Vec3(2, 0, 0), Vec3(0.5, 0.5, 0.5)), 2));
  const UnionScorer pair(two);
  const std::vector<SSV> pool = {PointSSV{Vec3(10, 0, 0), 0.5}, PointSSV{Vec3(2, 0, 0), 0.5}};
  const std::vector<SSV> left = {PointSSV{Vec3(-2, 0, 0), 0.5}};
  UnionScore score = pair.score(left);
  int moves = 0;
  const std::vector<SSV> out =
      repairFarthest(pair, left, pool, 2, &score, two.bounds().diagonal(), 0.2, 1, 0, &moves);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(moves, 1);
  EXPECT_NEAR(std::get<PointSSV>(out[1]).center.x(), 2.0, 1e-12);
  score = pair.score(left);
  EXPECT_EQ(repairFarthest(pair, left, pool, 1, &score, two.bounds().diagonal(), 0.2, 1).size(),
            1u);
}

TEST(EditAgainstUnion, AddsTheMissingPartDropsTheStray) {
  // Two unit cubes centred at x = ∓2; the start covers the left one with its inscribed ball. Of
  // the pool (a ball far off, the right cube's ball) only the right cube's lowers the score;
  // a stray ball above the gap adds only volume outside the mesh and is dropped.
  const TriangleMesh two = joined(subdivide(makeBox(Vec3(-2, 0, 0), Vec3(0.5, 0.5, 0.5)), 2),
                                  subdivide(makeBox(Vec3(2, 0, 0), Vec3(0.5, 0.5, 0.5)), 2));
  const UnionScorer scorer(two);
  const SSV left = PointSSV{Vec3(-2, 0, 0), 0.5}, stray = PointSSV{Vec3(0, 2, 0), 0.4};
  const std::vector<SSV> pool = {PointSSV{Vec3(10, 0, 0), 0.5}, PointSSV{Vec3(2, 0, 0), 0.5}};
  for (int threads : {1, 2}) {
    UnionScore score = scorer.score({left, stray});
    const double before = score.score;
    int moves = 0;
    const std::vector<SSV> out =
        editAgainstUnion(scorer, {left, stray}, pool, 3, &score, 8, threads, &moves);
    ASSERT_EQ(out.size(), 2u) << threads;
    EXPECT_EQ(moves, 2);  // one addition, one removal
    EXPECT_NEAR(std::get<PointSSV>(out[0]).center.x(), -2.0, 1e-12);
    EXPECT_NEAR(std::get<PointSSV>(out[1]).center.x(), 2.0, 1e-12);
    EXPECT_LT(score.score, before);
    EXPECT_EQ(score.score, scorer.score(out).score);
  }
  // Without removals (drop false, the organic edit) the stray stays.
  UnionScore kept = scorer.score({left, stray});
  EXPECT_EQ(editAgainstUnion(scorer, {left, stray}, pool, 3, &kept, 8, 1, nullptr, false).size(),
            3u);
  // The budget caps the additions.
  UnionScore score = scorer.score({left});
  EXPECT_EQ(editAgainstUnion(scorer, {left}, pool, 1, &score).size(), 1u);
}

TEST(ChooseCandidate, FewestGoodElseLowestScore) {
  AutoMethodOptions o;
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
  EXPECT_LE(r->ssvs.size(), 20u);  // the budget (AutoMethodOptions::maxSSVs)
  ASSERT_TRUE(r->error.unionError.has_value());
  EXPECT_LT(r->error.unionError->epsilon / r->error.bboxDiagonal, 0.01);
  EXPECT_GT(*r->error.iou, 0.85);
  ASSERT_EQ(r->triangleRegion.size(), box.triangles.size());
  // A smooth shape never enters the stacks: without AutoMethodOptions::organic (the default)
  // the paper's pipeline as with kMedial; with it the medial result edited with the k-means
  // SSVs, the union error no worse, the same on 1 and 2 threads.
  const TriangleMesh ball = makeIcosphere(Vec3::Zero(), 1.0, 3);
  const Result<ApproximateResult> a = approximate(ball, ApproximateOptions{});
  ApproximateOptions medial;
  medial.method = RegionMethod::kMedial;
  const Result<ApproximateResult> m = approximate(ball, medial);
  ApproximateOptions organic;
  organic.autoMethod.organic = true;
  organic.medial.threads = 1;
  const Result<ApproximateResult> o = approximate(ball, organic);
  organic.medial.threads = 2;
  const Result<ApproximateResult> o2 = approximate(ball, organic);
  ASSERT_TRUE(a.ok() && m.ok() && o.ok() && o2.ok());
  ASSERT_EQ(o->ssvs.size(), o2->ssvs.size());
  EXPECT_EQ(o->error.epsilon, o2->error.epsilon);
  EXPECT_EQ(a->decomposition, "medial");
  ASSERT_EQ(a->ssvs.size(), m->ssvs.size());
  EXPECT_EQ(a->error.epsilon, m->error.epsilon);
  EXPECT_TRUE(o->decomposition.rfind("medial", 0) == 0 || o->decomposition.rfind("kmeans", 0) == 0)
      << o->decomposition;
  ASSERT_TRUE(o->error.unionError && m->error.unionError);
  EXPECT_LE(o->error.unionError->epsilon, m->error.unionError->epsilon);
  std::printf("ball: %s, %zu SSVs, union eps %.5f (medial %.5f)\n", o->decomposition.c_str(),
              o->ssvs.size(), o->error.unionError->epsilon, m->error.unionError->epsilon);
}

TEST(ApproximateAuto, WasherKeepsItsHole) {
  // The automatic method on a washer (planar top, bottom and outer facets; each inner facet is
  // below 0.2 % of the area, and the inner wall is π/(2π + π + 2·3π) = 1/9 of it): the hole's
  // centre lies outside every SSV, and the IoU is above the slab stacks' that fill the hole
  // (at most 0.62 on this 0.5-thick washer).
  const TriangleMesh washer = makeWasher(1.0, 2.0, 0.5, 64);
  ApproximateOptions opt;
  opt.error.computeIoU = true;
  opt.error.iouGrid = 64;
  const Result<ApproximateResult> r = approximate(washer, opt);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_NEAR(r->planarFraction, 8.0 / 9.0, 0.01);
  EXPECT_LE(r->ssvs.size(), 20u);
  for (const SSV& x : r->ssvs) EXPECT_GT(signedDistance(x, Vec3(0, 0, 0.25)), 0.0);
  EXPECT_GT(*r->error.iou, 0.7);
}

}  // namespace
}  // namespace ssv::approx
