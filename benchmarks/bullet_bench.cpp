// Torus-pair narrow-phase benchmarks: the bespoke SSV narrow phase vs Bullet's own shapes for
// the same SSVs vs GImpact on the render mesh (issue "SSV narrow phase", benchmarks section).
//
// Geometry: torus R = 1 m, r = 0.25 m, makeTorus(1, 0.25, 50, 20) = 2,000 triangles, and its
// SSVs from the approximation pipeline exactly as `ssv approximate --method medial
// --max-ssvs 8` computes them (approx::approximate at set-up; the kinds are printed and are the
// benchmark label). Two tori lying flat, the upper one 0.45 m above the lower (0.05 m overlap
// of the meshes). Every variant uses the same shapes in the same pose.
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
#include <cstdio>
#include <cstdlib>
#include <string>
#include <memory>
#include <vector>

#include "ssv/approx/approximate.h"
#include "ssv/geometry/collide.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/io/mesh_validate.h"
#include "ssv/sim/bullet/baseline_shapes.h"
#include "ssv/sim/bullet/convert.h"
#include "ssv/sim/bullet/ssv_body_shape.h"
#include "ssv/sim/bullet/ssv_collision_algorithm.h"

namespace {

using namespace ssv;
using namespace ssv::sim;

constexpr double kMajor = 1.0, kMinor = 0.25, kOverlap = 0.05;

TriangleMesh torusMesh() {
  TriangleMesh m = makeTorus(kMajor, kMinor, 50, 20);  // 2 · 50 · 20 = 2,000 triangles
  if (m.numTriangles() != 2000) std::abort();
  return m;
}

/// "8 SSVs: 8 line" style summary of the kinds.
std::string kindSummary(const std::vector<SSV>& ssvs) {
  int count[kSSVKindCount] = {0, 0, 0};
  for (const SSV& s : ssvs) ++count[static_cast<int>(kindOf(s))];
  char buf[128];
  int len = std::snprintf(buf, sizeof buf, "%zu SSVs:", ssvs.size());
  for (int k = 0; k < kSSVKindCount; ++k)
    if (count[k] > 0 && len > 0 && len < static_cast<int>(sizeof buf))
      len += std::snprintf(buf + len, sizeof buf - static_cast<std::size_t>(len), " %d %s",
                           count[k], kindName(static_cast<SSVKind>(k)));
  return std::string(buf);
}

// The 8 SSVs of `ssv approximate --method medial --max-ssvs 8` on the torus mesh: the same
// pipeline calls as cli/approximate_command.cpp (prepareMesh, balanced medial preset with
// maxSSVs = 8 and the default fit options), run once at set-up and shared by all variants.
// The kinds that came out are printed on stderr and put in each benchmark's label.
const std::vector<SSV>& torusSSVs() {
  static const std::vector<SSV> ssvs = [] {
    const TriangleMesh mesh = torusMesh();
    Result<io::PreparedMesh> prepared = io::prepareMesh(mesh, "makeTorus(1, 0.25, 50, 20)");
    if (!prepared.ok()) {
      std::fprintf(stderr, "%s\n", prepared.error().c_str());
      std::abort();
    }
    approx::ApproximateOptions opt;
    opt.method = approx::RegionMethod::kMedial;
    opt.medial = approx::medialPreset(approx::SegmentationLevel::kBalanced);
    opt.medial.maxSSVs = 8;
    opt.medial.fit = opt.fit;
    Result<approx::ApproximateResult> r = approx::approximate(prepared->mesh, opt);
    if (!r.ok() || r->ssvs.empty()) {
      std::fprintf(stderr, "torus approximation failed: %s\n", r.ok() ? "no SSVs" : r.error().c_str());
      std::abort();
    }
    std::fprintf(stderr, "[BM_TorusPair] torus %d triangles -> %s\n", mesh.numTriangles(),
                 kindSummary(r->ssvs).c_str());
    return r->ssvs;
  }();
  return ssvs;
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

void run(benchmark::State& state, PairHarness& h, const std::string& label) {
  state.SetLabel(label);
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
  SSVBodyShape a(torusSSVs()), b(torusSSVs());
  PairHarness h(&a, &b, registerSSVCollision);
  run(state, h, kindSummary(torusSSVs()));
}

void BM_TorusPair_ssv_direct(benchmark::State& state) {
  const SSVBodyShape a(torusSSVs()), b(torusSSVs());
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
  state.SetLabel(kindSummary(torusSSVs()));
  state.counters["contact_points"] = points;
  state.counters["ssv_pairs"] = static_cast<double>(pairs.size());
}

void BM_TorusPair_bullet(benchmark::State& state) {
  ShapeStore store;
  btCompoundShape* a = makeBulletCompound(torusSSVs(), &store);
  btCompoundShape* b = makeBulletCompound(torusSSVs(), &store);
  PairHarness h(a, b, nullptr);
  run(state, h, kindSummary(torusSSVs()) + " as btCompoundShape");
}

void BM_TorusPair_gimpact(benchmark::State& state) {
  ShapeStore store;
  const TriangleMesh mesh = torusMesh();
  btGImpactMeshShape* a = makeGImpactShape(mesh, &store);
  btGImpactMeshShape* b = makeGImpactShape(mesh, &store);
  PairHarness h(a, b, registerGImpactCollision);
  run(state, h, std::to_string(mesh.numTriangles()) + " triangles as btGImpactMeshShape");
}

BENCHMARK(BM_TorusPair_ssv)->Name("BM_TorusPair/ssv");
BENCHMARK(BM_TorusPair_ssv_direct)->Name("BM_TorusPair/ssv_direct");
BENCHMARK(BM_TorusPair_bullet)->Name("BM_TorusPair/bullet");
BENCHMARK(BM_TorusPair_gimpact)->Name("BM_TorusPair/gimpact")->Unit(benchmark::kMillisecond);

}  // namespace

#endif  // SSV_HAVE_SIM
