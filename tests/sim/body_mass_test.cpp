// Mass, inertia and body frame come from the closed render mesh (meshMassProperties), not from
// Bullet's AABB box guess.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "sim_test_util.h"
#include "ssv/geometry/mass_properties.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/sim/body_mass.h"
#include "ssv/sim/bullet/convert.h"
#include "ssv/sim/bullet/ssv_body.h"
#include "ssv/sim/world.h"

namespace ssv::sim {
namespace {

TEST(RigidBodyInfo, BoxMatchesClosedForm) {
  const double a = 0.4, b = 0.6, c = 1.0, rho = 700.0;
  const TriangleMesh box = makeBox(Vec3(1, 2, 3), Vec3(a / 2, b / 2, c / 2));
  Result<BodyMass> m = computeBodyMass(box, rho);
  ASSERT_TRUE(m) << m.error();
  const double mass = rho * a * b * c;
  EXPECT_NEAR(m->mass, mass, 1e-9 * mass);
  EXPECT_NEAR(m->principalInertia.x(), mass / 12 * (b * b + c * c), 1e-9);
  EXPECT_NEAR(m->principalInertia.y(), mass / 12 * (a * a + c * c), 1e-9);
  EXPECT_NEAR(m->principalInertia.z(), mass / 12 * (a * a + b * b), 1e-9);
  // Diagonal already: axes kept, origin moved to the centroid.
  EXPECT_TRUE(m->meshToBody.R.isApprox(Mat3::Identity(), 1e-12));
  EXPECT_LT(m->meshToBody.apply(Vec3(1, 2, 3)).norm(), 1e-12);
}

TEST(RigidBodyInfo, RotatedMeshGivesPrincipalFrame) {
  test::SplitMix64 rng(7);
  const Mat3 R = rng.rotation();
  TriangleMesh mesh = makeCapsule(Vec3(0, 0, 0), Vec3(1.2, 0, 0), 0.2, 24, 6);
  for (Vec3& v : mesh.vertices) v = R * v + Vec3(0.3, -0.2, 0.5);
  const double rho = 1000.0;
  Result<BodyMass> m = computeBodyMass(mesh, rho);
  ASSERT_TRUE(m) << m.error();
  const MassProperties mp = meshMassProperties(mesh);
  EXPECT_NEAR(m->mass, rho * mp.volume, 1e-12 * m->mass);
  // Inertia in the body frame is diagonal with the eigenvalues of the mesh tensor.
  const Mat3 Ibody = m->meshToBody.R * (rho * mp.inertia) * m->meshToBody.R.transpose();
  EXPECT_LT((Ibody - Mat3(m->principalInertia.asDiagonal())).norm(), 1e-9 * Ibody.norm());
  EXPECT_NEAR(m->meshToBody.R.determinant(), 1.0, 1e-12);
  EXPECT_LT(m->meshToBody.apply(mp.centroid).norm(), 1e-12);
  // The capsule axis (long, smallest inertia) is a principal axis.
  const Vec3 axis = R * Vec3::UnitX();
  EXPECT_NEAR(std::abs((m->meshToBody.R * axis).x()), 1.0, 1e-9);  // ascending eigenvalues
}

TEST(RigidBodyInfo, ShapeInertiaIsMeshInertiaNotBoxGuess) {
  const TriangleMesh mesh = makeCapsule(Vec3(-0.5, 0, 0), Vec3(0.5, 0, 0), 0.25, 32, 8);
  Result<SSVBodyParts> parts =
      makeSSVBody(mesh, {LineSSV{Vec3(-0.5, 0, 0), Vec3(0.5, 0, 0), 0.25}}, 500.0);
  ASSERT_TRUE(parts) << parts.error();
  btVector3 inertia;
  parts->shape->calculateLocalInertia(parts->mass.mass, inertia);
  EXPECT_LT((toEigen(inertia) - parts->mass.principalInertia).norm(), 1e-12 * inertia.length());
  // The box guess of the same AABB (1.5 × 0.5 × 0.5) differs by more than 10 %.
  SSVBodyShape guess({LineSSV{Vec3(-0.5, 0, 0), Vec3(0.5, 0, 0), 0.25}});
  btVector3 boxI;
  guess.calculateLocalInertia(parts->mass.mass, boxI);
  EXPECT_GT((toEigen(boxI) - parts->mass.principalInertia).norm(), 0.1 * inertia.length());
  const auto ci = parts->constructionInfo();
  EXPECT_EQ(ci.m_mass, parts->mass.mass);
  EXPECT_EQ(toEigen(ci.m_localInertia), parts->mass.principalInertia);
}

TEST(RigidBodyInfo, WorldBodiesUseMeshMassInEveryMode) {
  test::SplitMix64 rng(11);
  TriangleMesh mesh = makeBox(Vec3(0, 0, 0), Vec3(0.5, 0.2, 0.1));
  const Mat3 R = rng.rotation();
  for (Vec3& v : mesh.vertices) v = R * v;
  const std::vector<SSV> ssvs = {
      transformed(RectSSV{Vec3(-0.4, -0.1, 0), Vec3(0.8, 0, 0), Vec3(0, 0.2, 0), 0.1},
                  Transform{R, Vec3::Zero()})};
  const MassProperties mp = meshMassProperties(mesh);
  for (CollisionMode mode : {CollisionMode::kSsv, CollisionMode::kBullet, CollisionMode::kMesh}) {
    WorldOptions opt;
    opt.mode = mode;
    World w(opt);
    BodyDesc d;
    d.mesh = mesh;
    d.ssvs = ssvs;
    d.density = 800;
    d.pose = Transform{rng.rotation(), Vec3(1, 2, 3)};
    Result<int> id = w.addBody(d);
    ASSERT_TRUE(id) << id.error();
    EXPECT_NEAR(w.mass(*id), 800 * mp.volume, 1e-12);
    const Vec3 expectI = Eigen::SelfAdjointEigenSolver<Mat3>(800 * mp.inertia).eigenvalues();
    EXPECT_LT((w.principalInertia(*id) - expectI).norm(), 1e-9) << collisionModeName(mode);
    EXPECT_LT((w.bodyPose(*id).p - d.pose.p).norm(), 1e-12);
    EXPECT_LT((w.bodyPose(*id).R - d.pose.R).norm(), 1e-12);
    EXPECT_LT((w.centerOfMass(*id) - d.pose.apply(mp.centroid)).norm(), 1e-12);
  }
}

TEST(RigidBodyInfo, RejectsBadInput) {
  TriangleMesh inward = makeBox(Vec3::Zero(), Vec3::Ones());
  for (auto& t : inward.triangles) std::swap(t[1], t[2]);
  Result<BodyMass> m = computeBodyMass(inward, 1000);
  ASSERT_FALSE(m);
  EXPECT_NE(m.error().find("inward"), std::string::npos);
  EXPECT_FALSE(computeBodyMass(makeBox(Vec3::Zero(), Vec3::Ones()), 0.0));
  EXPECT_FALSE(makeSSVBody(makeBox(Vec3::Zero(), Vec3::Ones()), {}, 1000));
}

}  // namespace
}  // namespace ssv::sim
