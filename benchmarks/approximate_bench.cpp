// BM_Approximate/<mesh>: the whole medial-axis approximation (approximate() with the medial
// method at the balanced preset and default grid 128: distance field, medial axis, growing,
// mapping, one SSV per region and the error) on real CGAL meshes, all cores.
// Counters: peak_rss_mb = peak resident set size of the process during this benchmark (Linux:
// the high-water mark VmHWM is reset through /proc/self/clear_refs before the run; elsewhere
// getrusage's ru_maxrss, the peak of the whole process so far); wall time is the real time.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "ssv/approx/approximate.h"
#include "ssv/approx/medial_segmentation.h"
#include "ssv/approx/sheets.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/io/mesh_io.h"

namespace {

// Resets the peak-RSS high-water mark (Linux ≥ 4.0); false when not available.
bool resetPeakRss() {
  std::ofstream f("/proc/self/clear_refs");
  if (!f) return false;
  f << "5";
  return bool(f);
}

// Peak RSS in MB: VmHWM when available, else ru_maxrss.
double peakRssMb() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      std::istringstream in(line.substr(6));
      double kb = 0.0;
      in >> kb;
      if (kb > 0.0) return kb / 1024.0;
    }
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_maxrss) / 1024.0;
}

void BM_Approximate(benchmark::State& state, const std::string& name, bool organic = false) {
  const std::string path = std::string(SSV_SOURCE_DIR) + "/data/meshes/" + name + ".off";
  auto mesh = ssv::io::readMesh(path);
  if (!mesh.ok()) {
    state.SkipWithError(mesh.error().c_str());
    return;
  }
  ssv::approx::ApproximateOptions ao;
  ao.method = ssv::approx::RegionMethod::kAuto;  // the default (medial on organic meshes)
  ao.medial = ssv::approx::medialPreset(ssv::approx::SegmentationLevel::kBalanced);
  ao.autoMethod.organic = organic;
  int ssvs = 0;
  double eps = 0.0;
  resetPeakRss();
  for (auto _ : state) {
    auto res = ssv::approx::approximate(*mesh, ao);
    if (!res.ok()) {
      state.SkipWithError(res.error().c_str());
      return;
    }
    ssvs = int(res->ssvs.size());
    eps = res->error.epsilon / res->error.bboxDiagonal;
    benchmark::DoNotOptimize(res->error.epsilon);
  }
  state.counters["peak_rss_mb"] = peakRssMb();
  state.counters["triangles"] = double(mesh->numTriangles());
  state.counters["ssvs"] = ssvs;
  state.counters["epsilon_over_diag"] = eps;
}

// A triangle soup of three parts in one mesh: an icosphere (`level` subdivisions) without its
// top cap (open), a torus of 400s × 420s quads overlapping it, and a flat 280s × 280s grid of
// quads beside them (a sheet): the winding-number path, the sheet path and the pipeline
// together. level 7, s = 1: 787,642 triangles.
ssv::TriangleMesh soup(int level, double s) {
  ssv::TriangleMesh m;
  const auto append = [&m](const ssv::TriangleMesh& part) {
    const int offset = m.numVertices();
    m.vertices.insert(m.vertices.end(), part.vertices.begin(), part.vertices.end());
    for (auto f : part.triangles) {
      for (int& v : f) v += offset;
      m.triangles.push_back(f);
    }
  };
  const ssv::TriangleMesh sphere = ssv::makeIcosphere(ssv::Vec3::Zero(), 1.0, level);
  ssv::TriangleMesh open;
  open.vertices = sphere.vertices;
  for (int t = 0; t < sphere.numTriangles(); ++t)
    if (sphere.triangleCentroid(t).z() < 0.8) open.triangles.push_back(sphere.triangles[size_t(t)]);
  append(open);
  ssv::TriangleMesh torus = ssv::makeTorus(1.2, 0.3, int(400 * s), int(420 * s));
  for (ssv::Vec3& v : torus.vertices) v.x() += 0.8;
  append(torus);
  ssv::TriangleMesh grid;
  const int n = int(280 * s);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      grid.vertices.emplace_back(3.0 + 2.0 * i / n, -1.0 + 2.0 * j / n, 0.0);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      grid.triangles.push_back({a, b, d});
      grid.triangles.push_back({a, d, c});
    }
  }
  append(grid);
  return m;
}

// BM_ApproximateSoup<size>: approximate() with the defaults on soup(level, s) (all cores);
// BM_ApproximateSoup800k is level 7, s = 1. The sizes show the peak memory's growth.
void BM_ApproximateSoupOf(benchmark::State& state, int level, double s) {
  const ssv::TriangleMesh mesh = soup(level, s);
  ssv::approx::ApproximateOptions ao;
  int ssvs = 0;
  double eps = 0.0;
  resetPeakRss();
  for (auto _ : state) {
    auto res = ssv::approx::approximate(mesh, ao);
    if (!res.ok()) {
      state.SkipWithError(res.error().c_str());
      return;
    }
    ssvs = int(res->ssvs.size());
    eps = res->error.unionError ? res->error.unionError->epsilon / res->error.bboxDiagonal : -1.0;
    benchmark::DoNotOptimize(res->error.epsilon);
  }
  state.counters["peak_rss_mb"] = peakRssMb();
  state.counters["triangles"] = double(mesh.numTriangles());
  state.counters["ssvs"] = ssvs;
  state.counters["union_epsilon_over_diag"] = eps;
}

// BM_SoupSheetTriangles: sheetTriangles (sheets.h) on the 800k soup, the first stage of its
// approximation: one or two generalized-winding-number queries per triangle half the minimum
// thickness off its centroid (all cores).
void BM_SoupSheetTriangles(benchmark::State& state) {
  const ssv::TriangleMesh mesh = soup(7, 1.0);
  std::size_t sheets = 0;
  for (auto _ : state) {
    const std::vector<char> sheet = ssv::approx::sheetTriangles(mesh, {});
    sheets = std::size_t(std::count(sheet.begin(), sheet.end(), char(1)));
  }
  state.counters["sheet_triangles"] = double(sheets);
}
BENCHMARK(BM_SoupSheetTriangles)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

BENCHMARK_CAPTURE(BM_Approximate, bunny00, std::string("bunny00"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
// BM_Approximate/bunny00_organic: the same with AutoMethodOptions::organic (the medial result
// edited against the union error; `ssv approximate --organic-edit`).
BENCHMARK_CAPTURE(BM_Approximate, bunny00_organic, std::string("bunny00"), true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Approximate, armadillo, std::string("armadillo"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Approximate, elephant, std::string("elephant"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
void BM_ApproximateSoup800k(benchmark::State& state) { BM_ApproximateSoupOf(state, 7, 1.0); }
BENCHMARK(BM_ApproximateSoup800k)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_ApproximateSoupOf, 197k, 6, 0.5)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_ApproximateSoupOf, 543k, 7, 0.71)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
