#pragma once
// A Bullet constraint solver that counts the velocity iterations it really runs (Bullet stops
// an island's iterations once btContactSolverInfo::m_leastSquaresResidualThreshold is met, or at
// m_numIterations). Internal to sim (world.cpp).

#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>

#include <algorithm>

namespace ssv::sim::detail {

/// `Base` (btSequentialImpulseConstraintSolver or its Mt variant) plus the most velocity
/// iterations any island solved by this instance took since the last takeMostIterations().
/// One instance is used by one thread at a time (Bullet's solver pool locks it), so the counter
/// needs no atomics; read it between steps only.
template <class Base>
class IterationCountingSolver : public Base {
 public:
  btScalar solveGroupCacheFriendlyIterations(btCollisionObject** bodies, int numBodies,
                                             btPersistentManifold** manifolds, int numManifolds,
                                             btTypedConstraint** constraints, int numConstraints,
                                             const btContactSolverInfo& info,
                                             btIDebugDraw* debugDrawer) override {
    const btScalar r = Base::solveGroupCacheFriendlyIterations(
        bodies, numBodies, manifolds, numManifolds, constraints, numConstraints, info, debugDrawer);
    mostIterations_ = std::max(mostIterations_, this->m_analyticsData.m_numIterationsUsed);
    return r;
  }
  /// The most iterations of one island since the last call (0: no island solved), and resets.
  int takeMostIterations() {
    const int n = mostIterations_;
    mostIterations_ = 0;
    return n;
  }

 private:
  int mostIterations_ = 0;
};

}  // namespace ssv::sim::detail
