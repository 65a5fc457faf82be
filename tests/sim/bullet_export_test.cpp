// `.bullet` export (sim/src/bullet_export.cpp): the bytes load back with Bullet's own
// btBulletWorldImporter (libBulletWorldImporter-float64) as one named btCompoundShape whose
// children are the expected btSphereShape / btCapsuleShape / btMultiSphereShape with the
// SSVs' radii, positions and axes; the bytes are deterministic; bad SSVs are refused.
#include "ssv/sim/bullet/file_export.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btMultiSphereShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletWorldImporter/btBulletWorldImporter.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "ssv/io/atomic_file.h"
#include "ssv/sim/bullet/convert.h"

namespace ssv::sim {
namespace {

std::vector<SSV> sampleBody() {
  return {PointSSV{Vec3(1.0, 2.0, 3.0), 0.5},
          LineSSV{Vec3(0.0, 0.0, 0.0), Vec3(0.0, 0.0, 2.0), 0.25},
          RectSSV{Vec3(0.0, 0.0, 1.0), Vec3(2.0, 0.0, 0.0), Vec3(0.0, 1.0, 0.0), 0.1},
          LineSSV{Vec3(-1.0, 0.0, 0.0), Vec3(-1.0, 0.0, 0.0), 0.3},  // zero length → sphere
          LineSSV{Vec3(1.0, 1.0, 1.0), Vec3(2.0, 3.0, 4.0), 0.05}};
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          (name + "_" + std::to_string(::getpid()) + ".bullet"))
      .string();
}

// Bullet's shape chunks (btConvexInternalShapeData, btPositionAndRadius, compound child
// transforms) store single-precision floats even in a double build: values round to float.
constexpr double kFloat = 1e-6;

void expectNear(const btVector3& got, const Vec3& want, const char* what) {
  EXPECT_NEAR(got.x(), want.x(), kFloat) << what;
  EXPECT_NEAR(got.y(), want.y(), kFloat) << what;
  EXPECT_NEAR(got.z(), want.z(), kFloat) << what;
}

TEST(BulletExport, LoadsBackWithBulletWorldImporter) {
  const std::vector<SSV> body = sampleBody();
  const Result<std::string> bytes = bulletFileBytes(body, "my_body");
  ASSERT_TRUE(bytes.ok()) << bytes.error();
  const std::string path = tempPath("ssv_bullet_export");
  ASSERT_TRUE(io::writeFileAtomic(path, *bytes).ok());

  btBulletWorldImporter importer(nullptr);  // no world: shapes only
  struct FreeImported {  // the importer owns what it created only until deleteAllData()
    btBulletWorldImporter& imp;
    ~FreeImported() { imp.deleteAllData(); }
  } freeImported{importer};
  ASSERT_TRUE(importer.loadFile(path.c_str()));
  std::filesystem::remove(path);
  btCompoundShape* compound = nullptr;
  int compounds = 0;
  for (int i = 0; i < importer.getNumCollisionShapes(); ++i) {
    btCollisionShape* s = importer.getCollisionShapeByIndex(i);
    if (s->getShapeType() == COMPOUND_SHAPE_PROXYTYPE) {
      compound = static_cast<btCompoundShape*>(s);
      ++compounds;
    }
  }
  ASSERT_EQ(compounds, 1);
  ASSERT_NE(compound, nullptr);
  const char* name = importer.getNameForPointer(compound);
  ASSERT_NE(name, nullptr);
  EXPECT_STREQ(name, "my_body");
  ASSERT_EQ(compound->getNumChildShapes(), 5);

  // 0: sphere of radius 0.5 at (1, 2, 3).
  ASSERT_EQ(compound->getChildShape(0)->getShapeType(), SPHERE_SHAPE_PROXYTYPE);
  EXPECT_NEAR(static_cast<btSphereShape*>(compound->getChildShape(0))->getRadius(), 0.5, kFloat);
  expectNear(compound->getChildTransform(0).getOrigin(), Vec3(1, 2, 3), "sphere centre");

  // 1: capsule r = 0.25, half height 1, centred at (0, 0, 1), local Y along world ±Z.
  ASSERT_EQ(compound->getChildShape(1)->getShapeType(), CAPSULE_SHAPE_PROXYTYPE);
  const auto* cap = static_cast<btCapsuleShape*>(compound->getChildShape(1));
  EXPECT_EQ(cap->getUpAxis(), 1);
  EXPECT_NEAR(cap->getRadius(), 0.25, kFloat);
  EXPECT_NEAR(cap->getHalfHeight(), 1.0, kFloat);
  expectNear(compound->getChildTransform(1).getOrigin(), Vec3(0, 0, 1), "capsule centre");
  const btVector3 axis = compound->getChildTransform(1).getBasis() * btVector3(0, 1, 0);
  EXPECT_NEAR(std::abs(axis.z()), 1.0, kFloat);

  // 2: multi-sphere = the rectangle's four corners, radius 0.1 each.
  ASSERT_EQ(compound->getChildShape(2)->getShapeType(), MULTI_SPHERE_SHAPE_PROXYTYPE);
  const auto* ms = static_cast<btMultiSphereShape*>(compound->getChildShape(2));
  ASSERT_EQ(ms->getSphereCount(), 4);
  const auto corners = std::get<RectSSV>(body[2]).corners();
  const btTransform& msXf = compound->getChildTransform(2);
  for (int i = 0; i < 4; ++i) {
    expectNear(msXf * ms->getSpherePosition(i), corners[static_cast<std::size_t>(i)], "corner");
    EXPECT_NEAR(ms->getSphereRadius(i), 0.1, kFloat);
  }

  // 3: the zero-length segment became a sphere at its point.
  ASSERT_EQ(compound->getChildShape(3)->getShapeType(), SPHERE_SHAPE_PROXYTYPE);
  EXPECT_NEAR(static_cast<btSphereShape*>(compound->getChildShape(3))->getRadius(), 0.3, kFloat);
  expectNear(compound->getChildTransform(3).getOrigin(), Vec3(-1, 0, 0), "degenerate capsule");

  // 4: an oblique capsule: both end points reproduced from centre ± half height · axis.
  ASSERT_EQ(compound->getChildShape(4)->getShapeType(), CAPSULE_SHAPE_PROXYTYPE);
  const auto* cap2 = static_cast<btCapsuleShape*>(compound->getChildShape(4));
  const btTransform& x4 = compound->getChildTransform(4);
  const btVector3 top = x4 * btVector3(0, cap2->getHalfHeight(), 0);
  const btVector3 bottom = x4 * btVector3(0, -cap2->getHalfHeight(), 0);
  expectNear(top, Vec3(2, 3, 4), "capsule end b");
  expectNear(bottom, Vec3(1, 1, 1), "capsule end a");
  EXPECT_NEAR(cap2->getRadius(), 0.05, kFloat);

  // The loaded compound's bounding box contains every SSV (sphere centre ± r etc.).
  btVector3 lo, hi;
  compound->getAabb(btTransform::getIdentity(), lo, hi);
  EXPECT_LE(lo.x(), -1.3 + kFloat);
  EXPECT_GE(hi.z(), 4.05 - kFloat);
  EXPECT_GE(hi.x(), 2.1 - kFloat);
  EXPECT_LE(lo.z(), -0.25 + kFloat);
}

TEST(BulletExport, BytesAreDeterministic) {
  const Result<std::string> a = bulletFileBytes(sampleBody(), "b");
  const Result<std::string> b = bulletFileBytes(sampleBody(), "b");
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(*a, *b);
  EXPECT_EQ(a->substr(0, 7), "BULLETd");  // Bullet's header: double precision
}

TEST(BulletExport, RefusesBadInput) {
  const Result<std::string> empty = bulletFileBytes({}, "x.bullet");
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error(), "x.bullet: no SSVs to export");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Result<std::string> bad =
      bulletFileBytes({PointSSV{Vec3(0, 0, 0), 1.0}, PointSSV{Vec3(nan, 0, 0), 1.0}}, "x.bullet");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("SSV 1"), std::string::npos) << bad.error();
  EXPECT_FALSE(bulletFileBytes({PointSSV{Vec3(0, 0, 0), -1.0}}, "x").ok());
}

}  // namespace
}  // namespace ssv::sim
