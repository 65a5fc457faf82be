#include "max_residual_solver_mt.h"

#if BT_THREADSAFE

namespace ssv::sim::detail {

/// The parallel body of MaxResidualSolverMt::maxOverBatches: batch b's largest squared
/// residual into slot[b].
template <class PerItem>
class MaxResidualBatchLoop final : public btIParallelForBody {
 public:
  MaxResidualBatchLoop(const btBatchedConstraints& bc, btScalar* slot, PerItem perItem)
      : bc_(bc), slot_(slot), perItem_(perItem) {}

  void forLoop(int iBegin, int iEnd) const override {
    for (int b = iBegin; b < iEnd; ++b) {
      const btBatchedConstraints::Range& batch = bc_.m_batches[b];
      btScalar most(0);
      for (int i = batch.begin; i < batch.end; ++i) most = btMax(most, perItem_(i));
      slot_[b] = most;
    }
  }

 private:
  const btBatchedConstraints& bc_;
  btScalar* slot_;
  PerItem perItem_;
};

template <class PerItem>
btScalar MaxResidualSolverMt::maxOverBatches(const btBatchedConstraints& bc, bool grainFromBatching,
                                             PerItem perItem) {
  if (batchMax_.size() < static_cast<size_t>(bc.m_batches.size()))
    batchMax_.resize(static_cast<size_t>(bc.m_batches.size()));
  const MaxResidualBatchLoop<PerItem> loop(bc, batchMax_.data(), perItem);
  btScalar most(0);
  for (int ii = 0; ii < bc.m_phases.size(); ++ii) {
    const int p = bc.m_phaseOrder[ii];
    const btBatchedConstraints::Range& phase = bc.m_phases[p];
    btParallelFor(phase.begin, phase.end, grainFromBatching ? bc.m_phaseGrainSize[p] : 1, loop);
    for (int b = phase.begin; b < phase.end; ++b)
      most = btMax(most, batchMax_[static_cast<size_t>(b)]);
  }
  return most;
}

bool MaxResidualSolverMt::s_moveRowsToBatchOrder = true;

void MaxResidualSolverMt::setupBatchedContactConstraints() {
  btSequentialImpulseConstraintSolverMt::setupBatchedContactConstraints();
  if (!s_moveRowsToBatchOrder) return;
  btAlignedObjectArray<int>& ix = m_batchedContactConstraints.m_constraintIndices;
  const int n = m_tmpSolverContactConstraintPool.size();
  const int nf = m_numFrictionDirections;
  // Only the layout btSequentialImpulseConstraintSolverMt allocates is moved: the indices a
  // permutation of the pool, nf friction rows per contact (contact-major, as the friction pass
  // reads them) and one rolling-friction table entry per contact. Any other: left as it is.
  if (ix.size() != n || m_tmpSolverContactFrictionConstraintPool.size() != n * nf ||
      m_rollingFrictionIndexTable.size() != n)
    return;
  // Here the rows hold only what the allocation wrote (bodies, contact point, friction links);
  // the set-up that follows writes the rest, so only those fields move.
  moved_.resize(static_cast<size_t>(n));
  newIndexOf_.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int old = ix[i];
    const btSolverConstraint& row = m_tmpSolverContactConstraintPool[old];
    moved_[static_cast<size_t>(i)] = {row.m_originalContactPoint, row.m_solverBodyIdA,
                                      row.m_solverBodyIdB, m_rollingFrictionIndexTable[old]};
    newIndexOf_[static_cast<size_t>(old)] = i;
  }
  for (int i = 0; i < n; ++i) {
    const MovedRow& m = moved_[static_cast<size_t>(i)];
    btSolverConstraint& row = m_tmpSolverContactConstraintPool[i];
    row.m_originalContactPoint = m.contactPoint;
    row.m_solverBodyIdA = m.bodyA;
    row.m_solverBodyIdB = m.bodyB;
    row.m_frictionIndex = i * nf;
    for (int f = 0; f < nf; ++f)
      m_tmpSolverContactFrictionConstraintPool[i * nf + f].m_frictionIndex = i;
    m_rollingFrictionIndexTable[i] = m.rolling;
  }
  for (int j = 0; j < m_tmpSolverContactRollingFrictionConstraintPool.size(); ++j) {
    int& c = m_tmpSolverContactRollingFrictionConstraintPool[j].m_frictionIndex;
    if (c >= 0 && c < n) c = newIndexOf_[static_cast<size_t>(c)];
  }
  for (int i = 0; i < n; ++i) ix[i] = i;
}

btScalar MaxResidualSolverMt::resolveAllJointConstraints(int iteration) {
  const btAlignedObjectArray<int>& ix = m_batchedJointConstraints.m_constraintIndices;
  return maxOverBatches(m_batchedJointConstraints, false, [this, &ix, iteration](int i) {
    return resolveMultipleJointConstraints(ix, i, i + 1, iteration);
  });
}

// The two hot passes solve their rows here, calling the row solver Bullet selected directly
// (the base's resolveMultiple* per row, and its resolveSingleConstraintRow* wrapper, would add
// calls to every row); the same rows in the same order.
btScalar MaxResidualSolverMt::resolveAllContactConstraints() {
  const btAlignedObjectArray<int>& ix = m_batchedContactConstraints.m_constraintIndices;
  const btSingleConstraintRowSolver solve = m_resolveSingleConstraintRowLowerLimit;
  return maxOverBatches(m_batchedContactConstraints, true, [this, &ix, solve](int i) {
    const btSolverConstraint& row = m_tmpSolverContactConstraintPool[ix[i]];
    const btScalar r = solve(m_tmpSolverBodyPool[row.m_solverBodyIdA],
                             m_tmpSolverBodyPool[row.m_solverBodyIdB], row);
    return r * r;
  });
}

/// A contact's friction rows (m_numFrictionDirections of them, bounded by friction × the
/// contact's normal impulse); the squared residual is their sum. (The base's loop advances its
/// index twice per row and so solves only the first of two directions.)
btScalar MaxResidualSolverMt::resolveAllContactFrictionConstraints() {
  const btAlignedObjectArray<int>& ix = m_batchedContactConstraints.m_constraintIndices;
  const btSingleConstraintRowSolver solve = m_resolveSingleConstraintRowGeneric;
  return maxOverBatches(m_batchedContactConstraints, true, [this, &ix, solve](int i) {
    const int contact = ix[i];
    const btScalar normalImpulse = m_tmpSolverContactConstraintPool[contact].m_appliedImpulse;
    btScalar sum(0);
    if (normalImpulse > btScalar(0)) {
      const int begin = contact * m_numFrictionDirections;
      for (int f = begin; f < begin + m_numFrictionDirections; ++f) {
        btSolverConstraint& row = m_tmpSolverContactFrictionConstraintPool[f];
        row.m_lowerLimit = -(row.m_friction * normalImpulse);
        row.m_upperLimit = row.m_friction * normalImpulse;
        const btScalar r = solve(m_tmpSolverBodyPool[row.m_solverBodyIdA],
                                 m_tmpSolverBodyPool[row.m_solverBodyIdB], row);
        sum += r * r;
      }
    }
    return sum;
  });
}

btScalar MaxResidualSolverMt::resolveAllContactConstraintsInterleaved() {
  const btAlignedObjectArray<int>& ix = m_batchedContactConstraints.m_constraintIndices;
  return maxOverBatches(m_batchedContactConstraints, false, [this, &ix](int i) {
    return resolveMultipleContactConstraintsInterleaved(ix, i, i + 1);
  });
}

btScalar MaxResidualSolverMt::resolveAllRollingFrictionConstraints() {
  const int numRolling = m_tmpSolverContactRollingFrictionConstraintPool.size();
  if (numRolling == 0) return btScalar(0);
  if (numRolling >= m_tmpSolverContactConstraintPool.size()) {
    // Most contacts have rolling friction: the contacts' batches (as the base does).
    const btAlignedObjectArray<int>& ix = m_batchedContactConstraints.m_constraintIndices;
    return maxOverBatches(m_batchedContactConstraints, false, [this, &ix](int i) {
      return resolveMultipleContactRollingFrictionConstraints(ix, i, i + 1);
    });
  }
  // Few: one thread, in pool order (as the base does).
  btScalar most(0);
  for (int j = 0; j < numRolling; ++j) {
    btSolverConstraint& row = m_tmpSolverContactRollingFrictionConstraintPool[j];
    if (row.m_frictionIndex < 0) continue;
    const btScalar normalImpulse =
        m_tmpSolverContactConstraintPool[row.m_frictionIndex].m_appliedImpulse;
    if (normalImpulse <= btScalar(0)) continue;
    const btScalar limit = btMin(row.m_friction * normalImpulse, row.m_friction);
    row.m_lowerLimit = -limit;
    row.m_upperLimit = limit;
    const btScalar r = resolveSingleConstraintRowGeneric(
        m_tmpSolverBodyPool[row.m_solverBodyIdA], m_tmpSolverBodyPool[row.m_solverBodyIdB], row);
    most = btMax(most, r * r);
  }
  return most;
}

void MaxResidualSolverMt::solveGroupCacheFriendlySplitImpulseIterations(
    btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds, int numManifolds,
    btTypedConstraint** constraints, int numConstraints, const btContactSolverInfo& info,
    btIDebugDraw* debugDrawer) {
  if (!info.m_splitImpulse) return;
  if (!m_useBatching) {
    btSequentialImpulseConstraintSolver::solveGroupCacheFriendlySplitImpulseIterations(
        bodies, numBodies, manifolds, numManifolds, constraints, numConstraints, info, debugDrawer);
    return;
  }
  const btAlignedObjectArray<int>& ix = m_batchedContactConstraints.m_constraintIndices;
  for (int iteration = 0; iteration < info.m_numIterations; ++iteration) {
    const btScalar residual = maxOverBatches(m_batchedContactConstraints, true, [this, &ix](int i) {
      return resolveMultipleContactSplitPenetrationImpulseConstraints(ix, i, i + 1);
    });
    if (residual <= info.m_leastSquaresResidualThreshold) break;
  }
}

}  // namespace ssv::sim::detail

#endif
