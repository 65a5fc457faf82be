// ssv simulate SCENE [--collision ssv|bullet|mesh|hull] [--seconds S] [--hz H]
//                    [--replay OUT.glb] [--mjcf OUT.xml] [--json]
// SCENE is a built-in scene (one_body, tori10, tori50, drop15, pile250, pile1000) or a scene .json file
// (ssv::scenes). Approximations are computed on first use and cached in .cache/ssv/.
// Fixed-step, deterministic simulation; progress on stderr; --json prints the run's metrics.
#include "commands.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#ifdef SSV_HAVE_SCENES
#include <nlohmann/json.hpp>

#include "ssv/io/replay_gltf.h"
#include "ssv/scenes/scene.h"
#include "ssv/scenes/scene_export.h"
#include "ssv/scenes/scene_run.h"
#endif

namespace ssv::cli {

int runSimulate(int argc, char** argv) {
  CLI::App app{"Simulate a scene with one of the collision modes.", "simulate"};
  std::string sceneName, collision = "ssv", replay, mjcf, cacheDir = ".cache/ssv";
  double seconds = 10.0, hz = 240.0;
  int iterations = 0;
  int threads = 0;
  bool json = false, quiet = false, samples = false, allContacts = false, noCache = false,
       noHitMargin = false, hitMargin = false;
  app.add_option("scene", sceneName, "built-in scene (one_body, tori10, tori50, drop15, pile250, pile1000) or scene .json")
      ->required();
  app.add_option("--collision", collision, "ssv | bullet | mesh | hull (default ssv)");
  app.add_option("--seconds", seconds, "simulated time in s (default 10)");
  app.add_option("--hz", hz, "fixed steps per second (default 240)");
  app.add_option("--solver-iterations", iterations, "most sequential-impulse iterations per step (default 100; stops when converged)");
  app.add_flag("--all-contacts", allContacts, "ssv mode: no contact reduction (every narrow-phase point goes to the solver)");
  app.add_flag("--no-contact-cache", noCache, "ssv mode: run the narrow phase for every body pair every step (no body-pair cache)");
  app.add_flag("--hit-margin", hitMargin,
               "ssv mode: widen the speculative margins for coming hits (struck sweeps; default off)");
  app.add_flag("--no-hit-margin", noHitMargin,
               "ssv mode: speculative margins from the bodies' own velocities only (the default)")
      ->excludes("--hit-margin");
  app.add_option("--threads", threads,
                 "ssv mode: threads of the narrow phase (0 = all cores; the same results for every count)")
      ->check(CLI::Range(0, 1024));
  app.add_option("--replay", replay, "write a glTF binary replay (60 Hz animation)");
  app.add_option("--mjcf", mjcf,
                 "write the scene as a MuJoCo model (ground, walls, bodies with freejoints, "
                 "timestep 1/hz; render meshes beside it) before simulating (--seconds 0: only that)");
  app.add_option("--cache", cacheDir, "approximation cache folder (default .cache/ssv; '' = off)");
  app.add_flag("--json", json, "print the metrics as one JSON object on stdout");
  app.add_flag("--quiet", quiet, "no progress on stderr");
  app.add_flag("--samples", samples, "with --json: add 60 Hz samples (t, top_height, penetration)");
  if (const int rc = parseCommandLine(app, argc, argv); rc >= 0) return rc;
#ifndef SSV_HAVE_SCENES
  std::fprintf(stderr, "ssv simulate: built without ssv::scenes (needs ssv::sim / Bullet)\n");
  return kExitFailure;
#else
  Result<sim::CollisionMode> mode = sim::parseCollisionMode(collision.c_str());
  if (!mode.ok()) {
    std::fprintf(stderr, "ssv simulate: %s\n", mode.error().c_str());
    return kExitUsage;
  }
  if (!(hz > 0) || !(seconds >= 0) || seconds > 1e6) {
    std::fprintf(stderr, "ssv simulate: --hz must be > 0 and --seconds in [0, 1e6]\n");
    return kExitUsage;
  }
  Result<scenes::SceneSpec> spec = scenes::findScene(sceneName);
  if (!spec.ok()) {
    std::fprintf(stderr, "ssv simulate: %s\n", spec.error().c_str());
    return kExitUsage;
  }
  scenes::SceneOptions so;
  so.cacheDir = cacheDir;
  so.progress = !quiet;
  Result<scenes::Scene> scene = scenes::realizeScene(*spec, so);
  if (!scene.ok()) {
    std::fprintf(stderr, "ssv simulate: %s\n", scene.error().c_str());
    return kExitUsage;
  }
  if (!quiet) {
    std::fprintf(stderr, "simulate: %s: %zu bodies, %d triangles, %d SSVs (%s), %s, %.3g s at %g Hz\n",
                 scene->name.c_str(), scene->bodies.size(), scene->totalTriangles(),
                 scene->totalSSVs(), scene->method.c_str(), collision.c_str(), seconds, hz);
  }
  if (!mjcf.empty()) {
    Result<io::MjcfResult> written = scenes::writeSceneMjcf(mjcf, *scene, hz);
    if (!written.ok()) {
      std::fprintf(stderr, "ssv simulate: %s\n", written.error().c_str());
      return kExitFailure;
    }
    if (!quiet) {
      for (const std::string& w : written->warnings) std::fprintf(stderr, "simulate: warning: %s: %s\n", mjcf.c_str(), w.c_str());
      std::fprintf(stderr, "simulate: wrote %s (%zu bodies, %zu meshes)\n", mjcf.c_str(),
                   scene->bodies.size(), written->meshPaths.size());
    }
  }
  scenes::RunOptions ro;
  ro.mode = *mode;
  ro.seconds = seconds;
  ro.hz = hz;
  ro.progress = !quiet;
  ro.solverIterations = iterations;
  ro.reduceContacts = !allContacts;
  ro.contactCache = !noCache;
  ro.marginForHits = hitMargin && !noHitMargin;
  ro.threads = threads;
  Result<scenes::RunResult> run = scenes::runScene(*scene, ro);
  if (!run.ok()) {
    std::fprintf(stderr, "ssv simulate: %s\n", run.error().c_str());
    return kExitFailure;
  }
  const scenes::RunResult& r = *run;
  if (!replay.empty()) {
    io::ReplayOptions rep;
    rep.statics = scenes::sceneStaticBoxes(*scene);
    Status st = io::writeReplayGltf(replay, scenes::sceneGltfBodies(*scene), r.sampleTimes, r.samplePoses, rep);
    if (!st.ok()) {
      std::fprintf(stderr, "ssv simulate: %s\n", st.error().c_str());
      return kExitFailure;
    }
    if (!quiet) std::fprintf(stderr, "simulate: wrote %s (%zu frames)\n", replay.c_str(), r.sampleTimes.size());
  }
  if (json) {
    const nlohmann::json j = scenes::runMetricsJson(*scene, ro, r, samples);
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s/%s: %lld steps, %.3f ms/step (median %.3f), max penetration %.3g m, KE %.3g J%s\n",
                scene->name.c_str(), sim::collisionModeName(*mode), static_cast<long long>(r.steps),
                r.msMean, r.msMedian, r.maxPenetration, r.kineticEnergyEnd,
                r.nanDetected ? ", NaN detected" : "");
    if (scene->stack) {
      std::printf("stack: top %.4f -> %.4f m, max tilt %.2f deg, %s\n", r.topHeightStart,
                  r.topHeightEnd, r.maxTiltDeg, r.standing ? "standing" : "NOT standing");
    }
  }
  return kExitOk;
#endif
}

}  // namespace ssv::cli
