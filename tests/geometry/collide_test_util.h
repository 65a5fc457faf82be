#pragma once
// Shared helpers of the narrow-phase tests: seeded random SSVs and poses, an independent exact
// reference distance, and the manifold invariant checks.

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <cstdint>
#include <algorithm>
#include <limits>

#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/collide.h"
#include "ssv/geometry/distance.h"
#include "ssv/geometry/random.h"
#include "ssv/geometry/ssv.h"

namespace ssv::test {

inline Vec3 randomUnit(Rng& rng) {
  for (;;) {
    const Vec3 v(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const double n = v.squaredNorm();
    if (n > 1e-4 && n <= 1.0) return v / std::sqrt(n);
  }
}

inline Mat3 randomRotation(Rng& rng) {
  for (;;) {
    Eigen::Vector4d q(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1),
                      rng.uniform(-1, 1));
    const double n = q.squaredNorm();
    if (n > 1e-4 && n <= 1.0) {
      q /= std::sqrt(n);
      return Quat(q[0], q[1], q[2], q[3]).toRotationMatrix();
    }
  }
}

/// One of the 24 axis-aligned rotations.
inline Mat3 axisRotation(Rng& rng) {
  Mat3 r = Mat3::Zero();
  const int perm[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  const int p = static_cast<int>(rng.below(6));
  for (int i = 0; i < 3; ++i) r(i, perm[p][i]) = rng.below(2) ? 1.0 : -1.0;
  if (r.determinant() < 0) r.col(0) = -r.col(0);
  return r;
}

/// A random SSV of the given kind; `aligned` puts its core along the local axes.
inline SSV randomSSV(Rng& rng, SSVKind kind, bool aligned) {
  const double radius = rng.uniform(0.05, 0.5);
  switch (kind) {
    case SSVKind::kPoint:
      return PointSSV{Vec3(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)),
                      radius};
    case SSVKind::kLine: {
      const Vec3 dir = aligned ? Vec3::UnitX() : randomUnit(rng);
      const double len = rng.uniform(0.3, 2.0);
      const Vec3 c(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
      return LineSSV{c - 0.5 * len * dir, c + 0.5 * len * dir, radius};
    }
    case SSVKind::kRect: {
      Vec3 u = Vec3::UnitX(), v = Vec3::UnitY();
      if (!aligned) {
        u = randomUnit(rng);
        v = u.cross(randomUnit(rng)).normalized();
      }
      const double l0 = rng.uniform(0.3, 2.0), l1 = rng.uniform(0.3, 2.0);
      const Vec3 c(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
      return RectSSV{c - 0.5 * l0 * u - 0.5 * l1 * v, l0 * u, l1 * v, radius};
    }
  }
  return PointSSV{};
}

/// Random pose of B in A: half uniform rotations, half axis-aligned ones with a small tilt
/// (< 0.04 rad, inside the multi-point tolerance) to exercise parallel and face contacts.
inline Transform randomPose(Rng& rng, bool aligned, double reach = 2.0) {
  Transform x;
  if (aligned) {
    const double angle = rng.below(3) == 0 ? 0.0 : rng.uniform(0.0, 0.04);
    x.R = axisRotation(rng) * Eigen::AngleAxisd(angle, randomUnit(rng)).toRotationMatrix();
    // Mostly stacked along z (face contacts), sometimes anywhere.
    if (rng.below(2)) {
      x.p = Vec3(rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8), rng.uniform(-1.2, 1.2));
    } else {
      x.p = reach * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    }
  } else {
    x.R = randomRotation(rng);
    x.p = reach * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  }
  return x;
}

/// An affine parameter box {o + Σ p_i e_i : p ∈ [0,1]^k} (k ≤ 3): SSV cores and solid boxes.
struct ParamSet {
  Vec3 o = Vec3::Zero();
  Vec3 e[3] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  int k = 0;
};

inline ParamSet paramSet(const SSV& s, const Transform& xf) {
  ParamSet p;
  switch (kindOf(s)) {
    case SSVKind::kPoint: p.o = xf.apply(std::get<PointSSV>(s).center); break;
    case SSVKind::kLine: {
      const auto& l = std::get<LineSSV>(s);
      p.o = xf.apply(l.a);
      p.e[0] = xf.applyVector(l.b - l.a);
      p.k = 1;
      break;
    }
    case SSVKind::kRect: {
      const auto& r = std::get<RectSSV>(s);
      p.o = xf.apply(r.origin);
      p.e[0] = xf.applyVector(r.edge0);
      p.e[1] = xf.applyVector(r.edge1);
      p.k = 2;
      break;
    }
  }
  return p;
}

inline ParamSet boxParamSet(const Vec3& h) {
  ParamSet p;
  p.o = -h;
  for (int i = 0; i < 3; ++i) p.e[i] = 2.0 * h[i] * Vec3::Unit(i);
  p.k = 3;
  return p;
}

/// Exact minimum distance between two parameter sets, independent of the library: the squared
/// distance is a convex quadratic over the box [0,1]^(kA+kB); its minimum is the stationary
/// point of the restriction to some face of that box (each variable fixed at 0, at 1, or free),
/// so all 3^n faces are enumerated and their least-squares solutions (complete orthogonal
/// decomposition: the minimum-norm one when degenerate) that are feasible are evaluated.
inline double referenceDistance(const ParamSet& A, const ParamSet& B, Vec3* pa = nullptr,
                                Vec3* pb = nullptr) {
  const int n = A.k + B.k;
  Vec3 cols[5];
  for (int i = 0; i < A.k; ++i) cols[i] = A.e[i];
  for (int j = 0; j < B.k; ++j) cols[A.k + j] = -B.e[j];
  const Vec3 c0 = A.o - B.o;
  int faces = 1;
  for (int i = 0; i < n; ++i) faces *= 3;
  double best = std::numeric_limits<double>::infinity();
  double z[5], bestZ[5] = {0, 0, 0, 0, 0};
  for (int code = 0; code < faces; ++code) {
    int c = code, nf = 0, freeIdx[5];
    Vec3 rhs = c0;
    for (int i = 0; i < n; ++i, c /= 3) {
      const int st = c % 3;
      if (st == 2) {
        freeIdx[nf++] = i;
      } else {
        z[i] = st;
        rhs += z[i] * cols[i];
      }
    }
    if (nf > 0) {
      Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, nf);
      for (int f = 0; f < nf; ++f) J.col(f) = cols[freeIdx[f]];
      const Eigen::VectorXd sol = J.completeOrthogonalDecomposition().solve(-rhs);
      bool ok = true;
      for (int f = 0; f < nf; ++f) {
        if (!(sol[f] >= -1e-12 && sol[f] <= 1.0 + 1e-12)) ok = false;
        z[freeIdx[f]] = std::clamp(sol[f], 0.0, 1.0);
      }
      if (!ok) continue;
    }
    Vec3 r = c0;
    for (int i = 0; i < n; ++i) r += z[i] * cols[i];
    const double d = r.norm();
    if (d < best) {
      best = d;
      for (int i = 0; i < n; ++i) bestZ[i] = z[i];
    }
  }
  if (pa) {
    *pa = A.o;
    for (int i = 0; i < A.k; ++i) *pa += bestZ[i] * A.e[i];
  }
  if (pb) {
    *pb = B.o;
    for (int j = 0; j < B.k; ++j) *pb += bestZ[A.k + j] * B.e[j];
  }
  return best;
}

/// Distance tolerance: 1e-9 relative to the geometry scale (cores are O(1)).
inline constexpr double kTol = 1e-9;

/// Directional core depth along u (translation of B along +u that separates the sets):
/// max over A's corners of x·u − min over B's corners of y·u (parameter boxes attain their
/// extremes at corners). Negative when the sets are apart along u.
inline double directionalDepth(const ParamSet& A, const ParamSet& B, const Vec3& u) {
  auto extreme = [&u](const ParamSet& P, double sg) {
    double best = -std::numeric_limits<double>::infinity();
    for (int c = 0; c < (1 << P.k); ++c) {
      Vec3 x = P.o;
      for (int i = 0; i < P.k; ++i)
        if ((c >> i) & 1) x += P.e[i];
      best = std::max(best, sg * x.dot(u));
    }
    return sg * best;
  };
  return extreme(A, 1.0) - extreme(B, -1.0);
}

/// Least directional depth over `count` Fibonacci-sphere directions: an upper bound of the true
/// (EPA) penetration depth, computed without the library's choice of axes.
inline double sampledMinDepth(const ParamSet& A, const ParamSet& B, int count = 600) {
  double best = std::numeric_limits<double>::infinity();
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / count;
    const double rr = std::sqrt(std::max(0.0, 1.0 - z * z));
    const Vec3 u(rr * std::cos(golden * i), rr * std::sin(golden * i), z);
    best = std::min(best, directionalDepth(A, B, u));
  }
  return best;
}

/// Checks the manifold contract for a pair with known reference core distance dRef (and the
/// reference closest-point direction when the cores are apart). `surfaceA` / `surfaceB` return
/// the signed distance of a point (A's frame) to the surfaces. With the cores' parameter sets
/// (setA, setB) the intersecting case is checked against the true penetration depth too: the
/// depth along the manifold normal is no more than along any of 600 sampled directions (the
/// normal is the least-translation one), no point is deeper than that depth + r_a + r_b, and
/// the deepest point reaches it.
template <class SdfA, class SdfB>
void checkManifold(const Manifold& m, double dRef, const Vec3& refDir, double ra, double rb,
                   double speculative, SdfA surfaceA, SdfB surfaceB, const char* what,
                   const ParamSet* setA = nullptr, const ParamSet* setB = nullptr) {
  SCOPED_TRACE(what);
  ASSERT_NEAR(m.normal.norm(), 1.0, 1e-12);
  ASSERT_LE(m.pointCount, kMaxManifoldPoints);
  ASSERT_GE(m.pointCount, 0);
  const double ssvRef = dRef - ra - rb;
  if (ssvRef < speculative - kTol) {
    EXPECT_GE(m.pointCount, 1) << "ssv distance " << ssvRef;
  }
  if (ssvRef > speculative + kTol) {
    EXPECT_EQ(m.pointCount, 0);
  }
  const bool apart = dRef > 1e-6;
  // (An empty manifold's normal is only a hint: pairs rejected by a bounding test keep the
  // centre direction.)
  if (apart && dRef > 1e-3 && m.pointCount > 0) {
    EXPECT_NEAR(m.normal.dot(refDir), 1.0, 1e-9) << "normal " << m.normal.transpose()
                                                 << " ref " << refDir.transpose();
  }
  // The deepest a contact may be: the SSV distance when apart; when the cores intersect, the
  // depth along the normal (checked to be the least) + r_a + r_b (needs the sets).
  double floorSep = ssvRef;
  if (!apart) {
    floorSep = -std::numeric_limits<double>::infinity();
    if (setA && setB) {
      const double dn = directionalDepth(*setA, *setB, m.normal);
      EXPECT_LE(dn, sampledMinDepth(*setA, *setB) + kTol) << "normal is not least translation";
      floorSep = -(dn + ra + rb);
    }
  }
  double minSep = std::numeric_limits<double>::infinity();
  for (int i = 0; i < m.pointCount; ++i) {
    const ManifoldPoint& p = m.points[i];
    EXPECT_NEAR(surfaceA(p.pointA), 0.0, kTol) << "pointA off A's surface, point " << i;
    EXPECT_NEAR(surfaceB(p.pointB), 0.0, kTol) << "pointB off B's surface, point " << i;
    EXPECT_NEAR(p.separation, (p.pointB - p.pointA).dot(m.normal), 1e-12);
    EXPECT_LT(p.separation, speculative);
    // No contact deeper than the true depth.
    EXPECT_GE(p.separation, floorSep - kTol) << "point " << i;
    minSep = std::min(minSep, p.separation);
    for (int j = 0; j < i; ++j) EXPECT_NE(p.id, m.points[j].id) << "duplicate id";
  }
  if (m.pointCount == 1 && apart) {
    EXPECT_NEAR(minSep, ssvRef, kTol);
  }
  if (!apart && m.pointCount > 0 && std::isfinite(floorSep)) {
    EXPECT_NEAR(minSep, floorSep, kTol) << "the deepest point is the true depth";
  }
}

/// A pose from the quaternion (w, x, y, z) and translation that fuzz_collide prints.
inline Transform fuzzPose(double w, double x, double y, double z, const Vec3& p) {
  Transform t;
  t.R = Quat(w, x, y, z).normalized().toRotationMatrix();
  t.p = p;
  return t;
}

/// The fuzz_collide invariants in both orders, with tight tolerances: unit normals (1e-12),
/// separation = dot(pointB − pointA, normal) (1e-12), points exactly when the SSV distance is
/// below `speculative`, and, when the cores are apart (core distance > tol), the deepest point
/// at the SSV distance (tol) and the swapped call's normal flipped (|n_ab + R·n_ba| ≤ angleTol).
/// Returns the angle between n_ab and −R·n_ba (0 when not compared).
inline double checkBothOrders(const SSV& a, const SSV& b, const Transform& bInA,
                              double speculative, double tol, double angleTol) {
  const Transform aInB = bInA.inverse();
  const Manifold m = collide(a, b, bInA, speculative);
  const Manifold w = collide(b, a, aInB, speculative);
  const double core = coreDistance(a, b, bInA).distance;
  const Manifold* ms[2] = {&m, &w};
  const double dists[2] = {ssvDistance(a, b, bInA), ssvDistance(b, a, aInB)};
  for (int o = 0; o < 2; ++o) {
    SCOPED_TRACE(o == 0 ? "A–B" : "B–A");
    const Manifold& mm = *ms[o];
    EXPECT_NEAR(mm.normal.norm(), 1.0, 1e-12);
    double deepest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < mm.pointCount; ++k) {
      const ManifoldPoint& p = mm.points[k];
      EXPECT_NEAR(p.separation, (p.pointB - p.pointA).dot(mm.normal), 1e-12) << "point " << k;
      EXPECT_LT(p.separation, speculative);
      deepest = std::min(deepest, p.separation);
    }
    if (dists[o] < speculative - tol) {
      EXPECT_GT(mm.pointCount, 0);
    }
    if (dists[o] > speculative + tol) {
      EXPECT_EQ(mm.pointCount, 0);
    }
    if (core > tol && mm.pointCount > 0) {
      EXPECT_NEAR(deepest, dists[o], tol);
    }
  }
  if (core > tol && m.pointCount > 0 && w.pointCount > 0) {
    const double gap = (m.normal + bInA.R * w.normal).norm();
    EXPECT_LE(gap, angleTol) << "swapped normal not flipped";
    return gap;
  }
  return 0.0;
}

}  // namespace ssv::test
