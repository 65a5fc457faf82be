// Tests approx/geometry/src/mass_properties.cpp: mesh mass properties against closed forms and
// rigid-motion invariants; exact SSV mass properties against independent numerical integration
// (stratified sampling of the SSV indicator with a seeded PRNG) and fine tessellations; AABBs.

#include "ssv/geometry/mass_properties.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/geometry/random.h"

namespace ssv {
namespace {

constexpr double kPi = std::numbers::pi;

Mat3 randomRotation(Rng& rng) {
  Quat q(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  q.normalize();
  return q.toRotationMatrix();
}

Vec3 randomVec(Rng& rng, double lo, double hi) {
  return Vec3(rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi));
}

/// Relative Frobenius difference of two tensors.
double relDiff(const Mat3& a, const Mat3& b) { return (a - b).norm() / b.norm(); }

/// Volume, centroid and inertia of the solid {x : signedDistance(s, x) ≤ 0} by stratified
/// (jittered-grid) sampling of its AABB: one uniform point in each of n³ cells.
MassProperties integrateNumerically(const SSV& s, int n, std::uint64_t seed) {
  const Aabb box = ssvBounds(s);
  const Vec3 h = box.extent() / n;
  const double cell = h.prod();
  Rng rng(seed);
  double vol = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  const Vec3 ref = box.center();
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        const Vec3 x = box.min + Vec3((i + rng.uniform()) * h.x(), (j + rng.uniform()) * h.y(),
                                      (k + rng.uniform()) * h.z());
        if (signedDistance(s, x) > 0.0) continue;
        const Vec3 r = x - ref;
        vol += cell;
        first += cell * r;
        second += cell * r * r.transpose();
      }
    }
  }
  MassProperties mp;
  mp.volume = vol;
  const Vec3 c = first / vol;
  mp.centroid = ref + c;
  const Mat3 m2 = second - vol * c * c.transpose();
  mp.inertia = m2.trace() * Mat3::Identity() - m2;
  return mp;
}

TEST(MeshMassProperties, UnitTetrahedronByHand) {
  TriangleMesh tet;
  tet.vertices = {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const MassProperties mp = meshMassProperties(tet);
  EXPECT_NEAR(mp.volume, 1.0 / 6.0, 1e-15);
  EXPECT_TRUE(mp.centroid.isApprox(Vec3::Constant(0.25), 1e-14));
  // ∫x² = 1/60, ∫xy = 1/120 over the tetrahedron; about the centroid:
  // Ixx = 2/60 − (1/6)(2/16) = 1/80, Ixy = −(1/120 − (1/6)/16) = 1/480.
  Mat3 expected;
  expected << 1.0 / 80, 1.0 / 480, 1.0 / 480, 1.0 / 480, 1.0 / 80, 1.0 / 480, 1.0 / 480, 1.0 / 480,
      1.0 / 80;
  EXPECT_LT((mp.inertia - expected).norm(), 1e-15);
}

TEST(MeshMassProperties, BoxClosedForm) {
  const Vec3 h(0.5, 1.0, 1.5);
  const MassProperties mp = meshMassProperties(makeBox(Vec3(1, -2, 3), h));
  const double v = 8.0 * h.prod();
  EXPECT_NEAR(mp.volume, v, 1e-12);
  EXPECT_TRUE(mp.centroid.isApprox(Vec3(1, -2, 3), 1e-14));
  const Mat3 expected =
      Vec3(v / 3 * (h.y() * h.y() + h.z() * h.z()), v / 3 * (h.x() * h.x() + h.z() * h.z()),
           v / 3 * (h.x() * h.x() + h.y() * h.y()))
          .asDiagonal();
  EXPECT_LT((mp.inertia - expected).norm(), 1e-12);
}

TEST(MeshMassProperties, IcosphereApproachesBall) {
  const double r = 1.5;
  const MassProperties mp = meshMassProperties(makeIcosphere(Vec3(2, 3, 4), r, 5));
  const double v = 4.0 / 3.0 * kPi * r * r * r;
  // Inscribed 20,480-triangle sphere: relative volume error ~ 3.5e-4.
  EXPECT_LT(mp.volume, v);
  EXPECT_NEAR(mp.volume, v, 1e-3 * v);
  EXPECT_LT((mp.centroid - Vec3(2, 3, 4)).norm(), 1e-12);
  const Mat3 ball = (0.4 * v * r * r) * Mat3::Identity();
  EXPECT_LT(relDiff(mp.inertia, ball), 2e-3);
}

TEST(MeshMassProperties, TorusClosedForm) {
  const double R = 1.0, r = 0.25;
  const MassProperties mp = meshMassProperties(makeTorus(R, r, 400, 160));
  const double v = 2.0 * kPi * kPi * R * r * r;
  EXPECT_NEAR(mp.volume, v, 5e-4 * v);
  EXPECT_LT(mp.centroid.norm(), 1e-12);
  // Solid torus: Izz = V(R² + 3r²/4), Ixx = Iyy = V(R²/2 + 5r²/8).
  const Mat3 expected = Vec3(v * (R * R / 2 + 5 * r * r / 8), v * (R * R / 2 + 5 * r * r / 8),
                             v * (R * R + 0.75 * r * r))
                            .asDiagonal();
  EXPECT_LT(relDiff(mp.inertia, expected), 1e-3);
  // The standard 2,000-triangle torus is within 2 % of the closed form.
  EXPECT_NEAR(meshMassProperties(makeTorus(R, r, 50, 20)).volume, v, 0.02 * v);
}

TEST(MeshMassProperties, RigidMotionInvariance) {
  Rng rng(7);
  const TriangleMesh base = concatenate(makeRoundedSlab(1.0, 0.4, 0.15, 12),
                                        makeCapsule(Vec3(2, 0, 0), Vec3(2, 1, 0.5), 0.2, 12, 4));
  const MassProperties mp0 = meshMassProperties(base);
  for (int trial = 0; trial < 5; ++trial) {
    Transform xf;
    xf.R = randomRotation(rng);
    xf.p = randomVec(rng, -1000.0, 1000.0);  // far from the origin: tests conditioning
    const MassProperties mp = meshMassProperties(transformed(base, xf));
    EXPECT_NEAR(mp.volume, mp0.volume, 1e-10 * mp0.volume);
    EXPECT_LT((mp.centroid - xf.apply(mp0.centroid)).norm(), 1e-9);
    EXPECT_LT(relDiff(mp.inertia, xf.R * mp0.inertia * xf.R.transpose()), 1e-9);
  }
}

TEST(MeshMassProperties, InwardMeshNegatesVolumeAndInertia) {
  TriangleMesh m = makeIcosphere(Vec3(1, 0, 0), 1.0, 2);
  const MassProperties out = meshMassProperties(m);
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  const MassProperties in = meshMassProperties(m);
  EXPECT_NEAR(in.volume, -out.volume, 1e-14);
  EXPECT_LT((in.centroid - out.centroid).norm(), 1e-14);
  EXPECT_LT((in.inertia + out.inertia).norm(), 1e-14);
}

TEST(MeshMassProperties, EmptyMesh) {
  const MassProperties mp = meshMassProperties(TriangleMesh{});
  EXPECT_EQ(mp.volume, 0.0);
  EXPECT_EQ(mp.inertia, Mat3::Zero());
}

TEST(SSVMassProperties, SphereAndCapsuleClosedForms) {
  const double r = 0.7;
  const MassProperties ball = ssvMassProperties(PointSSV{Vec3(1, 2, 3), r});
  const double vb = 4.0 / 3.0 * kPi * r * r * r;
  EXPECT_NEAR(ball.volume, vb, 1e-15);
  EXPECT_EQ(ball.centroid, Vec3(1, 2, 3));
  EXPECT_LT((ball.inertia - 0.4 * vb * r * r * Mat3::Identity()).norm(), 1e-15);

  // Capsule along Z of cylinder length L: textbook formula (cylinder + two hemispheres with the
  // hemisphere centroid 3r/8 from its flat face).
  const double L = 2.0;
  const MassProperties cap = ssvMassProperties(LineSSV{Vec3(0, 0, -1), Vec3(0, 0, 1), r});
  const double vc = kPi * r * r * L, vh = 2.0 / 3.0 * kPi * r * r * r;
  EXPECT_NEAR(cap.volume, vc + 2 * vh, 1e-14);
  const double izz = vc * r * r / 2 + 2 * vh * 2 * r * r / 5;
  const double ixx =
      vc * (r * r / 4 + L * L / 12) + 2 * vh * (2 * r * r / 5 + L * L / 4 + 3 * L * r / 8);
  EXPECT_LT((cap.inertia - Vec3(ixx, ixx, izz).asDiagonal().toDenseMatrix()).norm(), 1e-13);
}

TEST(SSVMassProperties, RectAgainstNumericalIntegration) {
  Rng rng(2024);
  for (int trial = 0; trial < 3; ++trial) {
    const Mat3 R = randomRotation(rng);
    const double a = rng.uniform(0.5, 2.0), b = rng.uniform(0.2, 1.0), r = rng.uniform(0.1, 0.5);
    const RectSSV rss{randomVec(rng, -2, 2), a * R.col(0), b * R.col(1), r};
    const MassProperties exact = ssvMassProperties(rss);
    const MassProperties num = integrateNumerically(rss, 120, 99 + trial);
    SCOPED_TRACE(trial);
    EXPECT_NEAR(exact.volume, num.volume, 2e-3 * exact.volume);
    EXPECT_LT((exact.centroid - num.centroid).norm(), 2e-3 * (a + b + r));
    EXPECT_LT(relDiff(num.inertia, exact.inertia), 3e-3);
    // Symmetric, positive definite, triangle inequality on principal moments.
    EXPECT_EQ(exact.inertia, exact.inertia.transpose());
    const Vec3 ev = Eigen::SelfAdjointEigenSolver<Mat3>(exact.inertia).eigenvalues();
    EXPECT_GT(ev.minCoeff(), 0.0);
    EXPECT_LE(ev(2), ev(0) + ev(1));
  }
}

TEST(SSVMassProperties, LineAgainstNumericalIntegration) {
  const LineSSV lss{Vec3(0.1, 0.2, 0.3), Vec3(1.1, -0.5, 0.9), 0.3};
  const MassProperties exact = ssvMassProperties(lss);
  const MassProperties num = integrateNumerically(lss, 120, 5);
  EXPECT_NEAR(exact.volume, num.volume, 2e-3 * exact.volume);
  EXPECT_LT(relDiff(num.inertia, exact.inertia), 3e-3);
}

TEST(SSVMassProperties, MatchesRichardsonExtrapolatedTessellations) {
  // Independent of the sampling above: the divergence theorem on inscribed meshes, whose error
  // is c·h² + O(h⁴); Richardson extrapolation (4·M(h/2) − M(h))/3 cancels the h² term. Measured:
  // 64/128 segments → relative error ~4e-7 (slab) and ~9e-7 (capsule); a wrong term in the closed
  // forms would show at the 1e-2 level.
  auto richardson = [](const MassProperties& coarse, const MassProperties& fine) {
    MassProperties r;
    r.volume = (4 * fine.volume - coarse.volume) / 3;
    r.centroid = (4 * fine.centroid - coarse.centroid) / 3;
    r.inertia = (4 * fine.inertia - coarse.inertia) / 3;
    return r;
  };
  Transform xf;
  xf.R = Eigen::AngleAxisd(0.9, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
  xf.p = Vec3(0.3, -0.7, 2.0);
  const RectSSV rss = std::get<RectSSV>(
      transformed(SSV(RectSSV{Vec3(-0.75, -0.3, 0), Vec3(1.5, 0, 0), Vec3(0, 0.6, 0), 0.2}), xf));
  const MassProperties slab =
      richardson(meshMassProperties(transformed(makeRoundedSlab(1.5, 0.6, 0.2, 64), xf)),
                 meshMassProperties(transformed(makeRoundedSlab(1.5, 0.6, 0.2, 128), xf)));
  const MassProperties exact = ssvMassProperties(rss);
  EXPECT_NEAR(slab.volume, exact.volume, 2e-6 * exact.volume);
  EXPECT_LT((slab.centroid - exact.centroid).norm(), 1e-9);
  EXPECT_LT(relDiff(slab.inertia, exact.inertia), 2e-6);

  const LineSSV lss{Vec3(1, 2, 3), Vec3(2, 2.5, 1), 0.35};
  const MassProperties capsule =
      richardson(meshMassProperties(makeCapsule(lss.a, lss.b, lss.radius, 64, 16)),
                 meshMassProperties(makeCapsule(lss.a, lss.b, lss.radius, 128, 32)));
  const MassProperties exactL = ssvMassProperties(lss);
  EXPECT_NEAR(capsule.volume, exactL.volume, 3e-6 * exactL.volume);
  EXPECT_LT((capsule.centroid - exactL.centroid).norm(), 1e-9);
  EXPECT_LT(relDiff(capsule.inertia, exactL.inertia), 3e-6);
}

TEST(SSVMassProperties, DegenerateCoresReduceContinuously) {
  const double r = 0.4;
  const Vec3 c(1, 1, 1);
  const MassProperties ball = ssvMassProperties(PointSSV{c, r});
  // Zero-size rectangle and zero-length segment = ball.
  for (const SSV& s : {SSV(RectSSV{c, Vec3::Zero(), Vec3::Zero(), r}), SSV(LineSSV{c, c, r})}) {
    const MassProperties mp = ssvMassProperties(s);
    EXPECT_NEAR(mp.volume, ball.volume, 1e-15);
    EXPECT_LT((mp.inertia - ball.inertia).norm(), 1e-15);
  }
  // A rectangle with one zero edge = the capsule along the other edge (either edge).
  const LineSSV lss{c, c + Vec3(0, 0, 1.2), r};
  const MassProperties cap = ssvMassProperties(lss);
  for (const RectSSV& rs : {RectSSV{c, Vec3(0, 0, 1.2), Vec3::Zero(), r},
                            RectSSV{c, Vec3::Zero(), Vec3(0, 0, 1.2), r}}) {
    const MassProperties mp = ssvMassProperties(rs);
    EXPECT_NEAR(mp.volume, cap.volume, 1e-14);
    EXPECT_LT((mp.centroid - cap.centroid).norm(), 1e-15);
    EXPECT_LT((mp.inertia - cap.inertia).norm(), 1e-14);
  }
  // Nearly degenerate rectangle ≈ capsule.
  const MassProperties thin = ssvMassProperties(RectSSV{c, Vec3(0, 0, 1.2), Vec3(1e-9, 0, 0), r});
  EXPECT_LT(relDiff(thin.inertia, cap.inertia), 1e-8);
}

TEST(SSVMassProperties, VolumeFormulas) {
  EXPECT_NEAR(ssvVolume(PointSSV{Vec3::Zero(), 1.0}), 4.0 / 3.0 * kPi, 1e-15);
  EXPECT_NEAR(ssvVolume(LineSSV{Vec3::Zero(), Vec3(3, 0, 0), 1.0}), 3 * kPi + 4.0 / 3.0 * kPi,
              1e-14);
  // a = 2, b = 3, r = 0.5: 2·0.5·6 + π·0.25·5 + π/6.
  EXPECT_NEAR(ssvVolume(RectSSV{Vec3::Zero(), Vec3(0, 2, 0), Vec3(0, 0, 3), 0.5}),
              6.0 + 1.25 * kPi + kPi / 6.0, 1e-14);
  EXPECT_EQ(ssvVolume(RectSSV{Vec3::Zero(), Vec3(1, 0, 0), Vec3(0, 1, 0), 0.0}), 0.0);
}

TEST(SSVBounds, ExactAndAttained) {
  Rng rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Mat3 R = randomRotation(rng);
    const double r = rng.uniform(0.05, 0.5);
    SSV s;
    switch (trial % 3) {
      case 0:
        s = PointSSV{randomVec(rng, -1, 1), r};
        break;
      case 1:
        s = LineSSV{randomVec(rng, -1, 1), randomVec(rng, -1, 1), r};
        break;
      default:
        s = RectSSV{randomVec(rng, -1, 1), rng.uniform(0, 2) * R.col(0),
                    rng.uniform(0, 2) * R.col(1), r};
    }
    const Aabb box = ssvBounds(s);
    std::vector<Vec3> coreVertices;
    if (const auto* p = std::get_if<PointSSV>(&s)) coreVertices = {p->center};
    if (const auto* l = std::get_if<LineSSV>(&s)) coreVertices = {l->a, l->b};
    if (const auto* q = std::get_if<RectSSV>(&s)) {
      const std::array<Vec3, 4> corners = q->corners();
      coreVertices.assign(corners.begin(), corners.end());
    }
    for (int axis = 0; axis < 3; ++axis) {
      for (double sign : {-1.0, 1.0}) {
        // The extreme core vertex pushed by r along ±axis lies on the surface and on the face.
        const Vec3 dir = sign * Vec3::Unit(axis);
        Vec3 best = coreVertices[0];
        for (const Vec3& v : coreVertices) {
          if (v.dot(dir) > best.dot(dir)) best = v;
        }
        const Vec3 probe = best + r * dir;
        EXPECT_NEAR(signedDistance(s, probe), 0.0, 1e-12);
        EXPECT_NEAR(probe(axis), sign > 0 ? box.max(axis) : box.min(axis), 1e-15);
      }
    }
    // Points of the solid, drawn from a box 50 % larger, all fall inside the bounds.
    const Vec3 lo = box.min - 0.25 * box.extent(), ext = 1.5 * box.extent();
    int inside = 0;
    for (int k = 0; k < 2000; ++k) {
      const Vec3 x = lo + ext.cwiseProduct(randomVec(rng, 0, 1));
      if (signedDistance(s, x) <= 0.0) {
        ++inside;
        EXPECT_TRUE((x.array() >= box.min.array()).all() && (x.array() <= box.max.array()).all());
      }
    }
    EXPECT_GT(inside, 0);
  }
}

// The principal frame of a tensor: a diagonal one keeps the axes (exactly), a rotated one gives a
// proper rotation and ascending moments that rebuild it.
TEST(PrincipalInertia, DiagonalKeepsTheAxesRotatedIsRebuilt) {
  const Vec3 moments(3.0, 1.0, 2.0);
  const PrincipalInertia d = principalInertia(Mat3(moments.asDiagonal()));
  EXPECT_EQ(d.moments, moments);
  EXPECT_EQ(d.axes, Mat3::Identity());
  const Mat3 R = Eigen::AngleAxisd(0.9, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
  const Mat3 I = R * moments.asDiagonal() * R.transpose();
  const PrincipalInertia p = principalInertia(I);
  EXPECT_NEAR(p.axes.determinant(), 1.0, 1e-12);
  EXPECT_NEAR(p.moments.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.moments.y(), 2.0, 1e-12);
  EXPECT_NEAR(p.moments.z(), 3.0, 1e-12);
  EXPECT_LT((p.axes * p.moments.asDiagonal() * p.axes.transpose() - I).norm(), 1e-12);
}

}  // namespace
}  // namespace ssv
