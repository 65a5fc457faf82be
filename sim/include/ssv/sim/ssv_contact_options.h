#pragma once
/// \file
/// Options of the SSV narrow phase's Bullet adapter (ssv_collision_algorithm.h), without Bullet.

#include "ssv/geometry/contact_reduction.h"

namespace ssv::sim {

/// How the adapter turns narrow-phase manifolds into solver contacts.
struct SSVContactOptions {
  /// Contact reduction per body pair (ssv::reduceContacts): of all the SSV-pair points, keep
  /// the spread ones of every normal cluster plus every point that is deep or about to close.
  /// A resting torus on a torus then gives the solver 4 points instead of 16. Skipped when it
  /// could drop at most maxPointsPerCluster points, or for a deep overlap (below). false: every
  /// narrow-phase point becomes a solver contact.
  bool reduce = true;
  /// A body pair whose deepest point is at least this deep (m) is not reduced: that is no
  /// resting contact but bodies created interpenetrating or a blow-up, and separating them
  /// robustly wants every point. 1 cm = twice kLinearSlop.
  double noReductionDeeperThan = 0.01;
  ContactReductionOptions reduction;  ///< see contact_reduction.h (defaults: 4 per cluster)
  /// Body-pair contact cache (Jolt's body pair cache, PhysicsSettings::mBodyPairCacheMaxDelta…):
  /// when no point of B has moved relative to A by more than this (m) since the last full narrow
  /// phase, and none can move that much in this step at the current velocities, that narrow
  /// phase's CHOICE of points is reused: only the SSV pairs that kept points run the narrow phase
  /// again (so the points themselves are exact), the candidate search over all SSV pairs and the
  /// reduction are skipped. Not used when the choice held points required by depth or velocity
  /// (they are re-judged every step) or when a kept feature disappears. A contact of another
  /// SSV pair is thus seen at most this much late, against the 2 cm speculative margin. 0
  /// disables it.
  double cacheTolerance = 5e-4;
  /// Margin for coming hits (needs the world's dispatcher to be an SSVCollisionDispatcher, as
  /// ssv::sim::World's is): a pair's speculative margin grows by both bodies' struck sweeps (how
  /// far a moving neighbour can throw them within the step), its points within that reach are
  /// required by the reduction, and the cache counts the reach as motion. A body lying on the
  /// ground and hit from above then keeps its ground points where the hit drives it. Off by
  /// default: in piles every body near a moving one gets the wide margin, so the cache and the
  /// reduction stop working where most bodies are (docs/results.md has the figures). false:
  /// margins from the bodies' own velocities only, and the dispatcher computes no struck sweeps.
  bool marginForHits = false;
};

}  // namespace ssv::sim
