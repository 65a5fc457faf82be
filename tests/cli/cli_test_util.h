#pragma once
// Helpers of the command-line tests: run the built `ssv` (SSV_EXE) with stdout/stderr captured,
// a fresh temporary folder per test, small mesh writers, file listing.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ssv/geometry/triangle_mesh.h"

namespace ssv::clitest {

namespace fs = std::filesystem;

struct CmdResult {
  int code = -1;        ///< exit code; -1 when killed by a signal (a crash)
  int signal = 0;       ///< the signal when killed
  std::string out, err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void spit(const fs::path& p, const std::string& bytes) {
  std::ofstream o(p, std::ios::binary);
  o << bytes;
}

inline int lineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

inline std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

/// OFF text of a mesh (17 significant digits: exact round trip).
inline std::string offText(const TriangleMesh& m) {
  std::ostringstream o;
  o.precision(17);
  o << "OFF\n" << m.numVertices() << " " << m.numTriangles() << " 0\n";
  for (const auto& v : m.vertices) o << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& f : m.triangles) o << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  return o.str();
}

/// A test fixture with its own empty folder (removed afterwards).
class CliFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("ssv_") + info->test_suite_name() + "_" +
                                        info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::create_directories(dir_ / "logs");
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  /// Runs `ssv ARGS` (ARGS is shell text) with cwd = the source root.
  CmdResult run(const std::string& args) const {
    const fs::path out = dir_ / "logs" / "stdout.txt";
    const fs::path err = dir_ / "logs" / "stderr.txt";
    const std::string cmd =
        std::string(SSV_EXE) + " " + args + " >" + out.string() + " 2>" + err.string();
    const int status = std::system(cmd.c_str());
    CmdResult r;
    if (WIFEXITED(status)) {
      r.code = WEXITSTATUS(status);
      // The shell reports a child killed by a signal as 128 + signal.
      if (r.code > 128) {
        r.signal = r.code - 128;
        r.code = -1;
      }
    } else {
      r.signal = WIFSIGNALED(status) ? WTERMSIG(status) : -1;
    }
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }

  /// Files in the test folder (not logs/), sorted.
  std::vector<std::string> files(const std::string& sub = "") const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_ / sub)) {
      if (e.path().filename() == "logs") continue;
      out.push_back(e.path().filename().string());
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  fs::path dir_;
};

}  // namespace ssv::clitest
