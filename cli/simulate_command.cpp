// ssv simulate SCENE [--collision ssv|bullet|mesh|hull] [--seconds S] [--hz H]
//                    [--replay OUT.glb] [--mjcf OUT.xml] [--json]
// SCENE is a built-in scene (one_body, tori10, tori50, drop15, pile250, pile1000) or a scene .json file
// (ssv::scenes). Approximations are computed on first use and cached in .cache/ssv/.
// Fixed-step, deterministic simulation; progress on stderr; --json prints the run's metrics.
#include "commands.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>

#ifdef SSV_HAVE_SCENES
#include <nlohmann/json.hpp>

#include "ssv/io/replay_gltf.h"
#include "ssv/scenes/scene.h"
#include "ssv/scenes/scene_export.h"
#include "ssv/scenes/scene_run.h"
#endif

namespace ssv::cli {
namespace {

/// Everything `ssv simulate` reads from its command line.
struct SimulateRequest {
  std::string sceneName, collision = "ssv", replay, mjcf, cacheDir = ".cache/ssv";
  double seconds = 10.0, hz = 240.0;
  int iterations = 0;
  double residual = -1.0;
  int threads = 0;
  bool json = false, quiet = false, samples = false, allContacts = false, noCache = false,
       noHitMargin = false, hitMargin = false;
};

/// The options, in the order --help lists them.
void addSimulateOptions(CLI::App& app, SimulateRequest& q) {
  app.add_option(
         "scene", q.sceneName,
         "built-in scene (one_body, tori10, tori50, drop15, pile250, pile1000) or scene .json")
      ->required();
  app.add_option("--collision", q.collision, "ssv | bullet | mesh | hull (default ssv)");
  app.add_option("--seconds", q.seconds, "simulated time in s (default 10)");
  app.add_option("--hz", q.hz, "fixed steps per second (default 240)");
  app.add_option("--solver-iterations", q.iterations,
                 "most sequential-impulse iterations per step (default 100; stops when converged)");
  app.add_option("--solver-residual", q.residual,
                 "solver stops once the largest squared velocity change of a row in an "
                 "iteration is below this, (m/s)^2 (default 1e-3)")
      ->check(CLI::Range(0.0, 1.0e6));
  app.add_flag("--all-contacts", q.allContacts,
               "ssv mode: no contact reduction (every narrow-phase point goes to the solver)");
  app.add_flag(
      "--no-contact-cache", q.noCache,
      "ssv mode: run the narrow phase for every body pair every step (no body-pair cache)");
  app.add_flag(
      "--hit-margin", q.hitMargin,
      "ssv mode: widen the speculative margins for coming hits (struck sweeps; default off)");
  app.add_flag("--no-hit-margin", q.noHitMargin,
               "ssv mode: speculative margins from the bodies' own velocities only (the default)")
      ->excludes("--hit-margin");
  app.add_option("--threads", q.threads,
                 "threads of the step (0 = all cores; the same results for every count)")
      ->check(CLI::Range(0, 1024));
  app.add_option("--replay", q.replay, "write a glTF binary replay (60 Hz animation)");
  app.add_option(
      "--mjcf", q.mjcf,
      "write the scene as a MuJoCo model (ground, walls, bodies with freejoints, "
      "timestep 1/hz; render meshes beside it) before simulating (--seconds 0: only that)");
  app.add_option("--cache", q.cacheDir,
                 "approximation cache folder (default .cache/ssv; '' = off)");
  app.add_flag("--json", q.json, "print the metrics as one JSON object on stdout");
  app.add_flag("--quiet", q.quiet, "no progress on stderr");
  app.add_flag("--samples", q.samples,
               "with --json: add 60 Hz samples (t, top_height, penetration)");
}

#ifdef SSV_HAVE_SCENES
/// Finds and realizes the scene (approximations from the cache or computed); prints the
/// one-line error and returns nullopt when it is unknown or cannot be realized.
std::optional<scenes::Scene> loadScene(const SimulateRequest& q) {
  Result<scenes::SceneSpec> spec = scenes::findScene(q.sceneName);
  if (!spec.ok()) {
    std::fprintf(stderr, "ssv simulate: %s\n", spec.error().c_str());
    return std::nullopt;
  }
  scenes::SceneOptions so;
  so.cacheDir = q.cacheDir;
  so.progress = !q.quiet;
  Result<scenes::Scene> scene = scenes::realizeScene(*spec, so);
  if (!scene.ok()) {
    std::fprintf(stderr, "ssv simulate: %s\n", scene.error().c_str());
    return std::nullopt;
  }
  if (!q.quiet) {
    std::fprintf(stderr,
                 "simulate: %s: %zu bodies, %d triangles, %d SSVs (%s), %s, %.3g s at %g Hz\n",
                 scene->name.c_str(), scene->bodies.size(), scene->totalTriangles(),
                 scene->totalSSVs(), scene->method.c_str(), q.collision.c_str(), q.seconds, q.hz);
  }
  return std::move(*scene);
}

/// --mjcf: the scene as a MuJoCo model. false after printing the one-line error.
bool writeMjcf(const SimulateRequest& q, const scenes::Scene& scene) {
  Result<io::MjcfResult> written = scenes::writeSceneMjcf(q.mjcf, scene, q.hz);
  if (!written.ok()) {
    std::fprintf(stderr, "ssv simulate: %s\n", written.error().c_str());
    return false;
  }
  if (!q.quiet) {
    for (const std::string& w : written->warnings)
      std::fprintf(stderr, "simulate: warning: %s: %s\n", q.mjcf.c_str(), w.c_str());
    std::fprintf(stderr, "simulate: wrote %s (%zu bodies, %zu meshes)\n", q.mjcf.c_str(),
                 scene.bodies.size(), written->meshPaths.size());
  }
  return true;
}

/// The run's options from the command line.
scenes::RunOptions runOptions(const SimulateRequest& q, sim::CollisionMode mode) {
  scenes::RunOptions ro;
  ro.mode = mode;
  ro.seconds = q.seconds;
  ro.hz = q.hz;
  ro.progress = !q.quiet;
  ro.solverIterations = q.iterations;
  ro.solverResidual = q.residual;
  ro.reduceContacts = !q.allContacts;
  ro.contactCache = !q.noCache;
  ro.marginForHits = q.hitMargin && !q.noHitMargin;
  ro.threads = q.threads;
  return ro;
}

/// --replay: the run's 60 Hz poses as a glTF animation. false after printing the error.
bool writeReplay(const SimulateRequest& q, const scenes::Scene& scene, const scenes::RunResult& r) {
  io::ReplayOptions rep;
  rep.statics = scenes::sceneStaticBoxes(scene);
  Status st = io::writeReplayGltf(q.replay, scenes::sceneGltfBodies(scene), r.sampleTimes,
                                  r.samplePoses, rep);
  if (!st.ok()) {
    std::fprintf(stderr, "ssv simulate: %s\n", st.error().c_str());
    return false;
  }
  if (!q.quiet)
    std::fprintf(stderr, "simulate: wrote %s (%zu frames)\n", q.replay.c_str(),
                 r.sampleTimes.size());
  return true;
}

/// The run's result on stdout: --json's object, or one line (and the stack's line).
void printMetrics(const SimulateRequest& q, const scenes::Scene& scene,
                  const scenes::RunOptions& ro, const scenes::RunResult& r) {
  if (q.json) {
    std::printf("%s\n", scenes::runMetricsJson(scene, ro, r, q.samples).dump(2).c_str());
    return;
  }
  std::printf(
      "%s/%s: %lld steps, %.3f ms/step (median %.3f), max penetration %.3g m, KE %.3g J%s\n",
      scene.name.c_str(), sim::collisionModeName(ro.mode), static_cast<long long>(r.steps),
      r.msMean, r.msMedian, r.maxPenetration, r.kineticEnergyEnd,
      r.nanDetected ? ", NaN detected" : "");
  if (scene.stack) {
    std::printf("stack: top %.4f -> %.4f m, max tilt %.2f deg, %s\n", r.topHeightStart,
                r.topHeightEnd, r.maxTiltDeg, r.standing ? "standing" : "NOT standing");
  }
}

/// Validates the command line, realizes the scene, writes --mjcf, runs, writes --replay and
/// prints the metrics. Returns the exit code.
int simulate(const SimulateRequest& q) {
  Result<sim::CollisionMode> mode = sim::parseCollisionMode(q.collision.c_str());
  if (!mode.ok()) {
    std::fprintf(stderr, "ssv simulate: %s\n", mode.error().c_str());
    return kExitUsage;
  }
  if (!(q.hz > 0) || !(q.seconds >= 0) || q.seconds > 1e6) {
    std::fprintf(stderr, "ssv simulate: --hz must be > 0 and --seconds in [0, 1e6]\n");
    return kExitUsage;
  }
  std::optional<scenes::Scene> scene = loadScene(q);
  if (!scene) return kExitUsage;
  if (!q.mjcf.empty() && !writeMjcf(q, *scene)) return kExitFailure;
  const scenes::RunOptions ro = runOptions(q, *mode);
  Result<scenes::RunResult> run = scenes::runScene(*scene, ro);
  if (!run.ok()) {
    std::fprintf(stderr, "ssv simulate: %s\n", run.error().c_str());
    return kExitFailure;
  }
  if (!q.replay.empty() && !writeReplay(q, *scene, *run)) return kExitFailure;
  printMetrics(q, *scene, ro, *run);
  return kExitOk;
}
#endif

}  // namespace

int runSimulate(int argc, char** argv) {
  CLI::App app{"Simulate a scene with one of the collision modes.", "simulate"};
  SimulateRequest q;
  addSimulateOptions(app, q);
  if (const int rc = parseCommandLine(app, argc, argv); rc >= 0) return rc;
#ifndef SSV_HAVE_SCENES
  std::fprintf(stderr, "ssv simulate: built without ssv::scenes (needs ssv::sim / Bullet)\n");
  return kExitFailure;
#else
  return simulate(q);
#endif
}

}  // namespace ssv::cli
