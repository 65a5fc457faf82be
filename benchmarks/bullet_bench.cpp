// Torus-pair narrow-phase benchmarks: the bespoke SSV narrow phase vs Bullet's own shapes for
// the same SSVs vs GImpact on the render mesh (issue "SSV narrow phase", benchmarks section).
//
// Geometry: torus R = 1 m, r = 0.25 m, makeTorus(1, 0.25, 50, 20) = 2,000 triangles; two tori
// lying flat, the upper one 0.45 m above the lower (0.05 m overlap).
//
// Every variant runs through Bullet's dispatcher machinery the way a simulation step does:
// the algorithm from btCollisionDispatcher::findAlgorithm, processCollision with a
// btManifoldResult, contacts written into btPersistentManifolds (steady state: the manifolds
// persist across iterations as across steps). So BM_TorusPair/ssv is the SSV algorithm THROUGH
// THE BULLET ADAPTER (SSVCollisionAlgorithm), not bare ssv::collide calls;
// BM_TorusPair/ssv_direct adds the bare calls (midphase + ssv::collide, no Bullet) for reference.

#ifdef SSV_HAVE_SIM

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/Gimpact/btGImpactShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "ssv/geometry/collide.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/sim/bullet_convert.h"
#include "ssv/sim/bullet_shapes.h"
#include "ssv/sim/ssv_body_shape.h"
#include "ssv/sim/ssv_collision_algorithm.h"

namespace {

using namespace ssv;
using namespace ssv::sim;

constexpr double kMajor = 1.0, kMinor = 0.25, kOverlap = 0.05;

TriangleMesh torusMesh() {
  TriangleMesh m = makeTorus(kMajor, kMinor, 50, 20);  // 2 · 50 · 20 = 2,000 triangles
  if (m.numTriangles() != 2000) std::abort();
  return m;
}

// HAND-BUILT STAND-IN, NOT THE PIPELINE: the issue asks for the 8 SSVs of
// `ssv approximate --max-ssvs 8` (helper "medial"), which does not exist yet. Until it does,
// a ring of 8 LSS of radius r whose endpoints lie on a circle of radius ρ chosen so that the
// chords' mean distance from the axis is R: ρ (1 + cos 22.5°) / 2 = R.
// TODO(sim): replace by the pipeline output once `--max-ssvs` lands.
std::vector<SSV> torusRingSSVs() {
  const double half = M_PI / 8.0;
  const double rho = 2.0 * kMajor / (1.0 + std::cos(half));
  std::vector<SSV> out;
  for (int k = 0; k < 8; ++k) {
    const double a0 = 2.0 * half * k, a1 = 2.0 * half * (k + 1);
    out.push_back(LineSSV{Vec3(rho * std::cos(a0), rho * std::sin(a0), 0.0),
                          Vec3(rho * std::cos(a1), rho * std::sin(a1), 0.0), kMinor});
  }
  return out;
}

// Two collision objects with a persistent algorithm between them, as in a dispatcher pass.
struct PairHarness {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btCollisionObject objA, objB;
  btCollisionObjectWrapper wA, wB;
  btCollisionAlgorithm* algorithm = nullptr;
  btDispatcherInfo info;

  PairHarness(btCollisionShape* a, btCollisionShape* b, void (*registerFn)(btCollisionDispatcher*))
      : wA(nullptr, a, &objA, objA.getWorldTransform(), -1, -1),
        wB(nullptr, b, &objB, objB.getWorldTransform(), -1, -1) {
    if (registerFn) registerFn(&dispatcher);
    objA.setCollisionShape(a);
    objB.setCollisionShape(b);
    objA.setWorldTransform(btTransform::getIdentity());
    objB.setWorldTransform(btTransform(btMatrix3x3::getIdentity(), btVector3(0, 0, 2 * kMinor - kOverlap)));
    algorithm = dispatcher.findAlgorithm(&wA, &wB, nullptr, BT_CONTACT_POINT_ALGORITHMS);
  }
  ~PairHarness() {
    if (algorithm) {
      algorithm->~btCollisionAlgorithm();
      dispatcher.freeCollisionAlgorithm(algorithm);
    }
  }
  void process() {
    btManifoldResult result(&wA, &wB);
    algorithm->processCollision(&wA, &wB, info, &result);
  }
  int contactPoints() const {
    int n = 0;
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m)
      n += dispatcher.getManifoldByIndexInternal(m)->getNumContacts();
    return n;
  }
  double deepest() const {
    double d = 0.0;
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
      const btPersistentManifold* pm = dispatcher.getManifoldByIndexInternal(m);
      for (int k = 0; k < pm->getNumContacts(); ++k) d = std::min<double>(d, pm->getContactPoint(k).getDistance());
    }
    return -d;
  }
};

void run(benchmark::State& state, PairHarness& h) {
  for (int warm = 0; warm < 4; ++warm) h.process();  // fill the persistent manifolds
  for (auto _ : state) {
    h.process();
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["contact_points"] = h.contactPoints();
  state.counters["manifolds"] = h.dispatcher.getNumManifolds();
  state.counters["deepest_m"] = h.deepest();
}

void BM_TorusPair_ssv(benchmark::State& state) {
  SSVBodyShape a(torusRingSSVs()), b(torusRingSSVs());
  PairHarness h(&a, &b, registerSSVCollision);
  run(state, h);
}

void BM_TorusPair_ssv_direct(benchmark::State& state) {
  const SSVBodyShape a(torusRingSSVs()), b(torusRingSSVs());
  const Transform bInA{Mat3::Identity(), Vec3(0, 0, 2 * kMinor - kOverlap)};
  std::vector<std::pair<int, int>> pairs;
  int points = 0;
  for (auto _ : state) {
    pairs.clear();
    SSVBodyShape::overlappingPairs(a, b, bInA, kSpeculativeDistance, &pairs);
    points = 0;
    for (const auto& [i, j] : pairs) {
      const Manifold m = collide(a.ssvs()[static_cast<size_t>(i)], b.ssvs()[static_cast<size_t>(j)], bInA);
      points += m.pointCount;
      benchmark::DoNotOptimize(m);
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["contact_points"] = points;
  state.counters["ssv_pairs"] = static_cast<double>(pairs.size());
}

void BM_TorusPair_bullet(benchmark::State& state) {
  ShapeStore store;
  btCompoundShape* a = makeBulletCompound(torusRingSSVs(), &store);
  btCompoundShape* b = makeBulletCompound(torusRingSSVs(), &store);
  PairHarness h(a, b, nullptr);
  run(state, h);
}

void BM_TorusPair_gimpact(benchmark::State& state) {
  ShapeStore store;
  const TriangleMesh mesh = torusMesh();
  btGImpactMeshShape* a = makeGImpactShape(mesh, &store);
  btGImpactMeshShape* b = makeGImpactShape(mesh, &store);
  PairHarness h(a, b, registerGImpactCollision);
  run(state, h);
}

BENCHMARK(BM_TorusPair_ssv)->Name("BM_TorusPair/ssv");
BENCHMARK(BM_TorusPair_ssv_direct)->Name("BM_TorusPair/ssv_direct");
BENCHMARK(BM_TorusPair_bullet)->Name("BM_TorusPair/bullet");
BENCHMARK(BM_TorusPair_gimpact)->Name("BM_TorusPair/gimpact")->Unit(benchmark::kMillisecond);

}  // namespace

#endif  // SSV_HAVE_SIM
