// BM_Approximate/<mesh>: the whole medial-axis approximation (segmentMedial at the balanced
// preset and default grid 128, then one SSV per region and the error) on real CGAL meshes.
// Counter peak_rss_mb = the process's peak resident set size (getrusage ru_maxrss) after the
// run; wall time is the benchmark's real time (use --benchmark_min_time / UseRealTime).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <string>

#include "ssv/approx/approximate.h"
#include "ssv/approx/medial_segmentation.h"
#include "ssv/io/mesh_io.h"

namespace {

void BM_Approximate(benchmark::State& state, const std::string& name) {
  const std::string path = std::string(SSV_SOURCE_DIR) + "/data/meshes/" + name + ".off";
  auto mesh = ssv::io::readMesh(path);
  if (!mesh.ok()) {
    state.SkipWithError(mesh.error().c_str());
    return;
  }
  const ssv::approx::MedialSegmentationOptions o =
      ssv::approx::medialPreset(ssv::approx::SegmentationLevel::kBalanced);
  int ssvs = 0;
  for (auto _ : state) {
    auto seg = ssv::approx::segmentMedial(*mesh, o);
    if (!seg.ok()) {
      state.SkipWithError(seg.error().c_str());
      return;
    }
    ssv::approx::ApproximateOptions ao;
    ao.method = ssv::approx::RegionMethod::kGiven;
    ao.givenRegions = seg->segmentation.triangleRegion;
    auto res = ssv::approx::approximate(*mesh, ao);
    if (!res.ok()) {
      state.SkipWithError(res.error().c_str());
      return;
    }
    ssvs = int(res->ssvs.size());
    benchmark::DoNotOptimize(res->error.epsilon);
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  state.counters["peak_rss_mb"] = double(ru.ru_maxrss) / 1024.0;
  state.counters["triangles"] = double(mesh->numTriangles());
  state.counters["ssvs"] = ssvs;
}

BENCHMARK_CAPTURE(BM_Approximate, bunny00, std::string("bunny00"))
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_Approximate, armadillo, std::string("armadillo"))
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_Approximate, elephant, std::string("elephant"))
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
