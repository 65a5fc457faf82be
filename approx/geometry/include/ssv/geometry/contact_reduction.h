#pragma once
/// \file
/// Contact reduction: from all the contact points between two bodies (one narrow-phase manifold
/// per SSV pair), keep a few that carry the contact. A ring of capsules resting on another
/// ring touches at 16 crossings; four well-spread points support it as well, and every point
/// the solver does not see saves its rows in every iteration (the sequential-impulse cost is
/// linear in the rows). The selection is the area-maximising one of Bullet's
/// btPersistentManifold::sortCachedPoints and Jolt's PruneContactPoints, made per cluster of
/// similar normals so that a body held from two sides keeps points on both sides.

#include <algorithm>
#include <cstdint>
#include <span>

#include "ssv/geometry/types.h"

namespace ssv {

/// One candidate contact point. Any frame, the same for all candidates of one call.
struct ContactCandidate {
  Vec3 point = Vec3::Zero();   ///< contact position (e.g. the point on either surface)
  Vec3 normal = Vec3::UnitZ(); ///< unit normal of the point's manifold (A to B)
  double separation = 0.0;     ///< signed gap (m); negative = overlap
  /// Gap expected after the coming step at the current relative velocity (m); set it equal to
  /// `separation` when unknown.
  double predictedSeparation = 0.0;
  /// Kept by the previous step's reduction (same feature). Persistent points win near-ties, so
  /// the selection does not flicker between equivalent points of a resting contact and the
  /// solver's warm-start impulses stay with their points.
  bool persistent = false;
};

/// Most points reduceContacts keeps per normal cluster.
inline constexpr int kMaxReducedPoints = 16;

struct ContactReductionOptions {
  /// Points kept per normal cluster (1 … kMaxReducedPoints). Four span the support polygon of
  /// a resting contact (the size of btPersistentManifold).
  int maxPointsPerCluster = 4;
  /// Candidates whose normal is within this angle (degrees) of a cluster's seed normal join
  /// that cluster. 30°: the crossings of two capsule rings stay one cluster, while the
  /// opposite sides of a cradled body (normals ≥ 60° apart) stay separate.
  double clusterAngleDeg = 30.0;
  /// Hysteresis (m): a persistent candidate counts this much deeper when the cluster seed (the
  /// deepest point) is chosen. Well below the solver's slop (kLinearSlop = 5 mm).
  double persistentDepthBonus = 0.3e-3;
  /// Hysteresis (relative): a persistent candidate's spread score (distance, area) counts this
  /// much more (0.2 = 20 %), like Box2D's relative tolerance for the reference face.
  double persistentSpreadBonus = 0.3;
  /// Gap weighting (m): a candidate whose gap is g above the cluster seed's has its spread
  /// score divided by 1 + g / spreadGapScale, so the spread points are the ones that carry load
  /// now rather than far speculative ones (a ring settling onto another kept 4 crossings 5–7 mm
  /// apart and tipped 7 mm deep onto the dropped near ones). 0: no weighting.
  double spreadGapScale = 1e-3;
  /// Candidates at least this deep (m, a penetration depth ≥ 0), now or predicted after the
  /// step, are always kept on top of the spread points: an impact's points (speculative ones
  /// of a fast body included) all need the solver; only the shallow points of resting contact
  /// are redundant. Infinity keeps nothing extra.
  /// 1 mm: above the depth of resting contact under a 50-torus stack (≈ 0.7 mm).
  double keepDeeperThan = 1e-3;
  /// Candidates that close by at least this much (m) within the step and are then touching
  /// (predicted separation < 0) are always kept: a body moving into a contact needs all of
  /// its points now, before the solver's other impulses push it deeper where none were kept.
  /// 0.5 mm per step = 0.12 m/s at 240 Hz; resting contacts move far less.
  double keepClosingBy = 0.5e-3;
};

/// Whether reduceContacts always keeps `c`: at least keepDeeperThan deep now or predicted, or
/// predicted to touch after closing by at least keepClosingBy within the step.
inline bool isRequiredContact(const ContactCandidate& c, const ContactReductionOptions& options) {
  return std::min(c.separation, c.predictedSeparation) <= -options.keepDeeperThan ||
         (c.predictedSeparation < 0.0 && c.separation - c.predictedSeparation >= options.keepClosingBy);
}

/// Chooses which candidates to keep; writes keep[i] = 1 (kept) or 0 and returns the number kept.
/// Clusters are seeded greedily from the deepest remaining candidate (smallest separation, a
/// persistent one counting persistentDepthBonus deeper; ties by index) and take every remaining
/// candidate within clusterAngleDeg of the seed's normal. In a cluster of more than
/// maxPointsPerCluster points, projected onto the plane normal to the seed's normal: the seed,
/// then the point farthest from it, then the one making the largest triangle, then (up to
/// maxPointsPerCluster) the ones adding the most area outside the polygon kept so far — each
/// score weighted by the gap (spreadGapScale) and persistence (persistentSpreadBonus).
/// Required points (isRequiredContact) are kept on top. Deterministic (depends only on the
/// candidates and their order). `keep.size()` must equal `candidates.size()`.
int reduceContacts(std::span<const ContactCandidate> candidates, std::span<std::uint8_t> keep,
                   const ContactReductionOptions& options = {});

}  // namespace ssv
