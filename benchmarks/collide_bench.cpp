// Pair narrow-phase benchmarks: ssv::collide for the six SSV pairs vs Bullet on the same
// geometry and poses (issue "SSV narrow phase", benchmarks section).
//
// Geometry (fixed per pair): PSS radius 0.3; LSS core length 1 along x, radius 0.2; RSS core
// 1 × 0.6 in the xy plane, radius 0.1 — all centred at their local origin. Poses: 1024 per pair,
// prepared up front (seeded): uniformly random rotation of B and a random direction, with B
// moved along that direction until the SSV distance is a uniform target in [−0.08, 0.02]
// (every pose is within the speculative margin, about 4 in 5 penetrate: the contact case a
// solver step sees). LSS_LSS (and the two Bullet capsule benchmarks, on the same poses): every
// second pose is near-parallel (see benchPoses), so the 2-point manifold is part of the
// measurement; the counter points/query reports the average point count. Each iteration runs
// one pose, cycling through the 1024.
//
// Bullet paths (the algorithm btCollisionDispatcher::findAlgorithm picks with
// btDefaultCollisionConfiguration, found once per benchmark; per iteration the two
// btCollisionObjectWrappers, a btManifoldResult and processCollision, with the persistent
// manifold cleared first so every query is computed from scratch like ours):
// - BM_BulletCapsuleCapsule: two btCapsuleShapeX → btConvexConvexAlgorithm, whose
//   capsule–capsule special case (capsuleCapsuleDistance, analytic segment–segment) runs
//   instead of GJK. One contact point per query.
// - BM_BulletMultiSphere/LSS_LSS, /RSS_RSS: btMultiSphereShape with spheres of the SSV radius at
//   the core's corners (the convex hull of those spheres is exactly the LSS/RSS) →
//   btConvexConvexAlgorithm → btGjkPairDetector (+ btGjkEpaPenetrationDepthSolver when the
//   margins overlap). One contact point per query.

#include <BulletCollision/BroadphaseCollision/btCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btMultiSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <vector>

#include "ssv/geometry/collide.h"
#include "ssv/geometry/distance.h"
#include "ssv/geometry/random.h"

namespace {

using namespace ssv;

constexpr int kPoseCount = 1024;

SSV benchShape(SSVKind k) {
  switch (k) {
    case SSVKind::kPoint: return PointSSV{Vec3::Zero(), 0.3};
    case SSVKind::kLine: return LineSSV{Vec3(-0.5, 0, 0), Vec3(0.5, 0, 0), 0.2};
    case SSVKind::kRect: return RectSSV{Vec3(-0.5, -0.3, 0), Vec3(1, 0, 0), Vec3(0, 0.6, 0), 0.1};
  }
  return PointSSV{};
}

Vec3 unitVec(Rng& rng) {
  for (;;) {
    const Vec3 v(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const double n = v.squaredNorm();
    if (n > 1e-4 && n <= 1.0) return v / std::sqrt(n);
  }
}

/// Poses of B in A (A at the origin), seeded; see the file comment. With `nearParallel`, every
/// second pose is a capsule-on-capsule one: B's axis within 0.04 rad of A's (x), B displaced
/// along x by up to ±0.6 and moved away perpendicular to x (±0.04 rad), so the cores overlap
/// lengthwise and collideLineLine takes its 2-point path.
std::vector<Transform> benchPoses(const SSV& a, const SSV& b, std::uint64_t seed,
                                  bool nearParallel = false) {
  Rng rng(seed);
  std::vector<Transform> poses;
  poses.reserve(kPoseCount);
  while (static_cast<int>(poses.size()) < kPoseCount) {
    Transform x;
    Vec3 base = Vec3::Zero(), dir;
    if (nearParallel && poses.size() % 2 == 1) {
      const Vec3 tiltAxis = unitVec(rng);
      x.R = (Eigen::AngleAxisd(rng.uniform(-M_PI, M_PI), Vec3::UnitX()) *
             Eigen::AngleAxisd(rng.uniform(0.0, 0.04), tiltAxis))
                .toRotationMatrix();
      base = Vec3(rng.uniform(-0.6, 0.6), 0.0, 0.0);
      const double phi = rng.uniform(-M_PI, M_PI);
      dir = Vec3(rng.uniform(-0.04, 0.04), std::cos(phi), std::sin(phi)).normalized();
    } else {
      Eigen::Vector4d q;
      do {
        q = Eigen::Vector4d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1),
                            rng.uniform(-1, 1));
      } while (q.squaredNorm() < 1e-4 || q.squaredNorm() > 1.0);
      q.normalize();
      x.R = Quat(q[0], q[1], q[2], q[3]).toRotationMatrix();
      dir = unitVec(rng);
    }
    const double target = rng.uniform(-0.08, 0.02);
    // Bisection on the offset along dir (distance is monotone enough from 0 outward: B starts
    // overlapping A at the base point and is separated at 5 m).
    double lo = 0.0, hi = 5.0;
    for (int it = 0; it < 60; ++it) {
      x.p = base + 0.5 * (lo + hi) * dir;
      (ssvDistance(a, b, x) < target ? lo : hi) = 0.5 * (lo + hi);
    }
    x.p = base + hi * dir;
    if (std::abs(ssvDistance(a, b, x) - target) < 1e-6) poses.push_back(x);
  }
  return poses;
}

/// The pose set of a pair: LSS_LSS mixes in the near-parallel poses (the 2-point
/// manifold must be measured), every other pair uses uniform random poses.
std::vector<Transform> pairPoses(const SSV& a, const SSV& b, SSVKind ka, SSVKind kb,
                                 std::uint64_t seed) {
  return benchPoses(a, b, seed, ka == SSVKind::kLine && kb == SSVKind::kLine);
}

const char* shortName(SSVKind k) {
  return k == SSVKind::kPoint ? "PSS" : (k == SSVKind::kLine ? "LSS" : "RSS");
}

std::uint64_t pairSeed(SSVKind a, SSVKind b) {
  return 0xbe7c4 + 7 * static_cast<std::uint64_t>(static_cast<int>(a) * 3 + static_cast<int>(b));
}

void BM_Collide(benchmark::State& state, SSVKind ka, SSVKind kb) {
  const SSV a = benchShape(ka), b = benchShape(kb);
  const std::vector<Transform> poses = pairPoses(a, b, ka, kb, pairSeed(ka, kb));
  std::size_t i = 0;
  std::int64_t points = 0;
  for (auto _ : state) {
    const Manifold m = collide(a, b, poses[i]);
    benchmark::DoNotOptimize(m);
    points += m.pointCount;
    i = (i + 1) & (kPoseCount - 1);
  }
  state.counters["points/query"] =
      benchmark::Counter(static_cast<double>(points) / static_cast<double>(state.iterations()));
  state.SetLabel(std::string(shortName(ka)) + "_" + shortName(kb));
}

// ---- Bullet ----------------------------------------------------------------------------------

btTransform toBt(const Transform& x) {
  btMatrix3x3 r(x.R(0, 0), x.R(0, 1), x.R(0, 2), x.R(1, 0), x.R(1, 1), x.R(1, 2), x.R(2, 0),
                x.R(2, 1), x.R(2, 2));
  return btTransform(r, btVector3(x.p.x(), x.p.y(), x.p.z()));
}

/// Bullet shape with exactly the SSV's geometry: spheres at the core corners.
std::unique_ptr<btCollisionShape> multiSphere(const SSV& s) {
  std::vector<btVector3> pos;
  std::vector<btScalar> rad;
  const double r = radiusOf(s);
  switch (kindOf(s)) {
    case SSVKind::kPoint: pos.emplace_back(0, 0, 0); break;
    case SSVKind::kLine: {
      const auto& l = std::get<LineSSV>(s);
      pos.emplace_back(l.a.x(), l.a.y(), l.a.z());
      pos.emplace_back(l.b.x(), l.b.y(), l.b.z());
      break;
    }
    case SSVKind::kRect:
      for (const Vec3& c : std::get<RectSSV>(s).corners()) pos.emplace_back(c.x(), c.y(), c.z());
      break;
  }
  rad.assign(pos.size(), r);
  return std::make_unique<btMultiSphereShape>(pos.data(), rad.data(), static_cast<int>(pos.size()));
}

void runBullet(benchmark::State& state, btCollisionShape* shapeA, btCollisionShape* shapeB,
               const std::vector<Transform>& poses) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btCollisionObject objA, objB;
  objA.setCollisionShape(shapeA);
  objB.setCollisionShape(shapeB);
  const btTransform trA = btTransform::getIdentity();
  objA.setWorldTransform(trA);
  btTransform trB = toBt(poses[0]);
  objB.setWorldTransform(trB);
  btCollisionObjectWrapper w0(nullptr, shapeA, &objA, trA, -1, -1);
  btCollisionObjectWrapper w1(nullptr, shapeB, &objB, trB, -1, -1);
  btCollisionAlgorithm* algo = dispatcher.findAlgorithm(&w0, &w1, nullptr, BT_CONTACT_POINT_ALGORITHMS);
  if (!algo) std::abort();
  btManifoldArray manifolds;
  btDispatcherInfo info;
  std::vector<btTransform> btPoses;
  for (const Transform& x : poses) btPoses.push_back(toBt(x));
  std::size_t i = 0;
  std::int64_t points = 0;
  for (auto _ : state) {
    const btTransform& tb = btPoses[i];
    objB.setWorldTransform(tb);
    btCollisionObjectWrapper wa(nullptr, shapeA, &objA, trA, -1, -1);
    btCollisionObjectWrapper wb(nullptr, shapeB, &objB, tb, -1, -1);
    manifolds.resize(0);
    algo->getAllContactManifolds(manifolds);
    for (int k = 0; k < manifolds.size(); ++k) manifolds[k]->clearManifold();
    btManifoldResult result(&wa, &wb);
    algo->processCollision(&wa, &wb, info, &result);
    manifolds.resize(0);
    algo->getAllContactManifolds(manifolds);
    for (int k = 0; k < manifolds.size(); ++k) points += manifolds[k]->getNumContacts();
    benchmark::ClobberMemory();
    i = (i + 1) & (kPoseCount - 1);
  }
  state.counters["points/query"] =
      benchmark::Counter(static_cast<double>(points) / static_cast<double>(state.iterations()));
  algo->~btCollisionAlgorithm();
  dispatcher.freeCollisionAlgorithm(algo);
}

void BM_BulletCapsuleCapsule(benchmark::State& state) {
  const SSV a = benchShape(SSVKind::kLine);
  const std::vector<Transform> poses =
      pairPoses(a, a, SSVKind::kLine, SSVKind::kLine, pairSeed(SSVKind::kLine, SSVKind::kLine));
  const auto& l = std::get<LineSSV>(a);
  btCapsuleShapeX ca(l.radius, l.length()), cb(l.radius, l.length());
  runBullet(state, &ca, &cb, poses);
}

void BM_BulletMultiSphere(benchmark::State& state, SSVKind ka, SSVKind kb) {
  const SSV a = benchShape(ka), b = benchShape(kb);
  const std::vector<Transform> poses = pairPoses(a, b, ka, kb, pairSeed(ka, kb));
  const auto sa = multiSphere(a), sb = multiSphere(b);
  runBullet(state, sa.get(), sb.get(), poses);
}

BENCHMARK_CAPTURE(BM_Collide, PSS_PSS, SSVKind::kPoint, SSVKind::kPoint);
BENCHMARK_CAPTURE(BM_Collide, PSS_LSS, SSVKind::kPoint, SSVKind::kLine);
BENCHMARK_CAPTURE(BM_Collide, PSS_RSS, SSVKind::kPoint, SSVKind::kRect);
BENCHMARK_CAPTURE(BM_Collide, LSS_LSS, SSVKind::kLine, SSVKind::kLine);
BENCHMARK_CAPTURE(BM_Collide, LSS_RSS, SSVKind::kLine, SSVKind::kRect);
BENCHMARK_CAPTURE(BM_Collide, RSS_RSS, SSVKind::kRect, SSVKind::kRect);
BENCHMARK(BM_BulletCapsuleCapsule);
BENCHMARK_CAPTURE(BM_BulletMultiSphere, LSS_LSS, SSVKind::kLine, SSVKind::kLine);
BENCHMARK_CAPTURE(BM_BulletMultiSphere, RSS_RSS, SSVKind::kRect, SSVKind::kRect);

}  // namespace
