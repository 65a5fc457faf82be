// Tests approx/geometry/src/sampling.cpp and ssv/geometry/random.h: exact surface areas,
// samples on the surface with correct normals, area-uniformity (per-piece counts and chi-square
// tests within pieces, in the SSV's own frame), determinism, and the PRNG's reference values.

#include "ssv/geometry/sampling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/mass_properties.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/geometry/random.h"

namespace ssv {
namespace {

constexpr double kPi = std::numbers::pi;

double meshArea(const TriangleMesh& m) {
  double a = 0.0;
  for (int t = 0; t < m.numTriangles(); ++t) a += m.triangleArea(t);
  return a;
}

/// Pearson chi-square statistic of observed counts against equal expected counts.
double chiSquareUniform(const std::vector<int>& counts) {
  double total = 0.0;
  for (int c : counts) total += c;
  const double expected = total / counts.size();
  double chi2 = 0.0;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  return chi2;
}

/// Upper 0.1 % critical value of chi-square with k degrees of freedom (Wilson–Hilferty).
double chiSquareCritical(int k) {
  const double z = 3.09;  // standard normal upper 0.1 % point
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

int bin(double x, double lo, double hi, int n) {
  return std::clamp(static_cast<int>((x - lo) / (hi - lo) * n), 0, n - 1);
}

/// The test RSS in its local frame (u = X, v = Y, w = Z), posed by `xf`.
struct PosedRect {
  double A = 0.8, B = 0.3, r = 0.25;
  Transform xf;
  RectSSV rss() const {
    return std::get<RectSSV>(
        transformed(SSV(RectSSV{Vec3(-A, -B, 0), Vec3(2 * A, 0, 0), Vec3(0, 2 * B, 0), r}), xf));
  }
};

Transform someTransform() {
  Transform xf;
  xf.R = Eigen::AngleAxisd(1.1, Vec3(0.3, 1, -0.4).normalized()).toRotationMatrix();
  xf.p = Vec3(2, -1, 0.5);
  return xf;
}

TEST(Random, ReferenceValuesAndRanges) {
  // splitmix64 reference output for state 0 (Vigna's splitmix64.c).
  std::uint64_t state = 0;
  EXPECT_EQ(splitmix64(state), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitmix64(state), 0x6e789e6aa1b965f4ULL);
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    differs |= x != c.next();
  }
  EXPECT_TRUE(differs);
  Rng r(1);
  double mean = 0.0;
  std::vector<int> hist(10, 0);
  for (int i = 0; i < 100000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    mean += u / 100000;
    ++hist[bin(u, 0, 1, 10)];
    const std::uint64_t k = r.below(7);
    ASSERT_LT(k, 7u);
  }
  EXPECT_NEAR(mean, 0.5, 0.005);
  EXPECT_LT(chiSquareUniform(hist), chiSquareCritical(9));
}

TEST(SurfaceArea, ClosedForms) {
  EXPECT_NEAR(ssvSurfaceArea(PointSSV{Vec3(1, 2, 3), 0.5}), kPi, 1e-15);
  EXPECT_NEAR(ssvSurfaceArea(LineSSV{Vec3::Zero(), Vec3(0, 3, 4), 0.5}), 2 * kPi * 0.5 * 5 + kPi,
              1e-14);
  // 2ab + 2πr(a + b) + 4πr², a = 1.6, b = 0.6, r = 0.25.
  const PosedRect p{0.8, 0.3, 0.25, someTransform()};
  EXPECT_NEAR(ssvSurfaceArea(p.rss()), 2 * 1.6 * 0.6 + 2 * kPi * 0.25 * 2.2 + kPi * 0.25, 1e-14);
  // Fine tessellations converge from below.
  const RectSSV slab{Vec3(-0.75, -0.3, 0), Vec3(1.5, 0, 0), Vec3(0, 0.6, 0), 0.2};
  const double exact = ssvSurfaceArea(slab);
  const double mesh = meshArea(makeRoundedSlab(1.5, 0.6, 0.2, 128));
  EXPECT_LT(mesh, exact);
  EXPECT_NEAR(mesh, exact, 5e-4 * exact);
  const LineSSV cap{Vec3(1, 0, 0), Vec3(1, 2, 1), 0.3};
  EXPECT_NEAR(meshArea(makeCapsule(cap.a, cap.b, cap.radius, 128, 32)), ssvSurfaceArea(cap),
              5e-4 * ssvSurfaceArea(cap));
}

TEST(SampleSurface, PointsOnSurfaceWithOutwardNormals) {
  Rng rng(5);
  for (int trial = 0; trial < 30; ++trial) {
    const Vec3 o(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    const Mat3 R =
        Quat(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))
            .normalized()
            .toRotationMatrix();
    const double r = rng.uniform(0.01, 1.0);
    SSV s;
    switch (trial % 4) {
      case 0:
        s = PointSSV{o, r};
        break;
      case 1:
        s = LineSSV{o, o + rng.uniform(0.1, 3) * R.col(0), r};
        break;
      case 2:
        s = RectSSV{o, rng.uniform(0.1, 3) * R.col(0), rng.uniform(0.1, 3) * R.col(1), r};
        break;
      default:
        s = RectSSV{o, rng.uniform(0.1, 3) * R.col(0), Vec3::Zero(), r};
        break;  // degenerate
    }
    const double scale = ssvBounds(s).diagonal();
    const std::vector<SurfaceSample> samples = sampleSurfaceWithNormals(s, 2000, trial);
    ASSERT_EQ(samples.size(), 2000u);
    for (const SurfaceSample& x : samples) {
      ASSERT_LT(std::abs(signedDistance(s, x.point)), 1e-12 * scale);
      ASSERT_NEAR(x.normal.norm(), 1.0, 1e-14);
      // The normal is the direction from the closest core point (points just outside along it
      // are farther from the core by the step).
      const double step = 1e-3 * r;
      ASSERT_NEAR(signedDistance(s, x.point + step * x.normal), step, 1e-9 * scale);
    }
  }
}

TEST(SampleSurface, DeterministicAndSeedDependent) {
  const PosedRect p{0.8, 0.3, 0.25, someTransform()};
  const std::vector<Vec3> a = sampleSurface(p.rss(), 500, 9);
  const std::vector<Vec3> b = sampleSurface(p.rss(), 500, 9);
  const std::vector<Vec3> c = sampleSurface(p.rss(), 500, 10);
  ASSERT_EQ(a.size(), 500u);
  int same = 0;
  for (int i = 0; i < 500; ++i) {
    EXPECT_EQ(a[i], b[i]);  // bit for bit
    same += a[i] == c[i];
  }
  EXPECT_EQ(same, 0);
  EXPECT_TRUE(sampleSurface(p.rss(), 0).empty());
  EXPECT_TRUE(sampleSurface(p.rss(), -3).empty());
  const std::vector<Vec3> dot = sampleSurface(PointSSV{Vec3(1, 2, 3), 0.0}, 4);
  ASSERT_EQ(dot.size(), 4u);
  EXPECT_EQ(dot[3], Vec3(1, 2, 3));
}

TEST(SampleSurface, SphereIsUniform) {
  // Archimedes: z is uniform on [−r, r]; azimuth uniform. 10 × 10 equal-area bins.
  const Vec3 c(0.5, -1, 2);
  const double r = 0.7;
  const int n = 50000;
  std::vector<int> counts(100, 0);
  for (const Vec3& x : sampleSurface(PointSSV{c, r}, n, 3)) {
    const Vec3 d = (x - c) / r;
    ++counts[10 * bin(d.z(), -1, 1, 10) + bin(std::atan2(d.y(), d.x()), -kPi, kPi, 10)];
  }
  EXPECT_LT(chiSquareUniform(counts), chiSquareCritical(99));
}

/// Piece of an RSS sample in its local frame: 0 top face, 1 bottom face, 2 strips along u,
/// 3 strips along v, 4 corners; plus two coordinates that are uniform within the piece.
struct Classified {
  int piece = 0;
  double p = 0, q = 0;  // in [0, 1)
};

Classified classify(const Vec3& local, double A, double B) {
  const bool inU = std::abs(local.x()) < A, inV = std::abs(local.y()) < B;
  Classified c;
  if (inU && inV) {
    c.piece = local.z() > 0 ? 0 : 1;
    c.p = (local.x() + A) / (2 * A);
    c.q = (local.y() + B) / (2 * B);
  } else if (inU) {  // around an edge v = ±B: angle in the (v, w) plane is uniform on [−π/2, π/2]
    c.piece = 2;
    const double dv = std::abs(local.y()) - B;
    c.p = (local.x() + A) / (2 * A);
    c.q = (std::atan2(local.z(), dv) + kPi / 2) / kPi;
  } else if (inV) {
    c.piece = 3;
    const double du = std::abs(local.x()) - A;
    c.p = (local.y() + B) / (2 * B);
    c.q = (std::atan2(local.z(), du) + kPi / 2) / kPi;
  } else {  // quarter-sphere caps; fold to one octant pair: w uniform (Archimedes), azimuth uniform
    c.piece = 4;
    const double du = std::abs(local.x()) - A, dv = std::abs(local.y()) - B;
    const double rr = std::sqrt(du * du + dv * dv + local.z() * local.z());
    c.p = (local.z() / rr + 1) / 2;
    c.q = std::atan2(dv, du) / (kPi / 2);
  }
  return c;
}

TEST(SampleSurface, RectIsAreaUniform) {
  const PosedRect posed{0.8, 0.3, 0.25, someTransform()};
  const double A = posed.A, B = posed.B, r = posed.r;
  const RectSSV rss = posed.rss();
  const int n = 100000;
  const std::vector<Vec3> samples = sampleSurface(rss, n, 77);
  const double areas[5] = {4 * A * B, 4 * A * B, 2 * kPi * r * 2 * A, 2 * kPi * r * 2 * B,
                           4 * kPi * r * r};
  const double total = ssvSurfaceArea(rss);
  std::vector<int> pieceCount(5, 0);
  std::vector<std::vector<int>> cells(5, std::vector<int>(64, 0));
  std::vector<int> corner(4, 0), sideU(2, 0), sideV(2, 0);
  for (const Vec3& x : samples) {
    const Vec3 local = posed.xf.R.transpose() * (x - posed.xf.p);
    const Classified c = classify(local, A, B);
    ++pieceCount[c.piece];
    ++cells[c.piece][8 * bin(c.p, 0, 1, 8) + bin(c.q, 0, 1, 8)];
    if (c.piece == 4) ++corner[(local.x() > 0 ? 1 : 0) + (local.y() > 0 ? 2 : 0)];
    if (c.piece == 2) ++sideU[local.y() > 0 ? 1 : 0];
    if (c.piece == 3) ++sideV[local.x() > 0 ? 1 : 0];
  }
  // Stratified allocation: each piece gets its area share (rounded), exactly.
  for (int i = 0; i < 5; ++i) {
    EXPECT_LE(std::abs(pieceCount[i] - n * areas[i] / total), 1.0) << "piece " << i;
    EXPECT_LT(chiSquareUniform(cells[i]), chiSquareCritical(63)) << "piece " << i;
  }
  // The folded coordinates above hide which side / corner: check the balance separately.
  EXPECT_LT(chiSquareUniform(corner), chiSquareCritical(3));
  EXPECT_LT(chiSquareUniform(sideU), chiSquareCritical(1));
  EXPECT_LT(chiSquareUniform(sideV), chiSquareCritical(1));
}

TEST(SampleSurface, CapsuleIsAreaUniform) {
  const Transform xf = someTransform();
  const double halfLen = 0.6, r = 0.3;
  const LineSSV lss = std::get<LineSSV>(
      transformed(SSV(LineSSV{Vec3(-halfLen, 0, 0), Vec3(halfLen, 0, 0), r}), xf));
  const int n = 60000;
  std::vector<int> cyl(64, 0), caps(64, 0);
  int onCylinder = 0;
  for (const Vec3& x : sampleSurface(lss, n, 4)) {
    const Vec3 l = xf.R.transpose() * (x - xf.p);
    const double az = std::atan2(l.z(), l.y());
    if (std::abs(l.x()) < halfLen) {
      ++onCylinder;
      ++cyl[8 * bin(l.x(), -halfLen, halfLen, 8) + bin(az, -kPi, kPi, 8)];
    } else {  // both hemispheres folded: axial coordinate uniform on [0, r]
      ++caps[8 * bin(std::abs(l.x()) - halfLen, 0, r, 8) + bin(az, -kPi, kPi, 8)];
    }
  }
  const double cylArea = 2 * kPi * r * 2 * halfLen;
  EXPECT_LE(std::abs(onCylinder - n * cylArea / ssvSurfaceArea(lss)), 1.0);
  EXPECT_LT(chiSquareUniform(cyl), chiSquareCritical(63));
  EXPECT_LT(chiSquareUniform(caps), chiSquareCritical(63));
}

TEST(SampleSurface, ChiSquareDetectsNonUniformity) {
  // Guards the statistic itself: naive (θ, φ)-uniform sphere sampling must be rejected.
  Rng rng(3);
  std::vector<int> counts(100, 0);
  for (int i = 0; i < 50000; ++i) {
    const double theta = rng.uniform(0, kPi), phi = rng.uniform(-kPi, kPi);
    ++counts[10 * bin(std::cos(theta), -1, 1, 10) + bin(phi, -kPi, kPi, 10)];
  }
  EXPECT_GT(chiSquareUniform(counts), chiSquareCritical(99));
}

}  // namespace
}  // namespace ssv
