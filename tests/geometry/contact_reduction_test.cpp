// ssv::reduceContacts: hand-built point sets (a grid keeps its corners, the deepest point and
// the required points survive, opposite normals stay separate clusters, persistence wins
// near-ties) and seeded random sets checked against the documented invariants.

#include "ssv/geometry/contact_reduction.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace ssv {
namespace {

std::vector<ContactCandidate> grid(int n, double spacing, const Vec3& normal, double separation) {
  std::vector<ContactCandidate> c;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) c.push_back({Vec3(i * spacing, j * spacing, 0.0), normal, separation, separation, false});
  return c;
}

std::vector<int> keptIndices(const std::vector<std::uint8_t>& keep) {
  std::vector<int> out;
  for (size_t i = 0; i < keep.size(); ++i)
    if (keep[i]) out.push_back(static_cast<int>(i));
  return out;
}

TEST(ContactReduction, FewPointsAreAllKept) {
  std::vector<ContactCandidate> c = grid(2, 0.1, Vec3::UnitZ(), -1e-4);  // 4 points
  std::vector<std::uint8_t> keep(c.size());
  EXPECT_EQ(reduceContacts(c, keep), 4);
  EXPECT_EQ(keptIndices(keep), (std::vector<int>{0, 1, 2, 3}));
}

TEST(ContactReduction, FlatGridKeepsItsFourCorners) {
  // 4 × 4 grid, equal shallow depth: seed = index 0 (0, 0); farthest = (3, 3) (index 15); the
  // largest triangle on that diagonal: (0, 3) (index 3, first of the two tied corners); then the
  // remaining corner (3, 0) (index 12) adds the most area.
  std::vector<ContactCandidate> c = grid(4, 0.1, Vec3::UnitZ(), -1e-4);
  std::vector<std::uint8_t> keep(c.size());
  EXPECT_EQ(reduceContacts(c, keep), 4);
  EXPECT_EQ(keptIndices(keep), (std::vector<int>{0, 3, 12, 15}));
}

TEST(ContactReduction, DeepestPointIsTheSeed) {
  std::vector<ContactCandidate> c = grid(4, 0.1, Vec3::UnitZ(), -1e-4);
  c[5].separation = c[5].predictedSeparation = -1e-3;  // interior point, deepest (not required)
  std::vector<std::uint8_t> keep(c.size());
  ContactReductionOptions o;
  EXPECT_EQ(reduceContacts(c, keep, o), 4);
  EXPECT_TRUE(keep[5]);
  // From (1, 1) the farthest point is (3, 3).
  EXPECT_TRUE(keep[15]);
}

// Gap weighting (spreadGapScale): of a ring of 8 crossings, the 4 touching ones (gap ≤ 0) and
// not the 4 speculative ones 6 mm away that lie slightly farther out — a ring settling on those
// would tip into the dropped near ones before the far ones close.
TEST(ContactReduction, SpreadPrefersTouchingPointsOverFarSpeculativeOnes) {
  std::vector<ContactCandidate> c;
  for (int k = 0; k < 8; ++k) {
    const double a = k * kPi / 4.0, radius = k % 2 == 0 ? 1.0 : 1.3;
    const double gap = k == 0 ? -2e-4 : (k % 2 == 0 ? 0.0 : 6e-3);
    c.push_back({Vec3(radius * std::cos(a), radius * std::sin(a), 0.0), Vec3::UnitZ(), gap, gap, false});
  }
  std::vector<std::uint8_t> keep(c.size());
  EXPECT_EQ(reduceContacts(c, keep), 4);
  EXPECT_EQ(keptIndices(keep), (std::vector<int>{0, 2, 4, 6}));
  // Unweighted, the area alone picks speculative points (the farther-out ones).
  ContactReductionOptions unweighted;
  unweighted.spreadGapScale = 0.0;
  EXPECT_EQ(reduceContacts(c, keep, unweighted), 4);
  const std::vector<int> kept = keptIndices(keep);
  EXPECT_TRUE(std::any_of(kept.begin(), kept.end(), [](int i) { return i % 2 == 1; }));
}

TEST(ContactReduction, DeepAndClosingPointsAreRequired) {
  std::vector<ContactCandidate> c = grid(4, 0.1, Vec3::UnitZ(), -1e-4);
  c[5].separation = c[5].predictedSeparation = -3e-3;  // deeper than keepDeeperThan (1 mm)
  c[6].predictedSeparation = -2.5e-3;                  // shallow now, deep after the step
  c[9].separation = c[9].predictedSeparation = 0.01;   // speculative, not closing
  std::vector<std::uint8_t> keep(c.size());
  const int kept = reduceContacts(c, keep);
  EXPECT_TRUE(keep[5]);
  EXPECT_TRUE(keep[6]);
  EXPECT_FALSE(keep[9]);
  EXPECT_EQ(kept, 5);  // 4 spread points (seeded at the deepest, 5) + the closing point 6
  EXPECT_TRUE(isRequiredContact(c[5], {}));
  EXPECT_TRUE(isRequiredContact(c[6], {}));
  EXPECT_FALSE(isRequiredContact(c[0], {}));
}

TEST(ContactReduction, OppositeNormalsAreSeparateClusters) {
  // A body pinched from above and below: 9 points with normal +z at z = 0, 9 with −z at z = 1.
  std::vector<ContactCandidate> c = grid(3, 0.1, Vec3::UnitZ(), -1e-4);
  std::vector<ContactCandidate> top = grid(3, 0.1, -Vec3::UnitZ(), -2e-4);
  for (ContactCandidate& t : top) t.point.z() = 1.0;
  c.insert(c.end(), top.begin(), top.end());
  std::vector<std::uint8_t> keep(c.size());
  EXPECT_EQ(reduceContacts(c, keep), 8);
  EXPECT_EQ(std::count(keep.begin(), keep.begin() + 9, 1), 4);
  EXPECT_EQ(std::count(keep.begin() + 9, keep.end(), 1), 4);
  // Normals 20° apart stay one cluster (clusterAngleDeg = 30°).
  const Vec3 tilted(std::sin(20 * kPi / 180), 0.0, std::cos(20 * kPi / 180));
  for (int i = 9; i < 18; ++i) c[static_cast<size_t>(i)].normal = tilted;
  EXPECT_EQ(reduceContacts(c, keep), 4);
}

TEST(ContactReduction, PersistentPointsWinNearTies) {
  // Points on a line: seed 0 at x = 0 (deepest); x = 1.0 (new) vs x = 0.9 (persistent): 0.81 ·
  // 1.3 > 1.0, so the persistent one is the far point; without the bonus the new one is.
  std::vector<ContactCandidate> c;
  for (double x : {0.0, 0.5, 1.0, 0.9, 0.3}) c.push_back({Vec3(x, 0, 0), Vec3::UnitZ(), -1e-4, -1e-4, false});
  c[0].separation = c[0].predictedSeparation = -2e-4;
  ContactReductionOptions o;
  o.maxPointsPerCluster = 2;
  std::vector<std::uint8_t> keep(c.size());
  reduceContacts(c, keep, o);
  EXPECT_EQ(keptIndices(keep), (std::vector<int>{0, 2}));
  c[3].persistent = true;
  reduceContacts(c, keep, o);
  EXPECT_EQ(keptIndices(keep), (std::vector<int>{0, 3}));
  // The seed: persistent points count persistentDepthBonus (0.3 mm) deeper. Point 4 (−0.15 mm,
  // persistent: −0.45) beats point 0 (−0.2 mm, new) and point 3 (−0.1, persistent: −0.4).
  c[4].persistent = true;
  c[4].separation = c[4].predictedSeparation = -1.5e-4;
  reduceContacts(c, keep, o);
  EXPECT_EQ(keptIndices(keep), (std::vector<int>{2, 4}));
}

TEST(ContactReduction, SeededRandomSetsKeepTheInvariants) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 40);
    std::vector<ContactCandidate> c(static_cast<size_t>(n));
    for (ContactCandidate& k : c) {
      k.point = Vec3(u(rng), u(rng), 0.1 * u(rng));
      // Mostly up, some sideways/down normals.
      Vec3 nrm = (rng() % 4 == 0) ? Vec3(u(rng), u(rng), u(rng)) : Vec3(0.2 * u(rng), 0.2 * u(rng), 1.0);
      if (nrm.norm() < 1e-3) nrm = Vec3::UnitZ();
      k.normal = nrm.normalized();
      k.separation = 0.004 * u(rng);
      k.predictedSeparation = k.separation + 0.002 * u(rng);
      k.persistent = rng() % 3 == 0;
    }
    std::vector<std::uint8_t> keep(c.size());
    const int kept = reduceContacts(c, keep);
    SCOPED_TRACE(trial);
    ASSERT_EQ(kept, std::count(keep.begin(), keep.end(), 1));
    ASSERT_GE(kept, std::min(n, 1));
    // Every required point is kept; the deepest point is kept unless a persistent point within
    // the depth bonus was seeded instead.
    int required = 0;
    int deepest = 0;
    for (int i = 0; i < n; ++i) {
      if (isRequiredContact(c[static_cast<size_t>(i)], {})) {
        ++required;
        EXPECT_TRUE(keep[static_cast<size_t>(i)]);
      }
      if (c[static_cast<size_t>(i)].separation < c[static_cast<size_t>(deepest)].separation) deepest = i;
    }
    if (!keep[static_cast<size_t>(deepest)]) {
      bool covered = false;
      for (int i = 0; i < n; ++i)
        covered |= keep[static_cast<size_t>(i)] && c[static_cast<size_t>(i)].persistent &&
                   c[static_cast<size_t>(i)].separation - 0.3e-3 <= c[static_cast<size_t>(deepest)].separation;
      EXPECT_TRUE(covered);
    }
    // Deterministic.
    std::vector<std::uint8_t> again(c.size());
    reduceContacts(c, again);
    EXPECT_EQ(keep, again);
    if (n <= 4) {
      EXPECT_EQ(kept, n);
    }
  }
}

}  // namespace
}  // namespace ssv
