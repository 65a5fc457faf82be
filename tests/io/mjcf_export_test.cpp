// MJCF export (ssv::io::writeMjcf) loaded back by MuJoCo 2.2's own parser (mj_loadXML): no
// warning, geom types / sizes / placement against the SSVs within 1e-9 relative, the RSS as box +
// 4 edge capsules against the RSS itself (seeded sample points inside / outside), mass, centre of
// mass and inertia against a hand-computed box, refusals without partial output.
#include "ssv/io/mjcf_export.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "io_test_util.h"
#include "mujoco_peer.h"
#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/mass_properties.h"
#include "ssv/io/atomic_file.h"

namespace ssv::io {
namespace {

using bench::loadMujoco;
using bench::mujocoWarnings;

Vec3 geomPos(const mjModel* m, int g) { return Vec3(m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2]); }
Mat3 geomMat(const mjModel* m, int g) {
  const mjtNum* q = m->geom_quat + 4 * g;
  return Quat(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}
double rel(double a, double b) { return std::abs(a - b) / std::max(1.0, std::max(std::abs(a), std::abs(b))); }
double relVec(const Vec3& a, const Vec3& b) { return (a - b).norm() / std::max(1.0, std::max(a.norm(), b.norm())); }

/// A 2 × 4 × 1 box (half sizes 1, 2, 0.5), rotated and moved: non-diagonal inertia.
struct RotatedBox {
  Mat3 R = (Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized())).toRotationMatrix();
  Vec3 c = Vec3(0.3, -0.2, 1.1);
  Vec3 half = Vec3(1, 2, 0.5);
  TriangleMesh mesh;
  RotatedBox() {
    mesh = test::cubeMesh(1.0);
    for (Vec3& v : mesh.vertices) v = R * half.cwiseProduct(v) + c;
  }
};

/// Whether x lies inside the union of the body's collision geoms, from MuJoCo's own geom data
/// (type, size, pos, quat of the compiled model; the body sits at the origin).
bool insideMujocoGeoms(const mjModel* m, const Vec3& x) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;  // the render mesh
    const Vec3 local = geomMat(m, g).transpose() * (x - geomPos(m, g));
    const mjtNum* s = m->geom_size + 3 * g;
    switch (m->geom_type[g]) {
      case mjGEOM_SPHERE:
        if (local.norm() <= s[0]) return true;
        break;
      case mjGEOM_CAPSULE: {  // axis local z, half length s[1]
        const double z = std::clamp(local.z(), -s[1], s[1]);
        if ((local - Vec3(0, 0, z)).norm() <= s[0]) return true;
        break;
      }
      case mjGEOM_BOX:
        if (std::abs(local.x()) <= s[0] && std::abs(local.y()) <= s[1] && std::abs(local.z()) <= s[2]) return true;
        break;
      default: ADD_FAILURE() << "unexpected geom type " << m->geom_type[g];
    }
  }
  return false;
}

TEST(WriteMjcf, LoadsWithoutWarningAndGeomsMatchTheSsvs) {
  test::TempDir d;
  const RotatedBox box;
  MjcfBody body;
  body.name = "part";
  body.mesh = &box.mesh;
  const PointSSV p{Vec3(0.1, 0.2, 0.3), 0.5};
  const LineSSV l{Vec3(1, 2, 3), Vec3(2, 4, 5), 0.3};
  const RectSSV r{Vec3(-1, 0, 0), Vec3(2, 0, 0), Vec3(0, 0.6, 0.8), 0.2};
  const LineSSV degenerate{Vec3(4, 4, 4), Vec3(4, 4, 4), 0.25};
  body.ssvs = {p, l, r, degenerate};
  MjcfModel model;
  model.bodies = {body};
  const std::string path = d.file("part.xml");
  Result<MjcfResult> res = writeMjcf(path, model);
  ASSERT_TRUE(res.ok()) << res.error();
  ASSERT_EQ(res->meshPaths.size(), 1u);
  EXPECT_EQ(res->meshPaths[0], d.file("part.stl"));
  const auto mj = loadMujoco(path);
  ASSERT_TRUE(mj->ok()) << mj->error;
  EXPECT_TRUE(mujocoWarnings().empty()) << mujocoWarnings().front();
  const mjModel* m = mj->m;
  ASSERT_EQ(m->nbody, 2);
  // sphere, capsule, box + 4 capsules, sphere (degenerate capsule), render mesh
  ASSERT_EQ(m->ngeom, 9);
  const int types[9] = {mjGEOM_SPHERE, mjGEOM_CAPSULE, mjGEOM_BOX, mjGEOM_CAPSULE, mjGEOM_CAPSULE,
                        mjGEOM_CAPSULE, mjGEOM_CAPSULE, mjGEOM_SPHERE, mjGEOM_MESH};
  for (int g = 0; g < 9; ++g) {
    EXPECT_EQ(m->geom_type[g], types[g]) << g;
    EXPECT_EQ(m->geom_bodyid[g], 1) << g;
  }
  EXPECT_EQ(m->geom_contype[8], 0);
  EXPECT_EQ(m->geom_conaffinity[8], 0);
  EXPECT_EQ(m->geom_contype[0], 1);
  // sphere
  EXPECT_LT(rel(m->geom_size[0], 0.5), 1e-9);
  EXPECT_LT(relVec(geomPos(m, 0), p.center), 1e-9);
  // capsule: MuJoCo's frame has the axis along local z, half length in size[1]
  EXPECT_LT(rel(m->geom_size[3], 0.3), 1e-9);
  EXPECT_LT(rel(m->geom_size[4], 0.5 * l.length()), 1e-9);
  EXPECT_LT(relVec(geomPos(m, 1), 0.5 * (l.a + l.b)), 1e-9);
  EXPECT_LT(std::abs(std::abs(geomMat(m, 1).col(2).dot(l.direction().normalized())) - 1.0), 1e-9);
  // box: the core rectangle, half-thickness r, axes edge0, edge1, normal
  EXPECT_LT(relVec(Vec3(m->geom_size[6], m->geom_size[7], m->geom_size[8]), Vec3(1.0, 0.5, 0.2)), 1e-9);
  EXPECT_LT(relVec(geomPos(m, 2), r.center()), 1e-9);
  EXPECT_LT(relVec(geomMat(m, 2).col(0), r.edge0.normalized()), 1e-9);
  EXPECT_LT(relVec(geomMat(m, 2).col(1), r.edge1.normalized()), 1e-9);
  // edge capsules between consecutive corners
  const auto corners = r.corners();
  for (int e = 0; e < 4; ++e) {
    const int g = 3 + e;
    const Vec3 a = corners[static_cast<size_t>(e)], b = corners[static_cast<size_t>((e + 1) % 4)];
    EXPECT_LT(rel(m->geom_size[3 * g], 0.2), 1e-9) << e;
    EXPECT_LT(rel(m->geom_size[3 * g + 1], 0.5 * (b - a).norm()), 1e-9) << e;
    EXPECT_LT(relVec(geomPos(m, g), 0.5 * (a + b)), 1e-9) << e;
    EXPECT_LT(std::abs(std::abs(geomMat(m, g).col(2).dot((b - a).normalized())) - 1.0), 1e-9) << e;
  }
  EXPECT_LT(rel(m->geom_size[3 * 7], 0.25), 1e-9);
  EXPECT_LT(relVec(geomPos(m, 7), degenerate.a), 1e-9);
}

TEST(WriteMjcf, RssUnionEqualsTheRss) {
  test::TempDir d;
  const RotatedBox box;
  test::SplitMix64 rng(22);
  for (int trial = 0; trial < 5; ++trial) {
    // a random RSS: orthogonal edges of random lengths and orientation
    const Mat3 R = Quat(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5)
                       .normalized()
                       .toRotationMatrix();
    const RectSSV rss{Vec3(rng.uniform(), rng.uniform(), rng.uniform()), (0.2 + 2 * rng.uniform()) * R.col(0),
                      (0.2 + 2 * rng.uniform()) * R.col(1), 0.05 + 0.5 * rng.uniform()};
    MjcfModel model;
    model.bodies = {MjcfBody{"rss", &box.mesh, {rss}, Transform{}, 1000.0}};
    const std::string path = d.file("rss" + std::to_string(trial) + ".xml");
    ASSERT_TRUE(writeMjcf(path, model).ok());
    const auto mj = loadMujoco(path);
    ASSERT_TRUE(mj->ok()) << mj->error;
    ASSERT_EQ(mj->m->ngeom, 6);
    const Aabb bounds = ssvBounds(rss);
    int inside = 0, outside = 0;
    for (int k = 0; k < 4000; ++k) {
      const Vec3 x = bounds.min + (bounds.max - bounds.min).cwiseProduct(Vec3(rng.uniform(), rng.uniform(), rng.uniform())) * 1.2 -
                     0.1 * (bounds.max - bounds.min);
      const double sd = signedDistance(SSV(rss), x);
      if (std::abs(sd) < 1e-9) continue;  // on the surface: rounding decides
      const bool in = sd < 0;
      EXPECT_EQ(insideMujocoGeoms(mj->m, x), in) << "trial " << trial << " point " << x.transpose() << " sd " << sd;
      (in ? inside : outside) += 1;
    }
    EXPECT_GT(inside, 400);
    EXPECT_GT(outside, 400);
  }
}

TEST(WriteMjcf, MassAndInertiaOfTheMesh) {
  test::TempDir d;
  const RotatedBox box;
  const double density = 750.0;
  MjcfModel model;
  model.bodies = {MjcfBody{"box", &box.mesh, {PointSSV{Vec3::Zero(), 0.5}}, Transform{}, density}};
  const std::string path = d.file("box.xml");
  ASSERT_TRUE(writeMjcf(path, model).ok());
  const auto mj = loadMujoco(path);
  ASSERT_TRUE(mj->ok()) << mj->error;
  EXPECT_TRUE(mujocoWarnings().empty());
  const mjModel* m = mj->m;
  // hand: a 2 × 4 × 1 box, mass ρ·8, I = m/12 (b² + c², a² + c², a² + b²) in its own axes
  const double mass = density * 8.0;
  const Vec3 diag = mass / 12.0 * Vec3(16 + 1, 4 + 1, 4 + 16);
  const Mat3 expected = box.R * diag.asDiagonal() * box.R.transpose();
  EXPECT_LT(rel(m->body_mass[1], mass), 1e-9);
  EXPECT_LT(relVec(Vec3(m->body_ipos[3], m->body_ipos[4], m->body_ipos[5]), box.c), 1e-9);
  const mjtNum* q = m->body_iquat + 4;
  const Mat3 Ri = Quat(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  const Mat3 I = Ri * Vec3(m->body_inertia[3], m->body_inertia[4], m->body_inertia[5]).asDiagonal() * Ri.transpose();
  EXPECT_LT((I - expected).norm() / expected.norm(), 1e-9) << I << "\n" << expected;
}

TEST(WriteMjcf, SceneWithGroundWallsAndFreeBodiesSharesOneMesh) {
  test::TempDir d;
  const TriangleMesh ball = test::sphereMesh(0.5, 3);
  MjcfModel model;
  model.name = "two";
  model.ground = true;
  model.freeJoints = true;
  model.timestep = 1.0 / 240.0;
  model.friction = 0.25;
  model.nconmax = 100, model.njmax = 400;
  model.walls.push_back(MjcfBox{Vec3(3, 0.25, 2), Transform{Mat3::Identity(), Vec3(0, 3.25, 2)}});
  Transform up{Eigen::AngleAxisd(0.3, Vec3::UnitX()).toRotationMatrix(), Vec3(0, 0, 2)};
  model.bodies = {MjcfBody{"b", &ball, {PointSSV{Vec3::Zero(), 0.5}}, Transform{Mat3::Identity(), Vec3(0, 0, 0.6)}, 1000},
                  MjcfBody{"b", &ball, {PointSSV{Vec3::Zero(), 0.5}}, up, 1000}};
  const std::string path = d.file("two.xml");
  Result<MjcfResult> res = writeMjcf(path, model);
  ASSERT_TRUE(res.ok()) << res.error();
  EXPECT_EQ(res->meshPaths.size(), 1u);  // one distinct mesh
  const auto mj = loadMujoco(path);
  ASSERT_TRUE(mj->ok()) << mj->error;
  EXPECT_TRUE(mujocoWarnings().empty());
  const mjModel* m = mj->m;
  EXPECT_EQ(m->nbody, 3);
  EXPECT_EQ(m->njnt, 2);
  EXPECT_EQ(m->jnt_type[0], mjJNT_FREE);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 1.0 / 240.0);
  EXPECT_EQ(m->nconmax, 100);
  EXPECT_EQ(m->njmax, 400);
  EXPECT_DOUBLE_EQ(m->geom_friction[0], 0.25);
  EXPECT_EQ(m->geom_type[0], mjGEOM_PLANE);
  EXPECT_EQ(m->geom_type[1], mjGEOM_BOX);
  EXPECT_EQ(mj_name2id(m, mjOBJ_BODY, "b_1"), 2);  // repeated names made unique
  // the second body at its pose: xpos / xmat after mj_forward
  EXPECT_LT(relVec(Vec3(mj->d->xpos[6], mj->d->xpos[7], mj->d->xpos[8]), up.p), 1e-12);
  EXPECT_NEAR(mj->d->xmat[18 + 8], std::cos(0.3), 1e-12);
  // the ball rests on the ground after 1 s (r = 0.5 starting 0.1 m up)
  for (int i = 0; i < 240; ++i) mj_step(mj->m, mj->d);
  EXPECT_NEAR(mj->d->xpos[5], 0.5, 0.01);
  EXPECT_EQ(bench::mujocoDataWarnings(mj->d), 0);
}

TEST(WriteMjcf, RefusesOpenMeshAndUnwritablePathWithoutOutput) {
  test::TempDir d;
  TriangleMesh inward = test::cubeMesh(1.0);
  for (auto& t : inward.triangles) std::swap(t[1], t[2]);
  MjcfModel model;
  model.bodies = {MjcfBody{"in", &inward, {PointSSV{Vec3::Zero(), 0.5}}, Transform{}, 1000}};
  const std::string path = d.file("in.xml");
  Result<MjcfResult> res = writeMjcf(path, model);
  ASSERT_FALSE(res.ok());
  EXPECT_EQ(res.error().rfind(path + ": body 'in': mesh volume is -8", 0), 0u) << res.error();
  EXPECT_TRUE(std::filesystem::is_empty(d.path()));
  const TriangleMesh cube = test::cubeMesh(1.0);
  model.bodies[0].mesh = &cube;
  model.bodies[0].density = 0;
  res = writeMjcf(path, model);
  ASSERT_FALSE(res.ok());
  EXPECT_EQ(res.error(), path + ": body 'in': density must be > 0");
  model.bodies[0].density = 1000;
  const std::string bad = d.file("no/such/x.xml");
  res = writeMjcf(bad, model);
  ASSERT_FALSE(res.ok());
  EXPECT_NE(res.error().find("no/such"), std::string::npos) << res.error();
  EXPECT_TRUE(std::filesystem::is_empty(d.path()));
}

}  // namespace
}  // namespace ssv::io
