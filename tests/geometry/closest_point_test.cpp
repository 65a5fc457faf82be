// Tests approx/geometry/src/closest_point.cpp: hand-computed cases, brute-force comparison with
// dense sampling of the core (seeded random cases), optimality (KKT) conditions, degenerate
// cores, signed distance and closest surface points.

#include "ssv/geometry/closest_point.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ssv/geometry/random.h"

namespace ssv {
namespace {

Vec3 randomVec(Rng& rng, double lo, double hi) {
  return Vec3(rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi));
}

Mat3 randomRotation(Rng& rng) {
  return Quat(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))
      .normalized()
      .toRotationMatrix();
}

/// A query point: mostly around the core, sometimes far away, sometimes exactly on the core's
/// plane / line or on the core itself.
Vec3 randomQuery(Rng& rng, const Vec3& center, double size, const Vec3& onCore) {
  switch (rng.below(6)) {
    case 0:
      return center + randomVec(rng, -50 * size, 50 * size);
    case 1:
      return onCore;
    default:
      return center + randomVec(rng, -2 * size, 2 * size);
  }
}

/// KKT conditions of min |x − p(t)|² over t ∈ [0,1]: `g` = (x − p)·(dp/dt) vanishes inside
/// and points out of the interval at an active bound.
void expectKkt(double t, double g, double tol) {
  if (t > 0.0 && t < 1.0) {
    EXPECT_NEAR(g, 0.0, tol);
  } else if (t == 0.0) {
    EXPECT_LE(g, tol);
  } else {
    EXPECT_GE(g, -tol);
  }
}

TEST(ClosestPointOnSegment, HandComputed) {
  const Vec3 a(0, 0, 0), b(2, 0, 0);
  double t = -1;
  EXPECT_EQ(closestPointOnSegment(Vec3(1, 1, 0), a, b, &t), Vec3(1, 0, 0));
  EXPECT_EQ(t, 0.5);
  EXPECT_EQ(closestPointOnSegment(Vec3(-1, 1, 0), a, b, &t), a);
  EXPECT_EQ(t, 0.0);
  EXPECT_EQ(closestPointOnSegment(Vec3(3, -1, 2), a, b, &t), b);
  EXPECT_EQ(t, 1.0);
  EXPECT_EQ(closestPointOnSegment(Vec3(0.5, 0, 0), a, b, &t), Vec3(0.5, 0, 0));
  EXPECT_EQ(t, 0.25);
}

TEST(ClosestPointOnSegment, MatchesBruteForceAndKkt) {
  Rng rng(101);
  const int kSamples = 20000;
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3 a = randomVec(rng, -2, 2);
    const Vec3 b = a + rng.uniform(0.01, 3.0) * randomVec(rng, -1, 1);
    const double len = (b - a).norm();
    const Vec3 x = randomQuery(rng, 0.5 * (a + b), len, a + rng.uniform() * (b - a));
    double t = -1;
    const Vec3 p = closestPointOnSegment(x, a, b, &t);
    ASSERT_GE(t, 0.0);
    ASSERT_LE(t, 1.0);
    EXPECT_LT((p - (a + t * (b - a))).norm(), 1e-14 * (1 + a.norm() + b.norm()));
    const double d = (x - p).norm();
    double brute = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= kSamples; ++k) {
      brute = std::min(brute, (x - (a + (static_cast<double>(k) / kSamples) * (b - a))).norm());
    }
    const double tol = 1e-12 * (1 + x.norm());
    EXPECT_LE(d, brute + tol);                         // exact is the minimum
    EXPECT_LE(brute - d, 0.5 * len / kSamples + tol);  // within half a sample spacing
    // KKT: the gradient of |x − p|² along the segment vanishes inside, points outwards at ends.
    const double g = (x - p).dot(b - a);
    const double gtol = 1e-11 * (1 + x.norm()) * len;
    expectKkt(t, g, gtol);
  }
}

TEST(ClosestPointOnSegment, Degenerate) {
  const Vec3 a(1, 2, 3);
  double t = -1;
  EXPECT_EQ(closestPointOnSegment(Vec3(5, 5, 5), a, a, &t), a);
  EXPECT_EQ(t, 0.0);
  const SSV s = LineSSV{a, a, 0.5};
  EXPECT_NEAR(signedDistance(s, Vec3(1, 2, 5)), 1.5, 1e-15);
}

TEST(ClosestPointOnRect, HandComputed) {
  const Vec3 o(0, 0, 0), e0(2, 0, 0), e1(0, 1, 0);
  double s = -1, t = -1;
  EXPECT_EQ(closestPointOnRect(Vec3(1, 0.5, 3), o, e0, e1, &s, &t), Vec3(1, 0.5, 0));
  EXPECT_EQ(s, 0.5);
  EXPECT_EQ(t, 0.5);
  EXPECT_EQ(closestPointOnRect(Vec3(3, 2, -1), o, e0, e1, &s, &t), Vec3(2, 1, 0));  // corner
  EXPECT_EQ(s, 1.0);
  EXPECT_EQ(t, 1.0);
  EXPECT_EQ(closestPointOnRect(Vec3(-1, 0.5, 1), o, e0, e1, &s, &t), Vec3(0, 0.5, 0));  // edge
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(t, 0.5);
  EXPECT_EQ(closestPointOnRect(Vec3(1.5, -4, 0), o, e0, e1), Vec3(1.5, 0, 0));  // in plane
}

TEST(ClosestPointOnRect, MatchesBruteForceAndKkt) {
  Rng rng(202);
  const int kGrid = 300;
  for (int trial = 0; trial < 40; ++trial) {
    const Mat3 R = randomRotation(rng);
    const Vec3 o = randomVec(rng, -2, 2);
    const Vec3 e0 = rng.uniform(0.05, 3.0) * R.col(0), e1 = rng.uniform(0.05, 3.0) * R.col(1);
    const double size = (e0 + e1).norm();
    Vec3 x =
        randomQuery(rng, o + 0.5 * (e0 + e1), size, o + rng.uniform() * e0 + rng.uniform() * e1);
    if (trial % 5 == 0) x -= (x - o).dot(R.col(2)) * R.col(2);  // exactly in the plane
    double s = -1, t = -1;
    const Vec3 p = closestPointOnRect(x, o, e0, e1, &s, &t);
    ASSERT_TRUE(s >= 0.0 && s <= 1.0 && t >= 0.0 && t <= 1.0);
    EXPECT_LT((p - (o + s * e0 + t * e1)).norm(), 1e-14 * (1 + o.norm() + size));
    const double d = (x - p).norm();
    double brute = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= kGrid; ++i) {
      for (int j = 0; j <= kGrid; ++j) {
        const Vec3 q =
            o + (static_cast<double>(i) / kGrid) * e0 + (static_cast<double>(j) / kGrid) * e1;
        brute = std::min(brute, (x - q).squaredNorm());
      }
    }
    brute = std::sqrt(brute);
    const double tol = 1e-12 * (1 + x.norm());
    EXPECT_LE(d, brute + tol);
    EXPECT_LE(brute - d, 0.5 * size / kGrid + tol);
    // KKT per edge direction.
    const double gtol = 1e-11 * (1 + x.norm()) * size;
    const double g0 = (x - p).dot(e0), g1 = (x - p).dot(e1);
    expectKkt(s, g0, gtol);
    expectKkt(t, g1, gtol);
  }
}

TEST(ClosestPointOnRect, DegenerateRectangles) {
  Rng rng(303);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec3 o = randomVec(rng, -1, 1), e = randomVec(rng, -1, 1), x = randomVec(rng, -3, 3);
    // One zero edge (either one) = the segment along the other edge.
    const Vec3 seg = closestPointOnSegment(x, o, o + e);
    EXPECT_LT((closestPointOnRect(x, o, e, Vec3::Zero()) - seg).norm(), 1e-14);
    EXPECT_LT((closestPointOnRect(x, o, Vec3::Zero(), e) - seg).norm(), 1e-14);
    // Both zero = the point.
    double s = -1, t = -1;
    EXPECT_EQ(closestPointOnRect(x, o, Vec3::Zero(), Vec3::Zero(), &s, &t), o);
    EXPECT_EQ(s, 0.0);
    EXPECT_EQ(t, 0.0);
    // Through the SSV API.
    EXPECT_NEAR(distanceToCore(RectSSV{o, e, Vec3::Zero(), 0.1}, x),
                distanceToCore(LineSSV{o, o + e, 0.1}, x), 1e-14);
    EXPECT_NEAR(distanceToCore(RectSSV{o, Vec3::Zero(), Vec3::Zero(), 0.1}, x),
                distanceToCore(PointSSV{o, 0.1}, x), 1e-14);
  }
}

TEST(SignedDistance, SignsAndValues) {
  const SSV ball = PointSSV{Vec3(1, 0, 0), 0.5};
  EXPECT_NEAR(signedDistance(ball, Vec3(1, 0, 0)), -0.5, 1e-15);
  EXPECT_NEAR(signedDistance(ball, Vec3(1, 2, 0)), 1.5, 1e-15);
  const SSV capsule = LineSSV{Vec3(0, 0, 0), Vec3(0, 0, 2), 0.25};
  EXPECT_NEAR(signedDistance(capsule, Vec3(0.1, 0, 1)), -0.15, 1e-15);
  EXPECT_NEAR(signedDistance(capsule, Vec3(0, 0, 3)), 0.75, 1e-15);
  const SSV rect = RectSSV{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 1, 0), 0.1};
  EXPECT_NEAR(signedDistance(rect, Vec3(1, 0.5, 0.05)), -0.05, 1e-15);
  EXPECT_NEAR(signedDistance(rect, Vec3(3, 0.5, 0)), 0.9, 1e-15);
  EXPECT_NEAR(signedDistance(rect, Vec3(5, 5, 0)), 5.0 - 0.1, 1e-15);  // 3-4-5 from the corner
  EXPECT_EQ(kindOf(rect), SSVKind::kRect);
}

TEST(ClosestPointOnSurface, OnSurfaceAndNearest) {
  Rng rng(404);
  for (int trial = 0; trial < 300; ++trial) {
    const Mat3 R = randomRotation(rng);
    const Vec3 o = randomVec(rng, -1, 1);
    const double r = rng.uniform(0.05, 0.5);
    SSV s;
    Vec3 corePoint;
    switch (trial % 3) {
      case 0:
        s = PointSSV{o, r};
        corePoint = o;
        break;
      case 1: {
        const Vec3 b = o + rng.uniform(0.1, 2) * R.col(0);
        s = LineSSV{o, b, r};
        corePoint = o + rng.uniform() * (b - o);
        break;
      }
      default: {
        const Vec3 e0 = rng.uniform(0.1, 2) * R.col(0), e1 = rng.uniform(0.1, 2) * R.col(1);
        s = RectSSV{o, e0, e1, r};
        corePoint = o + rng.uniform() * e0 + rng.uniform() * e1;
      }
    }
    const Vec3 x = trial % 7 == 0 ? corePoint : corePoint + randomVec(rng, -1, 1);
    const Vec3 y = closestPointOnSurface(s, x);
    EXPECT_NEAR(signedDistance(s, y), 0.0, 1e-12);
    if (distanceToCore(s, x) > 1e-9) {
      // Nearest surface point: the distance to it is |signed distance|.
      EXPECT_NEAR((x - y).norm(), std::abs(signedDistance(s, x)), 1e-12);
    } else {
      EXPECT_NEAR((x - y).norm(), r, 1e-12);
    }
  }
  // On the core of a rectangle the direction is the core normal.
  const RectSSV rect{Vec3::Zero(), Vec3(2, 0, 0), Vec3(0, 1, 0), 0.3};
  EXPECT_LT((closestPointOnSurface(rect, Vec3(1, 0.5, 0)) - Vec3(1, 0.5, 0.3)).norm(), 1e-15);
  // On the axis of a capsule: a point at distance r perpendicular to the axis.
  const LineSSV cap{Vec3::Zero(), Vec3(0, 0, 2), 0.3};
  const Vec3 y = closestPointOnSurface(cap, Vec3(0, 0, 1));
  EXPECT_NEAR(y.z(), 1.0, 1e-15);
  EXPECT_NEAR(std::hypot(y.x(), y.y()), 0.3, 1e-15);
}

TEST(ClosestPointOnSurface, QueriesOnTheCoreStayOnTheSurface) {
  // Regression: for x on (or within rounding of) the core, x − c is rounding noise whose
  // direction is arbitrary; it must not be used as is (it pointed along the core → inside).
  const LineSSV line{Vec3(0.1, 0.2, 0.3), Vec3(1.3, -0.7, 0.9), 0.3};
  const RectSSV rect{Vec3(0.1, 0.2, 0.3), Vec3(1.2, -0.9, 0.6), Vec3(0.0, 0.6, 0.9), 0.2};
  ASSERT_NEAR(rect.edge0.dot(rect.edge1), 0.0, 1e-15);
  const RectSSV sliver{Vec3(0.1, 0.2, 0.3), Vec3(1.2, -0.9, 0.6), Vec3::Zero(), 0.2};
  for (int i = 0; i <= 200; ++i) {
    const double u = i / 200.0, v = std::fmod(0.37 * i, 1.0);
    const Vec3 xl = line.a + u * (line.b - line.a);
    EXPECT_NEAR(signedDistance(line, closestPointOnSurface(line, xl)), 0.0, 1e-12) << u;
    const Vec3 xr = rect.origin + u * rect.edge0 + v * rect.edge1;
    EXPECT_NEAR(signedDistance(rect, closestPointOnSurface(rect, xr)), 0.0, 1e-12) << u;
    const Vec3 xs = sliver.origin + u * sliver.edge0;
    const Vec3 ys = closestPointOnSurface(sliver, xs);
    ASSERT_TRUE(ys.allFinite());
    EXPECT_NEAR(signedDistance(sliver, ys), 0.0, 1e-12) << u;
  }
  // Points just off the core keep their own direction.
  const Vec3 n = rect.normal();
  const Vec3 x = rect.center() - 1e-7 * n;
  EXPECT_LT((closestPointOnSurface(rect, x) - (rect.center() - rect.radius * n)).norm(), 1e-12);
}

}  // namespace
}  // namespace ssv
