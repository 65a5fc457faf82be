// ssv/geometry/version.h records the Bullet build ssv::sim compiles against: its version,
// precision and thread safety are those of the Bullet headers and library actually in use.
#include <gtest/gtest.h>

#include <LinearMath/btScalar.h>
#include <LinearMath/btThreads.h>

#include <memory>
#include <string>

#include "ssv/geometry/version.h"

namespace ssv {
namespace {

TEST(BulletBuild, VersionHeaderMatchesTheBulletInUse) {
  const int v = btGetVersion();  // e.g. 324
  EXPECT_EQ(std::string(kBulletVersion), std::to_string(v / 100) + "." + std::to_string(v % 100));
  EXPECT_EQ(std::string(kBulletPrecision), btIsDoublePrecision() ? "double" : "single");
  EXPECT_EQ(std::string(kBulletPrecision), "double");
}

TEST(BulletBuild, ThreadSafetyIsThatOfTheLinkedLibrary) {
  // Bullet's library returns a default task scheduler only when compiled with BT_THREADSAFE.
  const std::unique_ptr<btITaskScheduler> scheduler(btCreateDefaultTaskScheduler());
  EXPECT_EQ(kBulletThreadSafe, scheduler != nullptr);
  // The headers this test compiles with agree with the library.
#if BT_THREADSAFE
  EXPECT_TRUE(kBulletThreadSafe);
#else
  EXPECT_FALSE(kBulletThreadSafe);
#endif
  // The source build (Debian's source package built by the toolkit) is the thread-safe one.
  EXPECT_EQ(std::string(kBulletBuild), kBulletThreadSafe ? "source" : "system");
}

}  // namespace
}  // namespace ssv
