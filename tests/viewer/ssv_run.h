#pragma once
// Shared by the window tests: run the built `ssv` (SSV_EXE) and a per-test scratch folder.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace ssv::viewer::test {

/// Runs `ssv ARGS` (stderr discarded; stdout too when `quiet`); returns the shell's status.
inline int runSsv(const std::string& args, bool quiet = false) {
  const std::string cmd = std::string(SSV_EXE) + " " + args + " 2>/dev/null" + (quiet ? " >/dev/null" : "");
  return std::system(cmd.c_str());
}

/// TempDir()/name/ (created), with a trailing slash.
inline std::string scratchDir(const std::string& name) {
  const std::string d = testing::TempDir() + name + "/";
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace ssv::viewer::test
