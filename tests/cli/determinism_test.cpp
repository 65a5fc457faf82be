// Determinism (issue 7): the `.ssv.json` of three real CGAL meshes (medial method) is byte-
// identical across runs and for 1 vs 2 worker threads, and the state of tori50 after 2,000
// fixed steps (FNV-1a state hash printed by `ssv simulate --json`) is identical across runs.
// Equality, not a stored hash: the approximation is still being tuned; the hashes are
// recorded as test properties (ctest --output-junit) for comparison between machines.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace ssv::clitest {
namespace {

std::string fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

class Determinism : public CliFixture {};

TEST_F(Determinism, SsvJsonIdenticalAcrossRunsAndThreadCounts) {
  const char* const meshes[] = {"cactus", "anchor", "couplingdown"};
  for (const char* name : meshes) {
    const std::string mesh = std::string(SSV_SOURCE_DIR) + "/data/meshes/" + name + ".off";
    if (!fs::exists(mesh)) GTEST_SKIP() << mesh << " missing (run cli/scripts/setup.sh)";
    std::string first;
    int k = 0;
    for (const char* threads : {"1", "2", "2"}) {
      const std::string out = path(std::string(name) + "_" + std::to_string(k++) + ".ssv.json");
      const CmdResult r = run("approximate " + mesh + " -o " + out +
                              " --method medial --grid 64 -q --threads " + threads);
      ASSERT_EQ(r.code, 0) << name << ": " << r.err;
      const std::string bytes = slurp(out);
      ASSERT_GT(bytes.size(), 100u);
      if (first.empty()) {
        first = bytes;
        RecordProperty(std::string(name) + "_ssv_json_fnv1a", fnv1a(bytes));
      } else {
        EXPECT_EQ(bytes, first) << name << " with " << threads << " threads differs";
      }
    }
  }
}

TEST_F(Determinism, Tori50StateAfter2000StepsIdenticalAcrossRuns) {
  std::string hash;
  for (int run_ = 0; run_ < 2; ++run_) {
    // 8.333 s at 240 Hz = ceil(1999.92) = 2,000 steps; no cache: both runs approximate.
    const CmdResult r = run("simulate tori50 --seconds 8.333 --hz 240 --json --quiet --cache ''");
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
    ASSERT_TRUE(j.is_object()) << r.out;
    EXPECT_EQ(j.at("steps").get<long long>(), 2000);
    const std::string h = j.at("state_hash").get<std::string>();
    ASSERT_EQ(h.size(), 16u);
    if (hash.empty()) {
      hash = h;
      RecordProperty("tori50_2000_steps_state_hash", h);
    } else {
      EXPECT_EQ(h, hash);
    }
  }
}

}  // namespace
}  // namespace ssv::clitest
