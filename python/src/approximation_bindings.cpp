// ssv.Mesh, ssv.load_mesh, ssv.approximate, ssv.Approximation, ssv.load: the CLI's
// `ssv approximate` pipeline (scenes/approximate_file.h, the edit replay of approx/edit_script.h)
// and its writers, so that the same options give the same bytes.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <set>

#include "python_glue.h"
#include "python_types.h"
#include "ssv/approx/edit_script.h"
#include "ssv/geometry/mass_properties.h"
#include "ssv/io/atomic_file.h"
#include "ssv/io/edit_script_json.h"
#include "ssv/io/gltf_export.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/mjcf_export.h"
#include "ssv/scenes/approximate_file.h"
#include "ssv/sim/bullet/file_export.h"

namespace py = pybind11;

namespace ssv::python {
namespace {

// The keyword options of ssv.approximate, as the CLI's flags of the same names.
struct PyOptions {
  std::string method = "auto", level = "balanced";
  std::optional<int> maxSsvs, grid, threads, clusters, samples, iouGrid;
  std::optional<double> separationAngle, similarity;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> edits;
  bool iou = false, allowOpen = false, strict = false;
};

template <class T>
void checkRange(const std::optional<T>& v, T lo, T hi, const char* name) {
  if (v && !(*v >= lo && *v <= hi))
    throw py::value_error(std::string(name) + " must be in [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "], got " + std::to_string(*v));
}

// The CLI's mapping of its flags onto ApproximateOptions (cli/approximate_command.cpp).
approx::ApproximateOptions toOptions(const PyOptions& o) {
  static const std::set<std::string> kMethods = {"auto", "components", "medial", "kmeans", "slabs"};
  if (!kMethods.count(o.method))
    throw py::value_error("method must be auto, components, medial, kmeans or slabs, not '" +
                          o.method + "'");
  approx::SegmentationLevel lv = approx::SegmentationLevel::kBalanced;
  if (!approx::parseSegmentationLevel(o.level, &lv))
    throw py::value_error("level must be tight, balanced or coarse, not '" + o.level + "'");
  checkRange(o.maxSsvs, 1, 100000, "max_ssvs");
  checkRange(o.grid, 8, 1024, "grid");
  checkRange(o.threads, 0, 1024, "threads");
  checkRange(o.clusters, 1, 100000, "clusters");
  checkRange(o.samples, 1, 10000000, "samples");
  checkRange(o.iouGrid, 4, 2048, "iou_grid");
  checkRange(o.separationAngle, 1.0, 180.0, "separation_angle");
  checkRange(o.similarity, 1e-6, 1.0, "similarity");
  approx::ApproximateOptions opt;
  opt.method = o.method == "auto"     ? approx::RegionMethod::kAuto
               : o.method == "medial" ? approx::RegionMethod::kMedial
               : o.method == "kmeans" ? approx::RegionMethod::kKMeans
               : o.method == "slabs"  ? approx::RegionMethod::kSlabs
                                      : approx::RegionMethod::kComponents;
  if (o.clusters) opt.clusters = *o.clusters;
  if (o.seed) opt.seed = *o.seed;
  if (o.similarity) opt.fit.similarityRatio = *o.similarity;
  if (o.samples) opt.error.samplesPerSSV = *o.samples;
  if (o.iouGrid) opt.error.iouGrid = *o.iouGrid;
  opt.error.computeIoU = o.iou;
  opt.medial = approx::medialPreset(lv);
  if (o.grid) opt.medial.grid = *o.grid;
  if (o.separationAngle) opt.medial.separationAngleDeg = *o.separationAngle;
  if (o.maxSsvs) opt.medial.maxSSVs = *o.maxSsvs;
  opt.medial.fit = opt.fit;
  opt.medial.threads = o.threads.value_or(0);
  return opt;
}

// `ssv approximate --edits`: the editor's save path (cli/edit_command_replay.cpp).
Result<io::ApproximationFile> approximateEdits(const scenes::MeshInput& in, const PyOptions& o,
                                               const approx::ApproximateOptions& opt) {
  using R = Result<io::ApproximationFile>;
  const std::string base = o.method == "auto" ? "medial" : o.method;
  if (base != "medial" && base != "components")
    return R::failure("edits start from the editor's base: method medial or components, not '" +
                      base + "'");
  auto script = io::readEditScript(*o.edits);
  if (!script) return R::failure(script.error());
  approx::EditBaseOptions bo;
  bo.medial = base == "medial";
  bo.medialOptions = opt.medial;
  bo.level = o.level;
  approx::EditBase eb = approx::makeEditBase(in.prepared.mesh, bo);
  auto edited = approx::approximateWithEdits(in.prepared.mesh, eb.segmentation, *script, {},
                                             opt.fit, opt.error);
  if (!edited) return R::failure(*o.edits + ": " + edited.error());
  io::EditSource src;
  src.meshPath = in.path;
  src.inputTriangles = in.input.numTriangles();
  src.inputVertices = in.input.numVertices();
  src.originalTriangle = in.prepared.originalTriangle;
  src.baseName = eb.name;
  src.level = o.level;
  src.maxSSVs = bo.medial ? opt.medial.maxSSVs : 0;
  return io::editedApproximationFile(*edited, src);
}

// Everything one approximation owns, so that a worker abandoned on Ctrl+C can finish alone.
struct ApproximateJob {
  bool isMesh = false;
  TriangleMesh mesh;  // isMesh: the Mesh's triangles
  std::string path;   // the file, or the Mesh's path ("" for arrays)
  PyOptions options;
  approx::ApproximateOptions approximate;
  io::PrepareMeshOptions prepare;
  PyApproximation out;
  std::string error;
};

void runJob(ApproximateJob& job, const std::shared_ptr<Poller>& poller) {
  auto quiet = [](const std::string&) {};
  const std::string& path = job.path;
  Result<scenes::MeshInput> in =
      job.isMesh ? scenes::prepareMeshInput(std::move(job.mesh), path.empty() ? "mesh" : path,
                                            job.prepare, quiet)
                 : scenes::readMeshInput(path, job.prepare, quiet);
  if (!in.ok()) {
    job.error = in.error();
    return;
  }
  in->path = path;
  approx::ApproximateOptions opt = job.approximate;
  opt.onProgress = [poller](const std::string& s, double f) { return (*poller)(s, f); };
  if (job.options.edits) {
    Result<io::ApproximationFile> f = approximateEdits(*in, job.options, opt);
    if (f.ok())
      job.out.file = std::move(*f);
    else
      job.error = f.error();
  } else if (Result<approx::ApproximateResult> r = approx::approximate(in->prepared.mesh, opt);
             r.ok()) {
    job.out.file = scenes::approximationFile(*in, *r, opt, job.options.level);
  } else {
    job.error = (path.empty() ? std::string("mesh") : path) + ": " + r.error();
  }
  job.out.mesh = std::make_shared<TriangleMesh>(std::move(in->prepared.mesh));
}

PyApproximation approximatePy(const py::object& meshOrPath, const PyOptions& o,
                              const py::object& progress) {
  auto job = std::make_shared<ApproximateJob>();
  job->options = o;
  job->approximate = toOptions(o);
  job->prepare.allowOpen = o.allowOpen;
  job->prepare.fixOrientation = !o.strict;
  job->isMesh = py::isinstance<PyMesh>(meshOrPath);
  if (job->isMesh) {
    const PyMesh& pm = meshOrPath.cast<const PyMesh&>();
    job->mesh = pm.mesh;
    job->path = pm.path;
  } else {
    job->path = py::str(meshOrPath).cast<std::string>();
  }
  auto poller = std::make_shared<Poller>(progress);
  runInterruptible(poller, [job, poller] { runJob(*job, poller); });
  if (!job->error.empty()) raiseFailure(job->error);
  return std::move(job->out);
}

}  // namespace

void bindApproximation(py::module_& m) {
  bindApproximationClass(m);
  m.def(
      "approximate",
      [](const py::object& meshOrPath, const std::string& method, std::optional<int> maxSsvs,
         std::optional<std::string> level, std::optional<std::string> edits,
         std::optional<int> threads, const py::object& progress, std::optional<int> grid,
         std::optional<double> separationAngle, std::optional<int> clusters,
         std::optional<std::uint64_t> seed, std::optional<double> similarity,
         std::optional<int> samples, bool iou, std::optional<int> iouGrid, bool allowOpen,
         bool strict) {
        PyOptions o;
        o.method = method;
        o.maxSsvs = maxSsvs;
        if (level) o.level = *level;
        o.edits = edits;
        o.threads = threads;
        o.grid = grid;
        o.separationAngle = separationAngle;
        o.clusters = clusters;
        o.seed = seed;
        o.similarity = similarity;
        o.samples = samples;
        o.iou = iou;
        o.iouGrid = iouGrid;
        o.allowOpen = allowOpen;
        o.strict = strict;
        return approximatePy(meshOrPath, o, progress);
      },
      py::arg("mesh_or_path"), py::arg("method") = "auto", py::arg("max_ssvs") = py::none(),
      py::arg("level") = py::none(), py::arg("edits") = py::none(), py::arg("threads") = py::none(),
      py::arg("progress") = py::none(), py::kw_only(), py::arg("grid") = py::none(),
      py::arg("separation_angle") = py::none(), py::arg("clusters") = py::none(),
      py::arg("seed") = py::none(), py::arg("similarity") = py::none(),
      py::arg("samples") = py::none(), py::arg("iou") = false, py::arg("iou_grid") = py::none(),
      py::arg("allow_open") = false, py::arg("strict") = false,
      "Fit swept sphere volumes to a closed mesh: `ssv approximate` with the same options.\n\n"
      "mesh_or_path: a Mesh or a mesh file (OFF, OBJ, STL, PLY, glTF/GLB).\n"
      "method: auto | medial | components | kmeans | slabs (the CLI's --method).\n"
      "max_ssvs, level (tight | balanced | coarse), grid, separation_angle (degrees),\n"
      "clusters, seed, similarity, samples, iou, iou_grid, allow_open, strict: the CLI's flags.\n"
      "edits: an `ssv edit` script (.edits.json) replayed on the editor's base (--edits).\n"
      "threads: worker threads (None or 0 = all cores; the result does not depend on it).\n"
      "progress: None or a callable progress(stage: str, fraction: float); raising in it\n"
      "cancels the run and re-raises. Ctrl+C raises KeyboardInterrupt between stages.\n"
      "Raises OSError (unreadable file) or ValueError (bad mesh or options) with the CLI's\n"
      "one-line message. The GIL is released while it runs.");
}

}  // namespace ssv::python
