// Tests for the union scorer's per-SSV cache: the cached score against a brute-force
// recomputation from the same per-SSV samples, its independence of call order and thread
// count, and no stale entry for an SSV that differs in one field.
#include "ssv/approx/union_score.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "ssv/approx/error.h"
#include "ssv/approx/parallel.h"
#include "ssv/approx/triangle_bvh.h"
#include "ssv/approx/voxelize.h"
#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/mass_properties.h"
#include "ssv/geometry/mesh_primitives.h"

namespace ssv::approx {
namespace {

/// Per-SSV samples (UnionScoreOptions::perSSVSamples), the mode the cache keeps samples in.
UnionScoreOptions perSSVOptions() {
  UnionScoreOptions o;
  o.perSSVSamples = true;
  return o;
}

/// A 2 × 1 × 1 box of 12 · 4³ triangles (closed), centred at the origin.
TriangleMesh unionScoreTestBox() {
  TriangleMesh box = makeBox(Vec3::Zero(), Vec3(1.0, 0.5, 0.5));
  for (int level = 0; level < 3; ++level) {
    TriangleMesh finer;
    finer.vertices = box.vertices;
    for (const auto& t : box.triangles) {
      int mid[3];
      for (int e = 0; e < 3; ++e) {
        finer.vertices.push_back(0.5 * (box.vertices[std::size_t(t[std::size_t(e)])] +
                                        box.vertices[std::size_t(t[std::size_t((e + 1) % 3)])]));
        mid[e] = finer.numVertices() - 1;
      }
      finer.triangles.push_back({t[0], mid[0], mid[2]});
      finer.triangles.push_back({mid[0], t[1], mid[1]});
      finer.triangles.push_back({mid[2], mid[1], t[2]});
      finer.triangles.push_back({mid[0], mid[1], mid[2]});
    }
    box = std::move(finer);  // duplicate midpoints are harmless for distances and the grid
  }
  return box;
}

/// Overlapping SSVs of every kind, some sticking out of the box.
std::vector<SSV> unionScoreTestSet() {
  return {PointSSV{Vec3(-0.7, 0.0, 0.0), 0.45},
          LineSSV{Vec3(-0.5, 0.1, 0.0), Vec3(0.6, -0.1, 0.05), 0.35},
          RectSSV{Vec3(0.2, -0.4, -0.3), Vec3(0.7, 0.0, 0.0), Vec3(0.0, 0.8, 0.1), 0.2},
          PointSSV{Vec3(0.9, 0.3, 0.4), 0.3}};
}

/// The score of `ssvs` recomputed by brute force from the scorer's per-SSV samples (samplesOf):
/// every vertex (options.maxVertices ≥ their count), every triangle, every grid cell.
UnionScore bruteUnionScore(const TriangleMesh& mesh, const UnionScorer& scorer,
                           const UnionScoreOptions& options, const std::vector<SSV>& ssvs) {
  const double diagonal = mesh.bounds().diagonal();
  std::vector<Aabb> boxes;
  for (const SSV& s : ssvs) boxes.push_back(ssvBounds(s));
  UnionScore out;
  double meshSum = 0.0;
  for (const Vec3& x : mesh.vertices) {
    double best = std::numeric_limits<double>::infinity();
    for (const SSV& s : ssvs) best = std::min(best, signedDistance(s, x));
    meshSum += std::abs(best);
    out.hausdorff = std::max(out.hausdorff, std::abs(best));
  }
  double sampleSum = 0.0;
  int kept = 0;
  for (std::size_t j = 0; j < ssvs.size(); ++j)
    for (const SurfaceSample& p : scorer.samplesOf(ssvs[j])) {
      if (!onUnionSurface(ssvs, boxes, j, p.point, p.normal, 1e-9 * diagonal)) continue;
      double d2 = std::numeric_limits<double>::infinity();
      for (const auto& t : mesh.triangles) {
        const Vec3& a = mesh.vertices[std::size_t(t[0])];
        const Vec3& b = mesh.vertices[std::size_t(t[1])];
        const Vec3& c = mesh.vertices[std::size_t(t[2])];
        d2 = std::min(d2, (closestPointOnTriangle(p.point, a, b, c) - p.point).squaredNorm());
      }
      sampleSum += std::sqrt(d2);
      out.hausdorff = std::max(out.hausdorff, std::sqrt(d2));
      ++kept;
    }
  out.epsilon = 0.5 * (meshSum / double(mesh.vertices.size()) + sampleSum / double(kept));
  const GridSpec g = makeGridSpec(mesh.bounds(), options.grid, options.grid / 8);
  const VoxelGrid inside = voxelizeInterior(mesh, g);
  long both = 0, either = 0;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        bool covered = false;
        for (const SSV& s : ssvs) covered = covered || signedDistance(s, g.center(i, j, k)) <= 0.0;
        const bool in = inside.inside[std::size_t(g.index(i, j, k))] != 0;
        both += covered && in;
        either += covered || in;
      }
  out.iou = double(both) / double(either);
  return out;
}

TEST(UnionScorer, CachedScoreEqualsABruteForceRecomputation) {
  const TriangleMesh box = unionScoreTestBox();
  UnionScoreOptions options = perSSVOptions();
  options.maxVertices = box.numVertices();  // all of them: no stride to reproduce
  options.grid = 24;
  const UnionScorer scorer(box, options);
  const std::vector<SSV> set = unionScoreTestSet();
  // Twice: the second score reads every SSV's terms from the cache.
  for (int pass = 0; pass < 2; ++pass) {
    const UnionScore s = scorer.score(set);
    const UnionScore b = bruteUnionScore(box, scorer, options, set);
    EXPECT_NEAR(s.epsilon, b.epsilon, 1e-12) << pass;
    EXPECT_NEAR(s.hausdorff, b.hausdorff, 1e-12) << pass;
    EXPECT_EQ(s.iou, b.iou) << pass;
    EXPECT_GT(s.iou, 0.3);
    EXPECT_LT(s.iou, 0.95);
  }
}

TEST(UnionScorer, SamplesFollowTheSSVsOwnArea) {
  const TriangleMesh box = unionScoreTestBox();
  const UnionScorer scorer(box, perSSVOptions());
  double area = 0.0;
  for (int t = 0; t < box.numTriangles(); ++t) area += box.triangleArea(t);
  // Radius 0.4 and 0.2 balls: 6000 · 4πr² / area samples each, whatever the set.
  const SSV big = PointSSV{Vec3::Zero(), 0.4}, small = PointSSV{Vec3(0.5, 0, 0), 0.2};
  EXPECT_EQ(scorer.samplesOf(big).size(),
            std::size_t(std::lround(6000.0 * 4.0 * std::numbers::pi * 0.16 / area)));
  EXPECT_EQ(scorer.samplesOf(small).size(),
            std::size_t(std::lround(6000.0 * 4.0 * std::numbers::pi * 0.04 / area)));
  const std::vector<SurfaceSample> alone = scorer.samplesOf(small);
  scorer.score({big, small});
  const std::vector<SurfaceSample> after = scorer.samplesOf(small);
  ASSERT_EQ(after.size(), alone.size());
  for (std::size_t i = 0; i < alone.size(); ++i) EXPECT_EQ(after[i].point, alone[i].point);
}

TEST(UnionScorer, ScoreDoesNotDependOnCallOrderOrThreads) {
  // Both sampling modes: the per-set one caches the vertex distances and cells only.
  for (const bool perSSV : {true, false}) {
    UnionScoreOptions options;
    options.perSSVSamples = perSSV;
    const TriangleMesh box = unionScoreTestBox();
    const std::vector<SSV> set = unionScoreTestSet();
    std::vector<std::vector<SSV>> sets;
    for (std::size_t j = 0; j < set.size(); ++j) {
      sets.push_back(set);
      sets.back().erase(sets.back().begin() + std::ptrdiff_t(j));
      sets.push_back({set[j]});
    }
    sets.push_back(set);
    const UnionScorer forward(box, options), backward(box, options), parallel(box, options);
    std::vector<UnionScore> a(sets.size()), b(sets.size()), c(sets.size());
    for (std::size_t i = 0; i < sets.size(); ++i) a[i] = forward.score(sets[i]);
    for (std::size_t i = sets.size(); i-- > 0;) b[i] = backward.score(sets[i]);
    parallelRows(int(sets.size()), 4,
                 [&](int i) { c[std::size_t(i)] = parallel.score(sets[std::size_t(i)]); });
    for (std::size_t i = 0; i < sets.size(); ++i) {
      EXPECT_EQ(a[i].score, b[i].score) << i;
      EXPECT_EQ(a[i].score, c[i].score) << i;
      EXPECT_EQ(a[i].epsilon, c[i].epsilon) << i;
      EXPECT_EQ(a[i].hausdorff, c[i].hausdorff) << i;
      EXPECT_EQ(a[i].iou, c[i].iou) << i;
      EXPECT_EQ(a[i].farthestSSV, c[i].farthestSSV) << i;
    }
  }
}

TEST(UnionScorer, NoStaleEntryForAnSSVThatDiffersInOneField) {
  // Each variant differs from its base in one field only (the last double of a rectangle, a
  // line's far end, a radius by one ulp, the kind): a cache keyed on less would hand back the
  // base's samples, distances and cells.
  const TriangleMesh box = unionScoreTestBox();
  const RectSSV rect{Vec3(-0.5, -0.3, -0.2), Vec3(1.0, 0, 0), Vec3(0, 0.6, 0), 0.2};
  RectSSV taller = rect;
  taller.edge1.z() = 0.3;
  const LineSSV line{Vec3(-0.6, 0, 0), Vec3(0.6, 0, 0), 0.3};
  LineSSV shorter = line;
  shorter.b.x() = 0.1;
  const PointSSV ball{Vec3::Zero(), 0.4};
  const PointSSV ulp{Vec3::Zero(), std::nextafter(0.4, 1.0)};
  const LineSSV pointLike{Vec3::Zero(), Vec3::Zero(), 0.4};
  const std::vector<std::pair<SSV, SSV>> pairs = {
      {rect, taller}, {line, shorter}, {ball, ulp}, {ball, pointLike}};
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const UnionScorer warm(box, perSSVOptions());
    warm.score({pairs[i].first});
    const UnionScore second = warm.score({pairs[i].second});
    const UnionScore fresh = UnionScorer(box, perSSVOptions()).score({pairs[i].second});
    EXPECT_EQ(second.score, fresh.score) << i;
    EXPECT_EQ(second.epsilon, fresh.epsilon) << i;
    if (i < 2) {
      EXPECT_NE(second.score, warm.score({pairs[i].first}).score) << i;
    }
  }
}

}  // namespace
}  // namespace ssv::approx
