// runScene: fixed-step simulation with metrics and 60 Hz samples (see scene_run.h).
#include "ssv/scenes/scene_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <optional>

namespace ssv::scenes {

namespace {

bool finitePose(const sim::World& w) {
  for (int i = 0; i < w.bodyCount(); ++i) {
    const Transform t = w.bodyPose(i);
    if (!t.p.allFinite() || !t.R.allFinite() || !w.linearVelocity(i).allFinite()) return false;
  }
  return true;
}

double processCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

/// The world's options for a run: the scene's defaults with the run's overrides.
sim::WorldOptions worldOptions(const RunOptions& options) {
  sim::WorldOptions wo;
  wo.hz = options.hz;
  wo.mode = options.mode;
  if (options.solverIterations > 0) wo.solverIterations = options.solverIterations;
  if (options.solverResidual >= 0.0) wo.solverResidual = options.solverResidual;
  wo.contacts.reduce = options.reduceContacts;
  if (!options.contactCache) wo.contacts.cacheTolerance = 0.0;
  wo.contacts.marginForHits = options.marginForHits;
  wo.threads = options.threads;
  return wo;
}

/// Half extents (x, y) of the interior the scene's axis-aligned walls bound (∞ without walls
/// on that axis): the nearest wall faces to the origin.
Vec2 wallInterior(const Scene& scene) {
  double insideHalfX = INFINITY, insideHalfY = INFINITY;
  for (const WallSpec& w : scene.walls) {
    if (std::abs(w.pose.p.x()) > 1e-9) insideHalfX = std::min(insideHalfX, std::abs(w.pose.p.x()) - w.halfExtents.x());
    if (std::abs(w.pose.p.y()) > 1e-9) insideHalfY = std::min(insideHalfY, std::abs(w.pose.p.y()) - w.halfExtents.y());
  }
  return Vec2(insideHalfX, insideHalfY);
}

/// Appends one 60 Hz sample (time t in s, deepest penetration since the last sample in m) of
/// the world's poses, top height and, for stacks, the largest tilt so far.
void addSample(const Scene& scene, const sim::World& world, double t, double pen, RunResult* r) {
  r->sampleTimes.push_back(t);
  std::vector<Transform> poses;
  poses.reserve(static_cast<std::size_t>(world.bodyCount()));
  for (int i = 0; i < world.bodyCount(); ++i) poses.push_back(world.bodyPose(i));
  r->samplePoses.push_back(std::move(poses));
  r->sampleTopHeight.push_back(topHeight(world));
  r->samplePenetration.push_back(pen);
  if (scene.stack) r->maxTiltDeg = std::max(r->maxTiltDeg, maxTiltDeg(world));
}

/// Steps the world `steps` times, recording each step's wall time (ms, into `ms`) and CPU time
/// (returned, ms), the deepest penetration, NaNs and the samples at options.sampleHz; nullopt
/// when options.onProgress cancels the run.
std::optional<double> stepAndSample(const Scene& scene, const RunOptions& options, std::int64_t steps,
                     sim::World& world, RunResult* r, std::vector<double>* ms) {
  double cpuMs = 0.0;
  std::int64_t nextSample = 1;
  double penSinceSample = 0.0;
  int lastPercent = -1;
  for (std::int64_t s = 1; s <= steps; ++s) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = processCpuMs();
    world.step(1);
    cpuMs += processCpuMs() - c0;
    const auto t1 = std::chrono::steady_clock::now();
    ms->push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    const double pen = world.maxPenetration();
    if (std::isfinite(pen)) {
      r->maxPenetration = std::max(r->maxPenetration, pen);
      penSinceSample = std::max(penSinceSample, pen);
    } else {
      r->nanDetected = true;
    }
    // Sample k is at the step nearest to k / sampleHz.
    if (s == std::llround(nextSample * options.hz / options.sampleHz)) {
      if (!finitePose(world)) r->nanDetected = true;
      addSample(scene, world, static_cast<double>(nextSample) / options.sampleHz, penSinceSample,
                r);
      penSinceSample = 0.0;
      ++nextSample;
    }
    if (options.onProgress &&
        !options.onProgress("step", static_cast<double>(s) / static_cast<double>(steps)))
      return std::nullopt;
    if (options.progress) {
      const int percent = static_cast<int>(100 * s / std::max<std::int64_t>(1, steps));
      if (percent / 10 != lastPercent / 10) {
        std::fprintf(stderr, "simulate: %s/%s t = %.2f s (%d%%), %.3f ms/step\n",
                     scene.name.c_str(), sim::collisionModeName(options.mode), world.time(),
                     percent, ms->back());
        lastPercent = percent;
      }
    }
  }
  return cpuMs;
}

/// The end-of-run metrics: penetration, energy, sleeping bodies, NaNs, the stack's height and
/// standing, whether every body stayed inside the walls, the state hash.
void finalMetrics(const Scene& scene, const sim::World& world, const Vec2& inside, RunResult* r) {
  if (!finitePose(world)) r->nanDetected = true;
  r->penetrationAtEnd = world.maxPenetration();
  r->kineticEnergyEnd = world.kineticEnergy();
  r->sleepingBodiesEnd = world.sleepingBodyCount();
  r->solverIterationsMean = world.solverIterationCounts().meanPerStep;
  r->solverIterationsMost = world.solverIterationCounts().most;
  if (!std::isfinite(r->kineticEnergyEnd)) r->nanDetected = true;
  r->topHeightEnd = topHeight(world);
  if (scene.stack) r->maxTiltDeg = std::max(r->maxTiltDeg, maxTiltDeg(world));
  r->standing = scene.stack && !r->nanDetected && r->topHeightEnd >= 0.98 * r->topHeightStart &&
                r->maxTiltDeg <= 5.0;
  for (int i = 0; i < world.bodyCount(); ++i) {
    const Vec3 c = world.centerOfMass(i);
    if (!c.allFinite() || std::abs(c.x()) > inside.x() || std::abs(c.y()) > inside.y() ||
        c.z() < -0.5) {
      r->allInside = false;
    }
  }
  r->stateHash = world.stateHash();
}

/// Mean, median, p95, p99 and max of the per-step wall times, and the mean CPU time.
void stepTimeStats(const std::vector<double>& ms, double cpuMs, RunResult* r) {
  if (ms.empty()) return;
  double sum = 0;
  for (double v : ms) sum += v;
  r->msMean = sum / static_cast<double>(ms.size());
  r->cpuMsMean = cpuMs / static_cast<double>(ms.size());
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  r->msMedian = sorted[sorted.size() / 2];
  auto percentile = [&](double q) {
    return sorted[std::min(sorted.size() - 1,
                           static_cast<std::size_t>(q * static_cast<double>(sorted.size())))];
  };
  r->msP95 = percentile(0.95);
  r->msP99 = percentile(0.99);
  r->msMax = sorted.back();
}

}  // namespace

Result<RunResult> runScene(const Scene& scene, const RunOptions& options) {
  if (!(options.hz > 0) || !(options.seconds >= 0) || !(options.sampleHz > 0)) {
    return Result<RunResult>::failure("simulate: --hz must be > 0 and --seconds ≥ 0");
  }
  Result<std::unique_ptr<sim::World>> built =
      buildWorld(scene, worldOptions(options), options.progress);
  if (!built.ok()) return Result<RunResult>::failure(built.error());
  sim::World& world = **built;

  RunResult r;
  r.threads = world.threads();
  const std::int64_t steps =
      static_cast<std::int64_t>(std::ceil(options.seconds * options.hz - 1e-9));
  r.steps = steps;
  r.topHeightStart = topHeight(world);
  const Vec2 inside = wallInterior(scene);
  addSample(scene, world, 0.0, world.maxPenetration(), &r);
  std::vector<double> ms;
  ms.reserve(static_cast<std::size_t>(steps));
  const std::optional<double> cpuMs = stepAndSample(scene, options, steps, world, &r, &ms);
  if (!cpuMs) return Result<RunResult>::failure(approx::kCancelled);
  finalMetrics(scene, world, inside, &r);
  stepTimeStats(ms, *cpuMs, &r);
  return r;
}

nlohmann::json runMetricsJson(const Scene& scene, const RunOptions& options, const RunResult& r,
                              bool samples) {
  nlohmann::json j;
  j["scene"] = scene.name;
  j["collision"] = sim::collisionModeName(options.mode);
  j["hz"] = options.hz;
  j["seconds"] = options.seconds;
  j["bodies"] = scene.bodies.size();
  j["triangles"] = scene.totalTriangles();
  j["ssvs"] = scene.totalSSVs();
  j["steps"] = r.steps;
  j["solver_iterations"] = options.solverIterations > 0 ? options.solverIterations
                                                        : sim::WorldOptions().solverIterations;
  j["solver_residual"] =
      options.solverResidual >= 0.0 ? options.solverResidual : sim::WorldOptions().solverResidual;
  // What the solver really ran (it stops once converged): per step, the most of any island.
  j["solver_iterations_used"] = {{"mean", r.solverIterationsMean}, {"max", r.solverIterationsMost}};
  if (options.mode == sim::CollisionMode::kSsv) {
    j["contact_reduction"] = options.reduceContacts;
    j["contact_cache"] = options.contactCache;
    j["hit_margin"] = options.marginForHits;
  }
  j["ms_per_step"] = {{"mean", r.msMean},
                      {"median", r.msMedian},
                      {"p95", r.msP95},
                      {"p99", r.msP99},
                      {"max", r.msMax}};
  j["cpu_ms_per_step"] = r.cpuMsMean;
  j["sleeping_bodies"] = r.sleepingBodiesEnd;
  j["threads"] = r.threads;  // threads of the step (sim::WorldOptions::threads)
  j["max_penetration"] = r.maxPenetration;
  j["penetration_at_end"] = r.penetrationAtEnd;
  j["kinetic_energy_end"] = r.kineticEnergyEnd;
  j["nan_detected"] = r.nanDetected;
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(r.stateHash));
  j["state_hash"] = hash;
  if (scene.stack) {
    j["top_height_start"] = r.topHeightStart;
    j["top_height_end"] = r.topHeightEnd;
    j["max_tilt_deg"] = r.maxTiltDeg;
    j["standing"] = r.standing;
  }
  if (!scene.walls.empty()) j["all_inside"] = r.allInside;
  if (samples) {
    j["samples"] = {{"t", r.sampleTimes},
                    {"top_height", r.sampleTopHeight},
                    {"penetration", r.samplePenetration}};
  }
  return j;
}

}  // namespace ssv::scenes
