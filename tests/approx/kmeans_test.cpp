// Tests for the k-means baseline segmentation: determinism, separation, label invariants.
#include <gtest/gtest.h>

#include <set>

#include "ssv/approx/approximate.h"
#include "ssv/geometry/mesh_primitives.h"

namespace ssv::approx {
namespace {

TEST(KMeansRegions, DeterministicForASeed) {
  const TriangleMesh mesh = makeTorus(1.0, 0.25, 40, 16);
  const std::vector<int> a = kMeansRegions(mesh, 8, 42);
  const std::vector<int> b = kMeansRegions(mesh, 8, 42);
  EXPECT_EQ(a, b);
  const std::vector<int> c = kMeansRegions(mesh, 8, 43);
  EXPECT_NE(a, c);  // a different seed starts from other centres on the symmetric ring
}

TEST(KMeansRegions, LabelsAreCompactAndInRange) {
  const TriangleMesh mesh = makeDumbbell(0.6, 0.2, 1.5, 24);
  for (int k : {1, 2, 5, 12}) {
    const std::vector<int> labels = kMeansRegions(mesh, k, 1);
    ASSERT_EQ(labels.size(), mesh.triangles.size());
    std::set<int> seen(labels.begin(), labels.end());
    EXPECT_EQ(static_cast<int>(seen.size()), k);
    EXPECT_EQ(*seen.begin(), 0);
    EXPECT_EQ(*seen.rbegin(), k - 1);
    EXPECT_EQ(labels.front(), 0);  // compacted in order of first appearance
  }
}

TEST(KMeansRegions, SeparatesTwoFarSpheres) {
  const TriangleMesh a = makeIcosphere(Vec3(0, 0, 0), 1.0, 2);
  const TriangleMesh b = makeIcosphere(Vec3(20, 0, 0), 1.0, 2);
  const TriangleMesh both = concatenate(a, b);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const std::vector<int> labels = kMeansRegions(both, 2, seed);
    for (int t = 0; t < both.numTriangles(); ++t) {
      EXPECT_EQ(labels[static_cast<std::size_t>(t)], t < a.numTriangles() ? 0 : 1);
    }
  }
}

TEST(KMeansRegions, MoreClustersThanVertices) {
  const TriangleMesh box = makeBox(Vec3::Zero(), Vec3::Ones());  // 8 vertices
  const std::vector<int> labels = kMeansRegions(box, 50, 3);
  std::set<int> seen(labels.begin(), labels.end());
  EXPECT_LE(static_cast<int>(seen.size()), 8);
  EXPECT_GE(static_cast<int>(seen.size()), 1);
}

}  // namespace
}  // namespace ssv::approx
