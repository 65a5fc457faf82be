#include "ssv/geometry/contact_reduction.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "ssv/geometry/assert.h"

namespace ssv {
namespace {

// A cluster member projected onto the plane normal to the cluster's seed normal.
struct Projected {
  double x, y;          // coordinates in an orthonormal basis of that plane (m)
  double weight;        // gap weight × (1, or 1 + persistentSpreadBonus for persistent candidates)
  int index;            // candidate index
  bool chosen = false;  // picked as a spread point
};

// Twice the signed area of the triangle (u, v, p), positive when counter-clockwise.
inline double twiceArea(const Projected& u, const Projected& v, const Projected& p) {
  return (v.x - u.x) * (p.y - u.y) - (v.y - u.y) * (p.x - u.x);
}

// Position in `members` of the best-scoring member not yet chosen (first on ties), or -1 when
// no weighted score exceeds `floor`.
template <typename Score>
int argmaxFree(const std::vector<Projected>& members, double floor, Score score) {
  int best = -1;
  double bestScore = floor;
  for (size_t m = 0; m < members.size(); ++m) {
    if (members[m].chosen) continue;
    const double s = members[m].weight * score(members[m]);
    if (s > bestScore) {
      bestScore = s;
      best = static_cast<int>(m);
    }
  }
  return best;
}

// Chooses the seed (members[0]) and up to maxPoints − 1 further spread members.
void chooseSpread(std::vector<Projected>& members, int maxPoints) {
  // Spreads below 1e-12 (m², 1 µm) count as none.
  constexpr double kTiny = 1e-12;
  members[0].chosen = true;
  const Projected a = members[0];
  if (maxPoints < 2) return;
  const int b = argmaxFree(members, kTiny, [&](const Projected& p) {
    return (p.x - a.x) * (p.x - a.x) + (p.y - a.y) * (p.y - a.y);
  });
  if (b < 0) return;
  members[static_cast<size_t>(b)].chosen = true;
  const Projected pb = members[static_cast<size_t>(b)];
  if (maxPoints < 3) return;
  const int c = argmaxFree(members, kTiny, [&](const Projected& p) { return std::abs(twiceArea(a, pb, p)); });
  if (c < 0) return;
  members[static_cast<size_t>(c)].chosen = true;
  // Grow the counter-clockwise support polygon: each further point is the one adding the most
  // area outside it (a point outside edge (u, v) adds −twiceArea(u, v, p) / 2).
  thread_local std::vector<Projected> ring;
  ring.assign({a, pb, members[static_cast<size_t>(c)]});
  if (twiceArea(ring[0], ring[1], ring[2]) < 0.0) std::swap(ring[1], ring[2]);
  auto gainOf = [&](const Projected& p, size_t* edge) {
    double gain = 0.0;
    for (size_t e = 0; e < ring.size(); ++e) {
      const double g = -twiceArea(ring[e], ring[(e + 1) % ring.size()], p);
      if (g > gain) {
        gain = g;
        *edge = e;
      }
    }
    return gain;
  };
  for (int kept = 3; kept < maxPoints; ++kept) {
    size_t edge = 0;
    const int d = argmaxFree(members, kTiny, [&](const Projected& p) { return gainOf(p, &edge); });
    if (d < 0) return;
    gainOf(members[static_cast<size_t>(d)], &edge);
    members[static_cast<size_t>(d)].chosen = true;
    ring.insert(ring.begin() + static_cast<std::ptrdiff_t>(edge) + 1, members[static_cast<size_t>(d)]);
  }
}

}  // namespace

int reduceContacts(std::span<const ContactCandidate> candidates, std::span<std::uint8_t> keep,
                   const ContactReductionOptions& options) {
  SSV_ASSERT(keep.size() == candidates.size());
  SSV_ASSERT(options.maxPointsPerCluster >= 1 && options.maxPointsPerCluster <= kMaxReducedPoints);
  const int n = static_cast<int>(candidates.size());
  // Required points: deep now or after the step.
  int required = 0;
  for (int i = 0; i < n; ++i) {
    keep[static_cast<size_t>(i)] = isRequiredContact(candidates[static_cast<size_t>(i)], options);
    required += keep[static_cast<size_t>(i)];
  }
  if (n <= options.maxPointsPerCluster || required == n) {
    for (auto& k : keep) k = 1;
    return n;
  }
  const double cosLimit = std::cos(options.clusterAngleDeg * kPi / 180.0);
  const double sticky = 1.0 + options.persistentSpreadBonus;
  thread_local std::vector<std::uint8_t> assigned;
  thread_local std::vector<Projected> members;
  assigned.assign(static_cast<size_t>(n), 0);
  for (;;) {
    // Seed: the deepest unassigned candidate (persistent ones count persistentDepthBonus
    // deeper; first index on ties).
    int seed = -1;
    double seedDepth = 0.0;
    for (int i = 0; i < n; ++i) {
      if (assigned[static_cast<size_t>(i)]) continue;
      const ContactCandidate& ci = candidates[static_cast<size_t>(i)];
      const double depth = ci.separation - (ci.persistent ? options.persistentDepthBonus : 0.0);
      if (seed < 0 || depth < seedDepth) {
        seed = i;
        seedDepth = depth;
      }
    }
    if (seed < 0) break;
    const Vec3& normal = candidates[static_cast<size_t>(seed)].normal;
    // Orthonormal basis (u, v) of the plane normal to the seed's normal.
    const Vec3 u = (std::abs(normal.x()) < 0.57 ? Vec3::UnitX() : Vec3::UnitY()).cross(normal).normalized();
    const Vec3 v = normal.cross(u);
    auto project = [&](int i) {
      const ContactCandidate& ci = candidates[static_cast<size_t>(i)];
      assigned[static_cast<size_t>(i)] = 1;
      // A point the solver can only use once the gap above the seed's has closed counts less.
      const double above = std::max(0.0, ci.separation - candidates[static_cast<size_t>(seed)].separation);
      const double gapWeight = options.spreadGapScale > 0.0 ? 1.0 / (1.0 + above / options.spreadGapScale) : 1.0;
      return Projected{ci.point.dot(u), ci.point.dot(v), gapWeight * (ci.persistent ? sticky : 1.0), i};
    };
    members.clear();
    members.push_back(project(seed));  // the seed first, then the rest in index order
    for (int i = 0; i < n; ++i)
      if (!assigned[static_cast<size_t>(i)] && candidates[static_cast<size_t>(i)].normal.dot(normal) >= cosLimit)
        members.push_back(project(i));
    chooseSpread(members, options.maxPointsPerCluster);
    for (const Projected& p : members)
      if (p.chosen) keep[static_cast<size_t>(p.index)] = 1;
  }
  return static_cast<int>(std::count(keep.begin(), keep.end(), std::uint8_t{1}));
}

}  // namespace ssv
