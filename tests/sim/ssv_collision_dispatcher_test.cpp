// SSVCollisionDispatcher: the struck sweeps it derives from the broadphase pairs, and what they
// are for — a body lying on the ground and hit from above keeps the ground contact of a part
// that the hit drives down (the drop15 case), which it loses without them; and the parallel
// narrow phase, bit-identical to Bullet's own serial dispatch for every thread count.

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#if BT_THREADSAFE
#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolverMt.h>
#endif
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "max_residual_solver_mt.h"
#include "sim_test_util.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/sim/bullet/ssv_body_shape.h"
#include "ssv/sim/bullet/ssv_collision_algorithm.h"
#include "ssv/sim/bullet/ssv_collision_dispatcher.h"
#include "ssv/sim/world.h"

namespace ssv::sim {
namespace {

TEST(SSVCollisionDispatcher, StruckSweepIsTwiceTheFastestRelativeSweep) {
  btDefaultCollisionConfiguration config;
  SSVCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btCollisionWorld world(&dispatcher, &broadphase, &config);
  registerSSVCollision(&dispatcher);
  const double dt = 1.0 / 240.0;
  world.getDispatchInfo().m_timeStep = dt;

  // Unit spheres (bounding radius 0.2 about the centre of mass): a fast one falling onto one
  // at rest, which a slow one touches from the side; a fourth far away.
  SSVBodyShape ball({PointSSV{Vec3::Zero(), 0.2}});
  const btRigidBody::btRigidBodyConstructionInfo ci(1.0, nullptr, &ball, btVector3(1, 1, 1));
  btRigidBody fast(ci), rest(ci), slow(ci), far(ci);
  // setCenterOfMassTransform also sets the interpolation pose Bullet's boxes span to.
  fast.setCenterOfMassTransform(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, 0.45)));
  rest.setCenterOfMassTransform(btTransform::getIdentity());
  slow.setCenterOfMassTransform(btTransform(btQuaternion::getIdentity(), btVector3(0.41, 0, -0.3)));
  far.setCenterOfMassTransform(btTransform(btQuaternion::getIdentity(), btVector3(5, 0, 0)));
  fast.setLinearVelocity(btVector3(0, 0, -6));
  fast.setAngularVelocity(btVector3(0, 5, 0));  // 5 rad/s · 0.2 m = 1 m/s more at the surface
  for (btRigidBody* b : {&fast, &rest, &slow, &far}) world.addCollisionObject(b);
  world.updateAabbs();
  world.performDiscreteCollisionDetection();
  // The fast ball's points move relative to the resting one by at most |v| + |ω|·0.2 = 7 m/s;
  // the resting ball's relative to the fast one by |v_fast(c_rest)| + |ω|·0.2, with
  // v_fast(c_rest) = v + ω × (0, 0, −0.45) = (−2.25, 0, −6).
  EXPECT_NEAR(dispatcher.struckSweep(&rest), 2.0 * dt * (6.0 + 1.0), 1e-12);
  EXPECT_NEAR(dispatcher.struckSweep(&fast), 2.0 * dt * (std::hypot(2.25, 6.0) + 1.0), 1e-12);
  EXPECT_EQ(dispatcher.struckSweep(&slow), 0.0);  // its neighbour does not move
  EXPECT_EQ(dispatcher.struckSweep(&far), 0.0);   // no neighbour

  // Only the slow one moves: 0.05 m/s is 2 · 0.21 mm per step, below kMinStruckSweep (resting
  // contact, not a hit); 0.1 m/s is 2 · 0.42 mm and counts, for both.
  fast.setLinearVelocity(btVector3(0, 0, 0));
  fast.setAngularVelocity(btVector3(0, 0, 0));
  slow.setLinearVelocity(btVector3(0.05, 0, 0));
  world.performDiscreteCollisionDetection();
  EXPECT_EQ(dispatcher.struckSweep(&rest), 0.0);
  slow.setLinearVelocity(btVector3(0.1, 0, 0));
  world.performDiscreteCollisionDetection();
  EXPECT_NEAR(dispatcher.struckSweep(&rest), 2.0 * dt * 0.1, 1e-15);
  EXPECT_NEAR(dispatcher.struckSweep(&slow), 2.0 * dt * 0.1, 1e-15);
  EXPECT_EQ(dispatcher.struckSweep(&fast), 0.0);  // at rest, and so is its neighbour

  // Moving together (a settling stack): no relative motion, no struck sweep.
  for (btRigidBody* b : {&fast, &rest, &slow}) b->setLinearVelocity(btVector3(0, 0, -3));
  world.performDiscreteCollisionDetection();
  for (btRigidBody* b : {&fast, &rest, &slow}) EXPECT_NEAR(dispatcher.struckSweep(b), 0.0, 0.0);

  // Closest-point queries between steps have no time step: the dispatch computes none.
  world.getDispatchInfo().m_timeStep = 0.0;
  world.performDiscreteCollisionDetection();
  EXPECT_EQ(dispatcher.struckSweep(&rest), 0.0);
  for (btRigidBody* b : {&fast, &rest, &slow, &far}) world.removeCollisionObject(b);
}

// A light plank lying on the ground with a ball fixed 0.3 m beyond one end, 1 cm above the
// ground; a heavy ball falls on it at 10 m/s. The plank's ground pair has five points (four
// corners and the fixed ball's, 1 cm up), of which the reduction keeps the four touching
// corners; the hit then swings the fixed ball down about the plank's end within the step.
// Returns the deepest contact over 1 s.
double lyingPlankStruckFromAbove(bool marginForHits) {
  WorldOptions opt;
  opt.contacts.marginForHits = marginForHits;
  World w(opt);
  w.addStaticPlane(Plane{Vec3::UnitZ(), 0.0});
  BodyDesc plank;
  plank.mesh =
      concatenate(makeRoundedSlab(1.0, 0.2, 0.02, 16), makeIcosphere(Vec3(0.8, 0, 0.04), 0.05, 2));
  plank.ssvs = {RectSSV{Vec3(-0.5, -0.1, 0), Vec3(1.0, 0, 0), Vec3(0, 0.2, 0), 0.02},
                PointSSV{Vec3(0.8, 0, 0.04), 0.05}};
  plank.pose = Transform{Mat3::Identity(), Vec3(0, 0, 0.0201)};
  EXPECT_TRUE(w.addBody(plank));
  BodyDesc striker;
  striker.mesh = makeIcosphere(Vec3::Zero(), 0.1, 2);
  striker.ssvs = {PointSSV{Vec3::Zero(), 0.1}};
  striker.density = 8000.0;
  striker.pose = Transform{Mat3::Identity(), Vec3(0.8, 0, 0.5)};
  striker.linearVelocity = Vec3(0, 0, -10.0);
  EXPECT_TRUE(w.addBody(striker));
  double worst = 0.0;
  for (int i = 0; i < 240; ++i) {
    w.step();
    worst = std::max(worst, w.maxPenetration());
  }
  return worst;
}

TEST(SSVCollisionDispatcher, StruckBodyKeepsTheGroundContactOfTheHitPart) {
  const double with = lyingPlankStruckFromAbove(true);
  const double without = lyingPlankStruckFromAbove(false);
  std::printf(
      "plank struck from above: deepest contact %.3g m with the hit margin, %.3g m without\n", with,
      without);
  EXPECT_LT(with, 2e-3);
  EXPECT_GT(without, 5e-3);  // the case is real: without the margin the hit part sinks
}

// Bullet's own serial dispatch: any near callback other than Bullet's default makes the
// dispatcher fall back to btCollisionDispatcher::dispatchAllCollisionPairs.
void forwardToDefaultNearCallback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                                  const btDispatcherInfo& info) {
  btCollisionDispatcher::defaultNearCallback(pair, dispatcher, info);
}

// 48 bodies (tori of 8 LSS, rounded slabs, balls, seeded random orientations) dropped in a 4 × 4
// × 3 grid into a walled 2.4 m box, 1.5 s at 240 Hz: landing, piling and rolling against the
// walls. Returns the state hash; `contacts` receives the contact point count at the end.
std::uint64_t pileStateHash(int threads, bool bulletsSerialDispatch, int* contacts,
                            SolverIterationCounts* iterations = nullptr) {
  WorldOptions opt;
  opt.threads = threads;
  World w(opt);
  w.addStaticPlane(Plane{Vec3::UnitZ(), 0.0});
  for (int k = 0; k < 4; ++k) {
    const Vec3 axis = k < 2 ? Vec3::UnitX() : Vec3::UnitY();
    const double side = (k % 2 == 0 ? -1.0 : 1.0) * 1.3;
    const Vec3 half = k < 2 ? Vec3(0.1, 1.4, 1.5) : Vec3(1.4, 0.1, 1.5);
    w.addStaticBox(Box{half}, Transform{Mat3::Identity(), side * axis + Vec3(0, 0, 1.5)});
  }
  test::SplitMix64 rng(20);
  for (int i = 0; i < 48; ++i) {
    BodyDesc d;
    if (i % 3 == 0) {
      d.mesh = makeTorus(0.25, 0.07, 24, 12);
      d.ssvs = test::torusRingSSVs(0.25, 0.07);
    } else if (i % 3 == 1) {
      d.mesh = makeRoundedSlab(0.4, 0.25, 0.06, 8);
      d.ssvs = {RectSSV{Vec3(-0.2, -0.125, 0), Vec3(0.4, 0, 0), Vec3(0, 0.25, 0), 0.06}};
    } else {
      d.mesh = makeIcosphere(Vec3::Zero(), 0.15, 2);
      d.ssvs = {PointSSV{Vec3::Zero(), 0.15}};
    }
    const Vec3 at(-0.9 + 0.6 * (i % 4), -0.9 + 0.6 * ((i / 4) % 4), 0.4 + 0.6 * (i / 16));
    d.pose = Transform{rng.rotation(), at + rng.vec(-0.05, 0.05)};
    EXPECT_TRUE(w.addBody(d));
  }
  if (bulletsSerialDispatch)
    static_cast<btCollisionDispatcher*>(w.bulletWorld()->getDispatcher())
        ->setNearCallback(&forwardToDefaultNearCallback);
  EXPECT_TRUE(w.threads() >= 1 && w.threads() <= threads);  // at most the cores
  w.step(360);
  *contacts = w.contactPointCount();
  if (iterations) *iterations = w.solverIterationCounts();
  return w.stateHash();
}

TEST(SSVCollisionDispatcher, ParallelNarrowPhaseIsBitIdenticalToBulletsSerialDispatch) {
  int contacts = 0;
  const std::uint64_t reference = pileStateHash(1, true, &contacts);
  EXPECT_GT(contacts, 60);  // a pile, not bodies falling apart
  for (int threads : {1, 2, 3, 8}) {
    int c = 0;
    EXPECT_EQ(pileStateHash(threads, false, &c), reference) << threads << " threads";
    EXPECT_EQ(c, contacts) << threads << " threads";
  }
}

#if BT_THREADSAFE
/// Bullet's batching threshold lowered from its 250 manifolds to 20 while it lives, so that the
/// 48-body pile's big island goes through the batched solver.
struct ForcedBatching {
  ForcedBatching() : saved(threshold()) { threshold() = 20; }
  ~ForcedBatching() { threshold() = saved; }
  ForcedBatching(const ForcedBatching&) = delete;
  ForcedBatching& operator=(const ForcedBatching&) = delete;
  static int& threshold() {
    return btSequentialImpulseConstraintSolverMt::s_minimumContactManifoldsForBatching;
  }
  int saved;
};

// Bullet's parallel world (the thread-safe build): the pile's big island goes through
// btSequentialImpulseConstraintSolverMt's batched solve (that it ran shows in a hash other
// than the unbatched one), the small islands of the first steps through the solver pool.
// Every thread count gives the same state, run after run.
TEST(SSVCollisionDispatcher, ParallelWorldIsBitIdenticalAcrossThreadCountsAndRuns) {
  int contacts = 0;
  const std::uint64_t unbatched = pileStateHash(2, false, &contacts);
  const ForcedBatching forced;
  const std::uint64_t reference = pileStateHash(1, false, &contacts);
  EXPECT_NE(reference, unbatched);
  EXPECT_GT(contacts, 60);
  for (int threads : {1, 2, 3, 8}) {
    for (int run = 0; run < 2; ++run) {
      int c = 0;
      EXPECT_EQ(pileStateHash(threads, false, &c), reference) << threads << " threads, run " << run;
      EXPECT_EQ(c, contacts) << threads << " threads, run " << run;
    }
  }
}

// The batched solver's rows moved into batch order (MaxResidualSolverMt) are the same rows
// solved in the same order: the pile ends in the same state with and without the move, and in
// another than the unbatched solve's (so the batched path ran).
TEST(SSVCollisionDispatcher, BatchOrderRowsChangeNoResult) {
  int contacts = 0;
  const std::uint64_t unbatched = pileStateHash(2, false, &contacts);
  const ForcedBatching forced;
  const std::uint64_t moved = pileStateHash(2, false, &contacts);
  detail::MaxResidualSolverMt::s_moveRowsToBatchOrder = false;
  const std::uint64_t inPlace = pileStateHash(2, false, &contacts);
  detail::MaxResidualSolverMt::s_moveRowsToBatchOrder = true;
  EXPECT_EQ(moved, inPlace);
  EXPECT_NE(moved, unbatched);
}

// The batched solve measures its residual as the sequential solver does (the largest squared
// row residual of an iteration, not their sum), so with the same threshold it stops after
// about as many iterations on the same pile (Bullet's sum of squares: about 1.3 times as many
// on this small pile, several times as many on a pile of 1,000 bodies).
TEST(SSVCollisionDispatcher, BatchedSolverStopsLikeTheSequentialOne) {
  int contacts = 0;
  SolverIterationCounts sequential, batched;
  pileStateHash(2, false, &contacts, &sequential);
  {
    const ForcedBatching forced;
    pileStateHash(2, false, &contacts, &batched);
  }
  // The pile needs iterations (the test can tell), and the solver mostly stops on its residual,
  // not at the cap (a step may reach the cap: the counts still compare convergence).
  EXPECT_GT(sequential.meanPerStep, 5.0);
  EXPECT_LT(sequential.meanPerStep, 0.5 * WorldOptions{}.solverIterations);
  EXPECT_LT(batched.meanPerStep, 1.15 * sequential.meanPerStep)
      << "batched " << batched.meanPerStep << ", sequential " << sequential.meanPerStep;
  EXPECT_GT(batched.meanPerStep, 0.85 * sequential.meanPerStep)
      << "batched " << batched.meanPerStep << ", sequential " << sequential.meanPerStep;
}
#endif

}  // namespace
}  // namespace ssv::sim
