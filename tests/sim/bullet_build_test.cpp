// ssv/geometry/version.h records the Bullet build ssv::sim compiles against: its version and
// precision are those of the Bullet headers and library actually in use.
#include <gtest/gtest.h>

#include <LinearMath/btScalar.h>

#include <string>

#include "ssv/geometry/version.h"

namespace ssv {
namespace {

TEST(BulletBuild, VersionHeaderMatchesTheBulletInUse) {
  const int v = btGetVersion();  // e.g. 324
  EXPECT_EQ(std::string(kBulletVersion), std::to_string(v / 100) + "." + std::to_string(v % 100));
  EXPECT_EQ(std::string(kBulletBuild), "system");
  EXPECT_EQ(std::string(kBulletPrecision), btIsDoublePrecision() ? "double" : "single");
  EXPECT_EQ(std::string(kBulletPrecision), "double");
}

}  // namespace
}  // namespace ssv
