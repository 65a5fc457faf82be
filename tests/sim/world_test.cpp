// ssv::sim::World: resting contact (LSS on a plane, RSS on an RSS) without penetration or drift,
// sleeping (a resting body sleeps, a hit wakes it), determinism of the state hash, and the baseline collision modes.

#include <gtest/gtest.h>

#include "sim_test_util.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/sim/world.h"

namespace ssv::sim {
namespace {

struct RestStats {
  double maxPenetrationLate = 0.0;  // deepest contact over the last 5 s
  double drift = 0.0;               // |Δ position| of every body over the last 3 s
  double tiltDrift = 0.0;           // rotation change (rad) over the last 3 s
  double kineticEnd = 0.0;
};

RestStats simulateRest(World& w, double seconds) {
  const int hz = static_cast<int>(w.options().hz);
  const int total = static_cast<int>(seconds * hz);
  std::vector<Transform> at7;
  RestStats s;
  for (int i = 0; i < total; ++i) {
    w.step();
    if (i >= total - 5 * hz) s.maxPenetrationLate = std::max(s.maxPenetrationLate, w.maxPenetration());
    if (i == total - 3 * hz) {
      for (int b = 0; b < w.bodyCount(); ++b) at7.push_back(w.bodyFrame(b));
    }
  }
  for (int b = 0; b < w.bodyCount(); ++b) {
    const Transform now = w.bodyFrame(b);
    s.drift = std::max(s.drift, (now.p - at7[static_cast<size_t>(b)].p).norm());
    s.tiltDrift = std::max(s.tiltDrift, Eigen::AngleAxisd(now.R * at7[static_cast<size_t>(b)].R.transpose()).angle());
  }
  s.kineticEnd = w.kineticEnergy();
  return s;
}

// The drift tests measure the contact, not the solver's stopping rule: a fixed 20 iterations
// (no early exit). With the default early exit (WorldOptions::solverResidual = 1e-3) the resting
// RSS creeps by ~8e-6 m over 3 s (measured), which these 1e-6 bounds would flag.
WorldOptions convergedSolver() {
  WorldOptions opt;
  opt.solverIterations = 20;
  opt.solverResidual = 0.0;
  opt.allowSleeping = false;  // a sleeping body would not drift by construction
  return opt;
}

BodyDesc capsuleBody(const Transform& pose) {
  BodyDesc d;
  d.mesh = makeCapsule(Vec3(-0.3, 0, 0), Vec3(0.3, 0, 0), 0.1, 32, 8);
  d.ssvs = {LineSSV{Vec3(-0.3, 0, 0), Vec3(0.3, 0, 0), 0.1}};
  d.pose = pose;
  return d;
}

BodyDesc slabBody(double sx, double sy, double r, const Transform& pose) {
  BodyDesc d;
  d.mesh = makeRoundedSlab(sx, sy, r, 16);
  d.ssvs = {RectSSV{Vec3(-sx / 2, -sy / 2, 0), Vec3(sx, 0, 0), Vec3(0, sy, 0), r}};
  d.pose = pose;
  return d;
}

// Sleeping (WorldOptions::allowSleeping, default on), in both SSV modes: a capsule dropped on the
// ground falls asleep (velocities exactly 0, not simulated), a ball dropped on it wakes it (the
// hit moves it), and both sleep again once they rest.
TEST(World, RestingBodySleepsAndAHitWakesIt) {
  for (CollisionMode mode : {CollisionMode::kSsv, CollisionMode::kBullet}) {
    WorldOptions opt;
    opt.mode = mode;
    World w(opt);
    w.addStaticPlane(Plane{Vec3::UnitZ(), 0.0});
    const Transform pose{Eigen::AngleAxisd(0.05, Vec3::UnitY()).toRotationMatrix(), Vec3(0, 0, 0.15)};
    ASSERT_TRUE(w.addBody(capsuleBody(pose)));
    int asleepAt = -1;
    for (int i = 0; i < 3 * 240 && asleepAt < 0; ++i) {
      w.step();
      if (w.sleepingBodyCount() == 1) asleepAt = i;
    }
    ASSERT_GE(asleepAt, 0) << collisionModeName(mode) << ": did not sleep within 3 s";
    EXPECT_GE(asleepAt, 120) << "asleep before resting 0.5 s";  // lands at ~0.1 s
    EXPECT_EQ(w.linearVelocity(0), Vec3::Zero());
    const Transform rest = w.bodyFrame(0);
    w.step(240);
    EXPECT_EQ(w.bodyFrame(0).p, rest.p);  // asleep: not integrated at all
    // A ball dropped on one end of the capsule.
    BodyDesc ball;
    ball.mesh = makeIcosphere(Vec3::Zero(), 0.08, 3);
    ball.ssvs = {PointSSV{Vec3(0, 0, 0), 0.08}};
    ball.pose.p = rest.p + Vec3(0.25, 0, 0.4);
    ball.linearVelocity = Vec3(0, 0, -2.0);
    ASSERT_TRUE(w.addBody(ball));
    bool woke = false;
    for (int i = 0; i < 240 && !woke; ++i) {
      w.step();
      woke = w.sleepingBodyCount() == 0 && w.linearVelocity(0).norm() > 1e-3;
    }
    EXPECT_TRUE(woke) << collisionModeName(mode);
    EXPECT_GT((w.bodyFrame(0).p - rest.p).norm() + (w.bodyFrame(0).R - rest.R).norm(), 0.0);
    w.step(5 * 240);
    EXPECT_EQ(w.sleepingBodyCount(), 2) << collisionModeName(mode) << ": at rest again";
  }
}

// World::solverIterationCounts reports what the solver really ran: a capsule resting on the
// ground converges in fewer than the cap (the residual threshold ends the iterations), and with
// a residual threshold of 0 (never met) every step with a contact runs exactly the cap.
TEST(World, SolverIterationCountsAreTheIterationsRun) {
  for (double residual : {1e-3, 0.0}) {
    WorldOptions opt;
    opt.solverIterations = 7;
    opt.solverResidual = residual;
    opt.allowSleeping = false;
    World w(opt);
    EXPECT_EQ(w.solverIterationCounts().most, 0);  // no step yet
    w.addStaticPlane(Plane{Vec3::UnitZ(), 0.0});
    ASSERT_TRUE(w.addBody(capsuleBody(Transform{Mat3::Identity(), Vec3(0, 0, 0.1)})));
    w.step(240);
    const SolverIterationCounts c = w.solverIterationCounts();
    SCOPED_TRACE(residual);
    EXPECT_LE(c.most, 7);
    EXPECT_GE(c.lastStep, 1);
    EXPECT_GE(c.meanPerStep, 1.0);
    EXPECT_LE(c.meanPerStep, c.most);
    if (residual > 0.0) {
      EXPECT_LT(c.lastStep, 7);  // at rest: converged early
    } else {
      EXPECT_EQ(c.lastStep, 7);
      EXPECT_EQ(c.most, 7);
      EXPECT_DOUBLE_EQ(c.meanPerStep, 7.0);
    }
  }
}

TEST(World, LssRestsOnPlane) {
  for (CollisionMode mode : {CollisionMode::kSsv, CollisionMode::kBullet}) {
    WorldOptions opt = convergedSolver();
    opt.mode = mode;
    World w(opt);
    w.addStaticPlane(Plane{Vec3::UnitZ(), 0.0});
    // Dropped from 5 cm, slightly tilted so one end lands first.
    const Transform pose{Eigen::AngleAxisd(0.05, Vec3::UnitY()).toRotationMatrix(), Vec3(0, 0, 0.15)};
    ASSERT_TRUE(w.addBody(capsuleBody(pose)));
    const RestStats s = simulateRest(w, 10.0);
    SCOPED_TRACE(collisionModeName(mode));
    std::printf("LSS on plane (%s): penetration(last 5 s) %.3g m, drift(last 3 s) %.3g m, tilt drift %.3g rad, z %.6f\n",
                collisionModeName(mode), s.maxPenetrationLate, s.drift, s.tiltDrift, w.centerOfMass(0).z());
    EXPECT_LE(s.maxPenetrationLate, 1e-3);
    // Drift is asserted for the SSV narrow phase only: Bullet's own capsule–plane contact (one
    // new point per step into a persistent manifold) lets the capsule roll slowly about its axis
    // (measured ~1e-4 m and ~1e-3 rad over the last 3 s), which is Bullet's behaviour, printed above.
    if (mode == CollisionMode::kSsv) {
      EXPECT_LT(s.drift, 1e-6);
      EXPECT_LT(s.tiltDrift, 1e-6);
    }
    EXPECT_NEAR(w.centerOfMass(0).z(), 0.1, 1e-3);                         // lies on its side
    EXPECT_LT(std::abs((w.bodyPose(0).R * Vec3::UnitX()).z()), 1e-3);       // flat
    EXPECT_LT(s.kineticEnd, 1e-6);
  }
}

TEST(World, RssRestsOnRss) {
  WorldOptions opt = convergedSolver();
  World w(opt);
  w.addStaticPlane(Plane{Vec3::UnitZ(), 0.0});
  ASSERT_TRUE(w.addBody(slabBody(1.0, 0.8, 0.05, Transform{Mat3::Identity(), Vec3(0, 0, 0.06)})));
  // Top slab rotated 30° about Z and dropped 2 cm onto the bottom one (top face at z = 0.1).
  const Transform top{Eigen::AngleAxisd(0.5236, Vec3::UnitZ()).toRotationMatrix(), Vec3(0.05, -0.03, 0.17)};
  ASSERT_TRUE(w.addBody(slabBody(0.6, 0.4, 0.05, top)));
  const RestStats s = simulateRest(w, 10.0);
  std::printf("RSS on RSS: penetration(last 5 s) %.3g m, drift(last 3 s) %.3g m, tilt drift %.3g rad, z %.6f %.6f, %d points\n",
              s.maxPenetrationLate, s.drift, s.tiltDrift, w.centerOfMass(0).z(), w.centerOfMass(1).z(),
              w.contactPointCount());
  EXPECT_LE(s.maxPenetrationLate, 1e-3);
  EXPECT_LT(s.drift, 1e-6);
  EXPECT_LT(s.tiltDrift, 1e-6);
  EXPECT_NEAR(w.centerOfMass(0).z(), 0.05, 1e-3);
  EXPECT_NEAR(w.centerOfMass(1).z(), 0.15, 2e-3);
  EXPECT_GE(w.contactPointCount(), 8);  // 4 corners on the plane + up to 4 face points
}

// Deterministic: identical runs give identical state hashes; a 1e-9 m change does not.
TEST(World, StateHashIsDeterministic) {
  auto run = [](double jitter) {
    World w;
    w.addStaticPlane(Plane{Vec3::UnitZ(), 0.0});
    w.addStaticBox(Box{Vec3(0.1, 2, 1)}, Transform{Mat3::Identity(), Vec3(1.0, 0, 1)});
    test::SplitMix64 rng(99);
    for (int i = 0; i < 6; ++i) {
      const Transform pose{rng.rotation(), Vec3(rng.uniform(-0.3, 0.3) + (i == 0 ? jitter : 0.0),
                                               rng.uniform(-0.3, 0.3), 0.3 + 0.25 * i)};
      EXPECT_TRUE(i % 2 ? w.addBody(capsuleBody(pose)) : w.addBody(slabBody(0.4, 0.3, 0.05, pose)));
    }
    w.step(480);
    EXPECT_GT(w.contactPointCount(), 0);
    return w.stateHash();
  };
  const std::uint64_t a = run(0.0);
  const std::uint64_t b = run(0.0);
  const std::uint64_t c = run(1e-9);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

// Bodies stay inside a walled box (static btBoxShape walls through collideBoxSSV).
TEST(World, WallsContainBodies) {
  World w;
  w.addStaticPlane(Plane{Vec3::UnitZ(), 0.0});
  const double h = 0.6;  // inner half width
  for (int s : {-1, 1}) {
    w.addStaticBox(Box{Vec3(0.1, h + 0.2, 0.5)}, Transform{Mat3::Identity(), Vec3(s * (h + 0.1), 0, 0.5)});
    w.addStaticBox(Box{Vec3(h + 0.2, 0.1, 0.5)}, Transform{Mat3::Identity(), Vec3(0, s * (h + 0.1), 0.5)});
  }
  BodyDesc d = capsuleBody(Transform{Mat3::Identity(), Vec3(0, 0, 0.3)});
  d.linearVelocity = Vec3(3.0, 2.0, 0.0);  // thrown at the walls
  ASSERT_TRUE(w.addBody(d));
  double worst = 0.0;
  for (int i = 0; i < 960; ++i) {
    w.step();
    worst = std::max(worst, w.maxPenetration());
    const Vec3 c = w.centerOfMass(0);
    ASSERT_LT(std::abs(c.x()), h);
    ASSERT_LT(std::abs(c.y()), h);
  }
  std::printf("walls: deepest contact %.3g m\n", worst);
  EXPECT_LT(worst, 0.02);
}

// Speculative contacts: a capsule thrown at 20 m/s (8.3 cm per 240 Hz step, four times the fixed
// 2 cm margin) onto the ground and into a wall stops at contact instead of a step deep, and does
// not tunnel through the 10 cm wall.
TEST(World, FastBodyStopsAtContact) {
  World w;
  w.addStaticPlane(Plane{Vec3::UnitZ(), 0.0});
  w.addStaticBox(Box{Vec3(0.05, 2, 1)}, Transform{Mat3::Identity(), Vec3(1.5, 0, 1)});
  BodyDesc d = capsuleBody(Transform{Mat3::Identity(), Vec3(0, 0, 1.0)});
  d.linearVelocity = Vec3(0, 0, -20.0);
  ASSERT_TRUE(w.addBody(d));
  BodyDesc side = capsuleBody(Transform{Eigen::AngleAxisd(1.5708, Vec3::UnitZ()).toRotationMatrix(), Vec3(0, 1, 0.5)});
  side.linearVelocity = Vec3(20.0, 0, 0);
  ASSERT_TRUE(w.addBody(side));
  double worst = 0.0;
  for (int i = 0; i < 240; ++i) {
    w.step();
    worst = std::max(worst, w.maxPenetration());
  }
  std::printf("fast bodies: deepest contact %.3g m\n", worst);
  EXPECT_LT(worst, 2e-3);
  EXPECT_NEAR(w.centerOfMass(0).z(), 0.1, 2e-3);
  EXPECT_LT(w.centerOfMass(1).x(), 1.45);  // still on the near side of the wall
}

TEST(World, HullModeDecomposesTorus) {
  WorldOptions opt;
  opt.mode = CollisionMode::kHull;
  World w(opt);
  w.addStaticPlane(Plane{Vec3::UnitZ(), 0.0});
  BodyDesc d;
  d.mesh = makeTorus(1.0, 0.25, 50, 20);
  d.pose = Transform{Mat3::Identity(), Vec3(0, 0, 0.3)};
  ASSERT_TRUE(w.addBody(d));
  w.step(480);
  // A torus lying flat: centre at z ≈ r (hull margin 4 mm, faceting ≤ 1 %).
  EXPECT_NEAR(w.centerOfMass(0).z(), 0.25, 0.01);
  EXPECT_LT(std::abs((w.bodyPose(0).R * Vec3::UnitZ()).z() - 1.0), 1e-3);
}

// Contacts stack: 5 tori (8-LSS rings) stacked flat with seeded jitter stand for 10 s.
TEST(World, TorusStackStands) {
  // ssv with the contact reduction (default), ssv with every narrow-phase point, bullet.
  struct Case {
    CollisionMode mode;
    bool reduce;
    const char* name;
  };
  for (const Case& c : {Case{CollisionMode::kSsv, true, "ssv"}, Case{CollisionMode::kSsv, false, "ssv, all contacts"},
                        Case{CollisionMode::kBullet, true, "bullet"}}) {
    const CollisionMode mode = c.mode;
    WorldOptions opt;
    opt.mode = mode;
    opt.contacts.reduce = c.reduce;
    World w(opt);
    w.addStaticPlane(Plane{Vec3::UnitZ(), 0.0});
    test::SplitMix64 rng(2024);
    const TriangleMesh torus = makeTorus(1.0, 0.25, 50, 20);
    const int n = 5;
    for (int i = 0; i < n; ++i) {
      BodyDesc d;
      d.mesh = torus;
      d.ssvs = test::torusRingSSVs(1.0, 0.25);
      d.pose = Transform{Eigen::AngleAxisd(rng.uniform(0, 6.283), Vec3::UnitZ()).toRotationMatrix(),
                         Vec3(rng.uniform(-0.02, 0.02), rng.uniform(-0.02, 0.02), 0.26 + 0.51 * i)};
      ASSERT_TRUE(w.addBody(d));
    }
    w.step(480);
    const double settled = w.centerOfMass(n - 1).z();
    double maxTilt = 0.0, maxPen = 0.0;
    for (int s = 0; s < 2400; ++s) {
      w.step();
      maxPen = std::max(maxPen, w.maxPenetration());
      for (int i = 0; i < n; ++i)
        maxTilt = std::max(maxTilt, std::acos(std::min(1.0, (w.bodyPose(i).R * Vec3::UnitZ()).z())));
    }
    std::printf("torus stack (%s): settled top %.4f m, after 10 s %.4f m, max tilt %.3g deg, max penetration %.3g m, %d contact points\n",
                c.name, settled, w.centerOfMass(n - 1).z(), maxTilt * 180 / 3.14159265, maxPen, w.contactPointCount());
    SCOPED_TRACE(c.name);
    EXPECT_GE(w.centerOfMass(n - 1).z(), 0.98 * settled);
    EXPECT_LT(maxTilt * 180 / 3.14159265, 5.0);
    EXPECT_LT(maxPen, 1e-3);
    // At rest nothing is ≥ 2 mm deep, so the reduction leaves one cluster of ≤ 4 points per
    // interface (5 interfaces: ground + 4 torus pairs); without it every ring crossing counts.
    if (mode == CollisionMode::kSsv) {
      if (c.reduce) {
        EXPECT_LE(w.contactPointCount(), 4 * n);
      } else {
        EXPECT_GT(w.contactPointCount(), 4 * n);
      }
    }
  }
}

TEST(World, MeshModeDropsOntoPlane) {
  WorldOptions opt;
  opt.mode = CollisionMode::kMesh;
  World w(opt);
  w.addStaticPlane(Plane{Vec3::UnitZ(), 0.0});
  ASSERT_TRUE(w.addBody(capsuleBody(Transform{Mat3::Identity(), Vec3(0, 0, 0.15)})));
  w.step(480);
  // Rests on its faceted mesh (plus GImpact's 4 mm margin): the axis at z ≈ r.
  EXPECT_NEAR(w.centerOfMass(0).z(), 0.1, 0.01);
}

TEST(World, ParsesCollisionModes) {
  for (const char* name : {"ssv", "bullet", "mesh", "hull"}) {
    Result<CollisionMode> m = parseCollisionMode(name);
    ASSERT_TRUE(m);
    EXPECT_STREQ(collisionModeName(*m), name);
  }
  Result<CollisionMode> bad = parseCollisionMode("gjk");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().find("gjk"), std::string::npos);
}

}  // namespace
}  // namespace ssv::sim
