// glTF export (approx/io/src/gltf_export.cpp): the JSON structure of KHR_implicit_shapes /
// KHR_physics_rigid_bodies / SSV_rect_swept_sphere, shape placement (capsule Y axis onto the
// segment), axis and unit mapping, the RSS hull mesh, reading our own output back, and the
// Khronos glTF validator (when installed under tests/tools/node_modules).
#include "ssv/io/gltf_export.h"

#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <set>
#include <nlohmann/json.hpp>

#include "io_test_util.h"
#include "ssv/geometry/mass_properties.h"
#include "ssv/io/atomic_file.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/mesh_validate.h"

namespace ssv::io {
namespace {

using nlohmann::json;

json glbJson(const std::string& path) {
  const Result<std::string> bytes = readFile(path);
  EXPECT_TRUE(bytes.ok());
  const std::string& b = *bytes;
  EXPECT_GE(b.size(), 20u);
  EXPECT_EQ(b.substr(0, 4), "glTF");
  std::uint32_t version = 0, length = 0, jsonLength = 0;
  std::memcpy(&version, b.data() + 4, 4);
  std::memcpy(&length, b.data() + 8, 4);
  std::memcpy(&jsonLength, b.data() + 12, 4);
  EXPECT_EQ(version, 2u);
  EXPECT_EQ(length, b.size());
  EXPECT_EQ(b.substr(16, 4), "JSON");
  return json::parse(b.substr(20, jsonLength));
}

Vec3 rotate(const json& node, const Vec3& v) {
  if (!node.contains("rotation")) return v;
  const auto& q = node["rotation"];
  const Quat quat(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
  EXPECT_NEAR(quat.norm(), 1.0, 1e-12);
  return quat * v;
}

Vec3 translation(const json& node) {
  if (!node.contains("translation")) return Vec3::Zero();
  const auto& t = node["translation"];
  return Vec3(t[0].get<double>(), t[1].get<double>(), t[2].get<double>());
}

struct Scene {
  TriangleMesh cube = test::cubeMesh(1.0);
  std::vector<GltfBody> bodies;
  Scene() {
    GltfBody a;
    a.name = "a";
    a.mesh = &cube;
    a.ssvs.push_back(PointSSV{Vec3(0.1, 0.2, 0.3), 0.5});
    a.ssvs.push_back(LineSSV{Vec3(1, 2, 3), Vec3(2, 4, 5), 0.3});
    a.ssvs.push_back(RectSSV{Vec3(-1, 0, 0), Vec3(2, 0, 0), Vec3(0, 0.6, 0.8), 0.2});
    a.ssvs.push_back(LineSSV{Vec3(4, 4, 4), Vec3(4, 4, 4), 0.25});  // degenerate: a sphere
    GltfBody b;
    b.name = "b";
    b.ssvs.push_back(PointSSV{Vec3(0, 0, 0), 0.0});  // zero radius: raised to the minimum
    bodies = {a, b};
  }
};

TEST(WriteGltf, ExtensionStructureAndShapePlacement) {
  test::TempDir d;
  Scene s;
  GltfExportOptions opt;
  opt.mass = 3.0;
  const std::string path = d.file("out.glb");
  ASSERT_TRUE(writeGltf(path, s.bodies, opt).ok());
  const json j = glbJson(path);
  std::set<std::string> used(j["extensionsUsed"].begin(), j["extensionsUsed"].end());
  for (const char* e : {"KHR_implicit_shapes", "KHR_physics_rigid_bodies", "SSV_rect_swept_sphere"}) {
    EXPECT_TRUE(used.count(e)) << e;
  }
  EXPECT_FALSE(j.contains("extensionsRequired"));
  const json& shapes = j["extensions"]["KHR_implicit_shapes"]["shapes"];
  ASSERT_EQ(shapes.size(), 4u);  // sphere, capsule, sphere (degenerate line), sphere (body b)
  EXPECT_EQ(shapes[0]["type"], "sphere");
  EXPECT_EQ(shapes[0]["sphere"]["radius"], 0.5);
  EXPECT_EQ(shapes[1]["type"], "capsule");
  EXPECT_DOUBLE_EQ(shapes[1]["capsule"]["height"].get<double>(), 3.0);  // |(1,2,2)|
  EXPECT_EQ(shapes[1]["capsule"]["radiusTop"], 0.3);
  EXPECT_EQ(shapes[1]["capsule"]["radiusBottom"], 0.3);
  EXPECT_EQ(shapes[2]["type"], "sphere");
  EXPECT_EQ(shapes[3]["sphere"]["radius"], 1e-6);

  const json& nodes = j["nodes"];
  const json& scene = j["scenes"][j["scene"].get<int>()];
  ASSERT_EQ(scene["nodes"].size(), 2u);
  const json& bodyA = nodes[scene["nodes"][0].get<int>()];
  EXPECT_EQ(bodyA["name"], "a");
  EXPECT_TRUE(bodyA.contains("mesh"));
  EXPECT_EQ(bodyA["extensions"]["KHR_physics_rigid_bodies"]["motion"]["mass"], 3.0);
  ASSERT_EQ(bodyA["children"].size(), 4u);
  // sphere collider at the SSV centre
  const json& c0 = nodes[bodyA["children"][0].get<int>()];
  EXPECT_EQ(c0["extensions"]["KHR_physics_rigid_bodies"]["collider"]["geometry"]["shape"], 0);
  EXPECT_LT((translation(c0) - Vec3(0.1, 0.2, 0.3)).norm(), 1e-15);
  // capsule: node origin at the midpoint, local +Y along b - a
  const json& c1 = nodes[bodyA["children"][1].get<int>()];
  EXPECT_EQ(c1["extensions"]["KHR_physics_rigid_bodies"]["collider"]["geometry"]["shape"], 1);
  EXPECT_LT((translation(c1) - Vec3(1.5, 3, 4)).norm(), 1e-15);
  EXPECT_LT((rotate(c1, Vec3::UnitY()) - Vec3(1, 2, 2) / 3.0).norm(), 1e-12);
  // the capsule's cap centres land on a and b
  EXPECT_LT((translation(c1) + rotate(c1, Vec3(0, 1.5, 0)) - Vec3(2, 4, 5)).norm(), 1e-12);
  EXPECT_LT((translation(c1) + rotate(c1, Vec3(0, -1.5, 0)) - Vec3(1, 2, 3)).norm(), 1e-12);
  // RSS: vendor extension + convex hull fallback on a hidden child node
  const json& c2 = nodes[bodyA["children"][2].get<int>()];
  const json& geom = c2["extensions"]["KHR_physics_rigid_bodies"]["collider"]["geometry"];
  EXPECT_EQ(geom["convexHull"], true);
  EXPECT_FALSE(geom.contains("shape"));
  const json& vendor = geom["extensions"]["SSV_rect_swept_sphere"];
  EXPECT_DOUBLE_EQ(vendor["sizeX"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(vendor["sizeZ"].get<double>(), 1.0);
  EXPECT_EQ(vendor["radius"], 0.2);
  EXPECT_LT((translation(c2) - Vec3(0, 0.3, 0.4)).norm(), 1e-15);  // rectangle centre
  EXPECT_LT((rotate(c2, Vec3::UnitX()) - Vec3(1, 0, 0)).norm(), 1e-12);            // edge0
  EXPECT_LT((rotate(c2, Vec3::UnitZ()) - Vec3(0, 0.6, 0.8)).norm(), 1e-12);        // edge1
  EXPECT_LT((rotate(c2, Vec3::UnitY()) - Vec3(0, 0.8, -0.6)).norm(), 1e-12);       // normal
  const int hull = geom["node"].get<int>();
  ASSERT_EQ(c2["children"].size(), 1u);
  EXPECT_EQ(c2["children"][0].get<int>(), hull);
  EXPECT_EQ(nodes[hull]["extensions"]["KHR_node_visibility"]["visible"], false);
  EXPECT_TRUE(nodes[hull].contains("mesh"));
  // body b has no mesh and no mass... but a motion (dynamic body)
  const json& bodyB = nodes[scene["nodes"][1].get<int>()];
  EXPECT_FALSE(bodyB.contains("mesh"));
  EXPECT_TRUE(bodyB["extensions"]["KHR_physics_rigid_bodies"]["motion"].is_object());
  // nothing serialised as null anywhere
  std::function<void(const json&, const std::string&)> noNull = [&](const json& v, const std::string& at) {
    EXPECT_FALSE(v.is_null()) << at;
    if (v.is_structured()) {
      for (auto it = v.begin(); it != v.end(); ++it) noNull(*it, at + "/" + (v.is_object() ? it.key() : "#"));
    }
  };
  noNull(j, "");
}

TEST(WriteGltf, ReadsBackAsTheRenderMeshOnly) {
  test::TempDir d;
  Scene s;
  const std::string path = d.file("out.glb");
  ASSERT_TRUE(writeGltf(path, s.bodies).ok());
  const Result<TriangleMesh> m = readMesh(path);
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->numVertices(), 8);  // hidden RSS hull skipped; vertices welded
  EXPECT_EQ(m->numTriangles(), 12);
  EXPECT_NEAR(analyzeMesh(*m).volume, 8.0, 1e-12);
  const json j = glbJson(path);
  EXPECT_EQ(j["extensions"]["KHR_implicit_shapes"]["shapes"].size(), 4u);
  // no mass given: a dynamic body without mass (the engine computes it), and not null
  const json& motion = j["nodes"][0]["extensions"]["KHR_physics_rigid_bodies"]["motion"];
  ASSERT_TRUE(motion.is_object()) << motion.dump();
  EXPECT_FALSE(motion.contains("mass"));
  EXPECT_EQ(motion["isKinematic"], false);
}

TEST(WriteGltf, ZUpAndUnitScale) {
  test::TempDir d;
  const TriangleMesh cube = test::cubeMesh(1.0, Vec3(0, 0, 5));
  GltfBody body;
  body.name = "z";
  body.mesh = &cube;
  body.ssvs.push_back(LineSSV{Vec3(0, 0, 0), Vec3(0, 0, 100), 10});  // along +Z
  GltfExportOptions opt;
  opt.zUp = true;
  opt.unitScale = 0.01;  // centimetres
  const std::string path = d.file("z.glb");
  ASSERT_TRUE(writeGltf(path, {body}, opt).ok());
  const Result<TriangleMesh> m = readMesh(path);
  ASSERT_TRUE(m.ok());
  const Aabb b = m->bounds();
  EXPECT_LT((b.center() - Vec3(0, 0.05, 0)).norm(), 1e-7);  // z = 5 cm -> y = 0.05 m
  EXPECT_LT((b.extent() - Vec3(0.02, 0.02, 0.02)).norm(), 1e-7);
  EXPECT_GT(analyzeMesh(*m).volume, 0.0);  // the mapping is a rotation: still outward
  const json j = glbJson(path);
  const json& shape = j["extensions"]["KHR_implicit_shapes"]["shapes"][0];
  EXPECT_DOUBLE_EQ(shape["capsule"]["height"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(shape["capsule"]["radiusTop"].get<double>(), 0.1);
  const json& c = j["nodes"][j["nodes"][0]["children"][0].get<int>()];
  EXPECT_LT((translation(c) - Vec3(0, 0.5, 0)).norm(), 1e-12);
  // Z-up segment maps to glTF +Y: identity rotation
  EXPECT_LT((rotate(c, Vec3::UnitY()) - Vec3::UnitY()).norm(), 1e-12);
}

TEST(WriteGltf, Errors) {
  test::TempDir d;
  TriangleMesh bad = test::cubeMesh();
  bad.vertices[1].x() = std::nan("");
  GltfBody body;
  body.mesh = &bad;
  std::string p = d.file("bad.glb");
  Status s = writeGltf(p, {body});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().rfind(p + ": body 'body0' vertex 1 is not finite", 0), 0u) << s.error();
  EXPECT_FALSE(std::filesystem::exists(p));
  GltfExportOptions opt;
  opt.unitScale = 0;
  EXPECT_FALSE(writeGltf(p, {}, opt).ok());
  p = d.file("missing/dir/x.glb");
  s = writeGltf(p, Scene().bodies);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("cannot write"), std::string::npos);
}

Vec3 vec3(const json& a) { return Vec3(a[0].get<double>(), a[1].get<double>(), a[2].get<double>()); }

TEST(WriteGltf, MotionCarriesTheMassPropertiesOfTheMesh) {
  test::TempDir d;
  // a 2 × 4 × 1 box, rotated and moved: mass 8ρ, I = m/12 (b² + c², a² + c², a² + b²) in its axes
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 c(0.3, -0.2, 1.1);
  TriangleMesh mesh = test::cubeMesh(1.0);
  for (Vec3& v : mesh.vertices) v = R * Vec3(1, 2, 0.5).cwiseProduct(v) + c;
  GltfBody body;
  body.name = "box";
  body.mesh = &mesh;
  body.ssvs.push_back(PointSSV{c, 0.5});
  body.density = 750;
  for (const bool zUp : {false, true}) {
    GltfExportOptions opt;
    opt.zUp = zUp;
    opt.unitScale = zUp ? 2.0 : 1.0;  // lengths × 2: mass × 8, inertia × 32
    const std::string path = d.file("m.glb");
    ASSERT_TRUE(writeGltf(path, {body}, opt).ok());
    const json j = glbJson(path);
    const json& motion = j["nodes"][0]["extensions"]["KHR_physics_rigid_bodies"]["motion"];
    Mat3 C = Mat3::Identity();
    if (zUp) C << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    const double s = opt.unitScale, mass = 750.0 * 8.0 * s * s * s;
    EXPECT_NEAR(motion["mass"].get<double>(), mass, 1e-9 * mass);
    EXPECT_LT((vec3(motion["centerOfMass"]) - C * (s * c)).norm(), 1e-9);
    const auto& q = motion["inertiaOrientation"];
    const Mat3 axes = Quat(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(), q[2].get<double>()).toRotationMatrix();
    const Mat3 I = axes * vec3(motion["inertiaDiagonal"]).asDiagonal() * axes.transpose();
    const Mat3 expected = s * s * C * R * (mass / 12.0 * Vec3(17, 5, 20)).asDiagonal() * R.transpose() * C.transpose();
    EXPECT_LT((I - expected).norm() / expected.norm(), 1e-9) << I << "\n" << expected;
  }
  body.density = 0;  // no density: the engine computes the mass
  ASSERT_TRUE(writeGltf(d.file("n.glb"), {body}).ok());
  EXPECT_EQ(glbJson(d.file("n.glb"))["nodes"][0]["extensions"]["KHR_physics_rigid_bodies"]["motion"],
            json({{"isKinematic", false}}));
}

TEST(WriteGltf, StaticBoxesAreDrawnCollidersWithoutMotion) {
  test::TempDir d;
  Scene s;
  GltfExportOptions opt;
  opt.zUp = true;
  const Transform wallPose{Eigen::AngleAxisd(0.5, Vec3::UnitZ()).toRotationMatrix(), Vec3(0, 3.25, 2)};
  opt.statics = {GltfStaticBox{"ground", Vec3(5, 5, 0.5), Transform{Mat3::Identity(), Vec3(0, 0, -0.5)}},
                 GltfStaticBox{"wall0", Vec3(3, 0.25, 2), wallPose}};
  const std::string path = d.file("w.glb");
  ASSERT_TRUE(writeGltf(path, s.bodies, opt).ok());
  const json j = glbJson(path);
  const json& roots = j["scenes"][0]["nodes"];
  ASSERT_EQ(roots.size(), 4u);  // two bodies, then the statics
  const json& ground = j["nodes"][roots[2].get<int>()];
  const json& wall = j["nodes"][roots[3].get<int>()];
  EXPECT_EQ(ground["name"], "ground");
  EXPECT_TRUE(ground.contains("mesh"));
  EXPECT_FALSE(ground["extensions"]["KHR_physics_rigid_bodies"].contains("motion"));
  const json& shapes = j["extensions"]["KHR_implicit_shapes"]["shapes"];
  const json& gshape = shapes[ground["extensions"]["KHR_physics_rigid_bodies"]["collider"]["geometry"]["shape"].get<int>()];
  EXPECT_EQ(gshape["type"], "box");
  EXPECT_LT((vec3(gshape["box"]["size"]) - Vec3(10, 1, 10)).norm(), 1e-12);  // Y-up: z extent → y
  EXPECT_LT((translation(ground) - Vec3(0, -0.5, 0)).norm(), 1e-12);
  // the wall's box corner (3, 0.25, 2) lands where the Z-up pose puts it, mapped to Y-up
  const json& wshape = shapes[wall["extensions"]["KHR_physics_rigid_bodies"]["collider"]["geometry"]["shape"].get<int>()];
  const Vec3 half = 0.5 * vec3(wshape["box"]["size"]);
  Mat3 C;
  C << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  const Vec3 cornerZUp = wallPose.apply(Vec3(3, 0.25, 2));
  const Vec3 cornerLocalYUp = C * Vec3(3, 0.25, 2);
  EXPECT_LT((half - cornerLocalYUp.cwiseAbs()).norm(), 1e-12);
  EXPECT_LT((rotate(wall, cornerLocalYUp) + translation(wall) - C * cornerZUp).norm(), 1e-12);
}

TEST(WriteGltf, PassesKhronosValidator) {
  const std::string root = SSV_SOURCE_DIR;
  if (!std::filesystem::exists(root + "/tests/tools/node_modules/gltf-validator")) {
    GTEST_SKIP() << "gltf-validator not installed (examples/scripts/setup.sh installs it into "
                    "tests/tools/node_modules)";
  }
  if (std::system("node --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "node not found";
  test::TempDir d;
  Scene s;
  GltfExportOptions opt;
  opt.mass = 2.5;
  const std::string path = d.file("v.glb");
  ASSERT_TRUE(writeGltf(path, s.bodies, opt).ok());
  // a larger mesh too (32-bit indices)
  const TriangleMesh big = test::sphereMesh(1.0, 7);
  ASSERT_GT(big.numVertices(), 65535);
  GltfBody b;
  b.name = "big";
  b.mesh = &big;
  b.ssvs.push_back(RectSSV{Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 2), 0.5});
  b.density = 1000;  // the motion's mass properties
  const std::string bigPath = d.file("big.glb");
  opt.zUp = true;
  opt.mass = 0;
  opt.statics = {GltfStaticBox{"ground", Vec3(5, 5, 0.5), Transform{Mat3::Identity(), Vec3(0, 0, -0.5)}}};
  ASSERT_TRUE(writeGltf(bigPath, {b}, opt).ok());
  for (const std::string& f : {path, bigPath}) {
    const std::string report = d.file("report.json");
    const std::string cmd = "node " + root + "/tests/tools/validate_gltf.js " + f + " > " + report + " 2>&1";
    const int rc = std::system(cmd.c_str());
    const Result<std::string> out = readFile(report);
    EXPECT_EQ(rc, 0) << (out.ok() ? *out : std::string("(no output)"));
    if (out.ok()) {
      const json r = json::parse(*out, nullptr, false);
      ASSERT_FALSE(r.is_discarded()) << *out;
      EXPECT_EQ(r["numErrors"], 0) << *out;
      EXPECT_EQ(r["numWarnings"], 0) << *out;
    }
  }
}

}  // namespace
}  // namespace ssv::io
