#include "ssv/sim/ssv_collision_algorithm.h"

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <new>

#include "ssv/geometry/collide.h"
#include "ssv/sim/bullet_convert.h"
#include "ssv/sim/ssv_body_shape.h"

namespace ssv::sim {
namespace {

std::uint64_t pairKey(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

void warnUnsupportedOnce(int otherType) {
  static bool warned[MAX_BROADPHASE_COLLISION_TYPES] = {};
  if (otherType >= 0 && otherType < MAX_BROADPHASE_COLLISION_TYPES && !warned[otherType]) {
    warned[otherType] = true;
    std::fprintf(stderr, "ssv::sim: SSV body vs Bullet shape type %d is not supported (no contacts)\n",
                 otherType);
  }
}

// Upper bound (m) on how far any point of `obj` (within `radius` of its centre of mass) moves in
// `dt` at its current velocity; 0 for static objects and non-rigid bodies.
double sweepBound(const btCollisionObject* obj, double radius, double dt) {
  const btRigidBody* body = btRigidBody::upcast(obj);
  if (body == nullptr || body->isStaticOrKinematicObject()) return 0.0;
  return dt * (static_cast<double>(body->getLinearVelocity().length()) +
               static_cast<double>(body->getAngularVelocity().length()) * radius);
}

// Distance from point p to the solid box [-h, h] (0 inside).
double pointBoxDistance(const Vec3& p, const Vec3& h) {
  const Vec3 d = (p.cwiseAbs() - h).cwiseMax(0.0);
  return d.norm();
}

}  // namespace

// Writes one narrow-phase manifold (A's frame) into a Bullet manifold or a closest-point result.
struct SSVCollisionAlgorithm::Emit {
  const btCollisionObject* objA;
  const btCollisionObject* objB;
  Transform worldA;      // pose of A's collision frame (the frame the SSV manifold is in)
  btTransform invObjA;   // inverses of the collision objects' world transforms
  btTransform invObjB;
  btScalar friction, restitution, rollingFriction, spinningFriction;
  btManifoldResult* result;  // closest-points mode only
  bool closestPoints;

  // The geometry and material of a contact point (new or carried over from the last step).
  void fill(btManifoldPoint& pt, const btVector3& wA, const btVector3& wB, const btVector3& normalOnB,
            double separation, int partA, int partB) const {
    pt.m_localPointA = invObjA * wA;
    pt.m_localPointB = invObjB * wB;
    pt.m_positionWorldOnA = wA;
    pt.m_positionWorldOnB = wB;
    pt.m_normalWorldOnB = normalOnB;
    pt.m_distance1 = separation;
    pt.m_combinedFriction = friction;
    pt.m_combinedRestitution = restitution;
    pt.m_combinedRollingFriction = rollingFriction;
    pt.m_combinedSpinningFriction = spinningFriction;
    pt.m_partId0 = partA;
    pt.m_partId1 = partB;
    pt.m_contactPointFlags = 0;
  }

  void operator()(btPersistentManifold* pm, const Manifold& m, int partA, int partB) const {
    if (closestPoints) {
      emitClosest(pm, m, partA, partB);
      return;
    }
    // Feature keys of the new points: (id, occurrence of that id within this manifold).
    std::array<int, kMaxManifoldPoints> occurrence{};
    for (int k = 0; k < m.pointCount; ++k)
      for (int l = 0; l < k; ++l) occurrence[static_cast<size_t>(k)] += (m.points[static_cast<size_t>(l)].id == m.points[static_cast<size_t>(k)].id);
    auto sameFeature = [&](const btManifoldPoint& p, int k) {
      return p.m_index0 == static_cast<int>(m.points[static_cast<size_t>(k)].id) && p.m_index1 == occurrence[static_cast<size_t>(k)];
    };
    // Drop points the narrow phase no longer reports.
    for (int i = pm->getNumContacts() - 1; i >= 0; --i) {
      bool keep = false;
      for (int k = 0; k < m.pointCount && !keep; ++k) keep = sameFeature(pm->getContactPoint(i), k);
      if (!keep) pm->removeContactPoint(i);
    }
    const btVector3 normalOnB = toBt(-(worldA.R * m.normal));  // on B, pointing to A
    for (int k = 0; k < m.pointCount; ++k) {
      const ManifoldPoint& mp = m.points[static_cast<size_t>(k)];
      const btVector3 wA = toBt(worldA.apply(mp.pointA));
      const btVector3 wB = toBt(worldA.apply(mp.pointB));
      int slot = -1;
      for (int i = 0; i < pm->getNumContacts(); ++i)
        if (sameFeature(pm->getContactPoint(i), k)) slot = i;
      if (slot >= 0) {
        // Same feature as last step: update the geometry in place and keep the accumulated
        // impulses, lifetime and user data — what btPersistentManifold::replaceContactPoint does,
        // without building and copying a whole btManifoldPoint.
        fill(pm->getContactPoint(slot), wA, wB, normalOnB, mp.separation, partA, partB);
        continue;
      }
      btManifoldPoint pt(invObjA * wA, invObjB * wB, normalOnB, mp.separation);
      fill(pt, wA, wB, normalOnB, mp.separation, partA, partB);
      pt.m_index0 = static_cast<int>(mp.id);
      pt.m_index1 = occurrence[static_cast<size_t>(k)];
      pm->addManifoldPoint(pt);
    }
  }

  void emitClosest(btPersistentManifold* pm, const Manifold& m, int partA, int partB) const {
    // btManifoldResult::addContactPoint takes the normal and point of the MANIFOLD's body1
    // (here always objB; the manifold was created as (objA, objB)), whatever the order of the
    // wrappers; only the shape identifiers refer to the wrappers.
    result->setPersistentManifold(pm);
    if (result->getBody0Internal() == objA) {
      result->setShapeIdentifiersA(partA, 0);
      result->setShapeIdentifiersB(partB, 0);
    } else {
      result->setShapeIdentifiersA(partB, 0);
      result->setShapeIdentifiersB(partA, 0);
    }
    const btVector3 normalOnB = toBt(-(worldA.R * m.normal));
    for (int k = 0; k < m.pointCount; ++k) {
      const ManifoldPoint& mp = m.points[static_cast<size_t>(k)];
      if (mp.separation > result->m_closestPointDistanceThreshold) continue;
      result->addContactPoint(normalOnB, toBt(worldA.apply(mp.pointB)), mp.separation);
    }
  }
};

SSVCollisionAlgorithm::SSVCollisionAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                                             bool closestPoints)
    : btCollisionAlgorithm(ci), closestPoints_(closestPoints) {}

SSVCollisionAlgorithm::~SSVCollisionAlgorithm() {
  for (const Entry& e : entries_) m_dispatcher->releaseManifold(e.manifold);
}

btPersistentManifold* SSVCollisionAlgorithm::manifoldFor(std::uint64_t key, const btCollisionObject* a,
                                                         const btCollisionObject* b, double threshold) {
  while (cursor_ < entries_.size() && entries_[cursor_].key < key) {
    m_dispatcher->releaseManifold(entries_[cursor_].manifold);
    ++cursor_;
  }
  btPersistentManifold* pm = nullptr;
  if (cursor_ < entries_.size() && entries_[cursor_].key == key) {
    pm = entries_[cursor_].manifold;
    ++cursor_;
  } else {
    pm = m_dispatcher->getNewManifold(a, b);
    pm->setContactBreakingThreshold(threshold);
  }
  next_.push_back({key, pm});
  return pm;
}

void SSVCollisionAlgorithm::processCollision(const btCollisionObjectWrapper* body0Wrap,
                                             const btCollisionObjectWrapper* body1Wrap,
                                             const btDispatcherInfo& dispatchInfo, btManifoldResult* resultOut) {
  const int t0 = body0Wrap->getCollisionShape()->getShapeType();
  const int t1 = body1Wrap->getCollisionShape()->getShapeType();
  // Roles: A = first argument of the narrow-phase function (body0 for SSV–SSV, the static shape
  // for plane/box), B = the SSV body.
  const btCollisionObjectWrapper* wA = body0Wrap;
  const btCollisionObjectWrapper* wB = body1Wrap;
  if (t0 == kSSVBodyShapeType && t1 != kSSVBodyShapeType) std::swap(wA, wB);
  const int typeA = wA->getCollisionShape()->getShapeType();
  if (typeA != kSSVBodyShapeType && typeA != STATIC_PLANE_PROXYTYPE && typeA != BOX_SHAPE_PROXYTYPE) {
    warnUnsupportedOnce(typeA);
    return;
  }
  const auto* shapeB = static_cast<const SSVBodyShape*>(wB->getCollisionShape());

  Emit emit;
  emit.objA = wA->getCollisionObject();
  emit.objB = wB->getCollisionObject();
  emit.worldA = toEigen(wA->getWorldTransform());
  emit.invObjA = emit.objA->getWorldTransform().inverse();
  emit.invObjB = emit.objB->getWorldTransform().inverse();
  emit.friction = btManifoldResult::calculateCombinedFriction(emit.objA, emit.objB);
  emit.restitution = btManifoldResult::calculateCombinedRestitution(emit.objA, emit.objB);
  emit.rollingFriction = btManifoldResult::calculateCombinedRollingFriction(emit.objA, emit.objB);
  emit.spinningFriction = btManifoldResult::calculateCombinedSpinningFriction(emit.objA, emit.objB);
  emit.result = resultOut;
  emit.closestPoints = closestPoints_;

  double margin = shapeB->speculative();
  if (typeA == kSSVBodyShapeType)
    margin = std::max(margin, static_cast<const SSVBodyShape*>(wA->getCollisionShape())->speculative());
  // Speculative contacts (Catto 2013): within one step the pair can close by at most the sum
  // of both bodies' sweep bounds, so points up to that much further apart are emitted too; the
  // solver lets a speculative point (distance > 0) close only by its distance, so fast bodies
  // (drop15 hits at up to 14 m/s, 6 cm per 240 Hz step) stop at contact instead of a step deep.
  // Resting bodies have no sweep, so stacks keep the fixed margin.
  const double dt = static_cast<double>(dispatchInfo.m_timeStep);
  if (!closestPoints_ && dt > 0.0) {
    double sweep = sweepBound(wB->getCollisionObject(), shapeB->boundingRadius(), dt);
    if (typeA == kSSVBodyShapeType) {
      sweep += sweepBound(wA->getCollisionObject(),
                          static_cast<const SSVBodyShape*>(wA->getCollisionShape())->boundingRadius(), dt);
    }
    margin += sweep;
  }
  const double threshold = margin;
  if (closestPoints_) margin = std::max(margin, static_cast<double>(resultOut->m_closestPointDistanceThreshold));

  const Transform worldB = toEigen(wB->getWorldTransform());
  const Transform bInA = emit.worldA.inverse() * worldB;
  next_.clear();
  cursor_ = 0;

  if (typeA == kSSVBodyShapeType) {
    const auto* shapeA = static_cast<const SSVBodyShape*>(wA->getCollisionShape());
    pairs_.clear();
    SSVBodyShape::overlappingPairs(*shapeA, *shapeB, bInA, margin, &pairs_);
    for (const auto& [i, j] : pairs_) {
      const Manifold m = collide(shapeA->ssvs()[static_cast<size_t>(i)], shapeB->ssvs()[static_cast<size_t>(j)], bInA, margin);
      emit(manifoldFor(pairKey(i, j), emit.objA, emit.objB, threshold), m, i, j);
    }
  } else if (typeA == STATIC_PLANE_PROXYTYPE) {
    const auto* plane = static_cast<const btStaticPlaneShape*>(wA->getCollisionShape());
    const Plane p{toEigen(plane->getPlaneNormal()), plane->getPlaneConstant()};
    for (int j = 0; j < shapeB->size(); ++j) {
      const BoundingSphere& s = shapeB->sphere(j);
      if (p.normal.dot(bInA.apply(s.center)) - p.offset - s.radius >= margin) continue;
      const Manifold m = collidePlaneSSV(p, shapeB->ssvs()[static_cast<size_t>(j)], bInA, margin);
      emit(manifoldFor(pairKey(0, j), emit.objA, emit.objB, threshold), m, 0, j);
    }
  } else {
    const auto* box = static_cast<const btBoxShape*>(wA->getCollisionShape());
    const Box b{toEigen(box->getHalfExtentsWithMargin())};
    for (int j = 0; j < shapeB->size(); ++j) {
      const BoundingSphere& s = shapeB->sphere(j);
      if (pointBoxDistance(bInA.apply(s.center), b.halfExtents) - s.radius >= margin) continue;
      const Manifold m = collideBoxSSV(b, shapeB->ssvs()[static_cast<size_t>(j)], bInA, margin);
      emit(manifoldFor(pairKey(0, j), emit.objA, emit.objB, threshold), m, 0, j);
    }
  }
  for (; cursor_ < entries_.size(); ++cursor_) m_dispatcher->releaseManifold(entries_[cursor_].manifold);
  entries_.swap(next_);
  next_.clear();
}

void SSVCollisionAlgorithm::getAllContactManifolds(btManifoldArray& manifoldArray) {
  for (const Entry& e : entries_) manifoldArray.push_back(e.manifold);
}

btCollisionAlgorithm* SSVCollisionAlgorithm::CreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper*,
    const btCollisionObjectWrapper*) {
  // Heap rather than the dispatcher's pool: the pool's element size is fixed by the collision
  // configuration and btPoolAllocator does not check it in release builds. The dispatcher's
  // freeCollisionAlgorithm falls back to btAlignedFree for pointers outside its pool.
  void* mem = btAlignedAlloc(sizeof(SSVCollisionAlgorithm), 16);
  return new (mem) SSVCollisionAlgorithm(ci, closestPoints_);
}

void registerSSVCollision(btCollisionDispatcher* dispatcher) {
  static SSVCollisionAlgorithm::CreateFunc contactFunc(false);
  static SSVCollisionAlgorithm::CreateFunc closestFunc(true);
  for (int t = 0; t < MAX_BROADPHASE_COLLISION_TYPES; ++t) {
    dispatcher->registerCollisionCreateFunc(kSSVBodyShapeType, t, &contactFunc);
    dispatcher->registerCollisionCreateFunc(t, kSSVBodyShapeType, &contactFunc);
    dispatcher->registerClosestPointsCreateFunc(kSSVBodyShapeType, t, &closestFunc);
    dispatcher->registerClosestPointsCreateFunc(t, kSSVBodyShapeType, &closestFunc);
  }
}

}  // namespace ssv::sim
