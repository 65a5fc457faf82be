// Replay .glb loader (the contract of replay.h and docs/formats.md) and SSV tessellation, without a
// window.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include <tiny_gltf.h>

#include "replay_fixture.h"
#include "ssv/geometry/closest_point.h"
#include "ssv/io/replay_gltf.h"
#include "ssv/viewer/replay.h"
#include "ssv/viewer/tessellate.h"

namespace ssv::viewer {
namespace {

TEST(Replay, LoadsBodiesProxiesAndAnimation) {
  const std::string path = testing::TempDir() + "replay_loader.glb";
  ASSERT_TRUE(test::writeReplayFixture(path));
  auto r = loadReplay(path);
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(r->bodies.size(), 2u);
  const ReplayBody& a = r->bodies[0];
  EXPECT_EQ(a.name, "box");
  EXPECT_EQ(a.mesh.numTriangles(), 12);
  ASSERT_EQ(a.ssvs.size(), 1u);
  ASSERT_EQ(kindOf(a.ssvs[0]), SSVKind::kPoint);
  EXPECT_NEAR(std::get<PointSSV>(a.ssvs[0]).radius, 0.35, 1e-6);
  EXPECT_NEAR(std::get<PointSSV>(a.ssvs[0]).center.norm(), 0.0, 1e-6);
  EXPECT_NEAR(a.mass, 2.0, 1e-9);
  // 60 Hz for one second: 61 samples, linear motion from x = −1 to x = +1.
  EXPECT_NEAR(r->duration, 1.0, 1e-6);
  EXPECT_NEAR(r->frameRate, 60.0, 1e-3);
  EXPECT_EQ(r->frameCount(), 61);
  EXPECT_NEAR(bodyPose(a, 0.0).p.x(), -1.0, 1e-6);
  EXPECT_NEAR(bodyPose(a, 0.5).p.x(), 0.0, 1e-6);
  EXPECT_NEAR(bodyPose(a, 0.25 + 1.0 / 120).p.x(), -0.5 + 1.0 / 60, 1e-6);  // between samples
  EXPECT_NEAR(bodyPose(a, 5.0).p.x(), 1.0, 1e-6);                           // clamped
  const ReplayBody& b = r->bodies[1];
  EXPECT_EQ(b.name, "rod");
  ASSERT_EQ(b.ssvs.size(), 2u);
  ASSERT_EQ(kindOf(b.ssvs[0]), SSVKind::kLine);
  const LineSSV& l = std::get<LineSSV>(b.ssvs[0]);
  // Capsule on the collider node's Y axis, the node rotated so that Y → X: ends at x = ±0.4.
  EXPECT_NEAR(std::abs(l.a.x()), 0.4, 1e-6);
  EXPECT_NEAR(l.a.x() + l.b.x(), 0.0, 1e-6);
  EXPECT_NEAR(l.a.y(), 0.0, 1e-6);
  EXPECT_NEAR(l.radius, 0.2, 1e-6);
  ASSERT_EQ(kindOf(b.ssvs[1]), SSVKind::kRect);
  const RectSSV& rc = std::get<RectSSV>(b.ssvs[1]);
  EXPECT_NEAR(rc.edge0.norm(), 0.6, 1e-6);
  EXPECT_NEAR(rc.edge1.norm(), 0.3, 1e-6);
  EXPECT_NEAR(rc.radius, 0.05, 1e-6);
  EXPECT_NEAR((rc.center() - Vec3(0, 0.3, 0)).norm(), 0.0, 1e-6);
  // The hidden hull node of the RSS is not part of the render mesh.
  EXPECT_EQ(b.mesh.numTriangles(), 12);
  // Rotation channel: quarter turn about Y after 1 s.
  const Transform end = bodyPose(b, 1.0);
  EXPECT_NEAR((end.R * Vec3::UnitX() - Vec3(0, 0, -1)).norm(), 0.0, 1e-6);
  const Aabb box = replayBounds(*r, 0.0);
  EXPECT_LT(box.min.x(), -1.3);
}

// A replay of ssv simulate carries its static world: the ground box loads as a static drawn
// body (no proxies), the moving body keeps its mass, and the view bounds leave the ground out.
TEST(Replay, StaticWorldLoadsAsDrawnStaticBodies) {
  const std::string path = testing::TempDir() + "replay_world.glb";
  const TriangleMesh cube = makeBox(Vec3::Zero(), Vec3(0.5, 0.5, 0.5));
  io::GltfBody body;
  body.name = "cube";
  body.mesh = &cube;
  body.ssvs.push_back(PointSSV{Vec3::Zero(), 0.5});
  body.density = 1000;
  io::ReplayOptions rep;
  rep.statics = {io::GltfStaticBox{"ground", Vec3(20, 20, 0.5), Transform{Mat3::Identity(), Vec3(0, 0, -0.5)}}};
  const std::vector<Transform> poses{Transform{Mat3::Identity(), Vec3(0, 0, 0.5)}};
  ASSERT_TRUE(io::writeReplayGltf(path, {body}, {0.0, 1.0}, {poses, poses}, rep).ok());
  auto r = loadReplay(path);
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(r->bodies.size(), 2u);
  EXPECT_FALSE(r->bodies[0].isStatic);
  EXPECT_NEAR(r->bodies[0].mass, 1000.0, 1e-9);
  const ReplayBody& ground = r->bodies[1];
  EXPECT_EQ(ground.name, "ground");
  EXPECT_TRUE(ground.isStatic);
  EXPECT_EQ(ground.mesh.numTriangles(), 12);  // the box is drawn
  EXPECT_TRUE(ground.ssvs.empty());
  EXPECT_TRUE(ground.hullProxies.empty());
  const Aabb box = replayBounds(*r, 0.0);
  EXPECT_NEAR(box.min.x(), -0.5, 1e-6);  // the cube, not the 40 m ground
  EXPECT_NEAR(box.max.x(), 0.5, 1e-6);
}

TEST(Replay, MissingFileFailsWithItsName) {
  auto r = loadReplay("/nonexistent/replay.glb");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("/nonexistent/replay.glb"), std::string::npos);
}

TEST(Tessellate, VerticesLieOnTheSSVSurfaceWithOutwardNormals) {
  const std::vector<SSV> shapes = {
      PointSSV{Vec3(1, 2, 3), 0.5}, LineSSV{Vec3(0, 0, 0), Vec3(1, 1, 0), 0.3},
      RectSSV{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 0, 1), 0.25}};
  for (const SSV& s : shapes) {
    const ShadedMesh m = tessellateSSV(s, 24);
    ASSERT_FALSE(m.triangles.empty());
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      EXPECT_NEAR(signedDistance(s, m.positions[i]), 0.0, 1e-9);
      const Vec3 c = closestPointOnCore(s, m.positions[i]);
      EXPECT_GT((m.positions[i] - c).dot(m.normals[i]), 0.0);
    }
    // Closed and outward: the divergence-theorem volume is positive and close to the exact one.
    double vol = 0;
    for (const auto& t : m.triangles)
      vol += m.positions[t[0]].dot(m.positions[t[1]].cross(m.positions[t[2]])) / 6.0;
    EXPECT_GT(vol, 0.0);
  }
  // Sphere volume converges to 4/3 π r³ (inscribed polyhedron: a bit below).
  const ShadedMesh sph = tessellateSSV(PointSSV{Vec3::Zero(), 1.0}, 64);
  double vol = 0;
  for (const auto& t : sph.triangles)
    vol += sph.positions[t[0]].dot(sph.positions[t[1]].cross(sph.positions[t[2]])) / 6.0;
  EXPECT_NEAR(vol, 4.0 / 3.0 * 3.14159265358979, 0.05);
}

}  // namespace
}  // namespace ssv::viewer
