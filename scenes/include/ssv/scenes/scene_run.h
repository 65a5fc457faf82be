#pragma once
/// \file
/// Runs a realised scene in a sim::World for a fixed number of fixed steps and collects the
/// metrics `ssv simulate --json` prints, plus 60 Hz pose samples for replays.

#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "ssv/approx/medial_segmentation.h"
#include "ssv/geometry/result.h"
#include "ssv/scenes/scene.h"

namespace ssv::scenes {

struct RunOptions {
  sim::CollisionMode mode = sim::CollisionMode::kSsv;
  double seconds = 10.0;  ///< simulated time (s)
  double hz = 240.0;      ///< fixed steps per second
  double sampleHz = 60.0;  ///< pose samples per second (replay, tilt/height curves)
  bool progress = false;   ///< progress on stderr
  int solverIterations = 0;  ///< > 0: overrides WorldOptions::solverIterations (default 100)
  /// ≥ 0: overrides WorldOptions::solverResidual ((m/s)², default 1e-3); < 0: the default.
  double solverResidual = -1.0;
  bool reduceContacts = true;  ///< ssv mode: WorldOptions::contacts.reduce
  bool contactCache = true;    ///< ssv mode: false sets WorldOptions::contacts.cacheTolerance = 0
  bool marginForHits = false;  ///< ssv mode: WorldOptions::contacts.marginForHits
  int threads = 0;             ///< ssv mode: WorldOptions::threads (0 = all cores; same results)
  /// Called after every step with ("step", fraction of the steps done); returning false
  /// cancels the run (runScene fails with approx::kCancelled). Empty: none.
  approx::ProgressCallback onProgress;
};

struct RunResult {
  std::int64_t steps = 0;
  /// Wall time per step (ms; not deterministic): mean, median, 95th / 99th percentile, max.
  double msMean = 0, msMedian = 0, msP95 = 0, msP99 = 0, msMax = 0;
  /// Process CPU time per step (ms, mean): on a shared machine the wall times above include the
  /// time other processes held the cores; this does not.
  double cpuMsMean = 0;
  double maxPenetration = 0;     ///< deepest contact over the run (m)
  double penetrationAtEnd = 0;   ///< deepest contact after the last step (m)
  double kineticEnergyEnd = 0;   ///< J
  int sleepingBodiesEnd = 0;     ///< bodies asleep (deactivated) after the last step
  int threads = 1;               ///< threads the steps ran on (World::threads)
  /// Velocity iterations the solver really ran (sim::World::solverIterationCounts): the mean
  /// over steps of the most any island took in the step, and the most in any step.
  double solverIterationsMean = 0;
  int solverIterationsMost = 0;
  bool nanDetected = false;
  // Stacks (Scene::stack): top = highest centre of mass.
  double topHeightStart = 0, topHeightEnd = 0, maxTiltDeg = 0;
  bool standing = false;  ///< top_end ≥ 0.98 · top_start and max tilt ≤ 5°
  bool allInside = true;  ///< every body's centre of mass inside the walls' footprint (walled scenes)
  std::uint64_t stateHash = 0;
  /// Samples at t = k / sampleHz (k = 0..): time (s), world-from-mesh pose per body.
  std::vector<double> sampleTimes;
  std::vector<std::vector<Transform>> samplePoses;
  std::vector<double> sampleTopHeight;    ///< per sample (m)
  std::vector<double> samplePenetration;  ///< per sample: max over the steps since the last (m)
};

/// Builds the world (buildWorld) and runs ⌈seconds · hz⌉ steps. Fails when the world cannot
/// be built (e.g. a failed decomposition in hull mode).
Result<RunResult> runScene(const Scene& scene, const RunOptions& options);

/// The metrics object `ssv simulate --json` prints for a run of `scene` with `options`
/// (`samples`: also the per-sample times, top heights and penetrations).
nlohmann::json runMetricsJson(const Scene& scene, const RunOptions& options, const RunResult& run,
                              bool samples);

}  // namespace ssv::scenes
