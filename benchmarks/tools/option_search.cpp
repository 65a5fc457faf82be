// ssv_option_search: seeded random search over the medial pipeline's options on one mesh, to
// see which (ε/diag, IoU) pairs the method can reach at all (docs/results.md). Each
// configuration draws the region-growing thresholds (ε, γ, α, β), the surface clean-up, the
// merging by error, grid, separation angle and the fit's type and medial-prior options from
// fixed ranges, runs approximate() with at most 20 SSVs and prints one TSV row; at the end the
// least ε/diag found at each IoU floor. Deterministic for a seed (the configurations and the
// pipeline both are). Progress on stderr.
//
//   ssv_option_search MESH [--configs N (100)] [--seed S (1)] [--threads T (0 = all cores)]
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "ssv/approx/approximate.h"
#include "ssv/approx/medial_segmentation.h"
#include "ssv/geometry/random.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/mesh_validate.h"

namespace {

struct Row {
  int ssvs = 0;
  double eps = 0.0, eps1 = 0.0, eps2 = 0.0, iou = 0.0;
};

/// The command line.
struct SearchArgs {
  std::string path;
  long configs = 100, seed = 1, threads = 0;
};

/// Parses the command line into `a`: −1 to go on, else the exit code (0 after --help, 2 with a
/// one-line message for a bad command line).
int parseArgs(int argc, char** argv, SearchArgs& a) {
  CLI::App app{"Seeded random search over the medial pipeline's options on one mesh.",
               "ssv_option_search"};
  app.add_option("mesh", a.path, "input mesh (OFF, OBJ, STL, PLY, glTF/GLB)")->required();
  app.add_option("--configs", a.configs, "configurations to try (100)")
      ->check(CLI::Range(1L, 1000000L));
  app.add_option("--seed", a.seed, "seed of the configurations (1)")
      ->check(CLI::Range(0L, 1000000L));
  app.add_option("--threads", a.threads, "worker threads (0 = all cores; same rows)")
      ->check(CLI::Range(0L, 1024L));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app.help().c_str());
    return 0;
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    for (char& c : what)
      if (c == '\n' || c == '\r') c = ' ';
    std::fprintf(stderr, "ssv_option_search: %s (run 'ssv_option_search --help')\n", what.c_str());
    return 2;
  }
  return -1;
}

/// One configuration drawn from `rng` (always in the same order of draws, so a seed gives the
/// same configurations): ranges around the presets (tight … coarse and beyond), all relative to
/// the bbox diagonal; at most 20 SSVs; IoU measured.
ssv::approx::ApproximateOptions drawConfig(ssv::Rng& rng, int threads) {
  using namespace ssv;
  auto logUniform = [&](double a, double b) { return a * std::pow(b / a, rng.uniform(0.0, 1.0)); };
  approx::ApproximateOptions o;
  o.error.computeIoU = true;
  approx::MedialSegmentationOptions& m = o.medial;
  m.threads = threads;
  approx::RegionGrowingOptions& g = m.growing;
  g.epsilon = logUniform(0.004, 0.03);
  g.gamma = logUniform(0.008, 0.06);
  g.alpha = rng.uniform(0.2, 0.7);
  g.beta = logUniform(0.006, 0.05);
  m.minRegionArea = logUniform(0.002, 0.05);
  m.smoothingPasses = int(rng.below(4));
  m.levelMaxSSVs = 20;
  m.mergeByError = rng.uniform(0.0, 1.0) < 0.8;
  m.mergeIncrease = logUniform(0.0005, 0.005);
  const int grids[] = {96, 128, 160};
  m.grid = grids[rng.below(3)];
  m.separationAngleDeg = rng.uniform(40.0, 85.0);
  o.fit.similarityRatio = rng.uniform(0.35, 0.7);
  const double tolerance = logUniform(0.05, 3.0);
  o.fit.medialTolerance =
      rng.uniform(0.0, 1.0) < 0.15 ? std::numeric_limits<double>::infinity() : tolerance;
  const double ratio = rng.uniform(0.0, 0.8);
  o.fit.medialMinRadiusRatio = rng.uniform(0.0, 1.0) < 0.3 ? 0.0 : ratio;
  const double band = rng.uniform(0.5, 2.0);
  o.fit.medialCoreBand = rng.uniform(0.0, 1.0) < 0.3 ? 0.0 : band;
  m.fit = o.fit;
  return o;
}

/// The TSV row of configuration `c`: its result and the options drawn.
void printRow(long c, const Row& row, const ssv::approx::ApproximateOptions& o) {
  const ssv::approx::MedialSegmentationOptions& m = o.medial;
  const ssv::approx::RegionGrowingOptions& g = m.growing;
  std::printf(
      "%ld\t%d\t%.5f\t%.5f\t%.5f\t%.4f\t%.5f\t%.5f\t%.3f\t%.5f\t%.5f\t%d\t%d\t%.5f\t%d\t%.2f\t%."
      "3f\t%.3f\t%.3f\t%.3f\n",
      c, row.ssvs, row.eps, row.eps1, row.eps2, row.iou, g.epsilon, g.gamma, g.alpha, g.beta,
      m.minRegionArea, m.smoothingPasses, int(m.mergeByError), m.mergeIncrease, m.grid,
      m.separationAngleDeg, o.fit.similarityRatio, o.fit.medialTolerance,
      o.fit.medialMinRadiusRatio, o.fit.medialCoreBand);
  std::fflush(stdout);
}

/// The least ε/diag among the configurations reaching each IoU floor (stderr).
void printSummary(const std::vector<Row>& rows) {
  for (double floor : {0.0, 0.4, 0.5, 0.6, 0.7, 0.8}) {
    const Row* best = nullptr;
    for (const Row& r : rows)
      if (r.iou >= floor && (!best || r.eps < best->eps)) best = &r;
    if (best)
      std::fprintf(stderr,
                   "ssv_option_search: IoU >= %.1f: least eps/diag %.3f %% (%d SSVs, IoU %.3f)\n",
                   floor, 100.0 * best->eps, best->ssvs, best->iou);
    else
      std::fprintf(stderr, "ssv_option_search: IoU >= %.1f: none of %zu configurations\n", floor,
                   rows.size());
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ssv;
  SearchArgs a;
  if (const int rc = parseArgs(argc, argv, a); rc >= 0) return rc;
  auto read = io::readMesh(a.path);
  if (!read) {
    std::fprintf(stderr, "ssv_option_search: %s\n", read.error().c_str());
    return 1;
  }
  auto prepared = io::prepareMesh(read.value(), a.path);
  if (!prepared) {
    std::fprintf(stderr, "ssv_option_search: %s\n", prepared.error().c_str());
    return 1;
  }
  const TriangleMesh& mesh = prepared->mesh;
  const double diag = prepared->report.bboxDiagonal;

  Rng rng{static_cast<std::uint64_t>(a.seed)};
  std::printf(
      "config\tssvs\teps_over_diag\teps1_over_diag\teps2_over_"
      "diag\tiou\tepsilon\tgamma\talpha\tbeta"
      "\tmin_region_area\tsmoothing\tmerge_by_error\tmerge_increase\tgrid\tseparation_angle"
      "\tsimilarity\tmedial_tolerance\tmedial_min_radius_ratio\tmedial_core_band\n");
  std::vector<Row> rows;
  for (long c = 0; c < a.configs; ++c) {
    const approx::ApproximateOptions o = drawConfig(rng, int(a.threads));
    std::fprintf(stderr, "ssv_option_search: %s config %ld/%ld\n", a.path.c_str(), c + 1,
                 a.configs);
    const auto r = approx::approximate(mesh, o);
    if (!r) {
      std::fprintf(stderr, "ssv_option_search: config %ld: %s\n", c, r.error().c_str());
      continue;
    }
    Row row;
    row.ssvs = int(r->ssvs.size());
    row.eps = r->error.epsilon / diag;
    row.eps1 = r->error.epsilon1 / diag;
    row.eps2 = r->error.epsilon2 / diag;
    row.iou = r->error.iou.value_or(0.0);
    rows.push_back(row);
    printRow(c, row, o);
  }
  printSummary(rows);
  return 0;
}
