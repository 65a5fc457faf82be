// The automatic method as one stage: candidates → scores → the pick → edit, refine, repair.
// See auto_method.h.
#include "ssv/approx/auto_method.h"

#include <algorithm>
#include <utility>

#include "ssv/approx/approximate.h"
#include "ssv/approx/parallel.h"
#include "ssv/geometry/assert.h"

namespace ssv::approx {

namespace {

/// One SSV per region (plain fits, no medial prior), regions given as labels 0..count−1.
std::vector<FitResult> fitRegions(const TriangleMesh& mesh, const std::vector<int>& labels,
                                  int count, const FitOptions& fit, int threads) {
  std::vector<std::vector<int>> regions(static_cast<std::size_t>(count));
  for (std::size_t t = 0; t < labels.size(); ++t)
    regions[static_cast<std::size_t>(labels[t])].push_back(static_cast<int>(t));
  std::vector<FitResult> fits(static_cast<std::size_t>(count));
  parallelRows(count, threads,
               [&](int j) { fits[std::size_t(j)] = fitSSV(mesh, regions[std::size_t(j)], fit); });
  return fits;
}

Decomposition candidateOf(const char* name, const std::vector<FitResult>& fits,
                          std::vector<int> labels) {
  Decomposition c;
  c.name = name;
  for (const FitResult& f : fits) c.ssvs.push_back(f.ssv);
  c.triangleRegion = std::move(labels);
  return c;
}

/// On an organic mesh (!in.stacks) the k-means candidate is mostly the edit's pool, and the
/// scorer serves the edit only, so both are made cheaper there. The k-means candidate's
/// Nelder–Mead evaluations per fit (FitOptions: 200) and Lloyd iterations (kMeansRegions: 100),
/// at most:
constexpr int kOrganicPoolEvaluations = 60;
constexpr int kOrganicKMeansIterations = 10;
/// The organic scorer's samples per mesh area (UnionScoreOptions::samples), at most.
constexpr int kOrganicScoreSamples = 3000;

/// The k-means baseline with `clusters` clusters, one capsule per cluster.
Decomposition kMeansCandidate(const TriangleMesh& mesh, int clusters, const AutoMethodInput& in) {
  std::vector<int> km = in.stacks
                            ? kMeansRegions(mesh, clusters, in.seed)
                            : kMeansRegions(mesh, clusters, in.seed, kOrganicKMeansIterations);
  const int kmCount = compactLabels(km);
  FitOptions line = in.fit;
  line.forceKind = static_cast<int>(SSVKind::kLine);
  if (!in.stacks) line.maxEvaluations = std::min(line.maxEvaluations, kOrganicPoolEvaluations);
  return candidateOf("kmeans", fitRegions(mesh, km, kmCount, line, in.threads), km);
}

/// Step 1, the candidates: (kAuto) the medial result, one SSV per component and k-means at
/// the medial count; then (but for kAuto on an organic mesh, !in.stacks) the slab and section
/// stacks in each component's dominant and PCA frames.
std::vector<Decomposition> candidateDecompositions(const TriangleMesh& mesh,
                                                   const AutoMethodInput& in) {
  std::vector<Decomposition> cands;
  const bool withMedial = !in.medialFits.empty();
  if (withMedial) cands.push_back(candidateOf("medial", in.medialFits, in.medialRegions));
  // An organic mesh of one component: no component candidate (one SSV, the k-means and medial
  // SSVs are the edit's pool).
  const bool organic = withMedial && !in.stacks;
  const bool components = !organic || in.componentCount > 1;
  std::vector<FitResult> componentFits;
  if (components)
    componentFits = fitRegions(mesh, in.components, in.componentCount, in.fit, in.threads);
  if (withMedial) {
    if (components) cands.push_back(candidateOf("components", componentFits, in.components));
    cands.push_back(kMeansCandidate(mesh, int(in.medialFits.size()), in));
  }
  if (organic) return cands;
  std::vector<Mat3> pcaFrames;
  for (const FitResult& f : componentFits) pcaFrames.push_back(f.axes);
  for (Decomposition& c : slabDecompositions(mesh, in.components, in.componentCount, pcaFrames,
                                             std::max(in.budget, in.componentCount)))
    cands.push_back(std::move(c));
  return cands;
}

/// Step 3, the pick (after step 2 scored every candidate): pickDecomposition's winner, or the
/// k-means baseline at the winner's count when that differs from the medial count and scores
/// lower (it is then appended to `cands`). Returns the winner's index.
int pickWinner(const TriangleMesh& mesh, const UnionScorer& scorer,
               std::vector<Decomposition>& cands, const AutoMethodInput& in,
               const AutoMethodOptions& options) {
  int winner = pickDecomposition(cands, in.diagonal, options);
  const Decomposition& win = cands[std::size_t(winner)];
  if (!in.medialFits.empty() && win.ssvs.size() != in.medialFits.size() &&
      win.name != "components") {
    Decomposition c = kMeansCandidate(mesh, int(win.ssvs.size()), in);
    c.score = scorer.score(c.ssvs);
    if (c.score.score < win.score.score) {
      cands.push_back(std::move(c));
      winner = int(cands.size()) - 1;
    }
  }
  return winner;
}

/// Step 4, the repair of the winner `win` (an element of `cands`): edit it with the SSVs of the
/// other kinds of candidate (medial, components, k-means), refine it, repair its farthest point
/// (on an organic mesh, !in.stacks, the edit's additions only). Returns the SSVs added plus
/// removed (then its regions are stale: cleared, "+edit").
int repairWinner(const UnionScorer& scorer, const std::vector<Decomposition>& cands,
                 Decomposition& win, const AutoMethodInput& in, const AutoMethodOptions& options) {
  std::vector<SSV> pool;
  for (const Decomposition& c : cands)
    if (c.name != "slabs" && c.name != "sections" && &c != &win)
      pool.insert(pool.end(), c.ssvs.begin(), c.ssvs.end());
  const int budget = std::max(in.budget, in.componentCount);
  int edits = 0;
  if (options.editMoves > 0)
    win.ssvs = editAgainstUnion(scorer, std::move(win.ssvs), pool, budget, &win.score,
                                options.editMoves, in.threads, &edits, in.stacks);
  if (in.stacks) {
    win.ssvs = refineAgainstUnion(scorer, std::move(win.ssvs), &win.score, options.refinePasses);
    int repairs = 0;
    if (options.repairRounds > 0)
      win.ssvs = repairFarthest(scorer, std::move(win.ssvs), pool, budget, &win.score, in.diagonal,
                                options.repairWeight, options.repairRounds, in.threads, &repairs);
    edits += repairs;
  }
  if (edits > 0) {
    win.triangleRegion.clear();
    win.name += "+edit";
  }
  return edits;
}

}  // namespace

AutoMethodResult chooseDecomposition(const TriangleMesh& mesh, const AutoMethodInput& input,
                                     const AutoMethodOptions& options) {
  SSV_ASSERT(int(input.components.size()) == mesh.numTriangles());
  std::vector<Decomposition> cands = candidateDecompositions(mesh, input);
  // Step 2, the scores.
  UnionScoreOptions scoring = options.score;
  if (!input.stacks) {  // the edit's pool scores, cached
    scoring.perSSVSamples = true;
    scoring.samples = std::min(scoring.samples, kOrganicScoreSamples);
  }
  const UnionScorer scorer(mesh, scoring, input.bvh, input.solid);
  parallelRows(int(cands.size()), input.threads, [&](int i) {
    cands[std::size_t(i)].score = scorer.score(cands[std::size_t(i)].ssvs);
  });
  const int winner = pickWinner(mesh, scorer, cands, input, options);
  Decomposition& win = cands[std::size_t(winner)];
  repairWinner(scorer, cands, win, input, options);
  AutoMethodResult out;
  out.name = win.name;
  out.medialRegionsKept = !input.medialFits.empty() && win.name == "medial";
  if (win.triangleRegion.empty()) win.triangleRegion = nearestSSVRegions(mesh, win.ssvs);
  out.ssvs = std::move(win.ssvs);
  out.triangleRegion = std::move(win.triangleRegion);
  return out;
}

int pickDecomposition(const std::vector<Decomposition>& candidates, double bboxDiagonal,
                      const AutoMethodOptions& options) {
  SSV_ASSERT(!candidates.empty());
  const double diag = std::max(bboxDiagonal, 1e-300);
  int good = -1, best = 0;
  for (int i = 0; i < int(candidates.size()); ++i) {
    const Decomposition& c = candidates[std::size_t(i)];
    if (c.score.score < candidates[std::size_t(best)].score.score) best = i;
    if (c.score.epsilon / diag <= options.goodEpsilon && c.score.iou >= options.goodIoU) {
      if (good < 0) {
        good = i;
        continue;
      }
      const Decomposition& g = candidates[std::size_t(good)];
      if (c.ssvs.size() < g.ssvs.size() ||
          (c.ssvs.size() == g.ssvs.size() && c.score.score < g.score.score))
        good = i;
    }
  }
  return good >= 0 ? good : best;
}

}  // namespace ssv::approx
