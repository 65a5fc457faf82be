// ssv_mujoco_run: steps an MJCF (e.g. `ssv simulate SCENE --mjcf OUT.xml --seconds 0`) in
// MuJoCo 2.2 for a fixed simulated time at the model's timestep and prints the metrics of
// `ssv simulate --json` that apply: ms_per_step, max_penetration (deepest contact over the run:
// −min over contacts of dist), penetration_at_end, kinetic_energy_end, top_height_start/end
// (highest centre of mass), max_tilt_deg (body Z against world Z), standing (top end ≥ 0.98 ·
// start and tilt ≤ 5°, as ssv::scenes::runScene), mujoco_warnings (full buffers and the like),
// peak contacts / constraint rows against nconmax / njmax, and with --samples 60 Hz samples. The model and data are MuJoCo's defaults as written.
//
//   ssv_mujoco_run MODEL.xml [--seconds S (10)] [--samples] [--stack] [--scene NAME] [--quiet]
// (top heights, tilt and standing only with --stack, as ssv simulate reports them for stacks)
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mujoco_peer.h"

int main(int argc, char** argv) {
  CLI::App app{"Step an MJCF model in MuJoCo and print ssv simulate's metrics as JSON.", "ssv_mujoco_run"};
  std::string path, scene;
  double seconds = 10.0;
  bool samples = false, quiet = false, stack = false;
  app.add_option("model", path, "MJCF file (ssv simulate SCENE --mjcf OUT.xml)")->required();
  app.add_option("--seconds", seconds, "simulated time (10)")->check(CLI::Range(0.0, 1e6));
  app.add_option("--scene", scene, "scene name for the JSON (default: the model's file stem)");
  app.add_flag("--samples", samples, "add 60 Hz samples (t, top_height, penetration)");
  app.add_flag("--quiet", quiet, "no progress on stderr");
  app.add_flag("--stack", stack, "the model is a stack: report top height, tilt and standing");
  CLI11_PARSE(app, argc, argv);
  const auto mj = ssv::bench::loadMujoco(path);
  if (!mj->ok()) {
    std::fprintf(stderr, "%s: MuJoCo cannot load it (%s)\n", path.c_str(), mj->error.c_str());
    return 1;
  }
  mjModel* m = mj->m;
  mjData* d = mj->d;
  m->opt.enableflags |= mjENBL_ENERGY;  // d->energy[1] = kinetic energy
  const long steps = std::lround(std::ceil(seconds / m->opt.timestep - 1e-9));
  const long perSample = std::max(1L, std::lround(1.0 / (60.0 * m->opt.timestep)));
  const double top0 = ssv::bench::mujocoTopHeight(m, d);
  double deepest = ssv::bench::mujocoDeepestContact(d), tilt = ssv::bench::mujocoMaxTiltDeg(m, d), window = deepest;
  int peakContacts = d->ncon, peakRows = d->nefc;
  std::vector<double> ts{0.0}, tops{top0}, pens{deepest}, ms;
  ms.reserve(static_cast<size_t>(steps));
  for (long i = 1; i <= steps; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    mj_step(m, d);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    peakContacts = std::max(peakContacts, d->ncon);
    peakRows = std::max(peakRows, d->nefc);
    const double pen = ssv::bench::mujocoDeepestContact(d);
    deepest = std::max(deepest, pen);
    window = std::max(window, pen);
    tilt = std::max(tilt, ssv::bench::mujocoMaxTiltDeg(m, d));
    if (i % perSample == 0) {
      ts.push_back(d->time);
      tops.push_back(ssv::bench::mujocoTopHeight(m, d));
      pens.push_back(window);
      window = 0;
    }
    if (!quiet && i % 2400 == 0) std::fprintf(stderr, "mujoco_run: %ld/%ld steps\n", i, steps);
  }
  double mean = 0;
  for (double x : ms) mean += x;
  mean = ms.empty() ? 0 : mean / static_cast<double>(ms.size());
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  const auto at = [&](double q) { return sorted.empty() ? 0.0 : sorted[static_cast<size_t>(q * static_cast<double>(sorted.size() - 1))]; };
  mj_forward(m, d);
  const double top1 = ssv::bench::mujocoTopHeight(m, d);
  nlohmann::json j;
  j["scene"] = scene.empty() ? std::filesystem::path(path).stem().string() : scene;
  j["collision"] = "mujoco";
  j["hz"] = 1.0 / m->opt.timestep;
  j["seconds"] = seconds;
  j["bodies"] = m->nbody - 1;
  j["steps"] = steps;
  j["ms_per_step"] = {{"mean", mean}, {"median", at(0.5)}, {"p95", at(0.95)}};
  j["max_penetration"] = deepest;
  j["penetration_at_end"] = ssv::bench::mujocoDeepestContact(d);
  j["kinetic_energy_end"] = d->energy[1];
  if (stack) {
    j["top_height_start"] = top0;
    j["top_height_end"] = top1;
    j["max_tilt_deg"] = tilt;
    j["standing"] = top1 >= 0.98 * top0 && tilt <= 5.0;
  }
  j["mujoco_warnings"] = ssv::bench::mujocoDataWarnings(d) + static_cast<int>(ssv::bench::mujocoWarnings().size());
  j["contacts_at_end"] = d->ncon;
  j["peak_contacts"] = peakContacts;  // against the model's nconmax
  j["peak_constraint_rows"] = peakRows;  // against njmax
  j["nconmax"] = m->nconmax;
  j["njmax"] = m->njmax;
  if (samples) j["samples"] = {{"t", ts}, {"top_height", tops}, {"penetration", pens}};
  std::printf("%s\n", j.dump(2).c_str());
  return 0;
}
