// resolveAssetReference: what a reference inside an asset may reach (a regular file in the
// asset's folder) and what it may not (absolute paths, `..` or links leaving the folder,
// folders, devices, NUL bytes, files larger than declared).
#include "ssv/io/asset_path.h"

#include <gtest/gtest.h>

#include "io_test_util.h"

namespace ssv::io {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

// The refusal's text for `reference` in `folder` ("" when it is accepted).
std::string refusal(const std::string& folder, const std::string& reference,
                    std::uintmax_t maxBytes = UINTMAX_MAX) {
  const Result<fs::path> r = resolveAssetReference(folder, reference, maxBytes);
  return r.ok() ? std::string() : r.error();
}

TEST(ResolveAssetReference, AcceptsRegularFilesInsideTheFolderOnly) {
  TempDir d;
  d.write("a.bin", "12345");
  fs::create_directories(d.file("sub/data"));
  d.write("sub/b.bin", "xy");
  fs::create_directory_symlink("sub", d.file("inlink"));
  const fs::path a = fs::canonical(d.file("a.bin"));
  const Result<fs::path> r = resolveAssetReference(d.path(), "a.bin", 5);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(*r, a);
  EXPECT_EQ(*resolveAssetReference(d.path(), "sub/../a.bin"), a);
  const Result<fs::path> viaLink = resolveAssetReference(d.path(), "inlink/b.bin");
  ASSERT_TRUE(viaLink.ok()) << viaLink.error();
  EXPECT_EQ(*viaLink, fs::canonical(d.file("sub/b.bin")));
}

TEST(ResolveAssetReference, RefusesEverythingElse) {
  TempDir d;
  d.write("a.bin", "12345");
  fs::create_directories(d.file("data"));
  fs::create_directories(d.file("sub"));
  fs::create_symlink("/etc/hostname", d.file("host"));
  fs::create_directory_symlink("/etc", d.file("outdir"));
  fs::create_directory_symlink("..", d.file("up"));
  fs::create_symlink("/dev/zero", d.file("zero"));
  EXPECT_NE(refusal(d.path(), "a.bin", 4).find("has 5 bytes, more than the 4 declared"),
            std::string::npos);
  EXPECT_NE(refusal(d.path(), "data").find("is a folder"), std::string::npos);
  EXPECT_NE(refusal(d.path(), "missing.bin").find("does not exist"), std::string::npos);
  EXPECT_NE(refusal(d.path(), "../../../../../../etc/hostname").find("leaves the asset's folder"),
            std::string::npos);
  EXPECT_NE(refusal(d.path() + "/sub", "../a.bin").find("leaves the asset's folder"),
            std::string::npos);
  EXPECT_NE(refusal(d.path(), "/etc/hostname").find("is an absolute path"), std::string::npos);
  EXPECT_NE(refusal(d.path(), "host").find("leaves the asset's folder"), std::string::npos);
  EXPECT_NE(refusal(d.path(), "outdir/hostname").find("leaves"), std::string::npos);
  EXPECT_NE(refusal(d.path(), "up/etc/hostname").find("leaves"), std::string::npos);
  EXPECT_NE(refusal(d.path(), "zero").find("leaves"), std::string::npos);
  EXPECT_NE(refusal(d.path(), std::string("data\0:x", 7)).find("NUL"), std::string::npos);
  EXPECT_NE(refusal(d.path(), "").find("is empty"), std::string::npos);
  EXPECT_NE(refusal(d.file("nope"), "a.bin").find("cannot be resolved"), std::string::npos);
}

TEST(ResolveAssetReference, DevicesInsideTheFolderAreNotRegularFiles) {
  // The folder /dev itself: its devices are inside it, and still refused.
  EXPECT_NE(refusal("/dev", "zero").find("is not a regular file"), std::string::npos);
  EXPECT_NE(refusal("/dev", "urandom").find("is not a regular file"), std::string::npos);
}

TEST(ResolveReferencedMesh, InTheDocumentsFolderOrTheCurrentDirectoryOnly) {
  TempDir d;
  fs::create_directories(d.file("out"));
  d.write("out/m.off", "OFF");
  d.write("m.off", "OFF");
  const std::string folder = d.file("out");
  const fs::path inOut = fs::canonical(d.file("out/m.off"));
  EXPECT_EQ(*resolveReferencedMesh(folder, "m.off"), inOut);
  EXPECT_EQ(*resolveReferencedMesh(folder, inOut.string()), inOut);
  // The test's current directory (the build tree) holds neither /etc nor the temp folder.
  for (const std::string& bad : {std::string("../m.off"), d.file("m.off"),
                                 std::string("/etc/hostname"), std::string("/dev/zero")}) {
    const Result<fs::path> r = resolveReferencedMesh(folder, bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().rfind("'" + bad + "' ", 0), 0u) << r.error();
    EXPECT_NE(r.error().find("leaves the asset's folder"), std::string::npos) << r.error();
  }
}

TEST(IsInsideFolder, ComparesWholeComponents) {
  EXPECT_TRUE(isInsideFolder("/a/b", "/a/b/c"));
  EXPECT_TRUE(isInsideFolder("/a/b", "/a/b"));
  EXPECT_FALSE(isInsideFolder("/a/b", "/a/bc"));
  EXPECT_FALSE(isInsideFolder("/a/b", "/a"));
  EXPECT_TRUE(isInsideFolder("/", "/etc"));
}

}  // namespace
}  // namespace ssv::io
