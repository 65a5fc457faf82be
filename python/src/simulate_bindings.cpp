// ssv.simulate and ssv.SimResult: scenes::realizeScene + scenes::runScene (as `ssv simulate`),
// the steps run with the GIL released and Ctrl+C polled between steps.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Geometry>
#include <memory>

#include "python_glue.h"
#include "ssv/io/replay_gltf.h"
#include "ssv/scenes/scene_export.h"
#include "ssv/scenes/scene_run.h"
#include "ssv/sim/world.h"

namespace py = pybind11;

namespace ssv::python {
namespace {

struct SimResult {
  std::shared_ptr<const scenes::Scene> scene;
  scenes::RunOptions options;
  scenes::RunResult run;
};

py::array_t<double> trajectories(const SimResult& r) {
  const py::ssize_t T = py::ssize_t(r.run.samplePoses.size());
  const py::ssize_t B = py::ssize_t(r.scene->bodies.size());
  py::array_t<double> a({T, B, py::ssize_t(7)});
  auto w = a.mutable_unchecked<3>();
  for (py::ssize_t t = 0; t < T; ++t)
    for (py::ssize_t b = 0; b < B; ++b) {
      const Transform& x = r.run.samplePoses[std::size_t(t)][std::size_t(b)];
      Eigen::Quaterniond q(x.R);
      if (q.w() < 0.0) q.coeffs() = -q.coeffs();
      const double v[7] = {x.p.x(), x.p.y(), x.p.z(), q.w(), q.x(), q.y(), q.z()};
      for (int c = 0; c < 7; ++c) w(t, b, c) = v[c];
    }
  return a;
}

SimResult simulatePy(const std::string& sceneName, double seconds, const std::string& collision,
                     std::optional<int> threads, double hz, const std::string& cache,
                     const py::object& progress) {
  Result<sim::CollisionMode> mode = sim::parseCollisionMode(collision.c_str());
  if (!mode.ok()) throw py::value_error(mode.error());
  if (!(hz > 0) || !(seconds >= 0) || seconds > 1e6)
    throw py::value_error("hz must be > 0 and seconds in [0, 1e6]");
  if (threads && (*threads < 0 || *threads > 1024))
    throw py::value_error("threads must be in [0, 1024]");
  struct Job {
    SimResult out;
    std::string error;
  };
  auto job = std::make_shared<Job>();
  job->out.options.mode = *mode;
  job->out.options.seconds = seconds;
  job->out.options.hz = hz;
  job->out.options.threads = threads.value_or(0);
  auto poller = std::make_shared<Poller>(progress);
  runInterruptible(poller, [job, poller, sceneName, cache] {
    Result<scenes::SceneSpec> spec = scenes::findScene(sceneName);
    if (!spec.ok()) {
      job->error = spec.error();
      return;
    }
    scenes::SceneOptions so;
    so.cacheDir = cache;
    Result<scenes::Scene> scene = scenes::realizeScene(*spec, so);
    if (!scene.ok()) {
      job->error = scene.error();
      return;
    }
    job->out.scene = std::make_shared<const scenes::Scene>(std::move(*scene));
    scenes::RunOptions ro = job->out.options;
    ro.onProgress = [poller](const std::string& s, double f) { return (*poller)(s, f); };
    Result<scenes::RunResult> run = scenes::runScene(*job->out.scene, ro);
    if (run.ok())
      job->out.run = std::move(*run);
    else
      job->error = run.error();
  });
  if (!job->error.empty()) raiseFailure(job->error);
  return std::move(job->out);
}

}  // namespace

void bindSimulate(py::module_& m) {
  py::class_<SimResult>(m, "SimResult",
                        "The outcome of ssv.simulate: poses sampled at 60 Hz and the metrics.")
      .def_property_readonly("trajectories", &trajectories,
                             "(T, B, 7) float64 world-from-mesh pose of every body at every "
                             "sample: x, y, z (m), qw, qx, qy, qz (unit, qw >= 0).")
      .def_property_readonly(
          "times",
          [](const SimResult& r) {
            return py::array_t<double>(py::ssize_t(r.run.sampleTimes.size()),
                                       r.run.sampleTimes.data());
          },
          "(T,) float64 sample times (s).")
      .def_property_readonly(
          "body_names",
          [](const SimResult& r) {
            std::vector<std::string> n;
            for (const auto& b : r.scene->bodies) n.push_back(b.name);
            return n;
          },
          "names of the B bodies, in trajectory order.")
      .def_property_readonly(
          "metrics",
          [](const SimResult& r) {
            const nlohmann::json j = scenes::runMetricsJson(*r.scene, r.options, r.run, false);
            return py::module_::import("json").attr("loads")(j.dump());
          },
          "dict: the metrics `ssv simulate --json` prints (state_hash, max_penetration, ...).")
      .def(
          "save_replay",
          [](const SimResult& r, const std::string& path) {
            io::ReplayOptions rep;
            rep.statics = scenes::sceneStaticBoxes(*r.scene);
            Status st = io::writeReplayGltf(path, scenes::sceneGltfBodies(*r.scene),
                                            r.run.sampleTimes, r.run.samplePoses, rep);
            if (!st.ok()) raiseFailure(st.error());
          },
          py::arg("path"), "Write the replay .glb of `ssv simulate --replay` (open in ssv view).");
  m.def("simulate", &simulatePy, py::arg("scene"), py::arg("seconds"), py::arg("collision") = "ssv",
        py::arg("threads") = py::none(), py::kw_only(), py::arg("hz") = 240.0,
        py::arg("cache") = ".cache/ssv", py::arg("progress") = py::none(),
        "Simulate a built-in scene (tori50, drop15, ...) or a scene file: `ssv simulate`.\n\n"
        "collision: ssv | bullet | mesh | hull. threads: None or 0 = all cores (the same\n"
        "result for any count). cache: the approximation cache folder ('' = off).\n"
        "progress(stage, fraction) is called as the steps run; Ctrl+C raises\n"
        "KeyboardInterrupt between steps. Raises ValueError / OSError with the CLI's message.");
}

}  // namespace ssv::python
