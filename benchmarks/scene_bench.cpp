// BM_SceneStep/<scene>/<collision>: one fixed 240 Hz step of a built-in scene (ssv::scenes) with
// each collision mode (pile250 and pile1000: ssv and bullet only). The world is built
// (approximations and hull-mode convex decompositions from the .cache/ssv cache; the first run
// computes them: drop15's 15 decompositions take ~1.5 min), stepped through a fixed warm-up
// (tori50 0.25 s, drop15 2 s, pile250 and pile1000 1 s) so the bodies are in contact and settling has started, then `items` = steps are timed over a fixed window of
// 240 steps (1 s of simulated time). Counters: contacts and max_penetration_m at the end.
// BM_SceneStep/<scene>/mujoco: the same scene exported by ssv::scenes::writeSceneMjcf (as
// `ssv simulate SCENE --mjcf`) and stepped by MuJoCo 2.2 (mj_step with the model's defaults:
// Newton solver, pyramidal cones; the same timestep, warm-up and window; buffers raised in the
// model); also max_penetration_run_m (deepest contact over warm-up and window) and
// mujoco_warnings (full buffers etc.; 0 in a valid run).
#if __has_include("ssv/scenes/scene.h")  // ssv::scenes is only built with ssv::sim
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "mujoco_peer.h"
#include "ssv/scenes/scene.h"
#include "ssv/scenes/scene_export.h"

namespace {

using ssv::scenes::Scene;

const Scene* cachedScene(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Scene>> scenes;
  auto it = scenes.find(name);
  if (it != scenes.end()) return it->second.get();
  ssv::Result<ssv::scenes::SceneSpec> spec = ssv::scenes::builtinScene(name);
  if (!spec.ok()) return nullptr;
  ssv::scenes::SceneOptions o;
  o.progress = true;
  ssv::Result<Scene> s = ssv::scenes::realizeScene(*spec, o);
  if (!s.ok()) {
    std::fprintf(stderr, "scene_bench: %s\n", s.error().c_str());
    return nullptr;
  }
  return scenes.emplace(name, std::make_unique<Scene>(std::move(*s))).first->second.get();
}

void BM_SceneStep(benchmark::State& state, const std::string& scene, ssv::sim::CollisionMode mode) {
  const Scene* s = cachedScene(scene);
  if (s == nullptr) {
    state.SkipWithError("scene could not be realised");
    return;
  }
  ssv::sim::WorldOptions wo;
  wo.mode = mode;
  ssv::Result<std::unique_ptr<ssv::sim::World>> world = ssv::scenes::buildWorld(*s, wo, true);
  if (!world.ok()) {
    state.SkipWithError(world.error().c_str());
    return;
  }
  // Warm-up until settling has started: the tori are in contact at once; the drop15 bodies
  // fall for about 1.5 s before the pile forms; the piles' lowest layer (a bounding radius plus
  // 5 cm above the floor: 0.59 m) lands within 0.35 s and the upper layers (1.12 m apart, the
  // top one 10.7 m up) keep landing for ~1 s more.
  (*world)->step(scene == "drop15" ? 480 : scene.rfind("pile", 0) == 0 ? 240 : 60);
  for (auto _ : state) (*world)->step(1);
  state.SetItemsProcessed(state.iterations());
  state.counters["contacts"] = (*world)->contactPointCount();
  state.counters["max_penetration_m"] = (*world)->maxPenetration();
  state.counters["top_height_m"] = ssv::scenes::topHeight(**world);
}

void BM_SceneStepMujoco(benchmark::State& state, const std::string& scene) {
  const Scene* s = cachedScene(scene);
  if (s == nullptr) {
    state.SkipWithError("scene could not be realised");
    return;
  }
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("ssv_bench_mjcf_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / (scene + ".xml")).string();
  const ssv::Result<ssv::io::MjcfResult> written = ssv::scenes::writeSceneMjcf(path, *s, ssv::sim::WorldOptions().hz);
  if (!written.ok()) {
    state.SkipWithError(written.error().c_str());
    return;
  }
  const auto mj = ssv::bench::loadMujoco(path);
  std::filesystem::remove_all(dir);
  if (!mj->ok()) {
    state.SkipWithError(("MuJoCo: " + mj->error).c_str());
    return;
  }
  double deepest = 0;
  for (int i = 0; i < (scene == "drop15" ? 480 : 60); ++i) {
    mj_step(mj->m, mj->d);
    deepest = std::max(deepest, ssv::bench::mujocoDeepestContact(mj->d));
  }
  for (auto _ : state) {  // (the deepest-contact scan is O(contacts), ~0.1 % of a step)
    mj_step(mj->m, mj->d);
    deepest = std::max(deepest, ssv::bench::mujocoDeepestContact(mj->d));
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["contacts"] = mj->d->ncon;
  state.counters["max_penetration_m"] = ssv::bench::mujocoDeepestContact(mj->d);
  state.counters["max_penetration_run_m"] = deepest;
  state.counters["top_height_m"] = ssv::bench::mujocoTopHeight(mj->m, mj->d);
  state.counters["mujoco_warnings"] = ssv::bench::mujocoDataWarnings(mj->d) + static_cast<double>(ssv::bench::mujocoWarnings().size());
}

const int kRegistered = [] {
  for (const char* scene : {"tori50", "drop15", "pile250", "pile1000"}) {
    for (auto mode : {ssv::sim::CollisionMode::kSsv, ssv::sim::CollisionMode::kBullet,
                      ssv::sim::CollisionMode::kMesh, ssv::sim::CollisionMode::kHull}) {
      // The piles are compared in the ssv and bullet modes only (the mesh and hull modes take
      // minutes per step there).
      const bool pile = std::string(scene).rfind("pile", 0) == 0;
      if (pile && mode != ssv::sim::CollisionMode::kSsv && mode != ssv::sim::CollisionMode::kBullet) continue;
      const std::string name =
          std::string("BM_SceneStep/") + scene + "/" + ssv::sim::collisionModeName(mode);
      benchmark::RegisterBenchmark(name.c_str(), [scene, mode](benchmark::State& st) {
        BM_SceneStep(st, scene, mode);
      })->Iterations(240)->Unit(benchmark::kMillisecond);
    }
    const std::string name = std::string("BM_SceneStep/") + scene + "/mujoco";
    benchmark::RegisterBenchmark(name.c_str(), [scene](benchmark::State& st) {
      BM_SceneStepMujoco(st, scene);
    })->Iterations(240)->Unit(benchmark::kMillisecond);
  }
  return 0;
}();

}  // namespace

#endif
