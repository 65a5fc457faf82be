// Scene exports. The replay (sceneGltfBodies, sceneStaticBoxes): the ground as a static drawn
// box collider, each body's motion with the mass, centre of mass and inertia ssv simulate uses.
// `ssv simulate SCENE --mjcf` (scenes::writeSceneMjcf) loaded and stepped by MuJoCo 2.2: tori50
// loads without a warning, has one free body per torus at its start pose with the mass and
// inertia ssv simulate gives it, and stands for 2 s; drop15 loads and falls into its box with no
// MuJoCo warning (full contact buffers would be one).
#include "ssv/scenes/scene_export.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "mujoco_peer.h"
#include "scene_test_util.h"
#include "ssv/io/atomic_file.h"
#include "ssv/io/replay_gltf.h"
#include "ssv/scenes/scene_run.h"
#include "ssv/sim/body_mass.h"

namespace ssv::scenes {
namespace {

double rel(double a, double b) { return std::abs(a - b) / std::max(1e-300, std::max(std::abs(a), std::abs(b))); }

/// Mass, centre of mass and inertia tensor of MuJoCo body b (world frame, after mj_forward)
/// against ssv simulate's (sim::computeBodyMass) at the scene pose.
void expectBodyMatches(const bench::MujocoModel& mj, int b, const SceneBody& body) {
  const Result<sim::BodyMass> mass = sim::computeBodyMass(*body.mesh, body.density);
  ASSERT_TRUE(mass.ok());
  EXPECT_LT(rel(mj.m->body_mass[b], mass->mass), 1e-9) << body.name;
  const Transform worldFromBody = body.pose * mass->bodyToMesh();
  const Vec3 com(mj.d->xipos[3 * b], mj.d->xipos[3 * b + 1], mj.d->xipos[3 * b + 2]);
  EXPECT_LT((com - worldFromBody.p).norm(), 1e-9 * (1 + com.norm())) << body.name;
  Mat3 ximat;
  for (int k = 0; k < 9; ++k) ximat(k / 3, k % 3) = mj.d->ximat[9 * b + k];
  const Vec3 diag(mj.m->body_inertia[3 * b], mj.m->body_inertia[3 * b + 1], mj.m->body_inertia[3 * b + 2]);
  const Mat3 I = ximat * diag.asDiagonal() * ximat.transpose();
  const Mat3 expected = worldFromBody.R * mass->principalInertia.asDiagonal() * worldFromBody.R.transpose();
  EXPECT_LT((I - expected).norm() / expected.norm(), 1e-9) << body.name;
}

std::string exportScene(const Scene& scene, const std::string& dirName) {
  const std::string dir = test::freshDir("scene_export_test_tmp", dirName);
  const std::string path = dir + "/" + scene.name + ".xml";
  const Result<io::MjcfResult> written = writeSceneMjcf(path, scene, 240.0);
  EXPECT_TRUE(written.ok()) << written.error();
  return path;
}

nlohmann::json glbJson(const std::string& path) {
  const Result<std::string> bytes = io::readFile(path);
  EXPECT_TRUE(bytes.ok());
  std::uint32_t jsonLength = 0;
  std::memcpy(&jsonLength, bytes->data() + 12, 4);
  return nlohmann::json::parse(bytes->substr(20, jsonLength));
}

/// A built-in torus stack with scene_test's shared torus cache.
Result<Scene> realizeTori(const std::string& name) {
  Result<SceneSpec> spec = builtinScene(name);
  if (!spec.ok()) return Result<Scene>::failure(spec.error());
  SceneOptions o;
  o.cacheDir = std::string(SSV_BINARY_DIR) + "/scene_test_tmp/cache_torus_shared";
  return realizeScene(*spec, o);
}

Vec3 vec3(const nlohmann::json& a) { return Vec3(a[0].get<double>(), a[1].get<double>(), a[2].get<double>()); }

TEST(SceneExport, ReplayCarriesTheGroundAndTheMassOfSsvSimulate) {
  Result<Scene> s = realizeTori("tori10");
  ASSERT_TRUE(s.ok()) << s.error();
  RunOptions ro;
  ro.seconds = 0.1;
  Result<RunResult> r = runScene(*s, ro);
  ASSERT_TRUE(r.ok());
  const std::string path = test::freshDir("scene_export_test_tmp", "replay") + "/tori10.glb";
  io::ReplayOptions rep;
  rep.statics = sceneStaticBoxes(*s);
  ASSERT_EQ(rep.statics.size(), 1u);  // the ground
  ASSERT_TRUE(io::writeReplayGltf(path, sceneGltfBodies(*s), r->sampleTimes, r->samplePoses, rep).ok());
  const nlohmann::json j = glbJson(path);
  const auto& roots = j["scenes"][0]["nodes"];
  ASSERT_EQ(roots.size(), 11u);
  const auto& ground = j["nodes"][roots[10].get<int>()];
  EXPECT_EQ(ground["name"], "ground");
  EXPECT_TRUE(ground.contains("mesh"));
  EXPECT_FALSE(ground["extensions"]["KHR_physics_rigid_bodies"].contains("motion"));
  EXPECT_TRUE(ground["extensions"]["KHR_physics_rigid_bodies"].contains("collider"));
  EXPECT_NEAR(ground["translation"][1].get<double>(), -0.5, 1e-12);  // top face at z = 0
  Mat3 C;
  C << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // Z-up → glTF's Y-up
  for (int b = 0; b < 10; ++b) {
    const SceneBody& body = s->bodies[static_cast<size_t>(b)];
    const Result<sim::BodyMass> mass = sim::computeBodyMass(*body.mesh, body.density);
    ASSERT_TRUE(mass.ok());
    const auto& motion = j["nodes"][roots[b].get<int>()]["extensions"]["KHR_physics_rigid_bodies"]["motion"];
    EXPECT_LT(rel(motion["mass"].get<double>(), mass->mass), 1e-9);
    const Transform bodyToMesh = mass->bodyToMesh();
    EXPECT_LT((vec3(motion["centerOfMass"]) - C * bodyToMesh.p).norm(), 1e-9);
    const auto& q = motion["inertiaOrientation"];
    const Mat3 axes = Quat(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(), q[2].get<double>()).toRotationMatrix();
    const Mat3 I = axes * vec3(motion["inertiaDiagonal"]).asDiagonal() * axes.transpose();
    const Mat3 expected = C * bodyToMesh.R * mass->principalInertia.asDiagonal() * bodyToMesh.R.transpose() * C.transpose();
    EXPECT_LT((I - expected).norm() / expected.norm(), 1e-9);
  }
}

TEST(SceneExport, Tori50LoadsWithTheBodiesOfSsvSimulateAndStandsFor2s) {
  Result<Scene> s = realizeTori("tori50");
  ASSERT_TRUE(s.ok()) << s.error();
  const auto mj = bench::loadMujoco(exportScene(*s, "tori50"));
  ASSERT_TRUE(mj->ok()) << mj->error;
  EXPECT_TRUE(bench::mujocoWarnings().empty()) << bench::mujocoWarnings().front();
  ASSERT_EQ(mj->m->nbody, 51);
  ASSERT_EQ(mj->m->njnt, 50);
  EXPECT_DOUBLE_EQ(mj->m->opt.timestep, 1.0 / 240.0);
  EXPECT_EQ(mj->m->ngeom, 1 + 50 * 8 + 50);  // ground, 8 capsules and the render mesh per torus
  for (int b = 1; b <= 50; ++b) {
    EXPECT_EQ(mj->m->jnt_type[b - 1], mjJNT_FREE);
    expectBodyMatches(*mj, b, s->bodies[static_cast<size_t>(b - 1)]);
  }
  const double top0 = bench::mujocoTopHeight(mj->m, mj->d);
  double tilt = 0, deepest = 0;
  for (int i = 0; i < 480; ++i) {
    mj_step(mj->m, mj->d);
    tilt = std::max(tilt, bench::mujocoMaxTiltDeg(mj->m, mj->d));
    deepest = std::max(deepest, bench::mujocoDeepestContact(mj->d));
  }
  const double top1 = bench::mujocoTopHeight(mj->m, mj->d);
  std::printf("tori50/mujoco 2 s: top %.4f -> %.4f m, max tilt %.3g deg, deepest contact %.3g m\n", top0, top1,
              tilt, deepest);
  EXPECT_GE(top1, 0.98 * top0);
  EXPECT_LE(tilt, 5.0);
  EXPECT_EQ(bench::mujocoDataWarnings(mj->d), 0);
}

TEST(SceneExport, Drop15LoadsAndFallsIntoItsBox) {
  Result<SceneSpec> spec = builtinScene("drop15");
  ASSERT_TRUE(spec.ok());
  for (const BodySpec& b : spec->bodies) {
    if (!std::filesystem::exists(b.mesh))
      GTEST_SKIP() << b.mesh << " missing (examples/scripts/setup.sh)";
  }
  Result<Scene> s = realizeScene(*spec, SceneOptions{});  // the .cache/ssv of ssv simulate
  ASSERT_TRUE(s.ok()) << s.error();
  const auto mj = bench::loadMujoco(exportScene(*s, "drop15"));
  ASSERT_TRUE(mj->ok()) << mj->error;
  EXPECT_TRUE(bench::mujocoWarnings().empty()) << bench::mujocoWarnings().front();
  ASSERT_EQ(mj->m->nbody, 16);
  int walls = 0;
  for (int g = 0; g < mj->m->ngeom; ++g) walls += mj->m->geom_bodyid[g] == 0 && mj->m->geom_type[g] == mjGEOM_BOX;
  EXPECT_EQ(walls, static_cast<int>(s->walls.size()));
  for (int b = 1; b <= 15; ++b) expectBodyMatches(*mj, b, s->bodies[static_cast<size_t>(b - 1)]);
  for (int i = 0; i < 480; ++i) mj_step(mj->m, mj->d);
  EXPECT_EQ(bench::mujocoDataWarnings(mj->d), 0);
  for (int b = 1; b <= 15; ++b) {  // inside the 6 m box, above the floor
    EXPECT_LT(std::abs(mj->d->xipos[3 * b]), 3.0);
    EXPECT_LT(std::abs(mj->d->xipos[3 * b + 1]), 3.0);
    EXPECT_GT(mj->d->xipos[3 * b + 2], 0.0);
  }
}

}  // namespace
}  // namespace ssv::scenes

namespace ssv::scenes {
namespace {

// The largest built-in scene: MuJoCo 2.2 allocates njmax² doubles when it makes its data, so the
// buffers of 24 contacts per body (24,200 contacts, 96,800 rows) could not be allocated; capped at
// kMjcfMaxContacts the model loads and its data is made.
TEST(SceneExport, Pile1000LoadsWithCappedBuffers) {
  Result<SceneSpec> spec = builtinScene("pile1000");
  ASSERT_TRUE(spec.ok());
  for (const BodySpec& b : spec->bodies) {
    if (b.mesh != "torus" && !std::filesystem::exists(b.mesh)) GTEST_SKIP() << b.mesh << " missing";
  }
  Result<Scene> s = realizeScene(*spec, SceneOptions{});
  ASSERT_TRUE(s.ok()) << s.error();
  const io::MjcfModel model = sceneMjcfModel(*s, 240.0);
  EXPECT_EQ(model.nconmax, kMjcfMaxContacts);
  EXPECT_EQ(model.njmax, 4 * kMjcfMaxContacts);
  const auto mj = bench::loadMujoco(exportScene(*s, "pile1000"));
  ASSERT_TRUE(mj->ok()) << mj->error;
  EXPECT_TRUE(bench::mujocoWarnings().empty()) << bench::mujocoWarnings().front();
  EXPECT_EQ(mj->m->nbody, 1001);
  EXPECT_EQ(mj->m->njmax, 4 * kMjcfMaxContacts);
}

}  // namespace
}  // namespace ssv::scenes
