// SSV bodies in a world the user builds (a plain btCollisionDispatcher with registerSSVCollision,
// no ssv::sim::World), as docs/integration.md describes it: a capsule body comes to rest on a
// plane, Bullet's manifold callbacks fire, the points carry Bullet's combined friction and
// restitution and the SSV index, and Coulomb friction stops a sliding body where μg predicts.
#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>

#include <memory>

#include "ssv/sim/bullet/convert.h"
#include "ssv/sim/bullet/ssv_body_shape.h"
#include "ssv/sim/bullet/ssv_collision_algorithm.h"

namespace ssv::sim {
namespace {

int gStarted = 0, gEnded = 0, gAdded = 0;
void onStarted(btPersistentManifold* const&) { ++gStarted; }
void onEnded(btPersistentManifold* const&) { ++gEnded; }
bool onAdded(btManifoldPoint&, const btCollisionObjectWrapper*, int, int,
             const btCollisionObjectWrapper*, int, int) {
  ++gAdded;
  return false;
}

constexpr double kHz = 240.0;
constexpr double kRadius = 0.05;  // m, the capsule's radius (core along x, 0.4 m long)

// The user's world: plane z = 0 (friction 0.5, restitution 0.2) and one 1 kg capsule SSV body
// (friction 0.8, restitution 0.1) at height z.
struct UserWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btStaticPlaneShape planeShape{btVector3(0, 0, 1), 0};
  SSVBodyShape capsuleShape{{LineSSV{Vec3(-0.2, 0, 0), Vec3(0.2, 0, 0), kRadius}}};
  std::unique_ptr<btRigidBody> plane, capsule;

  explicit UserWorld(double z) {
    registerSSVCollision(&dispatcher);
    world.setGravity(btVector3(0, 0, -9.81));
    plane = std::make_unique<btRigidBody>(
        btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &planeShape));
    plane->setFriction(0.5);
    plane->setRestitution(0.2);
    world.addRigidBody(plane.get());
    btVector3 inertia;
    capsuleShape.calculateLocalInertia(1.0, inertia);
    btRigidBody::btRigidBodyConstructionInfo ci(1.0, nullptr, &capsuleShape, inertia);
    ci.m_startWorldTransform = toBt(Transform{Mat3::Identity(), Vec3(0, 0, z)});
    ci.m_friction = 0.8;
    ci.m_restitution = 0.1;
    capsule = std::make_unique<btRigidBody>(ci);
    world.addRigidBody(capsule.get());
  }
  ~UserWorld() {
    world.removeRigidBody(capsule.get());
    world.removeRigidBody(plane.get());
  }
  void step(double seconds) {
    for (int i = 0; i < static_cast<int>(seconds * kHz); ++i)
      world.stepSimulation(1.0 / kHz, 0, 1.0 / kHz);
  }
};

TEST(UserWorld, CapsuleComesToRestOnThePlane) {
  UserWorld w(0.3);
  w.step(2.0);
  EXPECT_NEAR(w.capsule->getWorldTransform().getOrigin().z(), kRadius, 2e-3);
  EXPECT_LT(w.capsule->getLinearVelocity().length(), 1e-2);
  EXPECT_LT(w.capsule->getAngularVelocity().length(), 1e-1);
}

TEST(UserWorld, ManifoldsCallbacksAndCombinedMaterials) {
  gStarted = gEnded = gAdded = 0;
  gContactStartedCallback = onStarted;
  gContactEndedCallback = onEnded;
  gContactAddedCallback = onAdded;
  {
    UserWorld w(0.3);
    w.capsule->setCollisionFlags(w.capsule->getCollisionFlags() |
                                 btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
    w.step(1.0);
    EXPECT_GE(gStarted, 1);  // the adapter starts its manifolds as btManifoldResult does
    int points = 0;
    for (int m = 0; m < w.dispatcher.getNumManifolds(); ++m) {
      const btPersistentManifold* pm = w.dispatcher.getManifoldByIndexInternal(m);
      const bool planeFirst = pm->getBody0() == w.plane.get();
      EXPECT_EQ(planeFirst ? pm->getBody1() : pm->getBody0(), w.capsule.get());
      for (int k = 0; k < pm->getNumContacts(); ++k) {
        const btManifoldPoint& pt = pm->getContactPoint(k);
        ++points;
        EXPECT_EQ(planeFirst ? pt.m_partId1 : pt.m_partId0, 0);  // the capsule's SSV index
        EXPECT_DOUBLE_EQ(pt.m_combinedFriction, 0.8 * 0.5);      // Bullet's product rule
        EXPECT_DOUBLE_EQ(pt.m_combinedRestitution, 0.1 * 0.2);
        EXPECT_LT(pt.getDistance(), 1e-3);
      }
    }
    EXPECT_GE(points, 2);  // a capsule lying flat: both ends
    EXPECT_EQ(gAdded, 0);  // the adapter fills its points itself (docs/integration.md)
    // Lifted clear of the plane: its manifold loses its last point.
    w.capsule->setWorldTransform(toBt(Transform{Mat3::Identity(), Vec3(0, 0, 3)}));
    w.capsule->setLinearVelocity(btVector3(0, 0, 0));
    w.step(1.0 / kHz);
    EXPECT_GE(gEnded, 1);
  }
  gContactStartedCallback = nullptr;
  gContactEndedCallback = nullptr;
  gContactAddedCallback = nullptr;
}

TEST(UserWorld, SlidingCapsuleStopsWhereCoulombFrictionPredicts) {
  UserWorld w(kRadius);
  w.step(0.25);  // settle on the plane
  const double x0 = w.capsule->getWorldTransform().getOrigin().x();
  const double v0 = 1.0;  // m/s along the capsule's axis: it slides, it cannot roll
  w.capsule->setLinearVelocity(btVector3(v0, 0, 0));
  w.step(1.0);
  const double mu = 0.8 * 0.5;
  const double predicted = v0 * v0 / (2 * mu * 9.81);  // 0.127 m
  EXPECT_NEAR(w.capsule->getWorldTransform().getOrigin().x() - x0, predicted, 0.05 * predicted);
  EXPECT_LT(w.capsule->getLinearVelocity().length(), 1e-2);
}

}  // namespace
}  // namespace ssv::sim
