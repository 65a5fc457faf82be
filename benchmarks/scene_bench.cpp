// BM_SceneStep/<scene>/<collision>: one fixed 240 Hz step of a built-in scene (ssv::scenes) with
// each collision mode (pile250 and pile1000: ssv and bullet only). The world is built
// (approximations and hull-mode convex decompositions from the .cache/ssv cache; the first run
// computes them: drop15's 15 decompositions take ~1.5 min), stepped through a fixed warm-up
// (tori50 0.25 s, drop15 2 s, pile250 and pile1000 1 s) so the bodies are in contact and settling has started, then `items` = steps are timed over a fixed window of
// 240 steps (1 s of simulated time). Counters: contacts and max_penetration_m at the end.
#if __has_include("ssv/scenes/scene.h")  // ssv::scenes is only built with ssv::sim
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "ssv/scenes/scene.h"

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
  // fall for about 1.5 s before the pile forms, the pile bodies (lowest layers at 0.6 m) land
  // within 0.4 s and the upper layers keep landing for ~1.5 s more.
  (*world)->step(scene == "drop15" ? 480 : scene.rfind("pile", 0) == 0 ? 240 : 60);
  for (auto _ : state) (*world)->step(1);
  state.SetItemsProcessed(state.iterations());
  state.counters["contacts"] = (*world)->contactPointCount();
  state.counters["max_penetration_m"] = (*world)->maxPenetration();
  state.counters["top_height_m"] = ssv::scenes::topHeight(**world);
}

const int kRegistered = [] {
  for (const char* scene : {"tori50", "drop15", "pile250", "pile1000"}) {
    for (auto mode : {ssv::sim::CollisionMode::kSsv, ssv::sim::CollisionMode::kBullet,
                      ssv::sim::CollisionMode::kMesh, ssv::sim::CollisionMode::kHull}) {
      // The piles are compared in the ssv and bullet modes only (issue 20).
      const bool pile = std::string(scene).rfind("pile", 0) == 0;
      if (pile && mode != ssv::sim::CollisionMode::kSsv && mode != ssv::sim::CollisionMode::kBullet) continue;
      const std::string name =
          std::string("BM_SceneStep/") + scene + "/" + ssv::sim::collisionModeName(mode);
      benchmark::RegisterBenchmark(name.c_str(), [scene, mode](benchmark::State& st) {
        BM_SceneStep(st, scene, mode);
      })->Iterations(240)->Unit(benchmark::kMillisecond);
    }
  }
  return 0;
}();

}  // namespace

#endif
