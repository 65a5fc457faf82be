#pragma once
// Internal to sim (world.cpp): Bullet's parallel solver with the sequential solver's residual.

#include <LinearMath/btThreads.h>

#if BT_THREADSAFE

#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolverMt.h>

#include <vector>

namespace ssv::sim::detail {

/// btSequentialImpulseConstraintSolverMt whose batched (big-island) iterations measure their
/// residual as btSequentialImpulseConstraintSolver does, so that
/// btContactSolverInfo::m_leastSquaresResidualThreshold ((m/s)²) means the same in both.
///
/// Bullet 3.24's Mt solver *adds* the squared residuals of every row in its batched path, where
/// the sequential solver takes their *maximum*; on an island of thousands of rows the sum stays
/// above the threshold for many more iterations than the maximum does (the cap is reached where
/// the sequential solver would have stopped). Here each contact's squared residual (its normal
/// row; with its friction rows for the friction pass and the interleaved mode) enters a maximum
/// over the island. Each batch's maximum lands in its own slot and the slots are reduced in
/// batch order, so the residual and hence the iteration count do not depend on the thread count.
///
/// Also the split-impulse (position) pass: the base's batched pass stops after its first
/// iteration (its residual is never read); here it iterates to the same threshold and cap as the
/// velocity pass, as the sequential solver's does. Islands below the batching threshold
/// (s_minimumContactManifoldsForBatching manifolds) go to the sequential solver unchanged.
class MaxResidualSolverMt : public btSequentialImpulseConstraintSolverMt {
 public:
  /// setupBatchedContactConstraints moves the rows into batch order (default true; false keeps
  /// Bullet's pool order, for the test that the move changes no result).
  static bool s_moveRowsToBatchOrder;

  void solveGroupCacheFriendlySplitImpulseIterations(
      btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds, int numManifolds,
      btTypedConstraint** constraints, int numConstraints, const btContactSolverInfo& info,
      btIDebugDraw* debugDrawer) override;

 protected:
  /// The base's batching, then the contact rows (and their friction and rolling-friction rows)
  /// moved into batch order, so that every pass walks the pools front to back (the batches'
  /// indices become 0, 1, 2, …). The same rows are solved in the same order as without the move.
  /// Only for the pool layout the base allocates (contact-major friction rows, one rolling
  /// table entry per contact); any other layout keeps Bullet's order.
  void setupBatchedContactConstraints() override;
  btScalar resolveAllJointConstraints(int iteration) override;
  btScalar resolveAllContactConstraints() override;
  btScalar resolveAllContactFrictionConstraints() override;
  btScalar resolveAllContactConstraintsInterleaved() override;
  btScalar resolveAllRollingFrictionConstraints() override;

 private:
  /// Runs `perItem(i)` (one row or contact at index i of bc.m_constraintIndices; returns its
  /// squared residual) over every batch, phase by phase in bc's phase order, batches of a phase
  /// in parallel; returns the largest value. `grainFromBatching`: bc.m_phaseGrainSize, else 1.
  template <class PerItem>
  btScalar maxOverBatches(const btBatchedConstraints& bc, bool grainFromBatching, PerItem perItem);

  std::vector<btScalar> batchMax_;  ///< one slot per batch; grows only (no steady allocation)
  // Scratch of setupBatchedContactConstraints (grow only).
  struct MovedRow {
    void* contactPoint;
    int bodyA, bodyB, rolling;
  };
  std::vector<MovedRow> moved_;
  std::vector<int> newIndexOf_;
};

}  // namespace ssv::sim::detail

#endif
