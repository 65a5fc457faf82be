// Batched SSV-set distances (ssv::python::setDistances, the engine of ssv.distance) against
// the scalar per-pair call (ssv::ssvDistance): SSV-pair evaluations per second per core.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "ssv/geometry/distance.h"
#include "ssv/geometry/random.h"
#include "ssv/python/batch_queries.h"

namespace {

// A mixed set of n SSVs (a third each of spheres, capsules, rectangles) within a unit box.
std::vector<ssv::SSV> mixedSet(int n, std::uint64_t seed) {
  ssv::Rng rng(seed);
  std::vector<ssv::SSV> out;
  for (int i = 0; i < n; ++i) {
    const ssv::Vec3 o(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5));
    const double r = rng.uniform(0.02, 0.1);
    if (i % 3 == 0) {
      out.push_back(ssv::PointSSV{o, r});
    } else if (i % 3 == 1) {
      out.push_back(
          ssv::LineSSV{o, o + ssv::Vec3(rng.uniform(0.1, 0.3), rng.uniform(-0.1, 0.1), 0.05), r});
    } else {
      out.push_back(ssv::RectSSV{o, ssv::Vec3(0.2, 0.0, 0.05), ssv::Vec3(0.0, 0.15, 0.0), r});
    }
  }
  return out;
}

std::vector<ssv::Transform> randomPoses(int n, std::uint64_t seed) {
  ssv::Rng rng(seed);
  std::vector<ssv::Transform> poses;
  for (int k = 0; k < n; ++k) {
    const double v[7] = {rng.uniform(-1, 1),
                         rng.uniform(-1, 1),
                         rng.uniform(-1, 1),
                         rng.uniform(-1, 1),
                         rng.uniform(-1, 1),
                         rng.uniform(-1, 1),
                         0.5};
    poses.push_back(ssv::python::poseFromXyzQuat(v));
  }
  return poses;
}

constexpr int kSsvs = 12;  // per set: a typical approximation
constexpr int kPoses = 4096;

// One thread: the batched call; the counter is SSV pairs per second of this thread's CPU time
// (per core, also on a machine shared with other processes).
void BM_BatchDistanceOneCore(benchmark::State& state) {
  const auto a = mixedSet(kSsvs, 1), b = mixedSet(kSsvs, 2);
  const auto poses = randomPoses(kPoses, 3);
  std::vector<ssv::python::SetDistance> out;
  for (auto _ : state) {
    ssv::python::setDistances(a, b, poses, 1, &out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["pairs_per_second_per_core"] = benchmark::Counter(
      double(state.iterations()) * kPoses * kSsvs * kSsvs, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BatchDistanceOneCore)->Unit(benchmark::kMillisecond);

// The scalar call per pair (transforming B's SSV every time), for comparison.
void BM_BatchDistanceScalarCall(benchmark::State& state) {
  const auto a = mixedSet(kSsvs, 1), b = mixedSet(kSsvs, 2);
  const auto poses = randomPoses(kPoses, 3);
  for (auto _ : state) {
    double sum = 0.0;
    for (const ssv::Transform& x : poses)
      for (const ssv::SSV& sa : a)
        for (const ssv::SSV& sb : b) sum += ssv::ssvDistance(sa, sb, x);
    benchmark::DoNotOptimize(sum);
  }
  state.counters["pairs_per_second_per_core"] = benchmark::Counter(
      double(state.iterations()) * kPoses * kSsvs * kSsvs, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BatchDistanceScalarCall)->Unit(benchmark::kMillisecond);

}  // namespace
