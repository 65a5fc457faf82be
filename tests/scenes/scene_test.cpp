// Tests of ssv::scenes (scene.cpp, scene_file.cpp, scene_run.cpp) and io::writeReplayGltf:
// the built-in scenes' layout, the scene file format, the approximation cache, a 10-torus stack
// that must stand with the ssv narrow phase, determinism, and byte-identical, valid replays.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include "ssv/geometry/distance.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/io/atomic_file.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/replay_gltf.h"
#include "ssv/io/ssv_json.h"
#include "ssv/scenes/scene.h"
#include "ssv/scenes/scene_run.h"

#include "scene_test_util.h"

namespace ssv::scenes {
namespace {

std::string tempDir(const std::string& name) {
  return test::freshDir("scene_test_tmp", name);
}

/// The torus tests share one approximation through a cache folder that is kept between test
/// processes (each gtest case runs in its own process; the cache writes are atomic renames, so
/// concurrent processes at worst both compute it). Keys include the approximation version.
std::string sharedTorusCache() {
  const std::string d = std::string(SSV_BINARY_DIR) + "/scene_test_tmp/cache_torus_shared";
  std::filesystem::create_directories(d);
  return d;
}

/// The 10-torus scene, realized once per test executable.
const Scene& tori10() {
  static const Scene scene = [] {
    SceneOptions o;
    o.cacheDir = sharedTorusCache();
    Result<SceneSpec> spec = builtinScene("tori10");
    SSV_ASSERT(spec.ok());
    Result<Scene> s = realizeScene(*spec, o);
    SSV_ASSERT(s.ok());
    return *s;
  }();
  return scene;
}

bool sameSSV(const SSV& a, const SSV& b) {
  return io::ssvToJson(a).dump() == io::ssvToJson(b).dump();
}

TEST(Scenes, UnknownSceneIsOneLineError) {
  Result<SceneSpec> s = findScene("no_such_scene");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("no_such_scene"), std::string::npos);
  EXPECT_EQ(s.error().find('\n'), std::string::npos);
  Result<SceneSpec> f = findScene("/nonexistent/dir/scene.json");
  ASSERT_FALSE(f.ok());
  EXPECT_NE(f.error().find("/nonexistent/dir/scene.json"), std::string::npos);
}

TEST(Scenes, Tori10IsAStackOfPipelineTori) {
  const Scene& s = tori10();
  ASSERT_EQ(s.bodies.size(), 10u);
  EXPECT_TRUE(s.stack);
  EXPECT_EQ(s.bodies[0].mesh->numTriangles(), 2000);
  const std::size_t n = s.bodies[0].ssvs->size();
  EXPECT_GE(n, 2u);
  EXPECT_LE(n, 8u);
  double prevZ = -0.25;  // the first torus rests on the ground: centre at about r = 0.25 m
  for (const SceneBody& b : s.bodies) {
    EXPECT_EQ(b.mesh.get(), s.bodies[0].mesh.get());  // shared, approximated once
    EXPECT_GT(b.pose.p.z(), prevZ + 0.5);             // pitch ≥ torus height 2r
    EXPECT_LT(b.pose.p.z(), prevZ + 0.56);            // capsules bulge by a few cm at most
    EXPECT_LT(std::hypot(b.pose.p.x(), b.pose.p.y()), 0.003);  // ±2 mm jitter
    EXPECT_DOUBLE_EQ(b.pose.R(2, 2), 1.0);                      // flat: yaw only
    prevZ = b.pose.p.z();
  }
}

// The re-stack measures its 0.1 mm gaps on the SSVs: every torus's SSVs are exactly 0.1 mm from
// the torus below (not from its z-range, which is higher than where the next ring touches), no
// closer to any other, the first one's lowest point 0.1 mm above the ground, and the meshes'
// z-ranges do not overlap (the mesh and hull modes start apart too).
TEST(Scenes, StackGapsAreMeasuredOnTheSSVs) {
  const Scene& s = tori10();
  constexpr double kGap = 1e-4;
  auto closest = [&](std::size_t i, std::size_t j) {
    const Transform jInI = s.bodies[i].pose.inverse() * s.bodies[j].pose;
    double d = INFINITY;
    for (const SSV& a : *s.bodies[i].ssvs)
      for (const SSV& b : *s.bodies[j].ssvs) d = std::min(d, ssvDistance(a, b, jInI));
    return d;
  };
  auto zRangeOf = [&](std::size_t i, bool ssvs) {
    double lo = INFINITY, hi = -INFINITY;
    const Transform& T = s.bodies[i].pose;
    if (ssvs) {
      for (const SSV& v : *s.bodies[i].ssvs) {
        std::vector<Vec3> core;  // the core's extreme points
        if (const auto* p = std::get_if<PointSSV>(&v)) core = {p->center};
        if (const auto* l = std::get_if<LineSSV>(&v)) core = {l->a, l->b};
        if (const auto* q = std::get_if<RectSSV>(&v)) {
          for (const Vec3& c : q->corners()) core.push_back(c);
        }
        for (const Vec3& p : core) {
          lo = std::min(lo, T.apply(p).z() - radiusOf(v));
          hi = std::max(hi, T.apply(p).z() + radiusOf(v));
        }
      }
    } else {
      for (const Vec3& v : s.bodies[i].mesh->vertices) {
        lo = std::min(lo, T.apply(v).z());
        hi = std::max(hi, T.apply(v).z());
      }
    }
    return std::make_pair(lo, hi);
  };
  EXPECT_NEAR(std::min(zRangeOf(0, true).first, zRangeOf(0, false).first), kGap, 1e-12);
  for (std::size_t i = 1; i < s.bodies.size(); ++i) {
    EXPECT_NEAR(closest(i, i - 1), kGap, 1e-9) << "torus " << i;
    for (std::size_t j = 0; j + 1 < i; ++j) EXPECT_GT(closest(i, j), kGap) << i << " " << j;
    EXPECT_GE(zRangeOf(i, false).first, zRangeOf(i - 1, false).second + kGap - 1e-12);
  }
}

TEST(Scenes, CacheReturnsTheSameSSVs) {
  Result<SceneSpec> spec = builtinScene("tori10");
  ASSERT_TRUE(spec.ok());
  SceneOptions o;
  o.cacheDir = tempDir("cache_tori10");  // empty: this realization computes and stores
  Result<Scene> computed = realizeScene(*spec, o);
  ASSERT_TRUE(computed.ok()) << computed.error();
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(o.cacheDir)) files += e.path().extension() == ".json";
  EXPECT_EQ(files, 1);  // ten bodies, one mesh, one entry
  Result<Scene> again = realizeScene(*spec, o);  // read back from the cache
  ASSERT_TRUE(again.ok()) << again.error();
  // The read-back scene is the computed one: the same SSVs, bit for bit, and the same poses.
  // The Release run also compares with tori10() (the shared cache, or a second computation);
  // under the sanitizers that second torus approximation (~1 min) is left out.
  std::vector<const Scene*> refs = {&*computed};
#ifndef SSV_SANITIZED
  refs.push_back(&tori10());
#endif
  for (const Scene* ref : refs) {
    ASSERT_EQ(again->bodies.size(), ref->bodies.size());
    ASSERT_EQ(again->bodies[0].ssvs->size(), ref->bodies[0].ssvs->size());
    for (std::size_t i = 0; i < ref->bodies[0].ssvs->size(); ++i) {
      EXPECT_TRUE(sameSSV((*again->bodies[0].ssvs)[i], (*ref->bodies[0].ssvs)[i]));
    }
    for (std::size_t i = 0; i < ref->bodies.size(); ++i) {
      EXPECT_EQ(again->bodies[i].pose.p, ref->bodies[i].pose.p);
    }
  }
}

// An open body mesh (a slab missing one triangle) is a body: its mass comes from its
// winding-number solid, about the closed slab's (the missing triangle barely changes the solid),
// and the body falls onto the ground and comes to rest.
TEST(Scenes, OpenBodyMeshGetsTheMassOfItsSolid) {
  const std::string dir = tempDir("open_body");
  const TriangleMesh closed = makeRoundedSlab(1.0, 0.6, 0.1, 16);
  TriangleMesh open = closed;
  open.triangles.pop_back();
  ASSERT_TRUE(io::writeMesh(dir + "/open.off", open).ok());
  ASSERT_TRUE(io::writeMesh(dir + "/closed.off", closed).ok());
  for (const char* name : {"open", "closed"}) {
    std::ofstream(dir + "/" + name + ".json")
        << "{\"name\": \"" << name << "\", \"bodies\": [{\"mesh\": \"" << name
        << ".off\", \"position\": [0, 0, 0.3]}]}";
  }
  SceneOptions off;
  off.cacheDir = "";
  double mass[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    Result<SceneSpec> spec = findScene(dir + (k == 0 ? "/open.json" : "/closed.json"));
    ASSERT_TRUE(spec.ok()) << spec.error();
    const Result<Scene> scene = realizeScene(*spec, off);
    ASSERT_TRUE(scene.ok()) << scene.error();
    Result<std::unique_ptr<sim::World>> world = buildWorld(*scene, {}, false);
    ASSERT_TRUE(world.ok()) << world.error();
    mass[k] = (*world)->mass(0);
    (*world)->step(480);  // 2 s at the default 240 Hz: lands from 0.3 m and settles
    EXPECT_GT((*world)->centerOfMass(0).z(), 0.0);
    EXPECT_LT((*world)->centerOfMass(0).z(), 0.3);
  }
  ASSERT_GT(mass[1], 0.0);
  // Voxels at grid 128 along the 1 m side against the exact volume: within a few percent.
  EXPECT_NEAR(mass[0] / mass[1], 1.0, 0.05);
}

// An RSS is stored by its corners (origin, origin + edge0, origin + edge1), so its edges come
// back from the cache rounded; the scene must use the stored SSVs in every case, so that the
// run that computes them simulates exactly what later runs (reading them) do.
TEST(Scenes, ComputedAndCachedSSVsAreTheSameBits) {
  const std::string dir = tempDir("cache_slab");
  ASSERT_TRUE(io::writeMesh(dir + "/slab.off", makeRoundedSlab(1.0, 0.6, 0.1, 16)).ok());
  std::ofstream(dir + "/slab.json") << R"({"name": "slab", "bodies": [{"mesh": "slab.off",
    "position": [0, 0, 0.2], "rotation": [0.1, 0.2, 0.3, 0.927361849549570]}]})";
  Result<SceneSpec> spec = findScene(dir + "/slab.json");
  ASSERT_TRUE(spec.ok()) << spec.error();
  SceneOptions cached, off;
  cached.cacheDir = dir + "/cache";
  off.cacheDir = "";
  Result<Scene> computed = realizeScene(*spec, cached);
  Result<Scene> read = realizeScene(*spec, cached);
  Result<Scene> uncached = realizeScene(*spec, off);
  ASSERT_TRUE(computed.ok() && read.ok() && uncached.ok());
  auto bits = [](const Scene& s) {  // radius, origin, edges of every RSS, as bit patterns
    std::vector<std::uint64_t> out;
    auto put = [&out](double x) {
      std::uint64_t b;
      std::memcpy(&b, &x, sizeof b);
      out.push_back(b);
    };
    for (const SSV& v : *s.bodies.at(0).ssvs) {
      put(radiusOf(v));
      if (const auto* q = std::get_if<RectSSV>(&v)) {
        for (const Vec3* p : {&q->origin, &q->edge0, &q->edge1})
          for (int k = 0; k < 3; ++k) put((*p)[k]);
      }
    }
    return out;
  };
  int rects = 0;
  for (const SSV& v : *computed->bodies.at(0).ssvs) rects += kindOf(v) == SSVKind::kRect;
  EXPECT_GE(rects, 1);  // a thick plate: an RSS
  EXPECT_EQ(bits(*computed), bits(*read));
  EXPECT_EQ(bits(*uncached), bits(*read));
}

class Tori10Stands : public ::testing::TestWithParam<sim::CollisionMode> {};

TEST_P(Tori10Stands, After10Seconds) {
  RunOptions ro;
  ro.mode = GetParam();
  ro.seconds = 10.0;
  Result<RunResult> r = runScene(tori10(), ro);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->steps, 2400);
  EXPECT_FALSE(r->nanDetected);
  EXPECT_GE(r->topHeightEnd, 0.98 * r->topHeightStart);
  EXPECT_LE(r->topHeightEnd, r->topHeightStart + 1e-3);  // it cannot rise
  EXPECT_LE(r->maxTiltDeg, 5.0);
  EXPECT_LE(r->penetrationAtEnd, 1e-3);
  EXPECT_TRUE(r->standing);
  // Not falling: RMS speed below 2 cm/s (total mass 10 · 1000 · 2π²Rr² ≈ 12,337 kg; a
  // toppling stack has kJ). Measured: ssv 1.18 J (the stack keeps jittering), bullet < 0.6 J.
  EXPECT_LT(r->kineticEnergyEnd, 0.5 * 12337.0 * 0.02 * 0.02);
  EXPECT_EQ(r->sampleTimes.size(), 601u);  // 60 Hz over 10 s, plus t = 0
}

INSTANTIATE_TEST_SUITE_P(Modes, Tori10Stands,
                         ::testing::Values(sim::CollisionMode::kSsv, sim::CollisionMode::kBullet),
                         [](const auto& info) { return std::string(sim::collisionModeName(info.param)); });

TEST(Scenes, OneBodyIsDeterministicAndComesToRest) {
  Result<SceneSpec> spec = builtinScene("one_body");
  ASSERT_TRUE(spec.ok());
  SceneOptions o;
  o.cacheDir = tempDir("cache_one_body");
  Result<Scene> s = realizeScene(*spec, o);
  ASSERT_TRUE(s.ok()) << s.error();
  RunOptions ro;
  ro.seconds = 1.0;
  Result<RunResult> a = runScene(*s, ro);
  Result<RunResult> b = runScene(*s, ro);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->stateHash, b->stateHash);
  // A different run length gives a different state (the hash is not constant).
  ro.seconds = 0.5;
  Result<RunResult> c = runScene(*s, ro);
  ASSERT_TRUE(c.ok());
  EXPECT_NE(a->stateHash, c->stateHash);
  // It rests on the ground: centre of mass at about r = 0.25 m.
  EXPECT_NEAR(a->topHeightEnd, 0.25, 0.01);
  EXPECT_FALSE(a->nanDetected);
}

// The approximation may use any number of threads (uncached here) and the simulation of the
// result is bit for bit the same.
TEST(Scenes, StateHashDoesNotDependOnThreadCount) {
  Result<SceneSpec> spec = builtinScene("tori10");
  ASSERT_TRUE(spec.ok());
  std::uint64_t hash[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    SceneOptions o;
    o.cacheDir = "";
    o.threads = k + 1;
    Result<Scene> s = realizeScene(*spec, o);
    ASSERT_TRUE(s.ok()) << s.error();
    RunOptions ro;
    ro.seconds = 0.5;
    Result<RunResult> r = runScene(*s, ro);
    ASSERT_TRUE(r.ok());
    hash[k] = r->stateHash;
  }
  EXPECT_EQ(hash[0], hash[1]);
}

// The issue's stack: 50 pipeline tori (medial, max 8 SSVs) stand for 10 s (2,400 steps at
// 240 Hz) with `mode`.
void expectTori50Stands(sim::CollisionMode mode, const char* label) {
  Result<SceneSpec> spec = builtinScene("tori50");
  ASSERT_TRUE(spec.ok());
  SceneOptions o;
  o.cacheDir = sharedTorusCache();  // the same torus as tori10
  Result<Scene> s = realizeScene(*spec, o);
  ASSERT_TRUE(s.ok()) << s.error();
  RunOptions ro;
  ro.mode = mode;
  ro.seconds = 10.0;
  Result<RunResult> r = runScene(*s, ro);
  ASSERT_TRUE(r.ok()) << r.error();
  std::printf("tori50/%s: top %.4f -> %.4f m, max tilt %.3g deg, penetration at end %.3g m\n", label,
              r->topHeightStart, r->topHeightEnd, r->maxTiltDeg, r->penetrationAtEnd);
  EXPECT_FALSE(r->nanDetected);
  EXPECT_GE(r->topHeightEnd, 0.98 * r->topHeightStart);
  EXPECT_LE(r->maxTiltDeg, 5.0);
  EXPECT_LE(r->penetrationAtEnd, 1e-3);
  EXPECT_TRUE(r->standing);
}

TEST(Scenes, Tori50StandsWithSsv) { expectTori50Stands(sim::CollisionMode::kSsv, "ssv"); }

// The same SSVs as Bullet's own shapes (btCapsule compound): the issue asks the stack to stand
// with `bullet` too. Its margin is the thinner one (tilt 2.3–3.3° over seven jitter seeds with
// the pipeline's ring, 4.3° with an earlier ring, and other rings topple it): a pipeline change
// that moves the torus fit is checked here.
TEST(Scenes, Tori50StandsWithBullet) { expectTori50Stands(sim::CollisionMode::kBullet, "bullet"); }

TEST(Scenes, ReplayIsByteIdenticalAndValid) {
  Result<SceneSpec> spec = builtinScene("one_body");
  ASSERT_TRUE(spec.ok());
  SceneOptions o;
  o.cacheDir = tempDir("cache_replay");
  Result<Scene> s = realizeScene(*spec, o);
  ASSERT_TRUE(s.ok());
  const std::string dir = tempDir("replay");
  std::string bytes[2];
  for (int k = 0; k < 2; ++k) {
    RunOptions ro;
    ro.seconds = 0.5;
    Result<RunResult> r = runScene(*s, ro);
    ASSERT_TRUE(r.ok());
    std::vector<io::GltfBody> bodies;
    for (const SceneBody& b : s->bodies) bodies.push_back({b.name, b.mesh.get(), *b.ssvs});
    const std::string path = dir + "/replay" + std::to_string(k) + ".glb";
    Status st = io::writeReplayGltf(path, bodies, r->sampleTimes, r->samplePoses);
    ASSERT_TRUE(st.ok()) << st.error();
    Result<std::string> f = io::readFile(path);
    ASSERT_TRUE(f.ok());
    bytes[k] = *f;
  }
  EXPECT_GT(bytes[0].size(), 20000u);
  EXPECT_EQ(bytes[0].substr(0, 4), "glTF");
  EXPECT_TRUE(bytes[0] == bytes[1]);
  EXPECT_NE(bytes[0].find("\"animations\""), std::string::npos);
  EXPECT_NE(bytes[0].find("KHR_implicit_shapes"), std::string::npos);
  // No temporary files left behind.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 2);
  if (std::system("node --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "node not installed";
  const std::string cmd = "cd " SSV_SOURCE_DIR " && node tests/tools/validate_gltf.js " + dir + "/replay0.glb > " + dir + "/validator.txt 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << io::readFile(dir + "/validator.txt").value();
}

TEST(Scenes, ReplayRejectsMismatchedSamples) {
  TriangleMesh m;
  std::vector<io::GltfBody> bodies = {{"b", &m, {}}};
  std::vector<std::vector<Transform>> poses = {{Transform()}, {Transform()}};
  Status st = io::writeReplayGltf(tempDir("bad") + "/x.glb", bodies, {0.0, 0.0}, poses);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().find("x.glb"), std::string::npos);
  Status st2 = io::writeReplayGltf(tempDir("bad2") + "/y.glb", bodies, {0.0}, poses);
  EXPECT_FALSE(st2.ok());
}

TEST(Scenes, SceneFileRoundTrip) {
  const std::string dir = tempDir("file");
  const std::string path = dir + "/two.json";
  std::ofstream(path) << R"({"name": "two", "stack": false,
    "walls": [{"half_extents": [1, 0.1, 0.5], "position": [0, 2, 0.5]}],
    "bodies": [{"mesh": "torus", "position": [0, 0, 0.3], "max_ssvs": 4},
               {"name": "tilted", "mesh": "torus", "size": 1.0, "density": 500,
                "position": [0, 0, 2], "rotation": [0.7071067811865476, 0, 0, 0.7071067811865476]}]})";
  Result<SceneSpec> s = findScene(path);
  ASSERT_TRUE(s.ok()) << s.error();
  EXPECT_EQ(s->name, "two");
  ASSERT_EQ(s->bodies.size(), 2u);
  EXPECT_EQ(s->bodies[0].name, "body0");
  EXPECT_EQ(s->bodies[0].maxSSVs, 4);
  EXPECT_EQ(s->bodies[1].name, "tilted");
  EXPECT_DOUBLE_EQ(s->bodies[1].density, 500.0);
  EXPECT_DOUBLE_EQ(s->bodies[1].size, 1.0);
  EXPECT_NEAR(s->bodies[1].pose.R(2, 1), 1.0, 1e-12);  // 90° about X maps y to z
  ASSERT_EQ(s->walls.size(), 1u);
  EXPECT_EQ(s->walls[0].pose.p, Vec3(0, 2, 0.5));

  const char* bad[] = {R"({"bodies": []})", R"({"bodies": [{"mesh": 3}]})",
                       R"({"bodies": [{"mesh": "torus", "size": -1}]})",
                       R"({"bodies": [{"mesh": "torus", "position": [0, 0]}]})", "[1, 2",
                       // Fuzz finding: a float or an out-of-range integer count (get<int>() of
                       // 5.5e94 was undefined behaviour).
                       R"({"bodies": [{"mesh": "torus", "max_ssvs": 5.5e94}]})",
                       R"({"bodies": [{"mesh": "torus", "max_ssvs": 2.5}]})",
                       R"({"bodies": [{"mesh": "torus", "max_ssvs": 4294967300}]})",
                       R"({"bodies": [{"mesh": "torus", "max_ssvs": 0}]})"};
  for (const char* text : bad) {
    std::ofstream(dir + "/bad.json") << text;
    Result<SceneSpec> b = readSceneFile(dir + "/bad.json");
    ASSERT_FALSE(b.ok()) << text;
    EXPECT_EQ(b.error().rfind(dir + "/bad.json: ", 0), 0u) << b.error();
    EXPECT_EQ(b.error().find('\n'), std::string::npos);
  }
}

// pile250 / pile1000 as scene.h specifies them: side × side × 10 bodies on a PileGrid (5 cm
// gap, positions and walls left to realizeScene), the five meshes in turn, 0.8 m, max 8 SSVs;
// the same spec (orientations included) every time.
TEST(Scenes, PileSpec) {
  for (const auto& [name, side] : {std::pair<const char*, int>{"pile250", 5}, {"pile1000", 10}}) {
    Result<SceneSpec> s = builtinScene(name);
    ASSERT_TRUE(s.ok()) << name;
    ASSERT_EQ(s->bodies.size(), static_cast<std::size_t>(side * side * 10)) << name;
    EXPECT_TRUE(s->walls.empty());
    EXPECT_EQ(s->pileGrid.side, side);
    EXPECT_EQ(s->pileGrid.layers, 10);
    EXPECT_DOUBLE_EQ(s->pileGrid.gap, 0.05);
    EXPECT_FALSE(s->stack);
    const char* meshes[5] = {"torus", "bunny00", "armadillo", "elephant", "knot1"};
    for (std::size_t i = 0; i < s->bodies.size(); ++i) {
      const BodySpec& b = s->bodies[i];
      EXPECT_NE(b.mesh.find(meshes[i % 5]), std::string::npos) << b.mesh;
      EXPECT_DOUBLE_EQ(b.size, 0.8);
      EXPECT_EQ(b.maxSSVs, 8);
      EXPECT_NEAR((b.pose.R.transpose() * b.pose.R - Mat3::Identity()).norm(), 0.0, 1e-12);
      EXPECT_NEAR(b.pose.R.determinant(), 1.0, 1e-12);
    }
    Result<SceneSpec> again = builtinScene(name);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(again->bodies[7].pose.R, s->bodies[7].pose.R);  // seeded
    EXPECT_NE(s->bodies[7].pose.R, s->bodies[8].pose.R);      // random orientations
  }
}

/// Largest distance (m) from the mesh origin of a vertex of `b`'s mesh or a point of its SSVs.
double bodyReach(const SceneBody& b) {
  double r = 0.0;
  for (const Vec3& v : b.mesh->vertices) r = std::max(r, v.norm());
  for (const SSV& s : *b.ssvs) {
    std::vector<Vec3> pts;
    if (const auto* p = std::get_if<PointSSV>(&s)) pts = {p->center};
    if (const auto* l = std::get_if<LineSSV>(&s)) pts = {l->a, l->b};
    if (const auto* q = std::get_if<RectSSV>(&s)) {
      for (const Vec3& c : q->corners()) pts.push_back(c);
    }
    for (const Vec3& p : pts) r = std::max(r, p.norm() + radiusOf(s));
  }
  return r;
}

// pile250 as builtinScene gives it, realised once for the tests below (its meshes approximated
// through the shared test cache); a test skips when one of its meshes is missing.
class ScenesPile250 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    spec_ = std::make_unique<Result<SceneSpec>>(builtinScene("pile250"));
    if (!spec_->ok()) return;
    for (const BodySpec& b : (*spec_)->bodies) {
      if (b.mesh != "torus" && !std::filesystem::exists(b.mesh)) {
        missing_ = b.mesh;
        return;
      }
    }
    SceneOptions o;
    o.cacheDir = std::string(SSV_BINARY_DIR) + "/scene_test_tmp/cache_pile_shared";
    scene_ = std::make_unique<Result<Scene>>(realizeScene(**spec_, o));
  }
  static void TearDownTestSuite() {
    scene_.reset();
    spec_.reset();
  }
  void SetUp() override {
    ASSERT_TRUE(spec_->ok()) << spec_->error();
    if (!missing_.empty()) GTEST_SKIP() << missing_ << " missing";
    ASSERT_TRUE(scene_->ok()) << scene_->error();
  }
  static const SceneSpec& pileSpec() { return **spec_; }
  static const Scene& pileScene() { return **scene_; }

 private:
  static inline std::unique_ptr<Result<SceneSpec>> spec_;
  static inline std::unique_ptr<Result<Scene>> scene_;
  static inline std::string missing_;
};

// The realised pile250: one body per grid cell, every body's bounding sphere ≥ 5 cm clear of
// every other's and of the floor, every body inside the walls (whose faces bound the
// side·pitch floor), and no contact point after the first step in either mode.
TEST_F(ScenesPile250, StartsOutOfContact) {
  const SceneSpec* spec = &pileSpec();
  const Scene* s = &pileScene();
  ASSERT_EQ(s->walls.size(), 4u);
  double rho = 0.0;
  for (const SceneBody& b : s->bodies) rho = std::max(rho, bodyReach(b));
  EXPECT_GT(rho, 0.4);  // 0.8 m bodies
  double face = INFINITY;
  for (const WallSpec& w : s->walls) {
    face = std::min(face, std::max(std::abs(w.pose.p.x()) - w.halfExtents.x(),
                                   std::abs(w.pose.p.y()) - w.halfExtents.y()));
  }
  EXPECT_NEAR(face, 0.5 * 5 * (2 * rho + 0.05), 1e-9);
  std::set<std::tuple<long, long, long>> cells;
  for (std::size_t i = 0; i < s->bodies.size(); ++i) {
    const SceneBody& a = s->bodies[i];
    EXPECT_EQ(a.pose.R, spec->bodies[i].pose.R);  // the layout moves, never turns
    EXPECT_GE(a.pose.p.z() - bodyReach(a), 0.05 - 1e-9) << a.name;
    EXPECT_LE(std::max(std::abs(a.pose.p.x()), std::abs(a.pose.p.y())) + bodyReach(a), face);
    for (std::size_t j = 0; j < i; ++j) {
      const SceneBody& b = s->bodies[j];
      EXPECT_GE((a.pose.p - b.pose.p).norm() - bodyReach(a) - bodyReach(b), 0.05 - 1e-9);
    }
    const Vec3 g = a.pose.p / (2 * rho + 0.05);
    cells.insert({std::lround(g.x() * 2), std::lround(g.y() * 2), std::lround(g.z())});
  }
  EXPECT_EQ(cells.size(), s->bodies.size()) << "one body per grid cell";
  for (sim::CollisionMode mode : {sim::CollisionMode::kSsv, sim::CollisionMode::kBullet}) {
    sim::WorldOptions wo;
    wo.mode = mode;
    Result<std::unique_ptr<sim::World>> w = buildWorld(*s, wo);
    ASSERT_TRUE(w.ok()) << w.error();
    (*w)->step(1);
    EXPECT_EQ((*w)->contactPointCount(), 0) << sim::collisionModeName(mode);
  }
}

// A short run (0.1 s, 24 steps: the lowest layer is landing) of pile250 in both modes: no NaN,
// every body inside the walls, contacts shallow (no blow-up).
TEST_F(ScenesPile250, ShortRunStaysFiniteAndInside) {
  const Scene* s = &pileScene();
  for (sim::CollisionMode mode : {sim::CollisionMode::kSsv, sim::CollisionMode::kBullet}) {
    RunOptions ro;
    ro.mode = mode;
    ro.seconds = 0.1;
    Result<RunResult> r = runScene(*s, ro);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r->steps, 24);
    EXPECT_FALSE(r->nanDetected) << sim::collisionModeName(mode);
    EXPECT_TRUE(r->allInside) << sim::collisionModeName(mode);
    EXPECT_LT(r->maxPenetration, 0.1) << sim::collisionModeName(mode);
    EXPECT_GT(r->kineticEnergyEnd, 0.0);  // still falling (nothing asleep after 0.1 s)
    EXPECT_EQ(r->sleepingBodiesEnd, 0);
  }
}

TEST(Scenes, Drop15LayoutAndTriangleCount) {
  Result<SceneSpec> s = builtinScene("drop15");
  ASSERT_TRUE(s.ok());
  ASSERT_EQ(s->bodies.size(), 15u);
  EXPECT_EQ(s->walls.size(), 4u);
  for (std::size_t i = 0; i < s->bodies.size(); ++i) {
    const BodySpec& a = s->bodies[i];
    EXPECT_GE(a.size, 0.5);
    EXPECT_LE(a.size, 1.5);
    // Inside the 6 m box even in the worst orientation (bounding sphere ≤ 0.75·√3·size/1.5).
    EXPECT_LE(std::abs(a.pose.p.x()) + 0.5 * std::sqrt(3.0) * a.size, 3.0);
    EXPECT_LE(std::abs(a.pose.p.y()) + 0.5 * std::sqrt(3.0) * a.size, 3.0);
    EXPECT_GE(a.pose.p.z() - 0.5 * std::sqrt(3.0) * a.size, 0.0);
    for (std::size_t j = 0; j < i; ++j) {  // bounding spheres do not overlap
      const BodySpec& b = s->bodies[j];
      EXPECT_GT((a.pose.p - b.pose.p).norm(), 0.5 * std::sqrt(3.0) * (a.size + b.size));
    }
  }
  long total = 0;
  for (const BodySpec& b : s->bodies) {
    if (!std::filesystem::exists(b.mesh))
      GTEST_SKIP() << b.mesh << " missing (examples/scripts/setup.sh)";
    Result<TriangleMesh> m = io::readMesh(b.mesh);
    ASSERT_TRUE(m.ok()) << m.error();
    total += m->numTriangles();
  }
  EXPECT_EQ(total, 546852);
}

}  // namespace
}  // namespace ssv::scenes
