#pragma once
/// \file
/// A btCollisionDispatcher that runs the narrow phase of the SSV body pairs on several threads,
/// and that, before the narrow phase of each step, bounds for every body how
/// far a contact with a neighbour moving towards it can throw it within the step (the "struck
/// sweep"), so that SSVCollisionAlgorithm can widen its speculative margin for a body at rest
/// that is about to be hit.
///
/// Why: the speculative margin of a pair (Catto 2013) covers the motion of both bodies at the
/// velocities they have when the contacts are found. A resting body hit within the step (drop15:
/// a falling body lands on one lying on the ground) gets its velocity from the solver of that
/// same step, so points of it that were beyond the margin from the ground, or whose ground
/// points the contact reduction dropped, get no contact and can swing a step deep into it. With
/// the struck sweep the resting body's ground pairs keep those points as speculative contacts,
/// and the same solve stops them.
///
/// Parallel narrow phase (the mjraw_/mjc_ split applied to time: pure work in parallel, writes in
/// order): Bullet 3.24 as Debian builds it has no BT_THREADSAFE, so its dispatcher, manifold pool
/// and solver are single-threaded. dispatchAllCollisionPairs therefore (1) walks the broadphase
/// pairs in Bullet's order on the calling thread, filtering and creating algorithms as Bullet's
/// defaultNearCallback does, (2) runs SSVCollisionAlgorithm::computeContacts of every SSV pair on
/// `threads` workers (TBB; each writes only its own algorithm), then (3) walks the pairs again in
/// the same order on the calling thread: SSVCollisionAlgorithm::writeContacts, or Bullet's own
/// processCollision for any other pair. Every manifold is thus created, filled and released in
/// the same order whatever the thread count, and the simulation is bit-identical for every
/// `threads` (tests/sim/ssv_collision_dispatcher_test.cpp).

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>

#include <memory>
#include <unordered_map>
#include <vector>

class btCollisionObject;
struct btBroadphasePair;

namespace ssv::sim {

class SSVCollisionAlgorithm;

class SSVCollisionDispatcher : public btCollisionDispatcher {
 public:
  /// How much a contact can speed up a struck body relative to its neighbour's relative sweep:
  /// with no restitution a hit gives the struck body at most the striker's relative normal
  /// velocity at the contact point, and the struck body's rotation about the contact can move
  /// its far points up to about twice as fast (a rod hit at one end: the other end moves at
  /// twice the speed of its centre). Heuristic, not a proof: a chain of hits within one step
  /// (A hits B hits C) is bounded for B only.
  static constexpr double kStruckFactor = 2.0;
  /// Struck sweeps below this (m) count as 0: a neighbour that moves so little relative to the
  /// body within the step rests on it rather than hitting it (the tori50 stack while it
  /// settles), and their pairs keep the fixed margin, the contact reduction and the body-pair
  /// cache unchanged. 0.5 mm per step = 0.12 m/s at 240 Hz, as
  /// ContactReductionOptions::keepClosingBy.
  static constexpr double kMinStruckSweep = 0.5e-3;

  /// `struckSweeps` false: dispatchAllCollisionPairs computes none (struckSweep is 0 for every
  /// object; SSVContactOptions::marginForHits off, the default).
  /// `threads`: workers of the narrow phase (≥ 1; 1 = all on the calling thread).
  explicit SSVCollisionDispatcher(btCollisionConfiguration* config, bool struckSweeps = true,
                                  int threads = 1);
  ~SSVCollisionDispatcher() override;

  /// Computes the struck sweeps from the broadphase pairs (the pairs whose boxes, which Bullet
  /// extends by the predicted motion, overlap), then runs the narrow phase of every pair (see the
  /// file comment for the parallel order). A near callback other than Bullet's default, or a
  /// continuous dispatch, goes through btCollisionDispatcher's own serial path.
  void dispatchAllCollisionPairs(btOverlappingPairCache* pairCache,
                                 const btDispatcherInfo& dispatchInfo,
                                 btDispatcher* dispatcher) override;

  /// For a body: kStruckFactor × the largest relative sweep (how far a point of the neighbour
  /// can move relative to the body in dispatchInfo.m_timeStep of the last
  /// dispatchAllCollisionPairs: dt·(|v_n − v_b(c_n)| + |ω_n − ω_b|·R_n), R_n the neighbour's
  /// bounding radius about its centre of mass) over the dynamic bodies whose broadphase boxes
  /// overlapped its box then, when at least kMinStruckSweep; else 0 (always 0 for static
  /// objects). Closest-point queries (contactTest and friends) do not use it.
  double struckSweep(const btCollisionObject* obj) const;

  /// Workers of the narrow phase.
  int threads() const { return threads_; }

 private:
  struct Parallel;  // the TBB arena (threads > 1)
  struct Item {
    btBroadphasePair* pair;
    SSVCollisionAlgorithm* ssv;  ///< null: a pair of Bullet's own algorithms
    bool write;                  ///< ssv: computeContacts left something for writeContacts
  };
  void dispatchInOrder(btOverlappingPairCache* pairCache, const btDispatcherInfo& dispatchInfo);

  std::unordered_map<const btCollisionObject*, double> struck_;
  bool struckSweeps_;
  int threads_;
  std::unique_ptr<Parallel> parallel_;
  std::vector<Item> items_;  ///< scratch: this step's pairs that need the narrow phase
};

}  // namespace ssv::sim
