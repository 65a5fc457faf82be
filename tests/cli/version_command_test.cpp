// `ssv --version`: three lines — the toolkit version, the .ssv.json format version (the one
// `ssv approximate` writes) and the Bullet build — and exit 0.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_test_util.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/geometry/version.h"

namespace ssv::clitest {
namespace {

class VersionCommand : public CliFixture {};

TEST_F(VersionCommand, PrintsToolkitFormatAndBulletBuild) {
  const CmdResult r = run("--version");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::vector<std::string> l = lines(r.out);
  ASSERT_EQ(l.size(), 3u) << r.out;
  EXPECT_EQ(l[0], std::string("ssv ") + kToolkitVersion);
  EXPECT_EQ(l[1], ".ssv.json format 2");
  // The Bullet line names the build FindSSVBullet.cmake found (SSV_BULLET_DESCRIPTION).
  EXPECT_EQ(l[2], SSV_BULLET_DESCRIPTION);
  EXPECT_TRUE(l[2] == "Bullet 3.24 source thread-safe double" ||
              l[2] == "Bullet 3.24 system double")
      << l[2];
  // MAJOR.MINOR.PATCH, the same numbers as the integer constants.
  EXPECT_EQ(std::string(kToolkitVersion), std::to_string(kToolkitVersionMajor) + "." +
                                              std::to_string(kToolkitVersionMinor) + "." +
                                              std::to_string(kToolkitVersionPatch));
}

TEST_F(VersionCommand, FormatVersionIsTheOneApproximateWrites) {
  spit(path("torus.off"), offText(makeTorus(1.0, 0.25, 24, 12)));
  const CmdResult a =
      run("approximate " + path("torus.off") + " -o " + path("torus.ssv.json") + " --quiet");
  ASSERT_EQ(a.code, 0) << a.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(path("torus.ssv.json")));
  const CmdResult v = run("--version");
  ASSERT_EQ(v.code, 0);
  EXPECT_EQ(lines(v.out).at(1), ".ssv.json format " + std::to_string(j.at("version").get<int>()));
}

TEST_F(VersionCommand, HelpListsTheFlag) {
  const CmdResult r = run("--help");
  ASSERT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--version"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace ssv::clitest
