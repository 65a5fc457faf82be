#pragma once
/// \file
/// The SSV narrow phase inside Bullet: a thin adapter (MuJoCo's mjc_ collision functions behind
/// mjraw_ glue) from the geometry core's pure pair functions (ssv::collide, collidePlaneSSV,
/// collideBoxSSV) to Bullet's btPersistentManifold, so that btSequentialImpulseConstraintSolver
/// warm-starts and resolves the contacts.
///
/// Per body pair the narrow-phase manifolds of all SSV pairs whose bounding spheres are within the
/// speculative margin are computed first; then the contact reduction (SSVContactOptions,
/// ssv::reduceContacts) chooses the points the solver gets — per cluster of similar normals
/// (within 30°: Jolt's merging of manifolds with close normals) the ≤ 4 spread ones, plus every
/// point that is ≥ 1 mm deep now or at the end of the step — and the chosen points of the whole
/// body pair go into ONE btPersistentManifold (more only when more than 4 points are chosen,
/// e.g. a body held from two sides or an impact: 4 to a manifold, which is what
/// btPersistentManifold holds, so Bullet's own point replacement never runs). Each point keeps
/// its own normal. Warm starting matches points by feature — the SSV pair (m_partId0/1 = the
/// SSV indices), the narrow phase's feature id (m_index0) and its occurrence (m_index1) —
/// instead of Bullet's nearest-point cache, so close points cannot steal each other's
/// impulses; points no longer chosen are removed.
///
/// Body-pair cache (SSVContactOptions::cacheTolerance, as Jolt's body pair cache): while B has
/// moved less than the tolerance relative to A since the full narrow phase last ran for the
/// pair, and cannot move that much in this step, its choice of points is reused — only the SSV
/// pairs that kept points are collided again, no candidate search, no reduction.
///
/// Separated pairs: when the last full narrow phase found no SSV pair within the margin, the
/// smallest bounding-sphere gap is kept; while B's spheres cannot have moved relative to A by
/// that gap minus the current margin, the pair is skipped (no candidates can exist, so the
/// result is exactly what the full narrow phase would give). In piles most broadphase pairs are
/// such boxes-overlap-but-apart pairs.
///
/// Speculative margin: the fixed SSVBodyShape::speculative() plus both bodies' sweeps in the step
/// at their current velocities, plus — when the world's dispatcher is an SSVCollisionDispatcher
/// and SSVContactOptions::marginForHits is on — both bodies' struck sweeps (how far a neighbour
/// moving towards them can throw them within the step); points within the struck reach are also
/// required by the reduction, and the cache counts the reach as motion.
///
/// Supported pairs: SSV body–SSV body, SSV body–btStaticPlaneShape, SSV body–btBoxShape (static
/// walls; the box is treated as solid, using getHalfExtentsWithMargin). Any other partner
/// produces no contacts (reported once on stderr). SSV bodies must be top-level collision objects
/// (not children of a btCompoundShape) with unit local scaling.

#include <BulletCollision/BroadphaseCollision/btCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "ssv/geometry/collide.h"
#include "ssv/geometry/contact_reduction.h"
#include "ssv/geometry/manifold.h"
#include "ssv/geometry/types.h"
#include "ssv/sim/ssv_contact_options.h"

class btPersistentManifold;
class btManifoldPoint;

namespace ssv::sim {

class SSVBodyShape;
class SSVCollisionDispatcher;

class SSVCollisionAlgorithm : public btCollisionAlgorithm {
 public:
  /// `closestPoints`: created from the closest-points table (btCollisionWorld::contactTest,
  /// contactPairTest); then points go through the btManifoldResult given to processCollision
  /// (honouring its m_closestPointDistanceThreshold) instead of into the persistent manifolds,
  /// unreduced.
  SSVCollisionAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, bool closestPoints,
                        const SSVContactOptions& options = {});
  ~SSVCollisionAlgorithm() override;

  /// Cache hints for a coming computeContacts, which the dispatcher issues a few pairs ahead,
  /// each stage once the previous one's data has arrived: prefetch() this object's leading
  /// fields (the ones every call reads); prefetchPending() the body-pair cache's manifolds and
  /// the Bullet manifold list; prefetchManifold() the first Bullet manifold's first points and
  /// count (writeInPlace's writes). Hints only: nothing changes.
  void prefetch() const;
  void prefetchPending() const;
  void prefetchManifold() const;

  /// computeContacts, then writeContacts.
  void processCollision(const btCollisionObjectWrapper* body0Wrap,
                        const btCollisionObjectWrapper* body1Wrap,
                        const btDispatcherInfo& dispatchInfo, btManifoldResult* resultOut) override;
  /// First half of processCollision: the narrow phase of the candidate SSV pairs, the body-pair
  /// cache and the contact reduction, into this algorithm's own buffers; when the chosen points
  /// are the features the pair's manifolds already hold, slot for slot, it updates them in place
  /// (writeInPlace). Reads the two bodies and this pair's own manifolds only and writes nothing
  /// another pair reads, so the algorithms of
  /// different body pairs may run it concurrently (SSVCollisionDispatcher's parallel narrow
  /// phase). `resultOut` is used in closest-points mode only (may be null otherwise). Returns
  /// whether writeContacts has anything to do (false: the pair is unsupported, was skipped as
  /// separated or written in place, and writeContacts would return at once; the dispatcher then
  /// does not call it).
  bool computeContacts(const btCollisionObjectWrapper* body0Wrap,
                       const btCollisionObjectWrapper* body1Wrap,
                       const btDispatcherInfo& dispatchInfo, btManifoldResult* resultOut);
  /// Second half: moves the points chosen by the last computeContacts into the persistent
  /// manifolds (getting and releasing them from the dispatcher, which is not thread-safe: call
  /// serially, in the dispatcher's pair order, so the manifold order and hence the solver's
  /// result do not depend on the thread count). Does nothing when computeContacts found the pair
  /// unsupported.
  void writeContacts();
  /// No continuous collision: returns 1 (no time of impact before the end of the step).
  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1.0;
  }
  void getAllContactManifolds(btManifoldArray& manifoldArray) override;

  /// Number of Bullet manifolds this body pair currently holds (⌈chosen points / 4⌉; for tests
  /// and statistics).
  int manifoldCount() const { return static_cast<int>(manifolds_.size()); }
  /// Whether the last processCollision reused the previous points (the body-pair cache,
  /// SSVContactOptions::cacheTolerance) instead of running the narrow phase (for tests).
  bool reusedLastPoints() const { return reused_; }

  struct CreateFunc : public btCollisionAlgorithmCreateFunc {
    explicit CreateFunc(bool closestPoints, const SSVContactOptions& options = {})
        : closestPoints_(closestPoints), options_(options) {}
    btCollisionAlgorithm* CreateCollisionAlgorithm(
        btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0Wrap,
        const btCollisionObjectWrapper* body1Wrap) override;
    bool closestPoints_;
    SSVContactOptions options_;
  };

 private:
  /// Points per Bullet manifold (btPersistentManifold's MANIFOLD_CACHE_SIZE).
  static constexpr int kPointsPerManifold = 4;
  /// How a narrow-phase manifold (A's frame) becomes Bullet points: the bodies' roles, poses and
  /// materials of the current call (set by computeContacts, used by writeContacts).
  struct Emit {
    const btCollisionObject* objA = nullptr;
    const btCollisionObject* objB = nullptr;
    // Pose of A's collision frame (the frame the SSV manifold is in) and A's frame in B's.
    Transform worldA;
    Transform aInB;
    btScalar friction = 0, restitution = 0, rollingFriction = 0, spinningFriction = 0;
    btManifoldResult* result = nullptr;  ///< closest-points mode only
    bool closestPoints = false;
    void fill(btManifoldPoint& pt, const ManifoldPoint& mp, const btVector3& wA,
              const btVector3& wB, const btVector3& normalOnB, int partA, int partB) const;
    /// `pt`, the same feature last step, updated in place to `mp` (what point() returns for it).
    void refresh(btManifoldPoint& pt, const ManifoldPoint& mp, const Vec3& normalInA, int partA,
                 int partB) const;
    /// The Bullet point of narrow-phase point `mp` (normal `normalInA`, A's frame) of SSV pair
    /// (partA, partB): `last`'s impulses and lifetime when it is the same feature last step
    /// (null: a new point, feature `occurrence` of mp.id).
    btManifoldPoint point(const ManifoldPoint& mp, const Vec3& normalInA,
                          const btManifoldPoint* last, int occurrence, int partA, int partB) const;
    void emitClosest(btPersistentManifold* pm, const Manifold& m, int partA, int partB) const;
  };
  /// The narrow-phase manifold of one SSV pair (A's part, B's part) in this call.
  struct Pending {
    int partA, partB;
    Manifold manifold;
    unsigned keepMask = 0;  ///< bit k: point k survives the contact reduction
  };
  /// The speculative margin of this call (m): both shapes' fixed margin plus, in contact mode
  /// with a step dt > 0, both bodies' sweeps and struck sweeps (*struck: the latter alone);
  /// sets threshold_. wA is the static shape or the first SSV body, wB an SSV body.
  double speculativeMargin(const btCollisionObjectWrapper* wA, const btCollisionObjectWrapper* wB,
                           int typeA, double dt, const btManifoldResult* resultOut, double* struck);
  /// Sets emit_ for this call's bodies (roles, A's pose, B's pose in A, materials).
  void startEmit(const btCollisionObjectWrapper* wA, const btCollisionObjectWrapper* wB,
                 const Transform& worldA, const Transform& bInA, btManifoldResult* resultOut);
  /// The calling thread's candidate SSV pairs of the current full narrow phase (reused from
  /// pair to pair, so the step allocates nothing once it has seen its largest pair).
  static std::vector<Pending>& candidateScratch();
  /// The full narrow phase: candidateScratch() = collidePair(i, j) of every candidate SSV pair
  /// within `margin` (bounding spheres, A's frame), pendingMinGap_ when there is none.
  template <class CollidePair>
  void collideCandidates(const SSVBodyShape* shapeA, const SSVBodyShape& shapeB, int typeA,
                         const Plane& plane, const Box& box, const Transform& bInA, double margin,
                         const CollidePair& collidePair);
  /// Sets every candidateScratch() Pending's keepMask (all points in closest-points mode or
  /// with reduction off);
  /// dt = the step (s), 0 when unknown; struck = how far a hit within the step can move the
  /// bodies' points towards each other beyond their current motion (m, SSVCollisionDispatcher).
  void selectKeptPoints(const Emit& emit, double dt, double struck);
  /// The body-pair cache: runs the narrow phase again (collidePair(i, j) → Manifold) for the SSV
  /// pairs of pending_ that kept points, into refreshed_ with the same kept features; false when
  /// a kept feature is gone (then the whole narrow phase must run).
  template <class CollidePair>
  bool refreshKeptPoints(const CollidePair& collidePair);
  /// Exactly `count` manifolds in manifolds_ (released from the back, new ones from the
  /// dispatcher), all empty, with this call's breaking threshold.
  void resizeManifolds(size_t count);
  /// Point `index` of `pm` this step (in place, or added past its end).
  static void setManifoldPoint(btPersistentManifold* pm, int index, const btManifoldPoint& pt);
  /// Drops the points past the first `written` of the pair's manifolds (4 to a manifold).
  void trimManifolds(int written);
  /// writeContacts' common case, done by computeContacts: in contact mode, the pair's manifolds
  /// hold exactly the chosen points' count and each chosen point's feature is already in its
  /// own slot (a resting contact). Then those points are updated in place — what
  /// writeContacts would write (it finds each feature at its slot), without its copy of last
  /// step's points and its feature search — and nothing is left for writeContacts. This pair's
  /// manifolds only: no manifold is got or released, no contact starts or ends, so it may run
  /// concurrently with other pairs. False (nothing written) otherwise.
  bool writeInPlace(const std::vector<Pending>& chosen);

  // What every call reads first (the separated-pair check, the margin and the cache decision)
  // comes first, so that those reads touch the object's first cache lines (prefetch()).
  bool closestPoints_;
  /// pending_'s choice of points may be reused: contact mode, and no point was required by
  /// depth or velocity (those must be re-judged every step).
  bool pendingReusable_ = false;
  bool reused_ = false;     ///< the last call reused pending_'s choice
  bool toWrite_ = false;    ///< computeContacts left points (or releases) for writeContacts
  double threshold_ = 0.0;  ///< contact breaking threshold of new manifolds (m), this call
  /// When that narrow phase had no candidate SSV pair: the smallest gap between a bounding
  /// sphere of A (or the plane / box) and one of B then (m; the separated-pair cache); else −∞.
  double pendingMinGap_ = -1e300;
  /// The world's dispatcher when it bounds coming hits and options_.marginForHits, else null.
  const SSVCollisionDispatcher* hitDispatcher_;
  /// The narrow-phase manifolds of the SSV pairs that kept points in the last full narrow
  /// phase, with their keep masks (the body-pair cache's reference,
  /// SSVContactOptions::cacheTolerance; the cache re-collides those alone), so a body pair keeps
  /// a few hundred bytes, not every candidate SSV pair's manifold.
  std::vector<Pending> pending_;
  /// The body pair's Bullet manifolds (≤ 4 points each; usually one, none when apart).
  std::vector<btPersistentManifold*> manifolds_;
  std::vector<Pending> refreshed_;  ///< scratch: the kept SSV pairs' manifolds now
  Transform pendingBInA_;           ///< B's pose in A's frame when pending_ was computed
  SSVContactOptions options_;
  /// The candidate SSV pairs within candidateMargin_ of each other at candidateBInA_ (B's pose
  /// in A's frame then; SSVBodyShape::candidateMask, SSV–SSV pairs of ≤ 64 SSV pairs): while B
  /// has moved relative to A by less than candidateMargin_ minus this call's margin, every SSV
  /// pair within the margin is among them and the full narrow phase tests those alone (the same
  /// pairs as the search over all of them; a Verlet list).
  std::uint64_t candidateMask_ = 0;
  double candidateMargin_ = -1.0;  ///< < 0: no mask yet
  Transform candidateBInA_;
  Emit emit_;  ///< the current call's bodies (computeContacts → writeContacts)
};

/// Registers SSVCollisionAlgorithm on `dispatcher` for (SSV, t) and (t, SSV) for every Bullet
/// shape type t, in both the contact-point and the closest-point tables (see ssv_body_shape.h
/// for why all of them). The create functions are static objects; call once per dispatcher.
void registerSSVCollision(btCollisionDispatcher* dispatcher);
/// The same with caller-owned create functions (e.g. with non-default SSVContactOptions):
/// `contactFunc` made with closestPoints = false, `closestFunc` with true; both must outlive
/// the dispatcher.
void registerSSVCollision(btCollisionDispatcher* dispatcher,
                          SSVCollisionAlgorithm::CreateFunc* contactFunc,
                          SSVCollisionAlgorithm::CreateFunc* closestFunc);

}  // namespace ssv::sim
