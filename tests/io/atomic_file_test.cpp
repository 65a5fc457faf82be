// Atomic output and whole-file input (approx/io/src/atomic_file.cpp).
#include "ssv/io/atomic_file.h"

#include <gtest/gtest.h>

#include "io_test_util.h"

namespace ssv::io {
namespace {

int filesIn(const std::string& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) n += e.is_regular_file() ? 1 : 0;
  return n;
}

TEST(AtomicFile, WritesReplacesAndLeavesNoTemporaries) {
  test::TempDir d;
  const std::string p = d.file("out.bin");
  const std::string bytes("a\0b\xff\n", 5);
  ASSERT_TRUE(writeFileAtomic(p, bytes).ok());
  Result<std::string> r = readFile(p);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(*r, bytes);
  ASSERT_TRUE(writeFileAtomic(p, "second").ok());
  EXPECT_EQ(*readFile(p), "second");
  ASSERT_TRUE(writeFileAtomic(p, "").ok());
  EXPECT_EQ(*readFile(p), "");
  EXPECT_EQ(filesIn(d.path()), 1);
}

TEST(AtomicFile, ErrorsNameThePathAndKeepTheOldFile) {
  test::TempDir d;
  const std::string p = d.file("keep.txt");
  ASSERT_TRUE(writeFileAtomic(p, "old").ok());
  const Status s = writeFileAtomic(d.file("no/such/dir/x.txt"), "x");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().rfind(d.file("no/such/dir/x.txt") + ": cannot write (", 0), 0u) << s.error();
  // Replacing a directory fails; nothing is left behind.
  std::filesystem::create_directory(d.file("adir"));
  std::filesystem::create_directory(d.file("adir/inner"));
  EXPECT_FALSE(writeFileAtomic(d.file("adir"), "x").ok());
  EXPECT_EQ(filesIn(d.path()), 1);
  EXPECT_EQ(*readFile(p), "old");
  const Result<std::string> r = readFile(d.file("missing"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("missing: cannot open (No such file or directory)"), std::string::npos);
  EXPECT_NE(readFile(d.path()).error().find("is a directory"), std::string::npos);
}

}  // namespace
}  // namespace ssv::io
