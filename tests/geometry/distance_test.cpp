// Core distances (distance.cpp) against the independent exact reference on seeded random poses,
// plus hand-computed segment/rectangle cases.
#include "ssv/geometry/distance.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "collide_test_util.h"
#include "ssv/geometry/closest_point.h"

namespace ssv {
namespace {

using test::kTol;

TEST(ClosestSegmentSegment, HandCases) {
  double s, t;
  // Crossing at right angles, 1 apart.
  EXPECT_NEAR(closestSegmentSegment({-1, 0, 0}, {1, 0, 0}, {0, -1, 1}, {0, 1, 1}, &s, &t), 1.0,
              1e-15);
  EXPECT_DOUBLE_EQ(s, 0.5);
  EXPECT_DOUBLE_EQ(t, 0.5);
  // Parallel, overlapping: distance 2, the closest points inside the overlap [1, 2] of A.
  EXPECT_NEAR(closestSegmentSegment({0, 0, 0}, {2, 0, 0}, {1, 2, 0}, {5, 2, 0}, &s, &t), 4.0,
              1e-15);
  EXPECT_GE(2 * s, 1.0 - 1e-15);
  EXPECT_NEAR((Vec3(2 * s, 0, 0) - Vec3(1 + 4 * t, 2, 0)).norm(), 2.0, 1e-15);
  // Parallel, disjoint along the axis: end to end.
  EXPECT_NEAR(closestSegmentSegment({0, 0, 0}, {1, 0, 0}, {3, 1, 0}, {4, 1, 0}, &s, &t), 5.0,
              1e-15);
  EXPECT_EQ(s, 1.0);
  EXPECT_EQ(t, 0.0);
  // Anti-parallel collinear, overlapping: distance 0.
  EXPECT_NEAR(closestSegmentSegment({0, 0, 0}, {2, 0, 0}, {3, 0, 0}, {1, 0, 0}, &s, &t), 0.0,
              1e-30);
  // Degenerate: point against segment, point against point.
  EXPECT_NEAR(closestSegmentSegment({0, 3, 0}, {0, 3, 0}, {-1, 0, 0}, {1, 0, 0}, &s, &t), 9.0,
              1e-15);
  EXPECT_DOUBLE_EQ(t, 0.5);
  EXPECT_NEAR(closestSegmentSegment({1, 2, 3}, {1, 2, 3}, {1, 2, 4}, {1, 2, 4}, &s, &t), 1.0,
              1e-15);
  // Nearly parallel (1e-9 rad): still exact.
  const double e = 1e-9;
  EXPECT_NEAR(std::sqrt(closestSegmentSegment({0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {1.5, 1 + e, 0},
                                              &s, &t)),
              1.0, 1e-15);
}

TEST(ClosestSegmentRect, HandCases) {
  const Vec3 o(0, 0, 0), e0(2, 0, 0), e1(0, 1, 0);
  double t, s, u;
  // Through the face.
  EXPECT_EQ(closestSegmentRect({1, 0.5, -1}, {1, 0.5, 1}, o, e0, e1, &t, &s, &u), 0.0);
  EXPECT_DOUBLE_EQ(t, 0.5);
  EXPECT_DOUBLE_EQ(s, 0.5);
  EXPECT_DOUBLE_EQ(u, 0.5);
  // Lying above the face, parallel: distance 0.3.
  EXPECT_NEAR(std::sqrt(closestSegmentRect({-1, 0.5, 0.3}, {1, 0.5, 0.3}, o, e0, e1, &t, &s, &u)),
              0.3, 1e-15);
  // Beside an edge, skew: closest to edge s=1 (x = 2).
  EXPECT_NEAR(std::sqrt(closestSegmentRect({3, -1, 0.5}, {3, 2, 0.5}, o, e0, e1, &t, &s, &u)),
              std::sqrt(1.0 + 0.25), 1e-15);
  EXPECT_EQ(s, 1.0);
}

TEST(ClosestRectRect, HandCases) {
  double sA, tA, sB, tB;
  // Parallel stacked squares, 0.5 apart.
  EXPECT_NEAR(std::sqrt(closestRectRect({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 0.5, 0.5},
                                        {1, 0, 0}, {0, 1, 0}, &sA, &tA, &sB, &tB)),
              0.5, 1e-15);
  // Crossing like an X: distance 0.
  EXPECT_EQ(closestRectRect({-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, {-0.5, 0, -0.5}, {1, 0, 0},
                            {0, 0, 1}, &sA, &tA, &sB, &tB),
            0.0);
  // Coplanar, one inside the other.
  EXPECT_NEAR(closestRectRect({-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, {-0.1, -0.1, 0}, {0.2, 0, 0},
                              {0, 0.2, 0}, &sA, &tA, &sB, &tB),
              0.0, 1e-30);
  // Edge to edge, skew: A's edge y=1 (x∈[0,1], z=0) and B's vertical edge... B in plane x=0.5.
  EXPECT_NEAR(std::sqrt(closestRectRect({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 2, 1}, {0, 1, 0},
                                        {0, 0, 1}, &sA, &tA, &sB, &tB)),
              std::sqrt(2.0), 1e-15);
}

// closestRectRect's edge pairs (interior critical points of the 16 edge lines, distance as the
// lines' distance) against the brute force over the same candidates: every edge pair by
// closestSegmentSegment and every corner against the other rectangle. Seeded poses with B
// lifted clear of A's plane (no crossing), many of them with an edge-edge closest pair (B
// rotated mostly about the vertical, so edges pass over edges), some near-parallel.
TEST(ClosestRectRect, EdgePairsMatchBruteForceSeeded) {
  Rng rng(0x5eed0033);
  int edgeWins = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec3 oA(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Vec3 e0A(rng.uniform(0.1, 1.5), 0, 0), e1A(0, rng.uniform(0.1, 1.5), 0);
    const double tilt = i % 4 == 0 ? rng.uniform(-1e-6, 1e-6) : rng.uniform(-1.5, 1.5);
    const Mat3 R = (Eigen::AngleAxisd(rng.uniform(-M_PI, M_PI), Vec3::UnitZ()) *
                    Eigen::AngleAxisd(tilt, Vec3::UnitX()))
                       .toRotationMatrix();
    const Vec3 e0B = R * Vec3(rng.uniform(0.1, 1.5), 0, 0);
    const Vec3 e1B = R * Vec3(0, rng.uniform(0.1, 1.5), 0);
    Vec3 oB = oA + Vec3(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), 0);
    const double lowest = std::min({0.0, e0B.z(), e1B.z(), e0B.z() + e1B.z()});
    oB.z() = oA.z() - lowest + rng.uniform(1e-4, 0.5);  // every corner of B above A's plane
    double sA, tA, sB, tB;
    const double d2 = closestRectRect(oA, e0A, e1A, oB, e0B, e1B, &sA, &tA, &sB, &tB);
    const std::array<Vec3, 4> cA = {oA, oA + e0A, oA + e0A + e1A, oA + e1A};
    const std::array<Vec3, 4> cB = {oB, oB + e0B, oB + e0B + e1B, oB + e1B};
    double brute = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4; ++k) {
      brute = std::min(brute, (cA[k] - closestPointOnRect(cA[k], oB, e0B, e1B)).squaredNorm());
      brute = std::min(brute, (cB[k] - closestPointOnRect(cB[k], oA, e0A, e1A)).squaredNorm());
    }
    const double cornerBest = brute;
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        double s, t;
        brute = std::min(
            brute, closestSegmentSegment(cA[a], cA[(a + 1) & 3], cB[b], cB[(b + 1) & 3], &s, &t));
      }
    }
    edgeWins += brute < cornerBest * (1.0 - 1e-9);
    const double d = std::sqrt(d2), ref = std::sqrt(brute);
    ASSERT_NEAR(d, ref, 1e-12 * (1.0 + ref)) << "pose " << i;
    // The parameters realise the distance.
    const Vec3 pA = oA + sA * e0A + tA * e1A, pB = oB + sB * e0B + tB * e1B;
    ASSERT_NEAR((pB - pA).norm(), ref, 1e-12 * (1.0 + ref)) << "pose " << i;
    ASSERT_TRUE(sA >= 0.0 && sA <= 1.0 && tA >= 0.0 && tA <= 1.0 && sB >= 0.0 && sB <= 1.0 &&
                tB >= 0.0 && tB <= 1.0);
  }
  EXPECT_GT(edgeWins, 400);  // the edge-pair step decided a good share of the poses
}

// closestRectRect evaluates only the edge pairs that pass its Voronoi mask; these poses put the
// rectangles where that mask is decided at its margins: faces parallel and stacked (h may be
// 0: coplanar overlaps, crossing edges), B's corners on A's edge lines or on their extensions
// (B axis-aligned on a half-unit grid), near-parallel tilts, and all of it far from the origin
// (the margin scales with the coordinates). Every pose both ways, against the brute force over
// all 16 segment pairs and 8 corners (exact here: B never goes below A's plane, so no edge
// crosses a face unless it lies in the plane, where the brute force's segment pairs see it).
TEST(ClosestRectRect, EdgePairMaskKeepsClosestPairSeeded) {
  Rng rng(0x5eed3372);
  // Squared distance over the corners and over everything; *corners: the corners' alone.
  auto bruteForce = [](const Vec3& oA, const Vec3& e0A, const Vec3& e1A, const Vec3& oB,
                       const Vec3& e0B, const Vec3& e1B, double* corners) {
    const std::array<Vec3, 4> cA = {oA, oA + e0A, oA + e0A + e1A, oA + e1A};
    const std::array<Vec3, 4> cB = {oB, oB + e0B, oB + e0B + e1B, oB + e1B};
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4; ++k) {
      best = std::min(best, (cA[k] - closestPointOnRect(cA[k], oB, e0B, e1B)).squaredNorm());
      best = std::min(best, (cB[k] - closestPointOnRect(cB[k], oA, e0A, e1A)).squaredNorm());
    }
    *corners = best;
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        double s, t;
        best = std::min(
            best, closestSegmentSegment(cA[a], cA[(a + 1) & 3], cB[b], cB[(b + 1) & 3], &s, &t));
      }
    }
    return best;
  };
  int edgeWins = 0;
  for (int i = 0; i < 6000; ++i) {
    const int family = i % 3;
    const Vec3 far = i % 2 ? Vec3(1e3, -7e2, 4e2) : Vec3::Zero();
    const double a = 0.5 * static_cast<double>(1 + rng.below(4));
    const double b = 0.5 * static_cast<double>(1 + rng.below(4));
    const Vec3 oA = far + Vec3(0.0, 0.0, 0.0), e0A(a, 0, 0), e1A(0, b, 0);
    Vec3 oB, e0B, e1B;
    if (family == 0) {
      // Parallel faces: B rotated about z (by a quarter turn or a random angle), h ≥ 0 above.
      const double ang = rng.below(2) ? 0.5 * M_PI * static_cast<double>(rng.below(4))
                                      : rng.uniform(-M_PI, M_PI);
      const Mat3 R = Eigen::AngleAxisd(ang, Vec3::UnitZ()).toRotationMatrix();
      e0B = R * Vec3(0.5 * static_cast<double>(1 + rng.below(4)), 0, 0);
      e1B = R * Vec3(0, 0.5 * static_cast<double>(1 + rng.below(4)), 0);
      const double h = rng.below(4) == 0 ? 0.0 : rng.uniform(0.0, 0.5);
      oB = far + Vec3(0.5 * static_cast<double>(static_cast<int>(rng.below(9)) - 4),
                      0.5 * static_cast<double>(static_cast<int>(rng.below(9)) - 4), h);
    } else if (family == 1) {
      // B axis-aligned in a vertical plane on the half-unit grid: its corners on A's edge lines,
      // its bottom edge at height h ≥ 0.
      const int axis = static_cast<int>(rng.below(2));
      e0B = axis ? Vec3(0, 0.5 * static_cast<double>(1 + rng.below(4)), 0)
                 : Vec3(0.5 * static_cast<double>(1 + rng.below(4)), 0, 0);
      e1B = Vec3(0, 0, 0.5 * static_cast<double>(1 + rng.below(3)));
      const double h = rng.below(3) == 0 ? 0.0 : 0.5 * static_cast<double>(rng.below(3));
      oB = far + Vec3(0.5 * static_cast<double>(static_cast<int>(rng.below(9)) - 4),
                      0.5 * static_cast<double>(static_cast<int>(rng.below(9)) - 4), h);
    } else {
      // Tilted by 1e-6 .. 1.5 rad about a random axis, lifted clear of A's plane.
      const double tilt = std::pow(10.0, rng.uniform(-6.0, 0.18));
      const Mat3 R = (Eigen::AngleAxisd(rng.uniform(-M_PI, M_PI), Vec3::UnitZ()) *
                      Eigen::AngleAxisd(tilt, test::randomUnit(rng)))
                         .toRotationMatrix();
      e0B = R * Vec3(rng.uniform(0.1, 2.0), 0, 0);
      e1B = R * Vec3(0, rng.uniform(0.1, 2.0), 0);
      oB = far + Vec3(rng.uniform(-2.5, 2.5), rng.uniform(-2.5, 2.5), 0);
      const double lowest = std::min({0.0, e0B.z(), e1B.z(), e0B.z() + e1B.z()});
      oB.z() = far.z() - lowest + (rng.below(4) == 0 ? 0.0 : rng.uniform(0.0, 0.3));
    }
    double corners;
    const double ref2 = bruteForce(oA, e0A, e1A, oB, e0B, e1B, &corners), ref = std::sqrt(ref2);
    edgeWins += ref2 < corners * (1.0 - 1e-9);
    for (int order = 0; order < 2; ++order) {
      const Vec3& o0 = order ? oB : oA;
      const Vec3& f0 = order ? e0B : e0A;
      const Vec3& g0 = order ? e1B : e1A;
      const Vec3& o1 = order ? oA : oB;
      const Vec3& f1 = order ? e0A : e0B;
      const Vec3& g1 = order ? e1A : e1B;
      double s0, t0, s1, t1;
      const double d = std::sqrt(closestRectRect(o0, f0, g0, o1, f1, g1, &s0, &t0, &s1, &t1));
      const double tol = 1e-12 * (1.0 + ref + far.norm());
      ASSERT_NEAR(d, ref, tol) << "pose " << i << " order " << order;
      const Vec3 p0 = o0 + s0 * f0 + t0 * g0, p1 = o1 + s1 * f1 + t1 * g1;
      ASSERT_NEAR((p1 - p0).norm(), ref, tol) << "pose " << i << " order " << order;
    }
  }
  EXPECT_GT(edgeWins, 150);  // poses decided by an edge pair (strictly nearer than the corners)
}

// Every pair (all 9 ordered kinds, so the six core pairs both ways) vs the reference.
TEST(CoreDistance, MatchesReferenceOnRandomPoses) {
  Rng rng(0x5eed0001);
  for (int ka = 0; ka < kSSVKindCount; ++ka) {
    for (int kb = 0; kb < kSSVKindCount; ++kb) {
      double maxErr = 0.0;
      for (int i = 0; i < 1500; ++i) {
        const bool aligned = i % 2 == 1;
        const SSV a = test::randomSSV(rng, static_cast<SSVKind>(ka), aligned);
        const SSV b = test::randomSSV(rng, static_cast<SSVKind>(kb), aligned);
        const Transform bInA = test::randomPose(rng, aligned);
        const CoreDistance cd = coreDistance(a, b, bInA);
        const double ref = test::referenceDistance(test::paramSet(a, Transform{}),
                                                   test::paramSet(b, bInA));
        maxErr = std::max(maxErr, std::abs(cd.distance - ref));
        ASSERT_NEAR(cd.distance, ref, kTol) << kindName(static_cast<SSVKind>(ka)) << "–"
                                            << kindName(static_cast<SSVKind>(kb)) << " pose " << i;
        // The reported points are on the cores and realise the distance.
        EXPECT_NEAR(distanceToCore(a, cd.pointA), 0.0, kTol);
        EXPECT_NEAR(distanceToCore(transformed(b, bInA), cd.pointB), 0.0, kTol);
        EXPECT_NEAR((cd.pointB - cd.pointA).norm(), cd.distance, 1e-15);
        EXPECT_NEAR(ssvDistance(a, b, bInA), ref - radiusOf(a) - radiusOf(b), kTol);
      }
      EXPECT_LT(maxErr, kTol);
    }
  }
}

}  // namespace
}  // namespace ssv
