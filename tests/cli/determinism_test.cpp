// Determinism: the `.ssv.json` of three real CGAL meshes (medial method) is byte-
// identical across runs and for 1 vs 2 worker threads, and the state of tori50 after 2,000
// fixed steps (FNV-1a state hash printed by `ssv simulate --json`) is identical across runs
// and for 1 vs 2 narrow-phase threads.
// The Release build (g++ -O3, the README's build) also holds the expected hashes: a change that
// moves them (a new approximation version, a solver setting) must update them here, on purpose.
// Under the sanitizers (clang, other code generation) the hashes legitimately differ, and the
// runs are ~20x slower: there the test compares runs only, on one mesh and 240 steps, and the
// second tori50 run reads the first one's cached SSVs.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <iterator>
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

#ifdef SSV_SANITIZED
constexpr bool kHoldHashes = false;
#else
constexpr bool kHoldHashes = true;
#endif

/// Expected FNV-1a hashes of the Release build (printed on mismatch; update deliberately).
struct Expected {
  const char* mesh;
  const char* ssvJsonHash;
};
// The `.ssv.json` hashes of the current pipeline (kApproximationVersion); a change that moves
// one updates it here and says why in its commit message.
constexpr Expected kExpectedSsvJson[] = {{"cactus", "da85fed0e59f5639"},
                                         {"anchor", "bd3d54c30fd1b039"},
                                         {"couplingdown", "b480275ba05279d8"}};
// tori50's state hash after 2,000 steps with the default world options (sleeping on: the stack
// is asleep by then; the margin for coming hits off). Per Bullet build: the thread-safe one
// (SSV_BULLET=source, Bullet's parallel world) and Debian's libbullet-dev (SSV_BULLET=system).
#if SSV_BULLET_THREADSAFE
constexpr const char* kExpectedTori50Hash = "6f593d58351ddeb1";
#else
constexpr const char* kExpectedTori50Hash = "2cfc3083d20fe2fa";
#endif

class Determinism : public CliFixture {};

TEST_F(Determinism, SsvJsonIdenticalAcrossRunsAndThreadCounts) {
  const size_t meshCount = kHoldHashes ? std::size(kExpectedSsvJson) : 1;
  for (size_t m = 0; m < meshCount; ++m) {
    const char* name = kExpectedSsvJson[m].mesh;
    // Relative to the source root (the cwd of run()): the .ssv.json records the path as given,
    // and the held hash must not depend on where the checkout lives.
    const std::string mesh = std::string("data/meshes/") + name + ".off";
    if (!fs::exists(std::string(SSV_SOURCE_DIR) + "/" + mesh)) {
      GTEST_SKIP() << mesh << " missing (run examples/scripts/setup.sh)";
    }
    std::string first;
    // Threads per run: 1, 2, and 2 again (the repeat only in the Release run).
    const char* const threadCounts[] = {"1", "2", "2"};
    const int runs = kHoldHashes ? 3 : 2;
    for (int i = 0; i < runs; ++i) {
      const char* threads = threadCounts[i];
      const std::string out = path(std::string(name) + "_" + std::to_string(i) + ".ssv.json");
      const CmdResult r = run("approximate " + mesh + " -o " + out + " --grid 64 -q --threads " +
                              threads);  // the default method (auto)
      ASSERT_EQ(r.code, 0) << name << ": " << r.err;
      const std::string bytes = slurp(out);
      ASSERT_GT(bytes.size(), 100u);
      if (first.empty()) {
        first = bytes;
        const std::string h = fnv1a(bytes);
        RecordProperty(std::string(name) + "_ssv_json_fnv1a", h);
        if (kHoldHashes) {
          EXPECT_EQ(h, kExpectedSsvJson[m].ssvJsonHash) << name << ".ssv.json changed";
        }
      } else {
        EXPECT_EQ(bytes, first) << name << " with " << threads << " threads differs";
      }
    }
  }
}

// The two runs use 1 and 2 threads of the step (--threads): the state must not depend on it.
TEST_F(Determinism, Tori50StateAfter2000StepsIdenticalAcrossRunsAndThreadCounts) {
  std::string hash;
  // 8.333 s at 240 Hz = ceil(1999.92) = 2,000 steps (240 under the sanitizers).
  const long long steps = kHoldHashes ? 2000 : 240;
  const std::string seconds = kHoldHashes ? "8.333" : "1";
  // Release: no cache, both runs approximate. Under the sanitizers the torus approximation
  // takes over a minute, so the first run approximates into an empty cache folder and the
  // second reads it back (the simulation and the cache's round trip are what is compared; the
  // approximation's own run-to-run determinism is the test above, on cactus).
  const std::string cache = kHoldHashes ? std::string("''") : path("cache");
  for (int run_ = 0; run_ < 2; ++run_) {
    const CmdResult r = run("simulate tori50 --seconds " + seconds + " --threads " +
                            std::to_string(run_ + 1) + " --hz 240 --json --quiet --cache " + cache);
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
    ASSERT_TRUE(j.is_object()) << r.out;
    EXPECT_EQ(j.at("steps").get<long long>(), steps);
    const int threads = j.at("threads").get<int>();
    EXPECT_TRUE(threads >= 1 && threads <= run_ + 1) << threads;  // at most the cores
    const std::string h = j.at("state_hash").get<std::string>();
    ASSERT_EQ(h.size(), 16u);
    if (hash.empty()) {
      hash = h;
      RecordProperty("tori50_state_hash", h);
      if (kHoldHashes) {
        EXPECT_EQ(h, kExpectedTori50Hash) << "tori50 state after 2,000 steps changed";
      }
    } else {
      EXPECT_EQ(h, hash);
    }
  }
}

}  // namespace
}  // namespace ssv::clitest
