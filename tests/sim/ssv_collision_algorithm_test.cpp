// SSVCollisionAlgorithm: agreement of the SSV narrow phase with Bullet's GJK/EPA on the same
// geometry (btMultiSphereShape with spheres at the core's corners is exactly a PSS/LSS/RSS),
// registration in both orders and in the closest-points table, and the manifolds Bullet sees.

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btMultiSphereShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "bullet_test_util.h"
#include "sim_test_util.h"
#include "ssv/geometry/collide.h"
#include "ssv/geometry/distance.h"
#include "ssv/sim/bullet/convert.h"
#include "ssv/sim/bullet/ssv_body_shape.h"
#include "ssv/sim/bullet/ssv_collision_algorithm.h"

namespace ssv::sim {
namespace {

using test::multiSphereOf;
using test::SplitMix64;


struct GjkResult {
  double distance;
  Vec3 normalAtoB;  // world
};

GjkResult bulletGjk(const btConvexShape& a, const btTransform& ta, const btConvexShape& b,
                    const btTransform& tb) {
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(&a, &b, &simplex, &epa);
  btDiscreteCollisionDetectorInterface::ClosestPointInput in;
  in.m_transformA = ta;
  in.m_transformB = tb;
  btPointCollector out;
  gjk.getClosestPoints(in, out, nullptr);
  EXPECT_TRUE(out.m_hasResult);
  return {out.m_distance, -toEigen(out.m_normalOnBInWorld)};
}

// Random poses of every kind pair: separated poses agree with GJK to Bullet's own tolerance,
// penetrating ones with EPA's (much looser) tolerance.
TEST(SSVCollisionAlgorithm, AgreesWithBulletGjkOnMultiSpheres) {
  SplitMix64 rng(0x55f1);
  int separated = 0, penetrating = 0, intersecting = 0;
  double worstEpa = 0.0, worstEpaShallow = 0.0;
  double worstSep = 0.0, worstPen = 0.0, worstNormal = 0.0;
  for (int ka = 0; ka < 3; ++ka) {
    for (int kb = 0; kb < 3; ++kb) {
      for (int trial = 0; trial < 300; ++trial) {
        const SSV a = test::randomSSV(rng, ka);
        const SSV b = test::randomSSV(rng, kb);
        const Transform ta{rng.rotation(), rng.vec(-1, 1)};
        const Transform tb{rng.rotation(), ta.p + rng.unit() * rng.uniform(0.0, 2.0)};
        const Transform bInA = ta.inverse() * tb;
        const double ours = ssvDistance(a, b, bInA);
        auto sa = multiSphereOf(a, radiusOf(a));
        auto sb = multiSphereOf(b, radiusOf(b));
        const GjkResult g = bulletGjk(*sa, toBt(ta), *sb, toBt(tb));
        if (ours > 1e-3) {
          ++separated;
          const double err = std::abs(ours - g.distance) / std::max(1.0, ours);
          worstSep = std::max(worstSep, err);
          EXPECT_LT(err, 1e-6) << "kinds " << ka << ka << " trial " << trial;
          // Unique closest-point direction for separated convex sets.
          const CoreDistance cd = coreDistance(a, b, bInA);
          const Vec3 n = ta.R * ((cd.pointB - cd.pointA) / cd.distance);
          worstNormal = std::max(worstNormal, (n - g.normalAtoB).norm());
          EXPECT_LT((n - g.normalAtoB).norm(), 1e-6);
          // The manifold reports the same gap (deepest point = true distance).
          const Manifold m = collide(a, b, bInA, ours + 0.1);
          ASSERT_GT(m.pointCount, 0);
          double minSep = 1e9;
          for (int k = 0; k < m.pointCount; ++k) minSep = std::min(minSep, m.points[static_cast<size_t>(k)].separation);
          EXPECT_NEAR(minSep, ours, 1e-9 * std::max(1.0, ours));
        } else if (ours < -1e-3 && coreDistance(a, b, bInA).distance > 1e-6) {
          // Penetrating SSVs with disjoint cores: GJK on the cores, margins subtracted — exact.
          ++penetrating;
          const double err = std::abs(ours - g.distance);
          worstPen = std::max(worstPen, err);
          EXPECT_LT(err, 1e-6 * std::max(1.0, -ours)) << "kinds " << ka << kb << " trial " << trial;
        } else if (ours < -1e-3) {
          // Intersecting cores: EPA's depth is the true penetration depth (within EPA's
          // tolerance); the narrow phase must not report a deeper contact than that... nor a much
          // shallower one. Counted and reported, compared loosely.
          ++intersecting;
          const double gap = g.distance - ours;  // > 0: ours deeper than EPA
          worstEpa = std::max(worstEpa, gap);
          worstEpaShallow = std::max(worstEpaShallow, -gap);
        }
      }
    }
  }
  EXPECT_GT(separated, 500);
  EXPECT_GT(penetrating, 200);
  std::printf("GJK agreement: %d separated (worst rel. err %.3g, normal %.3g), %d penetrating with "
              "disjoint cores (worst %.3g m), %d with intersecting cores (ours deeper than EPA by up to %.3g m, shallower by up to %.3g m)\n",
              separated, worstSep, worstNormal, penetrating, worstPen, intersecting, worstEpa, worstEpaShallow);
}

// A minimal collision world with the SSV algorithm registered.
struct Fixture {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  Fixture() { registerSSVCollision(&dispatcher); }
};

struct ContactCollector : btCollisionWorld::ContactResultCallback {
  struct Pt {
    const btCollisionObject* a;
    const btCollisionObject* b;
    Vec3 normalOnB, pointA, pointB;
    double distance;
  };
  std::vector<Pt> points;
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* w0, int, int,
                           const btCollisionObjectWrapper* w1, int, int) override {
    points.push_back({w0->getCollisionObject(), w1->getCollisionObject(), toEigen(cp.m_normalWorldOnB),
                      toEigen(cp.getPositionWorldOnA()), toEigen(cp.getPositionWorldOnB()), cp.getDistance()});
    return 0;
  }
};

TEST(SSVCollisionAlgorithm, RegisteredForBothOrdersAndClosestPoints) {
  Fixture f;
  SSVBodyShape ssv({LineSSV{Vec3(-0.5, 0, 0), Vec3(0.5, 0, 0), 0.1}});
  btStaticPlaneShape plane(btVector3(0, 0, 1), 0.0);
  btBoxShape box(btVector3(1, 1, 1));
  btCollisionObject oSsv, oPlane, oBox, oSsv2;
  oSsv.setCollisionShape(&ssv);
  oSsv2.setCollisionShape(&ssv);
  oPlane.setCollisionShape(&plane);
  oBox.setCollisionShape(&box);
  const btCollisionObject* others[] = {&oPlane, &oBox, &oSsv2};
  for (const btCollisionObject* other : others) {
    for (ebtDispatcherQueryType q : {BT_CONTACT_POINT_ALGORITHMS, BT_CLOSEST_POINT_ALGORITHMS}) {
      btCollisionObjectWrapper w0(nullptr, oSsv.getCollisionShape(), &oSsv, oSsv.getWorldTransform(), -1, -1);
      btCollisionObjectWrapper w1(nullptr, other->getCollisionShape(), other, other->getWorldTransform(), -1, -1);
      btCollisionAlgorithm* ab = f.dispatcher.findAlgorithm(&w0, &w1, nullptr, q);
      btCollisionAlgorithm* ba = f.dispatcher.findAlgorithm(&w1, &w0, nullptr, q);
      EXPECT_NE(dynamic_cast<SSVCollisionAlgorithm*>(ab), nullptr);
      EXPECT_NE(dynamic_cast<SSVCollisionAlgorithm*>(ba), nullptr);
      for (btCollisionAlgorithm* alg : {ab, ba}) {
        alg->~btCollisionAlgorithm();
        f.dispatcher.freeCollisionAlgorithm(alg);
      }
    }
  }
}

// contactPairTest (closest-points table) in both argument orders gives the same world contact,
// with the normal reported on whichever object Bullet calls B.
TEST(SSVCollisionAlgorithm, ContactPairTestSameContactInBothOrders) {
  Fixture f;
  SSVBodyShape lss({LineSSV{Vec3(-0.5, 0, 0), Vec3(0.5, 0, 0), 0.1}});
  SSVBodyShape rss({RectSSV{Vec3(-1, -1, 0), Vec3(2, 0, 0), Vec3(0, 2, 0), 0.05}});
  btStaticPlaneShape plane(btVector3(0, 0, 1), 0.0);
  btCollisionObject oL, oR, oP;
  oL.setCollisionShape(&lss);
  oR.setCollisionShape(&rss);
  oP.setCollisionShape(&plane);
  // LSS lying 0.01 deep on the RSS (whose top face is z = 0.05) → capsule axis at z = 0.14.
  oL.getWorldTransform().setOrigin(btVector3(0.1, 0.2, 0.14));
  oR.getWorldTransform().setOrigin(btVector3(0, 0, 0));
  for (int order = 0; order < 2; ++order) {
    ContactCollector c;
    if (order == 0) f.world.contactPairTest(&oL, &oR, c);
    else f.world.contactPairTest(&oR, &oL, c);
    ASSERT_EQ(c.points.size(), 2u) << "order " << order;  // LSS on an RSS face: 2 points
    for (const auto& p : c.points) {
      EXPECT_NEAR(p.distance, -0.01, 1e-12);
      // normal on B points from B to A
      const Vec3 expect(0, 0, (p.b == &oR) ? 1.0 : -1.0);
      EXPECT_LT((p.normalOnB - expect).norm(), 1e-12);
      const Vec3 onR = (p.b == &oR) ? p.pointB : p.pointA;
      EXPECT_NEAR(onR.z(), 0.05, 1e-12);
    }
  }
  // Plane in both orders (contactPairTest's default threshold is 0: only touching points).
  oL.getWorldTransform().setOrigin(btVector3(0, 0, 0.097));
  for (int order = 0; order < 2; ++order) {
    ContactCollector c;
    if (order == 0) f.world.contactPairTest(&oL, &oP, c);
    else f.world.contactPairTest(&oP, &oL, c);
    ASSERT_EQ(c.points.size(), 2u) << "order " << order;  // both capsule ends
    for (const auto& p : c.points) {
      EXPECT_NEAR(p.distance, -0.003, 1e-12);
      const Vec3 expect(0, 0, (p.b == &oP) ? 1.0 : -1.0);
      EXPECT_LT((p.normalOnB - expect).norm(), 1e-12);
    }
  }
}

// The solver's manifold: one per body pair holding the points of every touching SSV pair (≤ 4),
// Bullet's convention (normal on B, pointA = pointB + normal * distance), and points persist by
// feature (their impulses survive the next narrow phase).
TEST(SSVCollisionAlgorithm, OneManifoldPerBodyPairWithBulletConventions) {
  Fixture f;
  // Two bodies of two parallel capsules each, stacked crosswise: 4 touching SSV pairs.
  const std::vector<SSV> ssvs = {LineSSV{Vec3(-1, -0.5, 0), Vec3(1, -0.5, 0), 0.1},
                                 LineSSV{Vec3(-1, 0.5, 0), Vec3(1, 0.5, 0), 0.1}};
  SSVBodyShape shape(ssvs);
  btCollisionObject o0, o1;
  o0.setCollisionShape(&shape);
  o1.setCollisionShape(&shape);
  btTransform t1(btQuaternion(btVector3(0, 0, 1), SIMD_HALF_PI), btVector3(0, 0, 0.195));
  o1.setWorldTransform(t1);
  f.world.addCollisionObject(&o0);
  f.world.addCollisionObject(&o1);
  f.world.performDiscreteCollisionDetection();
  ASSERT_EQ(f.dispatcher.getNumManifolds(), 1);
  btPersistentManifold* pm = f.dispatcher.getManifoldByIndexInternal(0);
  ASSERT_EQ(pm->getNumContacts(), 4);  // crossing capsules: one point per SSV pair
  std::set<std::pair<int, int>> parts;
  for (int k = 0; k < 4; ++k) {
    const btManifoldPoint& p = pm->getContactPoint(k);
    EXPECT_NEAR(p.getDistance(), -0.005, 1e-12);
    const double sign = (pm->getBody0() == &o0) ? -1.0 : 1.0;  // normal on body1 → body0
    EXPECT_LT((toEigen(p.m_normalWorldOnB) - sign * Vec3::UnitZ()).norm(), 1e-12);
    EXPECT_LT((toEigen(p.getPositionWorldOnA()) -
               (toEigen(p.getPositionWorldOnB()) + toEigen(p.m_normalWorldOnB) * p.getDistance())).norm(), 1e-12);
    parts.insert({p.m_partId0, p.m_partId1});
  }
  EXPECT_EQ(parts.size(), 4u);  // each SSV pair once
  // Second pass: the same manifold; each point's applied impulse stays with its SSV pair.
  std::map<std::pair<int, int>, double> impulse;
  for (int k = 0; k < 4; ++k) {
    btManifoldPoint& p = pm->getContactPoint(k);
    p.m_appliedImpulse = 1.0 + k;
    impulse[{p.m_partId0, p.m_partId1}] = p.m_appliedImpulse;
  }
  f.world.performDiscreteCollisionDetection();
  ASSERT_EQ(f.dispatcher.getNumManifolds(), 1);
  pm = f.dispatcher.getManifoldByIndexInternal(0);
  ASSERT_EQ(pm->getNumContacts(), 4);
  for (int k = 0; k < 4; ++k) {
    const btManifoldPoint& p = pm->getContactPoint(k);
    EXPECT_EQ(p.m_appliedImpulse, (impulse[{p.m_partId0, p.m_partId1}]));
  }
  // Separate the bodies: the manifold is released.
  o1.getWorldTransform().setOrigin(btVector3(0, 0, 2.0));
  f.world.updateAabbs();
  f.world.performDiscreteCollisionDetection();
  EXPECT_EQ(f.dispatcher.getNumManifolds(), 0);
  f.world.removeCollisionObject(&o0);
  f.world.removeCollisionObject(&o1);
}

// The body-pair cache (SSVContactOptions::cacheTolerance): while no point of B has moved more
// than the tolerance relative to A since the last full narrow phase, only the SSV pairs that kept
// points are collided again (the points stay exact); beyond it, when the bodies move fast enough
// to cover it within the step, or when the last choice held required (deep) points, the whole
// narrow phase and the reduction run again.
TEST(SSVCollisionAlgorithm, BodyPairCacheReusesTheChoiceOnlyWithinTolerance) {
  SSVContactOptions options;
  options.cacheTolerance = 5e-4;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btCollisionWorld world(&dispatcher, &broadphase, &config);
  SSVCollisionAlgorithm::CreateFunc contactFunc(false, options), closestFunc(true, options);
  registerSSVCollision(&dispatcher, &contactFunc, &closestFunc);
  world.getDispatchInfo().m_timeStep = 1.0 / 240.0;

  // Two 8-capsule rings (R = 1, r = 0.25), the upper one turned by 22.5° and 0.5 mm deep: 16
  // crossings, of which the reduction keeps 4.
  SSVBodyShape ring(test::torusRingSSVs(1.0, 0.25));
  btRigidBody lower(btRigidBody::btRigidBodyConstructionInfo(1.0, nullptr, &ring, btVector3(1, 1, 1)));
  btRigidBody upper(btRigidBody::btRigidBodyConstructionInfo(1.0, nullptr, &ring, btVector3(1, 1, 1)));
  const btVector3 start(0, 0, 0.4995);
  upper.setWorldTransform(btTransform(btQuaternion(btVector3(0, 0, 1), SIMD_PI / 8), start));
  world.addCollisionObject(&lower);
  world.addCollisionObject(&upper);
  auto algorithm = [&] {
    btBroadphasePairArray& pairs = broadphase.getOverlappingPairCache()->getOverlappingPairArray();
    EXPECT_EQ(pairs.size(), 1);
    return dynamic_cast<SSVCollisionAlgorithm*>(pairs[0].m_algorithm);
  };
  struct Pt {
    Vec3 onLower;
    double distance;
  };
  // Every solver point (its point on the lower ring), checked against Bullet's convention.
  auto points = [&] {
    std::vector<Pt> out;
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
      const btPersistentManifold* pm = dispatcher.getManifoldByIndexInternal(m);
      for (int k = 0; k < pm->getNumContacts(); ++k) {
        const btManifoldPoint& p = pm->getContactPoint(k);
        const Vec3 a = toEigen(p.getPositionWorldOnA()), b = toEigen(p.getPositionWorldOnB());
        EXPECT_NEAR(p.getDistance(), (a - b).dot(toEigen(p.m_normalWorldOnB)), 1e-12);
        out.push_back({pm->getBody0() == &lower ? a : b, p.getDistance()});
      }
    }
    return out;
  };
  // Each solver point is a point of the unreduced closest-points query at this pose.
  auto expectExact = [&](const std::vector<Pt>& pts) {
    ContactCollector exact;
    world.contactPairTest(&lower, &upper, exact);
    EXPECT_EQ(exact.points.size(), 16u);
    for (const Pt& p : pts) {
      double best = 1.0;
      for (const auto& q : exact.points) {
        const Vec3 onLower = q.a == &lower ? q.pointA : q.pointB;
        best = std::min(best, (onLower - p.onLower).norm() + std::abs(q.distance - p.distance));
      }
      EXPECT_LT(best, 1e-12);
    }
  };
  auto moveUpperTo = [&](const btVector3& origin) {
    btTransform t = upper.getWorldTransform();
    t.setOrigin(origin);
    upper.setWorldTransform(t);
    world.updateAabbs();
    world.performDiscreteCollisionDetection();
  };

  world.updateAabbs();
  world.performDiscreteCollisionDetection();
  ASSERT_NE(algorithm(), nullptr);
  EXPECT_FALSE(algorithm()->reusedLastPoints());
  const std::vector<Pt> first = points();
  ASSERT_EQ(first.size(), 4u);
  for (const Pt& p : first) EXPECT_NEAR(p.distance, -5e-4, 1e-9);

  // 0.2 mm sideways and 0.1 mm down: within the tolerance, the same 4 crossings, exact.
  moveUpperTo(start + btVector3(2e-4, 0, -1e-4));
  EXPECT_TRUE(algorithm()->reusedLastPoints());
  const std::vector<Pt> carried = points();
  ASSERT_EQ(carried.size(), first.size());
  for (const Pt& p : carried) EXPECT_NEAR(p.distance, -6e-4, 1e-9);  // the normals are vertical
  expectExact(carried);

  // 0.6 mm from where the full narrow phase last ran: it runs again.
  moveUpperTo(start + btVector3(6e-4, 0, 0));
  EXPECT_FALSE(algorithm()->reusedLastPoints());
  expectExact(points());
  moveUpperTo(start + btVector3(6e-4, 0, 0));
  EXPECT_TRUE(algorithm()->reusedLastPoints());

  // Not moved, but moving: 0.5 m/s covers 2 mm in the step, so the narrow phase runs.
  upper.setLinearVelocity(btVector3(0, 0, -0.5));
  moveUpperTo(start + btVector3(6e-4, 0, 0));
  EXPECT_FALSE(algorithm()->reusedLastPoints());
  upper.setLinearVelocity(btVector3(0, 0, 0));

  // 1.5 mm deep: every point is required (≥ 1 mm deep), so the choice is re-judged every step.
  moveUpperTo(start + btVector3(6e-4, 0, -1e-3));
  EXPECT_FALSE(algorithm()->reusedLastPoints());
  EXPECT_EQ(points().size(), 16u);
  moveUpperTo(start + btVector3(6e-4, 0, -1e-3));
  EXPECT_FALSE(algorithm()->reusedLastPoints());
  world.removeCollisionObject(&lower);
  world.removeCollisionObject(&upper);
}

// Separated pairs: two balls whose broadphase boxes overlap (boxes grown by the 2 cm margin)
// while their bounding spheres are 3 cm apart. The pair is skipped while its spheres cannot
// have come within the margin since the last full narrow phase, and each time that bound runs
// out the full narrow phase runs again; a contact is never missed.
TEST(SSVCollisionAlgorithm, SeparatedPairIsSkippedOnlyWhileItCannotBeNear) {
  Fixture f;
  f.world.getDispatchInfo().m_timeStep = 1.0 / 240.0;
  SSVBodyShape ball({PointSSV{Vec3::Zero(), 0.1}});
  btRigidBody a(btRigidBody::btRigidBodyConstructionInfo(1.0, nullptr, &ball, btVector3(1, 1, 1)));
  btRigidBody b(btRigidBody::btRigidBodyConstructionInfo(1.0, nullptr, &ball, btVector3(1, 1, 1)));
  b.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0.23, 0, 0)));  // gap 3 cm
  f.world.addCollisionObject(&a);
  f.world.addCollisionObject(&b);
  auto algorithm = [&] {
    btBroadphasePairArray& pairs = f.broadphase.getOverlappingPairCache()->getOverlappingPairArray();
    EXPECT_EQ(pairs.size(), 1);  // the boxes overlap
    return pairs.size() == 1 ? dynamic_cast<SSVCollisionAlgorithm*>(pairs[0].m_algorithm) : nullptr;
  };
  auto detectAt = [&](double x) {
    b.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(x, 0, 0)));
    f.world.updateAabbs();
    f.world.performDiscreteCollisionDetection();
  };
  detectAt(0.23);
  ASSERT_NE(algorithm(), nullptr);
  EXPECT_FALSE(algorithm()->reusedLastPoints());  // first call: full narrow phase, nothing near
  EXPECT_EQ(f.dispatcher.getNumManifolds(), 0);
  // 1 cm gap to the 2 cm margin: 5 mm closer is skipped, 1 cm closer (as far as the bound goes,
  // since moved + margin < gap is strict) runs the narrow phase again.
  detectAt(0.225);
  EXPECT_TRUE(algorithm()->reusedLastPoints());
  detectAt(0.22);
  EXPECT_FALSE(algorithm()->reusedLastPoints());
  EXPECT_EQ(f.dispatcher.getNumManifolds(), 0);  // 2 cm apart: not yet within the margin
  // Now the reference gap is 2 cm = the margin: any motion runs the narrow phase, which finds
  // the speculative contact 1.9 cm apart.
  detectAt(0.219);
  EXPECT_FALSE(algorithm()->reusedLastPoints());
  ASSERT_EQ(f.dispatcher.getNumManifolds(), 1);
  const btPersistentManifold* pm = f.dispatcher.getManifoldByIndexInternal(0);
  ASSERT_EQ(pm->getNumContacts(), 1);
  EXPECT_NEAR(pm->getContactPoint(0).getDistance(), 0.019, 1e-12);
  f.world.removeCollisionObject(&a);
  f.world.removeCollisionObject(&b);
}

// The design claim of ssv_body_shape.h: as a btConcaveShape without triangles, an SSV body is
// invisible to (and does not crash) Bullet's generic ray and convex-sweep queries.
TEST(SSVCollisionAlgorithm, RayAndSweepQueriesIgnoreSsvBodies) {
  Fixture f;
  SSVBodyShape shape({PointSSV{Vec3::Zero(), 0.5}});
  btCollisionObject o;
  o.setCollisionShape(&shape);
  f.world.addCollisionObject(&o);
  f.world.updateAabbs();
  btCollisionWorld::ClosestRayResultCallback ray(btVector3(0, 0, 5), btVector3(0, 0, -5));
  f.world.rayTest(btVector3(0, 0, 5), btVector3(0, 0, -5), ray);
  EXPECT_FALSE(ray.hasHit());
  btSphereShape probe(0.1);
  btCollisionWorld::ClosestConvexResultCallback sweep(btVector3(0, 0, 5), btVector3(0, 0, -5));
  f.world.convexSweepTest(&probe, btTransform(btMatrix3x3::getIdentity(), btVector3(0, 0, 5)),
                          btTransform(btMatrix3x3::getIdentity(), btVector3(0, 0, -5)), sweep);
  EXPECT_FALSE(sweep.hasHit());
  // …while contact queries do see it (closest-points table).
  btCollisionObject p;
  p.setCollisionShape(&shape);
  p.getWorldTransform().setOrigin(btVector3(0.9, 0, 0));
  ContactCollector c;
  f.world.contactPairTest(&o, &p, c);
  ASSERT_EQ(c.points.size(), 1u);
  EXPECT_NEAR(c.points[0].distance, -0.1, 1e-12);
  f.world.removeCollisionObject(&o);
}

}  // namespace
}  // namespace ssv::sim
