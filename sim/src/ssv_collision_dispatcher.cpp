#include "ssv/sim/ssv_collision_dispatcher.h"

#include <BulletCollision/BroadphaseCollision/btOverlappingPairCache.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <algorithm>

#include "ssv/sim/ssv_body_shape.h"

namespace ssv::sim {

double sweepBound(const btCollisionObject* obj, double radius, double dt) {
  const btRigidBody* body = btRigidBody::upcast(obj);
  if (body == nullptr || body->isStaticOrKinematicObject()) return 0.0;
  return dt * (static_cast<double>(body->getLinearVelocity().length()) +
               static_cast<double>(body->getAngularVelocity().length()) * radius);
}

double boundingRadiusOf(const btCollisionObject* obj) {
  const btCollisionShape* shape = obj->getCollisionShape();
  if (shape->getShapeType() == kSSVBodyShapeType)
    return static_cast<const SSVBodyShape*>(shape)->boundingRadius();
  btVector3 center;
  btScalar radius = 0;
  shape->getBoundingSphere(center, radius);
  return static_cast<double>(center.length() + radius);
}

void SSVCollisionDispatcher::dispatchAllCollisionPairs(btOverlappingPairCache* pairCache,
                                                       const btDispatcherInfo& dispatchInfo,
                                                       btDispatcher* dispatcher) {
  struck_.clear();
  const double dt = static_cast<double>(dispatchInfo.m_timeStep);
  if (dt > 0.0) {
    const int n = pairCache->getNumOverlappingPairs();
    const btBroadphasePair* pairs = pairCache->getOverlappingPairArrayPtr();
    for (int i = 0; i < n; ++i) {
      const auto* a = static_cast<const btCollisionObject*>(pairs[i].m_pProxy0->m_clientObject);
      const auto* b = static_cast<const btCollisionObject*>(pairs[i].m_pProxy1->m_clientObject);
      if (a->isStaticOrKinematicObject() || b->isStaticOrKinematicObject()) continue;
      const double sa = kStruckFactor * sweepBound(a, boundingRadiusOf(a), dt);
      const double sb = kStruckFactor * sweepBound(b, boundingRadiusOf(b), dt);
      if (sa >= kMinStruckSweep) {
        double& v = struck_[b];
        v = std::max(v, sa);
      }
      if (sb >= kMinStruckSweep) {
        double& v = struck_[a];
        v = std::max(v, sb);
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
