// ssv approximate MESH -o OUT.ssv.json [--gltf OUT.glb] [--regions LABELS.txt] [--json] ...
// readMesh → prepareMesh (counts open / non-manifold defects, one warning line) → approximate →
// writeApproximation (atomic) and optional writeGltf. Prints a one-line summary (or --json stats)
// on stdout.
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include "approximate_batch.h"
#include "approximation_outputs.h"
#include "commands.h"
#include "ssv/approx/approximate.h"
#include "ssv/io/atomic_file.h"
#include "ssv/io/gltf_export.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/mesh_validate.h"
#include "ssv/io/ssv_json.h"
#include "ssv/scenes/approximate_file.h"
#include "ssv/sim/bullet/file_export.h"

namespace ssv::cli {
namespace {

// One integer label per line (blank lines and surrounding spaces ignored).
Result<std::vector<int>> readLabels(const std::string& path) {
  Result<std::string> text = io::readFile(path);
  if (!text.ok()) return Result<std::vector<int>>::failure(text.error());
  std::vector<int> labels;
  std::istringstream in(*text);
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos) continue;
    const auto e = line.find_last_not_of(" \t\r");
    const std::string tok = line.substr(b, e - b + 1);
    std::size_t used = 0;
    long v = 0;
    try {
      v = std::stol(tok, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != tok.size() || v < 0 || v > 1000000000L) {
      return Result<std::vector<int>>::failure(path + ":" + std::to_string(lineNo) + ": '" + tok +
                                               "' is not a non-negative integer label");
    }
    labels.push_back(static_cast<int>(v));
  }
  return labels;
}

}  // namespace

// approximate_edits.cpp: `--edits`, the editor's save path run headless.
int runApproximateEdits(const std::string& meshPath, const TriangleMesh& input,
                        const io::PreparedMesh& prepared, const std::string& editsPath,
                        const std::string& outPath, const ExtraOutputs& extra,
                        const std::string& baseMethod, const std::string& level,
                        const approx::ApproximateOptions& opt, bool json, bool quiet);

namespace {

/// Everything `ssv approximate` reads from its command line.
struct ApproximateRequest {
  std::string meshPath, outPath, gltfPath, regionsPath, method = "auto";
  bool json = false, quiet = false, allowOpen = false, iou = false;
  approx::ApproximateOptions opt;
  std::string mjcfPath;
  double density = 1000.0;
  std::string editsPath;
  std::string level = "balanced";
  int grid = 0, maxSsvs = 0;
  double separationAngle = 0.0;
  std::string stage = "full";
  std::string bulletPath;
  bool strict = false;
  int jobs = 0, threads = 0;
  bool methodGiven = false;  ///< --method on the command line (set after parsing)
  double scale = 1.0;        ///< --scale: factor on the file's coordinates
  bool perNode = false;      ///< --per-node: one approximation per node, -o is a folder
  bool noRefine = false;     ///< --no-refine
};

/// Inputs, outputs and the region method's options, in the order --help lists them.
void addInputAndMethodOptions(CLI::App& app, ApproximateRequest& r) {
  app.add_option("mesh", r.meshPath,
                 "input mesh (OFF, OBJ, STL, PLY, glTF/GLB, or a format of the Open Asset Import "
                 "Library: FBX, COLLADA, .blend, 3DS, X, ...)")
      ->required();
  app.add_option("--scale", r.scale,
                 "multiply the file's coordinates by S (e.g. 0.01: centimetres to metres); "
                 "recorded as source.scale")
      ->check(CLI::PositiveNumber);
  app.add_option("-o,--output", r.outPath, "output .ssv.json")->required();
  app.add_option("--gltf", r.gltfPath, "also write a .glb with the render mesh and colliders");
  app.add_option("--mjcf", r.mjcfPath,
                 "also write a MuJoCo model OUT.xml (SSVs as sphere/capsule/box geoms, mass of the "
                 "mesh, render mesh OUT.stl beside it); a folder when MESH is a folder");
  app.add_option("--density", r.density, "kg/m^3 for the mass in --mjcf and --gltf (default 1000)")
      ->check(CLI::Range(1e-12, 1e12));
  app.add_option("--edits", r.editsPath,
                 "replay an ssv edit script (cut/merge/grow) on the editor's base segmentation "
                 "(medial with --level/--max-ssvs/--grid, or --method components): the same "
                 "bytes as 'ssv edit' saves");
  app.add_option("--regions", r.regionsPath,
                 "one integer label per input triangle, one per line (implies --method given)");
  app.add_option("--method", r.method,
                 "region method (default auto: medial, Kim et al. §4, or on machined parts the "
                 "best by the union error of medial, components, kmeans and slab stacks)")
      ->check(CLI::IsMember({"auto", "components", "medial", "kmeans", "given", "slabs"}));
  app.add_flag("--organic-edit", r.opt.autoMethod.organic,
               "--method auto on organic meshes: edit the medial result with k-means SSVs "
               "against the union error (AutoMethodOptions::organic; off by default)");
  app.add_option("--clusters", r.opt.clusters, "clusters for --method kmeans (default 12)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--seed", r.opt.seed, "seed of k-means++ (default 1)");
  app.add_option("--level", r.level, "medial presets: tight|balanced|coarse (default balanced)")
      ->check(CLI::IsMember({"tight", "balanced", "coarse"}));
  app.add_option("--grid", r.grid, "medial: distance-field cells along the longest axis (128)")
      ->check(CLI::Range(8, 1024));
  app.add_option("--separation-angle", r.separationAngle,
                 "medial: separation angle theta in degrees (60)")
      ->check(CLI::Range(1.0, 180.0));
  app.add_option("--max-ssvs", r.maxSsvs, "medial: merge regions until at most N SSVs")
      ->check(CLI::Range(1, 100000));
  app.add_option("--stage", r.stage,
                 "medial: 'medial' stops after the medial axis and writes only it (default full)")
      ->check(CLI::IsMember({"full", "medial"}));
}

/// Fitting, error, input checks, output and batch options (after addInputAndMethodOptions).
void addFitErrorAndRunOptions(CLI::App& app, ApproximateRequest& r) {
  app.add_option("--similarity", r.opt.fit.similarityRatio,
                 "PCA similarity ratio for the SSV type, in (0,1] (default 0.5)")
      ->check(CLI::Range(1e-6, 1.0));
  app.add_option("--samples", r.opt.error.samplesPerSSV,
                 "surface samples per SSV for eps2 / Hausdorff (default 2000)")
      ->check(CLI::Range(1, 10000000));
  app.add_flag("--iou", r.iou, "also measure the volume IoU of the SSV union vs the mesh");
  app.add_option("--iou-grid", r.opt.error.iouGrid, "IoU grid cells along the longest axis (128)")
      ->check(CLI::Range(4, 2048));
  app.add_flag("--allow-open", r.allowOpen,
               "accepted for compatibility (open meshes are always accepted)");
  app.add_flag("--json", r.json, "print the stats as one JSON object on stdout");
  app.add_flag("-q,--quiet", r.quiet, "no progress on stderr");
  // Batch mode, Bullet export, strict input, threads (approximate_batch.cpp, docs/commands.md).
  app.add_option("--bullet", r.bulletPath,
                 "also write the SSVs as a btCompoundShape (.bullet, btBulletWorldImporter)");
  app.add_flag("--strict", r.strict,
               "refuse inconsistently oriented or inward-facing meshes instead of fixing them");
  app.add_option("--jobs", r.jobs, "MESH is a folder: meshes approximated in parallel (cores)")
      ->check(CLI::Range(1, 1024));
  app.add_option("--threads", r.threads, "worker threads per mesh (0 = all cores; same output)")
      ->check(CLI::Range(0, 1024));
}

/// Options for assets as artists ship them: sheets (thin parts) and one approximation per node.
void addAssetOptions(CLI::App& app, ApproximateRequest& r) {
  app.add_option("--min-thickness", r.opt.sheets.minThickness,
                 "thinnest solid, mesh units: parts with no solid this thick (leaves, planes, "
                 "one-sided walls) become SSVs at least this thick (default 0.5% of the diagonal)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--per-node", r.perNode,
               "one approximation per node of the file (transforms applied): -o is a folder, "
               "written OUT/<node>.ssv.json");
}

/// The joint refinement and the enclosure (joint_refinement.h, enclose.h).
void addRefineOptions(CLI::App& app, ApproximateRequest& r) {
  app.add_flag("--no-refine", r.noRefine,
               "skip the joint refinement of all SSVs against the union error and volume");
  app.add_flag("--enclose", r.opt.enclose,
               "grow the SSVs until their union covers every point of the mesh surface");
  app.add_option("--enclose-add", r.opt.enclosure.maxAdded,
                 "with --enclose, SSVs that may be added over far parts of the mesh (-1 = as "
                 "many as the fit has, 0 = grow radii only; default -1)")
      ->check(CLI::Range(-1, 1000000));
}

/// Refuses unwritable outputs before any work (and so never writes one file of several):
/// kExitFailure with a one-line message, or −1 when every output can be written.
int checkOutputsWritable(const ApproximateRequest& r) {
  for (const std::string* out : {&r.outPath, &r.gltfPath, &r.bulletPath, &r.mjcfPath}) {
    if (out->empty()) continue;
    const std::filesystem::path folder = std::filesystem::path(*out).parent_path();
    const std::string f = folder.empty() ? "." : folder.string();
    if (!std::filesystem::is_directory(f) || ::access(f.c_str(), W_OK) != 0) {
      std::fprintf(stderr,
                   "%s: cannot write (folder '%s' does not exist or is not writable); check the "
                   "output path\n",
                   out->c_str(), f.c_str());
      return kExitFailure;
    }
    if (std::filesystem::is_directory(*out)) {
      std::fprintf(stderr, "%s: cannot write (is a folder); give a file name\n", out->c_str());
      return kExitFailure;
    }
  }
  return -1;
}

/// Resolves --method / --regions into r.opt.method and fills r.opt from the medial preset and
/// the options: kExitUsage with a one-line message for a contradiction, else −1.
int resolveMethodOptions(ApproximateRequest& r) {
  if (!r.regionsPath.empty()) {
    if (r.methodGiven && r.method != "given") {
      std::fprintf(stderr, "ssv approximate: --regions needs --method given, not '%s'\n",
                   r.method.c_str());
      return kExitUsage;
    }
    r.method = "given";
  } else if (r.method == "given") {
    std::fprintf(stderr, "ssv approximate: --method given needs --regions LABELS.txt\n");
    return kExitUsage;
  }
  approx::ApproximateOptions& opt = r.opt;
  opt.method = r.method == "auto"     ? approx::RegionMethod::kAuto
               : r.method == "medial" ? approx::RegionMethod::kMedial
               : r.method == "kmeans" ? approx::RegionMethod::kKMeans
               : r.method == "given"  ? approx::RegionMethod::kGiven
               : r.method == "slabs"  ? approx::RegionMethod::kSlabs
                                      : approx::RegionMethod::kComponents;
  opt.error.computeIoU = r.iou;
  opt.refine.enabled = !r.noRefine;
  approx::SegmentationLevel lv = approx::SegmentationLevel::kBalanced;
  approx::parseSegmentationLevel(r.level, &lv);  // validated by IsMember above
  opt.medial = approx::medialPreset(lv);
  if (r.grid > 0) opt.medial.grid = r.grid;
  if (r.separationAngle > 0.0) opt.medial.separationAngleDeg = r.separationAngle;
  if (r.maxSsvs > 0) opt.medial.maxSSVs = r.maxSsvs;
  opt.medial.fit = opt.fit;
  opt.medial.threads = r.threads;
  opt.progress = !r.quiet;
  return -1;
}

using Progress = std::function<void(const std::string&)>;

/// The input mesh as read and as prepared for the pipeline.
using LoadedMesh = scenes::MeshInput;

/// Reads, range-checks and prepares r.meshPath (prints the one-line error on failure).
std::optional<LoadedMesh> loadMesh(const ApproximateRequest& r, const Progress& progress) {
  io::PrepareMeshOptions prep;
  prep.allowOpen = r.allowOpen;
  prep.fixOrientation = !r.strict;  // --strict: refuse instead of re-orienting
  Result<LoadedMesh> mesh = scenes::readMeshInput(r.meshPath, prep, progress, r.scale);
  if (!mesh.ok()) {
    std::fprintf(stderr, "%s\n", mesh.error().c_str());
    return std::nullopt;
  }
  if (mesh->prepared.defects
          .any()) {  // one line per asset, even with --quiet: the input is not clean
    std::fprintf(stderr, "%s: warning: defects: %s\n", r.meshPath.c_str(),
                 io::describeDefects(mesh->prepared.defects).c_str());
  }
  return std::move(*mesh);
}

/// `--stage medial`: the simplified medial axis only, written in the .ssv.json layout without
/// SSVs (empty "ssvs" and "triangle_region", so it is not a complete approximation for
/// readApproximation) with "stage":"medial". Returns the exit code.
int runMedialStage(const ApproximateRequest& r, const LoadedMesh& mesh, const Progress& progress) {
  if (r.methodGiven && r.method != "medial" && r.method != "auto") {
    std::fprintf(stderr, "ssv approximate: --stage medial needs --method medial, not '%s'\n",
                 r.method.c_str());
    return kExitUsage;
  }
  approx::MedialSegmentationOptions mo = r.opt.medial;
  mo.stage = approx::MedialStage::kMedialAxis;
  mo.progress = !r.quiet;
  Result<approx::MedialSegmentationResult> seg = approx::segmentMedial(mesh.prepared.mesh, mo);
  if (!seg.ok()) {
    std::fprintf(stderr, "%s: %s\n", r.meshPath.c_str(), seg.error().c_str());
    return kExitFailure;
  }
  io::ApproximationFile file;
  scenes::setSource(file, mesh);
  file.error.bboxDiagonal = mesh.prepared.mesh.bounds().diagonal();
  approx::MedialAxisData axis;
  axis.points = seg->medialAxis.points;
  axis.radius = seg->medialAxis.radius;
  axis.region.assign(axis.points.size(), -1);
  file.medialAxis = std::move(axis);
  file.stats = {{"method", "medial"},
                {"stage", "medial"},
                {"level", r.level},
                {"grid", mo.grid},
                {"separation_angle", mo.separationAngleDeg},
                {"interior_cells", seg->interiorCells},
                {"medial_points", seg->medialAxis.size()}};
  nlohmann::json doc = io::toJson(file);
  doc["stage"] = "medial";
  progress("writing " + r.outPath);
  if (Status s = io::writeFileAtomic(r.outPath, doc.dump() + "\n"); !s.ok()) {
    std::fprintf(stderr, "%s\n", s.error().c_str());
    return kExitFailure;
  }
  if (r.json) {
    std::cout << file.stats.dump() << "\n";
  } else {
    std::printf("%s: %d triangles -> medial axis of %d points (%d interior cells)\n",
                r.meshPath.c_str(), mesh.input.numTriangles(), seg->medialAxis.size(),
                seg->interiorCells);
  }
  return kExitOk;
}

/// `--regions`: the labels of the input triangles, as r.opt.givenRegions of the prepared
/// mesh's triangles. false after printing the one-line error.
bool readGivenRegions(ApproximateRequest& r, const LoadedMesh& mesh) {
  Result<std::vector<int>> labels = readLabels(r.regionsPath);
  if (!labels.ok()) {
    std::fprintf(stderr, "%s\n", labels.error().c_str());
    return false;
  }
  if (labels->size() != mesh.input.triangles.size()) {
    std::fprintf(stderr, "%s: %zu labels for %d triangles of %s\n", r.regionsPath.c_str(),
                 labels->size(), mesh.input.numTriangles(), r.meshPath.c_str());
    return false;
  }
  r.opt.givenRegions.clear();
  for (int t : mesh.prepared.originalTriangle) {
    r.opt.givenRegions.push_back((*labels)[static_cast<std::size_t>(t)]);
  }
  return true;
}

/// SSVs by kind: point, line, rectangle.
std::array<int, kSSVKindCount> kindCounts(const std::vector<SSV>& ssvs) {
  std::array<int, kSSVKindCount> counts{};
  for (const SSV& s : ssvs) ++counts[static_cast<std::size_t>(kindOf(s))];
  return counts;
}

/// Writes the .ssv.json, the optional --gltf / --mjcf (writeApproximationOutputs) and --bullet
/// files; the .bullet bytes are built before any file is written, so a failure leaves no partial
/// output. false after printing the one-line error.
bool writeOutputs(const ApproximateRequest& r, const LoadedMesh& mesh,
                  const io::ApproximationFile& file, const std::vector<SSV>& ssvs,
                  const Progress& progress) {
  std::string bulletBytes;
  if (!r.bulletPath.empty()) {
    Result<std::string> bytes =
        sim::bulletFileBytes(ssvs, std::filesystem::path(r.meshPath).stem().string());
    if (!bytes.ok()) {
      std::fprintf(stderr, "%s: %s\n", r.bulletPath.c_str(), bytes.error().c_str());
      return false;
    }
    bulletBytes = std::move(*bytes);
  }
  const ExtraOutputs extra{r.gltfPath, r.mjcfPath, r.density};
  if (!cli::writeApproximationOutputs(r.outPath, file, extra, r.meshPath, mesh.prepared.mesh, ssvs,
                                      progress))
    return false;
  if (!r.bulletPath.empty()) {
    progress("writing " + r.bulletPath);
    if (Status s = io::writeFileAtomic(r.bulletPath, bulletBytes); !s.ok()) {
      std::fprintf(stderr, "%s\n", s.error().c_str());
      return false;
    }
  }
  return true;
}

/// The result on stdout: the stats as one JSON object (--json) or the one-line summary.
void printSummary(const ApproximateRequest& r, const LoadedMesh& mesh,
                  const approx::ApproximateResult& res, const nlohmann::json& stats,
                  double seconds) {
  if (r.json) {
    nlohmann::json j = stats;
    j["mesh"] = r.meshPath;
    j["output"] = r.outPath;
    if (!r.gltfPath.empty()) j["gltf"] = r.gltfPath;
    if (!r.mjcfPath.empty()) j["mjcf"] = r.mjcfPath;
    j["seconds"] = seconds;
    std::cout << j.dump() << "\n";
    return;
  }
  const std::array<int, kSSVKindCount> counts = kindCounts(res.ssvs);
  const double diag = res.error.bboxDiagonal > 0.0 ? res.error.bboxDiagonal : 1.0;
  std::printf(
      "%s: %d triangles -> %zu SSVs (%d point, %d line, %d rectangle), eps %.6g (%.3f%% of "
      "diag), union eps %.3f%% of diag, hausdorff %.3f%% of diag%s, %.2f s\n",
      r.meshPath.c_str(), mesh.input.numTriangles(), res.ssvs.size(), counts[0], counts[1],
      counts[2], res.error.epsilon, 100.0 * res.error.epsilon / diag,
      res.error.unionError ? 100.0 * res.error.unionError->epsilon / diag : 0.0,
      100.0 * res.error.hausdorff / diag,
      res.error.iou ? (", iou " + std::to_string(*res.error.iou)).c_str() : "", seconds);
}

/// A folder MESH: every mesh of it as a batch job (approximate_batch.cpp).
int runBatch(const CLI::App& app, const ApproximateRequest& r) {
  BatchRequest batch{r.meshPath, r.outPath, r.jobs, r.json, r.quiet, {}, app.count("--threads") > 0,
                     r.mjcfPath};
  std::string error;
  batch.forwarded = batchForwardedOptions(app, &error);
  if (!error.empty()) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return kExitUsage;
  }
  return runApproximateBatch(batch);
}

/// One mesh after its command line is resolved: load, then --edits, --stage medial or the
/// pipeline, the outputs and the summary. Returns the exit code.
int approximateOneMesh(ApproximateRequest& r) {
  const Progress progress = [&](const std::string& msg) {
    if (!r.quiet) std::fprintf(stderr, "[ssv approximate] %s\n", msg.c_str());
  };
  const auto start = std::chrono::steady_clock::now();
  std::optional<LoadedMesh> mesh = loadMesh(r, progress);
  if (!mesh) return kExitFailure;
  if (!r.editsPath.empty()) {
    const ExtraOutputs extra{r.gltfPath, r.mjcfPath, r.density};
    const bool baseGiven = (r.methodGiven && r.method != "auto") || !r.regionsPath.empty();
    return runApproximateEdits(r.meshPath, mesh->input, mesh->prepared, r.editsPath, r.outPath,
                               extra, baseGiven ? r.method : "medial", r.level, r.opt, r.json,
                               r.quiet);
  }
  if (r.stage == "medial") return runMedialStage(r, *mesh, progress);
  if (r.opt.method == approx::RegionMethod::kGiven && !readGivenRegions(r, *mesh))
    return kExitFailure;

  Result<approx::ApproximateResult> res = approximate(mesh->prepared.mesh, r.opt);
  if (!res.ok()) {
    std::fprintf(stderr, "%s: %s\n", r.meshPath.c_str(), res.error().c_str());
    return kExitFailure;
  }
  const io::ApproximationFile file = scenes::approximationFile(*mesh, *res, r.opt, r.level);
  if (!writeOutputs(r, *mesh, file, res->ssvs, progress)) return kExitFailure;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  printSummary(r, *mesh, *res, file.stats, seconds);
  return kExitOk;
}

/// The file name stem of node `name` in --per-node: characters other than letters, digits,
/// '.', '-' and '_' become '_' (an empty result "node"), a leading '.' too; a repeated stem
/// gets "_2", "_3", ... in node order.
std::string perNodeStem(const std::string& name, std::vector<std::string>* used) {
  std::string stem;
  for (char c : name) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ||
                      (c == '.' && !stem.empty());
    stem += keep ? c : '_';
  }
  if (stem.empty()) stem = "node";
  std::string unique = stem;
  for (int k = 2; std::find(used->begin(), used->end(), unique) != used->end(); ++k)
    unique = stem + "_" + std::to_string(k);
  used->push_back(unique);
  return unique;
}

/// One node of --per-node: its triangles as their own mesh, approximated and written to
/// r.outPath (the node's file). Returns the exit code (one-line error on failure).
int approximateNode(const ApproximateRequest& r, const std::string& label, TriangleMesh input,
                    const io::MeshSourceInfo& source, const Progress& progress) {
  io::PrepareMeshOptions prep;
  prep.fixOrientation = !r.strict;
  Result<LoadedMesh> mesh = scenes::prepareMeshInput(std::move(input), label, prep, progress);
  if (!mesh.ok()) {
    std::fprintf(stderr, "%s\n", mesh.error().c_str());
    return kExitFailure;
  }
  mesh->source = source;
  mesh->source.partNames.clear();
  mesh->source.trianglePart.clear();
  mesh->scale = r.scale;
  if (mesh->prepared.defects.any())
    std::fprintf(stderr, "%s: warning: defects: %s\n", label.c_str(),
                 io::describeDefects(mesh->prepared.defects).c_str());
  const auto start = std::chrono::steady_clock::now();
  Result<approx::ApproximateResult> res = approximate(mesh->prepared.mesh, r.opt);
  if (!res.ok()) {
    std::fprintf(stderr, "%s: %s\n", label.c_str(), res.error().c_str());
    return kExitFailure;
  }
  const io::ApproximationFile file = scenes::approximationFile(*mesh, *res, r.opt, r.level);
  if (!writeOutputs(r, *mesh, file, res->ssvs, progress)) return kExitFailure;
  printSummary(r, *mesh, *res, file.stats,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return kExitOk;
}

/// --per-node: reads r.meshPath once and approximates each node holding triangles on its own
/// (the file's coordinates, node transforms applied), writing OUT/<stem>.ssv.json (perNodeStem
/// of the node's name; a file of the toolkit's own readers is one node named after the file).
/// Every node is tried; the exit code is 1 when any failed.
int runPerNode(ApproximateRequest& r) {
  const Progress progress = [&](const std::string& msg) {
    if (!r.quiet) std::fprintf(stderr, "[ssv approximate] %s\n", msg.c_str());
  };
  progress("reading " + r.meshPath);
  Result<io::ImportedMesh> read = io::readMeshWithSource(r.meshPath);
  if (!read.ok()) {
    std::fprintf(stderr, "%s\n", read.error().c_str());
    return kExitFailure;
  }
  for (Vec3& v : read->mesh.vertices) v *= r.scale;
  const io::MeshSourceInfo& src = read->source;
  std::vector<std::string> names = src.partNames;
  std::vector<int> part = src.trianglePart;
  if (names.empty() || part.size() != read->mesh.triangles.size()) {
    names = {std::filesystem::path(r.meshPath).stem().string()};
    part.assign(read->mesh.triangles.size(), 0);
  }
  std::vector<std::string> used;
  int rc = kExitOk;
  const std::string outDir = r.outPath;
  for (std::size_t p = 0; p < names.size(); ++p) {
    TriangleMesh node;
    node.vertices = read->mesh.vertices;
    for (std::size_t t = 0; t < part.size(); ++t)
      if (part[t] == int(p)) node.triangles.push_back(read->mesh.triangles[t]);
    if (node.triangles.empty()) continue;
    ApproximateRequest nr = r;
    nr.outPath =
        (std::filesystem::path(outDir) / (perNodeStem(names[p], &used) + ".ssv.json")).string();
    nr.meshPath = r.meshPath;
    const std::string label = r.meshPath + " node '" + names[p] + "'";
    if (approximateNode(nr, label, std::move(node), src, progress) != kExitOk) rc = kExitFailure;
  }
  return rc;
}

/// Checks --per-node's command line (a folder -o, created when missing; no other outputs)
/// and runs it.
int runPerNodeRequest(const CLI::App& app, ApproximateRequest& r) {
  for (const char* o : {"--gltf", "--mjcf", "--bullet", "--edits", "--regions", "--stage"}) {
    if (app.count(o) > 0) {
      std::fprintf(stderr, "ssv approximate: --per-node writes .ssv.json files only, not %s\n", o);
      return kExitUsage;
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(r.outPath, ec);
  if (!std::filesystem::is_directory(r.outPath) || ::access(r.outPath.c_str(), W_OK) != 0) {
    std::fprintf(stderr, "%s: cannot write (not a writable folder); --per-node needs -o FOLDER\n",
                 r.outPath.c_str());
    return kExitFailure;
  }
  r.methodGiven = app.count("--method") > 0;
  if (const int rc = resolveMethodOptions(r); rc >= 0) return rc;
  return runPerNode(r);
}

}  // namespace

int runApproximate(int argc, char** argv) {
  CLI::App app{"Fit swept sphere volumes (Kim et al.) to a closed triangle mesh.", "approximate"};
  ApproximateRequest r;
  addInputAndMethodOptions(app, r);
  addFitErrorAndRunOptions(app, r);
  addAssetOptions(app, r);
  addRefineOptions(app, r);
  if (const int rc = parseCommandLine(app, argc, argv); rc >= 0) return rc;
  if (std::filesystem::is_directory(r.meshPath)) return runBatch(app, r);
  if (r.perNode) return runPerNodeRequest(app, r);
  if (r.jobs > 0) {
    std::fprintf(stderr, "ssv approximate: --jobs needs a folder of meshes, not '%s'\n",
                 r.meshPath.c_str());
    return kExitUsage;
  }
  if (const int rc = checkOutputsWritable(r); rc >= 0) return rc;
  r.methodGiven = app.count("--method") > 0;
  if (const int rc = resolveMethodOptions(r); rc >= 0) return rc;
  return approximateOneMesh(r);
}

}  // namespace ssv::cli
