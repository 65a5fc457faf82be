// Tests of hull_cache.cpp: decomposeHullsCached computes once, writes <hash>.hulls.json, returns
// bit-identical hulls from the cache, keys on the options and the mesh, and replaces a corrupt
// entry; and buildWorld's hull mode uses the cache.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ssv/geometry/mesh_primitives.h"
#include "ssv/scenes/hull_cache.h"
#include "ssv/scenes/scene.h"

#include "scene_test_util.h"

namespace ssv::scenes {
namespace {

std::string tempDir(const std::string& name) {
  return test::freshDir("hull_cache_test_tmp", name);
}

int countFiles(const std::string& dir, const std::string& suffix) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    n +=
        f.size() > suffix.size() && f.compare(f.size() - suffix.size(), suffix.size(), suffix) == 0;
  }
  return n;
}

sim::HullOptions smallOptions() {
  sim::HullOptions o;
  o.targetTriangles = 600;  // the 2,000-triangle torus, simplified: a fast decomposition
  return o;
}

TEST(HullCache, SecondCallHitsTheCacheWithIdenticalHulls) {
  const std::string dir = tempDir("hit");
  const TriangleMesh torus = makeTorus(1.0, 0.25, 50, 20);
  Result<HullCacheResult> first = decomposeHullsCached(torus, smallOptions(), dir, "torus");
  ASSERT_TRUE(first.ok()) << first.error();
  EXPECT_FALSE(first->fromCache);
  ASSERT_TRUE(std::filesystem::exists(first->file));
  EXPECT_EQ(countFiles(dir, ".hulls.json"), 1);
  Result<sim::HullDecompositionResult> direct = sim::decomposeConvexHulls(torus, smallOptions());
  ASSERT_TRUE(direct.ok());
  EXPECT_EQ(*first->hulls, direct->hulls);

  Result<HullCacheResult> second = decomposeHullsCached(torus, smallOptions(), dir, "torus");
  ASSERT_TRUE(second.ok()) << second.error();
  EXPECT_TRUE(second->fromCache);
  EXPECT_EQ(second->file, first->file);
  EXPECT_EQ(*second->hulls, *first->hulls);  // bit for bit through the JSON round trip

  // The margin is not a decomposition option: same entry.
  sim::HullOptions margin = smallOptions();
  margin.margin = 0.01;
  Result<HullCacheResult> third = decomposeHullsCached(torus, margin, dir, "torus");
  ASSERT_TRUE(third.ok());
  EXPECT_TRUE(third->fromCache);
}

TEST(HullCache, KeyDependsOnOptionsAndMesh) {
  const std::string dir = tempDir("keys");
  const TriangleMesh torus = makeTorus(1.0, 0.25, 50, 20);
  ASSERT_TRUE(decomposeHullsCached(torus, smallOptions(), dir, "torus").ok());
  sim::HullOptions other = smallOptions();
  other.targetTriangles = 500;
  Result<HullCacheResult> b = decomposeHullsCached(torus, other, dir, "torus");
  ASSERT_TRUE(b.ok());
  EXPECT_FALSE(b->fromCache);
  TriangleMesh moved = torus;
  moved.vertices[0].x() += 1e-12;  // any bit of the mesh changes the key
  Result<HullCacheResult> c = decomposeHullsCached(moved, smallOptions(), dir, "torus");
  ASSERT_TRUE(c.ok());
  EXPECT_FALSE(c->fromCache);
  EXPECT_EQ(countFiles(dir, ".hulls.json"), 3);
}

TEST(HullCache, CorruptEntryIsRecomputedAndReplaced) {
  const std::string dir = tempDir("corrupt");
  const TriangleMesh torus = makeTorus(1.0, 0.25, 50, 20);
  Result<HullCacheResult> first = decomposeHullsCached(torus, smallOptions(), dir, "torus");
  ASSERT_TRUE(first.ok());
  { std::ofstream(first->file) << "{\"key\": \"something else\", \"hulls\": []}\n"; }
  Result<HullCacheResult> again = decomposeHullsCached(torus, smallOptions(), dir, "torus");
  ASSERT_TRUE(again.ok()) << again.error();
  EXPECT_FALSE(again->fromCache);
  EXPECT_EQ(*again->hulls, *first->hulls);
  Result<HullCacheResult> hit = decomposeHullsCached(torus, smallOptions(), dir, "torus");
  ASSERT_TRUE(hit.ok());
  EXPECT_TRUE(hit->fromCache);
}

TEST(HullCache, NoCacheDirComputesEveryTime) {
  const TriangleMesh torus = makeTorus(1.0, 0.25, 50, 20);
  Result<HullCacheResult> r = decomposeHullsCached(torus, smallOptions(), "", "torus");
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->fromCache);
  EXPECT_TRUE(r->file.empty());
}

TEST(HullCache, BuildWorldHullModeWritesAndReusesTheCache) {
  Result<SceneSpec> spec = builtinScene("one_body");
  ASSERT_TRUE(spec.ok());
  // Hull mode collides with the hulls only (the mass comes from the mesh), so the body's SSVs
  // do not matter here: k-means ones are a fraction of a second where the medial torus takes
  // ~3 s in Release and over a minute under the sanitizers.
  spec->bodies[0].method = "kmeans";
  SceneOptions so;
  so.cacheDir = tempDir("world");
  Result<Scene> scene = realizeScene(*spec, so);
  ASSERT_TRUE(scene.ok()) << scene.error();
  EXPECT_EQ(scene->cacheDir, so.cacheDir);
  sim::WorldOptions wo;
  wo.mode = sim::CollisionMode::kHull;
  wo.hull = smallOptions();
  Result<std::unique_ptr<sim::World>> a = buildWorld(*scene, wo);
  ASSERT_TRUE(a.ok()) << a.error();
  EXPECT_EQ(countFiles(so.cacheDir, ".hulls.json"), 1);
  Result<std::unique_ptr<sim::World>> b = buildWorld(*scene, wo);
  ASSERT_TRUE(b.ok()) << b.error();
  (*a)->step(120);
  (*b)->step(120);
  EXPECT_EQ((*a)->stateHash(), (*b)->stateHash());
  // The torus (1 mm above the ground) rests on its hulls: centre at r = 0.25 m ± margin/faceting.
  EXPECT_NEAR((*a)->centerOfMass(0).z(), 0.25, 0.015);
}

}  // namespace
}  // namespace ssv::scenes
