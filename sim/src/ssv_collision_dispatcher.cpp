#include "ssv/sim/ssv_collision_dispatcher.h"

#include <BulletCollision/BroadphaseCollision/btOverlappingPairCache.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>

#include <algorithm>

#include "rigid_motion.h"
#include "ssv/sim/ssv_body_shape.h"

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

}  // namespace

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
      const auto* a = static_cast<const btCollisionObject*>(pairs[i].m_pProxy0->m_clientObject);
      const auto* b = static_cast<const btCollisionObject*>(pairs[i].m_pProxy1->m_clientObject);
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
  btCollisionDispatcher::dispatchAllCollisionPairs(pairCache, dispatchInfo, dispatcher);
}

double SSVCollisionDispatcher::struckSweep(const btCollisionObject* obj) const {
  const auto it = struck_.find(obj);
  return it == struck_.end() ? 0.0 : it->second;
}

}  // namespace ssv::sim
