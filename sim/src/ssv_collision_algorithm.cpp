#include "ssv/sim/bullet/ssv_collision_algorithm.h"

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdio>
#include <new>

#include "rigid_motion.h"
#include "ssv/geometry/assert.h"
#include "ssv/geometry/collide.h"
#include "ssv/geometry/contact_reduction.h"
#include "ssv/sim/bullet/convert.h"
#include "ssv/sim/bullet/ssv_body_shape.h"
#include "ssv/sim/bullet/ssv_collision_dispatcher.h"

namespace ssv::sim {
namespace {

// Scratch buffers shared by all algorithms of a thread (one body pair is processed at a time):
// per-algorithm buffers sized for the largest call ever made cost tens of kB per broadphase
// pair (pile1000: hundreds of MB).
struct Scratch {
  std::vector<std::pair<int, int>> pairs;  // candidate SSV pairs
  std::vector<ContactCandidate> candidates;
  std::vector<std::uint8_t> keep;
  std::vector<btManifoldPoint> lastPoints;  // writeContacts: last step's points
};
Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

using detail::Motion;
using detail::motionIn;
using detail::relativeSpeedBound;
using detail::sweepBound;

void warnUnsupportedOnce(int otherType) {
  // Atomic: the dispatcher may run the narrow phase of several pairs at once.
  static std::atomic<bool> warned[MAX_BROADPHASE_COLLISION_TYPES] = {};
  if (otherType >= 0 && otherType < MAX_BROADPHASE_COLLISION_TYPES && !warned[otherType].exchange(true)) {
    std::fprintf(stderr, "ssv::sim: SSV body vs Bullet shape type %d is not supported (no contacts)\n",
                 otherType);
  }
}

// Upper bound (m) on how far any point within `radius` of B's origin moves in A's frame when B's
// pose there goes from `from` to `to`: |Δp| + ‖ΔR‖·radius, with the Frobenius norm bounding the
// spectral one (no trigonometry, exact for tiny rotations).
double relativeDisplacementBound(const Transform& from, const Transform& to, double radius) {
  return (to.p - from.p).norm() + (to.R - from.R).norm() * radius;
}

// How much wider than the margin a pair's candidate mask is made (m): B may move this far
// relative to A (less the growth of the margin) before the mask is made again.
constexpr double kCandidateSlack = 0.03;

// Distance from point p to the solid box [-h, h] (0 inside).
double pointBoxDistance(const Vec3& p, const Vec3& h) {
  const Vec3 d = (p.cwiseAbs() - h).cwiseMax(0.0);
  return d.norm();
}

// Feature keys of the points of `m`: (id, occurrence of that id within the whole narrow-phase
// manifold, points dropped by the reduction included, so that the key of a kept point does not
// depend on which of its siblings the reduction kept).
std::array<int, kMaxManifoldPoints> featureOccurrence(const Manifold& m) {
  std::array<int, kMaxManifoldPoints> occurrence{};
  for (int k = 0; k < m.pointCount; ++k)
    for (int l = 0; l < k; ++l)
      occurrence[static_cast<size_t>(k)] += (m.points[static_cast<size_t>(l)].id == m.points[static_cast<size_t>(k)].id);
  return occurrence;
}

// Whether Bullet point p holds the feature of point k of m, the manifold of SSV pair (partA,
// partB): m_partId0/1 = the SSV indices, m_index0 = the narrow phase's id, m_index1 = its
// occurrence.
bool isSSVPairFeature(const btManifoldPoint& p, int partA, int partB, const Manifold& m,
                      const std::array<int, kMaxManifoldPoints>& occurrence, int k) {
  return p.m_partId0 == partA && p.m_partId1 == partB &&
         p.m_index0 == static_cast<int>(m.points[static_cast<size_t>(k)].id) &&
         p.m_index1 == occurrence[static_cast<size_t>(k)];
}

}  // namespace

// The geometry and material of a contact point (new or carried over from the last step). Both
// objects are top-level (see the header), so their collision frames are their object frames and
// a point in A's frame IS Bullet's m_localPointA.
void SSVCollisionAlgorithm::Emit::fill(btManifoldPoint& pt, const ManifoldPoint& mp, const btVector3& wA,
                                       const btVector3& wB, const btVector3& normalOnB, int partA,
                                       int partB) const {
  pt.m_localPointA = toBt(mp.pointA);
  pt.m_localPointB = toBt(aInB.apply(mp.pointB));
  const double separation = mp.separation;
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

void SSVCollisionAlgorithm::Emit::refresh(btManifoldPoint& pt, const ManifoldPoint& mp,
                                          const Vec3& normalInA, int partA, int partB) const {
  fill(pt, mp, toBt(worldA.apply(mp.pointA)), toBt(worldA.apply(mp.pointB)),
       toBt(-(worldA.R * normalInA)), partA, partB);
}

btManifoldPoint SSVCollisionAlgorithm::Emit::point(const ManifoldPoint& mp, const Vec3& normalInA,
                                                   const btManifoldPoint* last, int occurrence,
                                                   int partA, int partB) const {
  const btVector3 normalOnB = toBt(-(worldA.R * normalInA));  // on B, pointing to A
  const btVector3 wA = toBt(worldA.apply(mp.pointA));
  const btVector3 wB = toBt(worldA.apply(mp.pointB));
  if (last != nullptr) {
    // Same feature as last step: new geometry, the accumulated impulses, lifetime and user data
    // kept (what btPersistentManifold::replaceContactPoint does).
    btManifoldPoint pt = *last;
    fill(pt, mp, wA, wB, normalOnB, partA, partB);
    return pt;
  }
  btManifoldPoint pt(btVector3(0, 0, 0), btVector3(0, 0, 0), normalOnB,
                     mp.separation);  // zeroes the rest
  fill(pt, mp, wA, wB, normalOnB, partA, partB);
  pt.m_index0 = static_cast<int>(mp.id);
  pt.m_index1 = occurrence;
  return pt;
}

void SSVCollisionAlgorithm::Emit::emitClosest(btPersistentManifold* pm, const Manifold& m, int partA,
                                            int partB) const {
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

SSVCollisionAlgorithm::SSVCollisionAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                                             bool closestPoints, const SSVContactOptions& options)
    : btCollisionAlgorithm(ci),
      closestPoints_(closestPoints),
      hitDispatcher_(options.marginForHits ? dynamic_cast<const SSVCollisionDispatcher*>(ci.m_dispatcher1)
                                           : nullptr),
      options_(options) {}

void SSVCollisionAlgorithm::prefetch() const {
  const char* begin = reinterpret_cast<const char*>(this);
  const char* end = reinterpret_cast<const char*>(&options_ + 1);
  for (const char* p = begin; p < end; p += 64) __builtin_prefetch(p);
}

void SSVCollisionAlgorithm::prefetchPending() const {
  if (pending_.empty()) return;
  const char* begin = reinterpret_cast<const char*>(pending_.data());
  const char* end = begin + std::min<size_t>(pending_.size() * sizeof(Pending), 512);
  for (const char* p = begin; p < end; p += 64) __builtin_prefetch(p);
  __builtin_prefetch(manifolds_.data());
}

void SSVCollisionAlgorithm::prefetchManifold() const {
  if (manifolds_.empty()) return;
  // Addresses from Bullet 3.24's layout (the four point slots first, then the two bodies and
  // the count), computed without reading the manifold; a hint only, harmless if it moves.
  const char* begin = reinterpret_cast<const char*>(manifolds_.front());
  const char* end = begin + 2 * sizeof(btManifoldPoint) + 16;
  for (const char* p = begin; p < end; p += 64) __builtin_prefetch(p, 1);
  __builtin_prefetch(begin + kPointsPerManifold * sizeof(btManifoldPoint) + 16 + 2 * sizeof(void*));
}

SSVCollisionAlgorithm::~SSVCollisionAlgorithm() {
  for (btPersistentManifold* pm : manifolds_) m_dispatcher->releaseManifold(pm);
}

void SSVCollisionAlgorithm::resizeManifolds(size_t count) {
  while (manifolds_.size() > count) {
    m_dispatcher->releaseManifold(manifolds_.back());
    manifolds_.pop_back();
  }
  while (manifolds_.size() < count)
    manifolds_.push_back(m_dispatcher->getNewManifold(emit_.objA, emit_.objB));
  for (btPersistentManifold* pm : manifolds_) pm->setContactBreakingThreshold(threshold_);
}

void SSVCollisionAlgorithm::setManifoldPoint(btPersistentManifold* pm, int index,
                                             const btManifoldPoint& pt) {
  // In place while the contact goes on (no contact callbacks); past the manifold's end, added,
  // and the manifold's first point starts its contact, as btManifoldResult::addContactPoint.
  if (index < pm->getNumContacts()) {
    pm->getContactPoint(index) = pt;
    return;
  }
  const bool started = pm->getNumContacts() == 0;
  pm->addManifoldPoint(pt);
  if (started && gContactStartedCallback) gContactStartedCallback(pm);
}

void SSVCollisionAlgorithm::trimManifolds(int written) {
  // Points past the ones written this step go; a manifold left empty ends its contact
  // (btPersistentManifold::removeContactPoint calls gContactEndedCallback).
  for (size_t i = 0; i < manifolds_.size(); ++i) {
    const int keep = std::clamp(written - static_cast<int>(i) * kPointsPerManifold, 0,
                                kPointsPerManifold);
    btPersistentManifold* pm = manifolds_[i];
    while (pm->getNumContacts() > keep) pm->removeContactPoint(pm->getNumContacts() - 1);
  }
}

void SSVCollisionAlgorithm::processCollision(const btCollisionObjectWrapper* body0Wrap,
                                             const btCollisionObjectWrapper* body1Wrap,
                                             const btDispatcherInfo& dispatchInfo, btManifoldResult* resultOut) {
  computeContacts(body0Wrap, body1Wrap, dispatchInfo, resultOut);
  writeContacts();
}

double SSVCollisionAlgorithm::speculativeMargin(const btCollisionObjectWrapper* wA,
                                                const btCollisionObjectWrapper* wB, int typeA,
                                                double dt, const btManifoldResult* resultOut,
                                                double* struck) {
  const auto* shapeB = static_cast<const SSVBodyShape*>(wB->getCollisionShape());
  double margin = shapeB->speculative();
  if (typeA == kSSVBodyShapeType)
    margin = std::max(margin, static_cast<const SSVBodyShape*>(wA->getCollisionShape())->speculative());
  // Speculative contacts (Catto 2013): within one step the pair can close by at most the sum
  // of both bodies' sweep bounds, so points up to that much further apart are emitted too; the
  // solver lets a speculative point (distance > 0) close only by its distance, so fast bodies
  // stop at contact instead of a step deep. Resting bodies have no sweep, so stacks keep the
  // fixed margin. A body about to be hit by a moving neighbour in this step can be thrown by
  // that hit before the next detection: the dispatcher's struck sweep (SSVCollisionDispatcher)
  // widens its margin for that.
  *struck = 0.0;  // how far a hit within this step can throw A or B (m)
  if (!closestPoints_ && dt > 0.0) {
    double sweep = sweepBound(wB->getCollisionObject(), shapeB->boundingRadius(), dt);
    if (typeA == kSSVBodyShapeType) {
      sweep += sweepBound(wA->getCollisionObject(),
                          static_cast<const SSVBodyShape*>(wA->getCollisionShape())->boundingRadius(), dt);
    }
    if (hitDispatcher_ != nullptr)
      *struck = hitDispatcher_->struckSweep(wA->getCollisionObject()) +
                hitDispatcher_->struckSweep(wB->getCollisionObject());
    margin += sweep + *struck;
  }
  threshold_ = margin;
  if (closestPoints_) margin = std::max(margin, static_cast<double>(resultOut->m_closestPointDistanceThreshold));
  return margin;
}

void SSVCollisionAlgorithm::startEmit(const btCollisionObjectWrapper* wA,
                                      const btCollisionObjectWrapper* wB, const Transform& worldA,
                                      const Transform& bInA, btManifoldResult* resultOut) {
  const btCollisionObject* objA = wA->getCollisionObject();
  const btCollisionObject* objB = wB->getCollisionObject();
  Emit& emit = emit_;
  emit = Emit{};
  emit.objA = objA;
  emit.objB = objB;
  emit.worldA = worldA;
  emit.aInB = bInA.inverse();
  emit.friction = btManifoldResult::calculateCombinedFriction(objA, objB);
  emit.restitution = btManifoldResult::calculateCombinedRestitution(objA, objB);
  emit.rollingFriction = btManifoldResult::calculateCombinedRollingFriction(objA, objB);
  emit.spinningFriction = btManifoldResult::calculateCombinedSpinningFriction(objA, objB);
  emit.result = resultOut;
  emit.closestPoints = closestPoints_;
}

template <class CollidePair>
void SSVCollisionAlgorithm::collideCandidates(const SSVBodyShape* shapeA,
                                              const SSVBodyShape& shapeB, int typeA,
                                              const Plane& plane, const Box& box,
                                              const Transform& bInA, double margin,
                                              const CollidePair& collidePair) {
  std::vector<Pending>& all = candidateScratch();
  all.clear();
  pendingBInA_ = bInA;
  if (shapeA != nullptr) {
    std::vector<std::pair<int, int>>& pairs = scratch().pairs;
    pairs.clear();
    if (shapeA->size() * shapeB.size() <= SSVBodyShape::kMaskPairLimit) {
      // The mask is made with kCandidateSlack more than the margin and holds while B's motion
      // relative to A since (plus a rounding slack) stays within what that leaves.
      const bool holds = candidateMargin_ >= 0.0 &&
                         relativeDisplacementBound(candidateBInA_, bInA, shapeB.boundingRadius()) +
                                 margin + 1e-9 <=
                             candidateMargin_;
      if (!holds) {
        candidateMargin_ = margin + kCandidateSlack;
        candidateBInA_ = bInA;
        candidateMask_ = SSVBodyShape::candidateMask(*shapeA, shapeB, bInA, candidateMargin_);
      }
      SSVBodyShape::pairsInMask(*shapeA, shapeB, bInA, margin, candidateMask_, &pairs);
    } else {
      SSVBodyShape::overlappingPairs(*shapeA, shapeB, bInA, margin, &pairs);
    }
    pendingMinGap_ = pairs.empty() ? SSVBodyShape::minSphereGap(*shapeA, shapeB, bInA) : -INFINITY;
    for (const auto& [i, j] : pairs) all.push_back({i, j, collidePair(i, j)});
    return;
  }
  double minGap = INFINITY;
  for (int j = 0; j < shapeB.size(); ++j) {
    const BoundingSphere& sj = shapeB.sphere(j);
    const Vec3 c = bInA.apply(sj.center);
    const double gap = typeA == STATIC_PLANE_PROXYTYPE ? plane.normal.dot(c) - plane.offset
                                                       : pointBoxDistance(c, box.halfExtents);
    minGap = std::min(minGap, gap - sj.radius);
    if (gap - sj.radius >= margin) continue;
    all.push_back({0, j, collidePair(0, j)});
  }
  pendingMinGap_ = all.empty() ? minGap : -INFINITY;
}

bool SSVCollisionAlgorithm::computeContacts(const btCollisionObjectWrapper* body0Wrap,
                                            const btCollisionObjectWrapper* body1Wrap,
                                            const btDispatcherInfo& dispatchInfo,
                                            btManifoldResult* resultOut) {
  toWrite_ = false;
  const int t0 = body0Wrap->getCollisionShape()->getShapeType();
  const int t1 = body1Wrap->getCollisionShape()->getShapeType();
  // Roles: A = first argument of the narrow-phase function (body0 for SSV–SSV, the static shape
  // for plane/box), B = the SSV body.
  const btCollisionObjectWrapper* wA = body0Wrap;
  const btCollisionObjectWrapper* wB = body1Wrap;
  if (t0 == kSSVBodyShapeType && t1 != kSSVBodyShapeType) std::swap(wA, wB);
  const int typeA = wA->getCollisionShape()->getShapeType();
  if (typeA != kSSVBodyShapeType && typeA != STATIC_PLANE_PROXYTYPE &&
      typeA != BOX_SHAPE_PROXYTYPE) {
    warnUnsupportedOnce(typeA);
    return false;
  }
  const auto* shapeB = static_cast<const SSVBodyShape*>(wB->getCollisionShape());
  const double dt = static_cast<double>(dispatchInfo.m_timeStep);
  double struck = 0.0;
  const double margin = speculativeMargin(wA, wB, typeA, dt, resultOut, &struck);
  const Transform worldA = toEigen(wA->getWorldTransform());
  const Transform bInA = worldA.inverse() * toEigen(wB->getWorldTransform());

  // Separated pair (the broadphase boxes overlap, no SSV pair is near): at the last full narrow
  // phase every bounding-sphere pair was pendingMinGap_ apart; no sphere of B has moved by more
  // than `moved` relative to A since, so while moved + margin < pendingMinGap_ no sphere pair is
  // within the margin now and the full narrow phase would find no candidate (and the pair has
  // no manifolds to update): nothing to do. Checked before anything else is touched, since in
  // piles most broadphase pairs are such pairs.
  const bool cacheable = !closestPoints_ && pendingReusable_ && options_.cacheTolerance > 0.0 && dt > 0.0;
  const double moved = cacheable ? relativeDisplacementBound(pendingBInA_, bInA, shapeB->boundingRadius()) : 0.0;
  if (cacheable && pending_.empty() && moved + margin < pendingMinGap_) {
    SSV_ASSERT(manifolds_.empty());
    reused_ = true;
    refreshed_.clear();
    return false;
  }
  startEmit(wA, wB, worldA, bInA, resultOut);
  toWrite_ = true;

  // The narrow phase of one SSV pair (A's part i, B's part j; i = 0 for a static plane or box).
  const SSVBodyShape* shapeA =
      typeA == kSSVBodyShapeType ? static_cast<const SSVBodyShape*>(wA->getCollisionShape()) : nullptr;
  Plane plane;
  Box box;
  if (typeA == STATIC_PLANE_PROXYTYPE) {
    const auto* ps = static_cast<const btStaticPlaneShape*>(wA->getCollisionShape());
    plane = Plane{toEigen(ps->getPlaneNormal()), ps->getPlaneConstant()};
  } else if (typeA == BOX_SHAPE_PROXYTYPE) {
    box = Box{toEigen(static_cast<const btBoxShape*>(wA->getCollisionShape())->getHalfExtentsWithMargin())};
  }
  auto collidePair = [&](int i, int j) {
    const SSV& b = shapeB->ssvs()[static_cast<size_t>(j)];
    if (shapeA != nullptr) return collide(shapeA->ssvs()[static_cast<size_t>(i)], b, bInA, margin);
    if (typeA == STATIC_PLANE_PROXYTYPE) return collidePlaneSSV(plane, b, bInA, margin);
    return collideBoxSSV(box, b, bInA, margin);
  };

  // Body-pair cache: B has hardly moved relative to A since the last full narrow phase and
  // cannot move much relative to A in this step, and that narrow phase's choice of points did
  // not depend on depth or velocity (no required points); a coming hit (struck) counts as motion.
  reused_ = cacheable &&
            moved + struck +
                    dt * relativeSpeedBound(motionIn(emit_.objA, emit_.worldA),
                                            motionIn(emit_.objB, emit_.worldA),
                                            shapeB->boundingRadius()) <=
                options_.cacheTolerance &&
            refreshKeptPoints(collidePair);
  if (reused_) return !writeInPlace(refreshed_);

  // Narrow phase for every candidate SSV pair (A's part, B's part), then the reduction, then
  // the writes into the persistent manifolds.
  collideCandidates(shapeA, *shapeB, typeA, plane, box, bInA, margin, collidePair);
  selectKeptPoints(emit_, dt, struck);
  // The cache's reference and writeContacts need the SSV pairs that kept points only: copied
  // out of the thread's scratch, so pending_ grows to the most kept pairs once and then stays.
  pending_.clear();
  for (const Pending& q : candidateScratch())
    if (q.keepMask != 0) pending_.push_back(q);
  return !writeInPlace(pending_);
}

std::vector<SSVCollisionAlgorithm::Pending>& SSVCollisionAlgorithm::candidateScratch() {
  thread_local std::vector<Pending> all;
  return all;
}

void SSVCollisionAlgorithm::writeContacts() {
  if (!toWrite_) return;
  toWrite_ = false;
  const std::vector<Pending>& chosen = reused_ ? refreshed_ : pending_;
  if (closestPoints_) {
    resizeManifolds(chosen.empty() ? 0 : 1);
    if (!manifolds_.empty()) manifolds_[0]->clearManifold();  // a query: points anew each call
    for (const Pending& q : chosen) {
      emit_.emitClosest(manifolds_[0], q.manifold, q.partA, q.partB);
    }
    return;
  }
  // All the chosen points of the body pair, in pending order, 4 to a manifold (what
  // btPersistentManifold holds, so Bullet's own point replacement never runs): usually one.
  int kept = 0;
  for (const Pending& q : chosen) kept += std::popcount(q.keepMask);
  std::vector<btManifoldPoint>& last = scratch().lastPoints;
  last.clear();
  for (const btPersistentManifold* pm : manifolds_)
    for (int i = 0; i < pm->getNumContacts(); ++i) last.push_back(pm->getContactPoint(i));
  resizeManifolds(static_cast<size_t>((kept + kPointsPerManifold - 1) / kPointsPerManifold));
  int slot = 0;
  for (const Pending& q : chosen) {
    if (q.keepMask == 0) continue;
    const std::array<int, kMaxManifoldPoints> occurrence = featureOccurrence(q.manifold);
    for (int k = 0; k < q.manifold.pointCount; ++k) {
      if (((q.keepMask >> k) & 1u) == 0) continue;
      const btManifoldPoint* same = nullptr;
      for (const btManifoldPoint& p : last)
        if (isSSVPairFeature(p, q.partA, q.partB, q.manifold, occurrence, k)) same = &p;
      btPersistentManifold* pm = manifolds_[static_cast<size_t>(slot / kPointsPerManifold)];
      setManifoldPoint(pm, slot % kPointsPerManifold,
                       emit_.point(q.manifold.points[static_cast<size_t>(k)], q.manifold.normal,
                                   same, occurrence[static_cast<size_t>(k)], q.partA, q.partB));
      ++slot;
    }
  }
  trimManifolds(slot);
}

bool SSVCollisionAlgorithm::writeInPlace(const std::vector<Pending>& chosen) {
  if (closestPoints_) return false;
  int kept = 0;
  for (const Pending& q : chosen) kept += std::popcount(q.keepMask);
  if (kept == 0 || manifolds_.size() !=
                       static_cast<size_t>((kept + kPointsPerManifold - 1) / kPointsPerManifold))
    return false;
  int existing = 0;
  for (const btPersistentManifold* pm : manifolds_) existing += pm->getNumContacts();
  if (existing != kept) return false;
  // Every slot must hold its chosen point's feature (features are unique within a body pair,
  // so that is the point the general path's search would find).
  int slot = 0;
  for (const Pending& q : chosen) {
    if (q.keepMask == 0) continue;
    const std::array<int, kMaxManifoldPoints> occurrence = featureOccurrence(q.manifold);
    for (int k = 0; k < q.manifold.pointCount; ++k) {
      if (((q.keepMask >> k) & 1u) == 0) continue;
      const btPersistentManifold* pm = manifolds_[static_cast<size_t>(slot / kPointsPerManifold)];
      if (!isSSVPairFeature(pm->getContactPoint(slot % kPointsPerManifold), q.partA, q.partB,
                            q.manifold, occurrence, k))
        return false;
      ++slot;
    }
  }
  for (btPersistentManifold* pm : manifolds_) pm->setContactBreakingThreshold(threshold_);
  slot = 0;
  for (const Pending& q : chosen) {
    for (int k = 0; k < q.manifold.pointCount; ++k) {
      if (((q.keepMask >> k) & 1u) == 0) continue;
      btPersistentManifold* pm = manifolds_[static_cast<size_t>(slot / kPointsPerManifold)];
      emit_.refresh(pm->getContactPoint(slot % kPointsPerManifold),
                    q.manifold.points[static_cast<size_t>(k)], q.manifold.normal, q.partA, q.partB);
      ++slot;
    }
  }
  toWrite_ = false;
  return true;
}

void SSVCollisionAlgorithm::selectKeptPoints(const Emit& emit, double dt, double struck) {
  std::vector<Pending>& all = candidateScratch();
  for (Pending& q : all) q.keepMask = (1u << q.manifold.pointCount) - 1u;
  pendingReusable_ = !closestPoints_;
  if (closestPoints_ || !options_.reduce) return;
  // Candidates with their predicted gaps first; the persistence lookup only when the
  // reduction can drop anything.
  std::vector<ContactCandidate>& candidates = scratch().candidates;
  std::vector<std::uint8_t>& keep = scratch().keep;
  candidates.clear();
  int required = 0;
  double deepest = 0.0;
  Motion motionA, motionB;  // in A's frame, where the manifolds are
  if (dt > 0.0) {
    motionA = motionIn(emit.objA, emit.worldA);
    motionB = motionIn(emit.objB, emit.worldA);
  }
  for (const Pending& q : all) {
    for (int k = 0; k < q.manifold.pointCount; ++k) {
      const ManifoldPoint& mp = q.manifold.points[static_cast<size_t>(k)];
      ContactCandidate cand{0.5 * (mp.pointA + mp.pointB), q.manifold.normal, mp.separation, mp.separation, false};
      if (dt > 0.0) {
        // Gap after this step at the current velocities: a point about to close (an impact,
        // including a speculative point of a fast body) is required, whatever its spread.
        const Vec3 vRel = motionB.at(cand.point) - motionA.at(cand.point);  // A's frame
        cand.predictedSeparation = mp.separation + dt * q.manifold.normal.dot(vRel);
        // A hit within the step can close the gap by up to `struck` more (a body about to be
        // struck swings points that are still apart now into the partner): such points are
        // required too, or the hit drives them a step deep (drop15 with 120-evaluation fits:
        // a lying body's SSV 1.1 cm above the ground, 8 mm into it one step later).
        cand.predictedSeparation = std::min(cand.predictedSeparation, mp.separation - struck);
      }
      required += isRequiredContact(cand, options_.reduction);
      deepest = std::min(deepest, mp.separation);
      candidates.push_back(cand);
    }
  }
  const int n = static_cast<int>(candidates.size());
  pendingReusable_ = required == 0;
  // Nothing worth dropping (at most a cluster's worth of optional points), or a deep overlap
  // (bodies created interpenetrating, a blow-up), where the solver should see every point.
  if (n - required <= options_.reduction.maxPointsPerCluster || deepest <= -options_.noReductionDeeperThan) return;
  size_t c = 0;
  for (const Pending& q : all) {
    const std::array<int, kMaxManifoldPoints> occurrence = featureOccurrence(q.manifold);
    for (int k = 0; k < q.manifold.pointCount; ++k, ++c) {
      bool persistent = false;
      for (const btPersistentManifold* pm : manifolds_)
        for (int i = 0; i < pm->getNumContacts() && !persistent; ++i)
          persistent =
              isSSVPairFeature(pm->getContactPoint(i), q.partA, q.partB, q.manifold, occurrence, k);
      candidates[c].persistent = persistent;
    }
  }
  keep.resize(candidates.size());
  reduceContacts(candidates, keep, options_.reduction);
  c = 0;
  for (Pending& q : all) {
    q.keepMask = 0;
    for (int k = 0; k < q.manifold.pointCount; ++k, ++c)
      if (keep[c]) q.keepMask |= 1u << k;
  }
}

template <class CollidePair>
bool SSVCollisionAlgorithm::refreshKeptPoints(const CollidePair& collidePair) {
  refreshed_.clear();
  for (const Pending& q : pending_) {
    if (q.keepMask == 0) continue;
    Pending fresh{q.partA, q.partB, collidePair(q.partA, q.partB)};
    // Each kept feature of the reference must still be there; it keeps its place in the choice.
    const std::array<int, kMaxManifoldPoints> refOcc = featureOccurrence(q.manifold);
    const std::array<int, kMaxManifoldPoints> occ = featureOccurrence(fresh.manifold);
    for (int k = 0; k < q.manifold.pointCount; ++k) {
      if (((q.keepMask >> k) & 1u) == 0) continue;
      int found = -1;
      for (int l = 0; l < fresh.manifold.pointCount && found < 0; ++l)
        if (fresh.manifold.points[static_cast<size_t>(l)].id == q.manifold.points[static_cast<size_t>(k)].id &&
            occ[static_cast<size_t>(l)] == refOcc[static_cast<size_t>(k)])
          found = l;
      if (found < 0) return false;
      fresh.keepMask |= 1u << found;
    }
    refreshed_.push_back(fresh);
  }
  return true;
}

void SSVCollisionAlgorithm::getAllContactManifolds(btManifoldArray& manifoldArray) {
  for (btPersistentManifold* pm : manifolds_) manifoldArray.push_back(pm);
}

btCollisionAlgorithm* SSVCollisionAlgorithm::CreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper*,
    const btCollisionObjectWrapper*) {
  // Heap rather than the dispatcher's pool: the pool's element size is fixed by the collision
  // configuration and btPoolAllocator does not check it in release builds. The dispatcher's
  // freeCollisionAlgorithm falls back to btAlignedFree for pointers outside its pool.
  void* mem = btAlignedAlloc(sizeof(SSVCollisionAlgorithm), 16);
  return new (mem) SSVCollisionAlgorithm(ci, closestPoints_, options_);
}

void registerSSVCollision(btCollisionDispatcher* dispatcher, SSVCollisionAlgorithm::CreateFunc* contactFunc,
                          SSVCollisionAlgorithm::CreateFunc* closestFunc) {
  SSV_ASSERT(!contactFunc->closestPoints_ && closestFunc->closestPoints_);
  for (int t = 0; t < MAX_BROADPHASE_COLLISION_TYPES; ++t) {
    dispatcher->registerCollisionCreateFunc(kSSVBodyShapeType, t, contactFunc);
    dispatcher->registerCollisionCreateFunc(t, kSSVBodyShapeType, contactFunc);
    dispatcher->registerClosestPointsCreateFunc(kSSVBodyShapeType, t, closestFunc);
    dispatcher->registerClosestPointsCreateFunc(t, kSSVBodyShapeType, closestFunc);
  }
}

void registerSSVCollision(btCollisionDispatcher* dispatcher) {
  static SSVCollisionAlgorithm::CreateFunc contactFunc(false);
  static SSVCollisionAlgorithm::CreateFunc closestFunc(true);
  registerSSVCollision(dispatcher, &contactFunc, &closestFunc);
}

}  // namespace ssv::sim
