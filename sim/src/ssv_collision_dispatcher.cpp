#include "ssv/sim/bullet/ssv_collision_dispatcher.h"

#include <BulletCollision/BroadphaseCollision/btOverlappingPairCache.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <typeinfo>

#include "rigid_motion.h"
#include "ssv/geometry/assert.h"
#include "ssv/sim/bullet/ssv_body_shape.h"
#include "ssv/sim/bullet/ssv_collision_algorithm.h"

namespace ssv::sim {
namespace {

// Radius (m) of a sphere about `obj`'s centre of mass (its collision frame's origin) holding
// its collision shape.
double boundingRadiusOf(const btCollisionObject* obj) {
  const btCollisionShape* shape = obj->getCollisionShape();
  if (shape->getShapeType() == kSSVBodyShapeType)
    return static_cast<const SSVBodyShape*>(shape)->boundingRadius();
  btVector3 center;
  btScalar radius = 0;
  shape->getBoundingSphere(center, radius);
  return static_cast<double>(center.length() + radius);
}

// The collision object behind one side of a broadphase pair.
const btCollisionObject* objectOf(const btBroadphaseProxy* proxy) {
  return static_cast<const btCollisionObject*>(proxy->m_clientObject);
}

// Bullet's view of one object of a pair at its current pose (as defaultNearCallback makes it).
btCollisionObjectWrapper wrapperOf(const btBroadphaseProxy* proxy) {
  const btCollisionObject* obj = objectOf(proxy);
  return btCollisionObjectWrapper(nullptr, obj->getCollisionShape(), obj, obj->getWorldTransform(), -1, -1);
}

}  // namespace

struct SSVCollisionDispatcher::Parallel {
  explicit Parallel(int threads) : arena(threads) {}
  tbb::task_arena arena;
};

SSVCollisionDispatcher::SSVCollisionDispatcher(btCollisionConfiguration* config, bool struckSweeps, int threads)
    : btCollisionDispatcher(config), struckSweeps_(struckSweeps), threads_(threads) {
  SSV_ASSERT(threads >= 1);
  if (threads > 1) parallel_ = std::make_unique<Parallel>(threads);
}

SSVCollisionDispatcher::~SSVCollisionDispatcher() = default;

void SSVCollisionDispatcher::dispatchInOrder(btOverlappingPairCache* pairCache, const btDispatcherInfo& dispatchInfo) {
  // (1) Bullet's defaultNearCallback up to the algorithm, pair by pair in the cache's order.
  items_.clear();
  const int n = pairCache->getNumOverlappingPairs();
  btBroadphasePair* pairs = pairCache->getOverlappingPairArrayPtr();
  // This loop is serial, and each pair's reads would wait on three scattered objects: the
  // proxies are prefetched kPrefetchProxies pairs ahead, then (those at hand) the algorithm and
  // both objects kPrefetchObjects pairs ahead.
  constexpr int kPrefetchProxies = 16, kPrefetchObjects = 8;
  for (int i = 0; i < n; ++i) {
    if (i + kPrefetchProxies < n) {
      __builtin_prefetch(pairs[i + kPrefetchProxies].m_pProxy0);
      __builtin_prefetch(pairs[i + kPrefetchProxies].m_pProxy1);
    }
    if (i + kPrefetchObjects < n) {
      const btBroadphasePair& ahead = pairs[i + kPrefetchObjects];
      if (ahead.m_algorithm != nullptr) __builtin_prefetch(ahead.m_algorithm);
      __builtin_prefetch(ahead.m_pProxy0->m_clientObject);
      __builtin_prefetch(ahead.m_pProxy1->m_clientObject);
    }
    btBroadphasePair& pair = pairs[i];
    if (!needsCollision(objectOf(pair.m_pProxy0), objectOf(pair.m_pProxy1))) continue;
    if (pair.m_algorithm == nullptr) {
      const btCollisionObjectWrapper wa = wrapperOf(pair.m_pProxy0), wb = wrapperOf(pair.m_pProxy1);
      pair.m_algorithm = findAlgorithm(&wa, &wb, nullptr, BT_CONTACT_POINT_ALGORITHMS);
      if (pair.m_algorithm == nullptr) continue;
    }
    auto* ssv = typeid(*pair.m_algorithm) == typeid(SSVCollisionAlgorithm)
                    ? static_cast<SSVCollisionAlgorithm*>(pair.m_algorithm)
                    : nullptr;
    items_.push_back({&pair, ssv, true});
  }
  // (2) The SSV pairs' narrow phase, each into its own algorithm. The algorithms, their
  // manifolds and the shapes are scattered over the heap and most pairs end after a few reads
  // (separated, or cached), so each pair's first reads are prefetched in three stages (see
  // SSVCollisionAlgorithm::prefetch): kPrefetchFar, kPrefetchNear and kPrefetchNext pairs ahead.
  constexpr size_t kPrefetchFar = 8, kPrefetchNear = 4, kPrefetchNext = 2;
  auto prefetchFar = [&](size_t k) {
    if (const SSVCollisionAlgorithm* a = items_[k].ssv) a->prefetch();
  };
  auto prefetchNear = [&](size_t k) {
    const Item& item = items_[k];
    if (item.ssv == nullptr) return;
    item.ssv->prefetchPending();
    __builtin_prefetch(objectOf(item.pair->m_pProxy0)->getCollisionShape());
    __builtin_prefetch(objectOf(item.pair->m_pProxy1)->getCollisionShape());
  };
  auto prefetchNext = [&](size_t k) {
    if (const SSVCollisionAlgorithm* a = items_[k].ssv) a->prefetchManifold();
  };
  auto compute = [&](size_t k) {
    Item& item = items_[k];
    if (item.ssv == nullptr) return;
    const btCollisionObjectWrapper wa = wrapperOf(item.pair->m_pProxy0), wb = wrapperOf(item.pair->m_pProxy1);
    item.write = item.ssv->computeContacts(&wa, &wb, dispatchInfo, nullptr);
  };
  auto computeRange = [&](size_t begin, size_t end) {
    for (size_t k = begin; k < std::min(end, begin + kPrefetchFar); ++k) prefetchFar(k);
    for (size_t k = begin; k < std::min(end, begin + kPrefetchNear); ++k) prefetchNear(k);
    for (size_t k = begin; k < std::min(end, begin + kPrefetchNext); ++k) prefetchNext(k);
    for (size_t k = begin; k < end; ++k) {
      if (k + kPrefetchFar < end) prefetchFar(k + kPrefetchFar);
      if (k + kPrefetchNear < end) prefetchNear(k + kPrefetchNear);
      if (k + kPrefetchNext < end) prefetchNext(k + kPrefetchNext);
      compute(k);
    }
  };
  if (parallel_ && items_.size() > 1) {
    parallel_->arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<size_t>(0, items_.size(), 16),
                        [&](const tbb::blocked_range<size_t>& r) {
                          computeRange(r.begin(), r.end());
                        });
    });
  } else {
    computeRange(0, items_.size());
  }
  // (3) The writes, in the order of (1); the SSV pairs skipped as separated have none (their
  // algorithms are not touched again, which in piles saves most of this serial loop's misses).
  for (const Item& item : items_) {
    if (item.ssv != nullptr) {
      if (item.write) item.ssv->writeContacts();
      continue;
    }
    const btCollisionObjectWrapper wa = wrapperOf(item.pair->m_pProxy0), wb = wrapperOf(item.pair->m_pProxy1);
    btManifoldResult result(&wa, &wb);
    item.pair->m_algorithm->processCollision(&wa, &wb, dispatchInfo, &result);
  }
}

void SSVCollisionDispatcher::dispatchAllCollisionPairs(btOverlappingPairCache* pairCache,
                                                       const btDispatcherInfo& dispatchInfo,
                                                       btDispatcher* dispatcher) {
  struck_.clear();
  const double dt = static_cast<double>(dispatchInfo.m_timeStep);
  if (struckSweeps_ && dt > 0.0) {
    const int n = pairCache->getNumOverlappingPairs();
    const btBroadphasePair* pairs = pairCache->getOverlappingPairArrayPtr();
    const Transform world;  // identity: motions in the world frame
    for (int i = 0; i < n; ++i) {
      const btCollisionObject* a = objectOf(pairs[i].m_pProxy0);
      const btCollisionObject* b = objectOf(pairs[i].m_pProxy1);
      if (a->isStaticOrKinematicObject() || b->isStaticOrKinematicObject()) continue;
      const detail::Motion ma = detail::motionIn(a, world), mb = detail::motionIn(b, world);
      // b's points relative to a (a is struck by b), and a's relative to b.
      const double byB =
          kStruckFactor * dt * detail::relativeSpeedBound(ma, mb, boundingRadiusOf(b));
      const double byA =
          kStruckFactor * dt * detail::relativeSpeedBound(mb, ma, boundingRadiusOf(a));
      if (byB >= kMinStruckSweep) {
        double& v = struck_[a];
        v = std::max(v, byB);
      }
      if (byA >= kMinStruckSweep) {
        double& v = struck_[b];
        v = std::max(v, byA);
      }
    }
  }
  if (getNearCallback() != &btCollisionDispatcher::defaultNearCallback ||
      dispatchInfo.m_dispatchFunc != btDispatcherInfo::DISPATCH_DISCRETE || dispatchInfo.m_deterministicOverlappingPairs) {
    btCollisionDispatcher::dispatchAllCollisionPairs(pairCache, dispatchInfo, dispatcher);
    return;
  }
  dispatchInOrder(pairCache, dispatchInfo);
}

double SSVCollisionDispatcher::struckSweep(const btCollisionObject* obj) const {
  const auto it = struck_.find(obj);
  return it == struck_.end() ? 0.0 : it->second;
}

}  // namespace ssv::sim
