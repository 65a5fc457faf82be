// ssv approximate MESH -o OUT.ssv.json [--gltf OUT.glb] [--regions LABELS.txt] [--json] ...
// readMesh → prepareMesh (refuses open / non-manifold meshes) → approximate → writeApproximation
// (atomic) and optional writeGltf. Prints a one-line summary (or --json stats) on stdout.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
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
#include "ssv/sim/bullet_export.h"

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

// edit_command_replay.cpp: `--edits`, the editor's save path run headless.
int runApproximateEdits(const std::string& meshPath, const TriangleMesh& input,
                        const io::PreparedMesh& prepared, const std::string& editsPath,
                        const std::string& outPath, const ExtraOutputs& extra,
                        const std::string& baseMethod, const std::string& level,
                        const approx::ApproximateOptions& opt, bool json, bool quiet);

int runApproximate(int argc, char** argv) {
  CLI::App app{"Fit swept sphere volumes (Kim et al.) to a closed triangle mesh.", "approximate"};
  std::string meshPath, outPath, gltfPath, regionsPath, method = "auto";
  bool json = false, quiet = false, allowOpen = false, iou = false;
  approx::ApproximateOptions opt;
  app.add_option("mesh", meshPath, "input mesh (OFF, OBJ, STL, PLY, glTF/GLB)")->required();
  app.add_option("-o,--output", outPath, "output .ssv.json")->required();
  app.add_option("--gltf", gltfPath, "also write a .glb with the render mesh and colliders");
  std::string mjcfPath;
  double density = 1000.0;
  app.add_option("--mjcf", mjcfPath,
                 "also write a MuJoCo model OUT.xml (SSVs as sphere/capsule/box geoms, mass of the "
                 "mesh, render mesh OUT.stl beside it); a folder when MESH is a folder");
  app.add_option("--density", density, "kg/m^3 for the mass in --mjcf and --gltf (default 1000)")
      ->check(CLI::Range(1e-12, 1e12));
  std::string editsPath;
  app.add_option("--edits", editsPath,
                 "replay an ssv edit script (cut/merge/grow) on the editor's base segmentation "
                 "(medial with --level/--max-ssvs/--grid, or --method components): the same "
                 "bytes as 'ssv edit' saves");
  app.add_option("--regions", regionsPath,
                 "one integer label per input triangle, one per line (implies --method given)");
  app.add_option("--method", method,
                 "region method (default auto: medial, Kim et al. §4, or on machined parts the "
                 "best by the union error of medial, components, kmeans and slab stacks)")
      ->check(CLI::IsMember({"auto", "components", "medial", "kmeans", "given", "slabs"}));
  app.add_option("--clusters", opt.clusters, "clusters for --method kmeans (default 12)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--seed", opt.seed, "seed of k-means++ (default 1)");
  std::string level = "balanced";
  int grid = 0, maxSsvs = 0;
  double separationAngle = 0.0;
  app.add_option("--level", level, "medial presets: tight|balanced|coarse (default balanced)")
      ->check(CLI::IsMember({"tight", "balanced", "coarse"}));
  app.add_option("--grid", grid, "medial: distance-field cells along the longest axis (128)")
      ->check(CLI::Range(8, 1024));
  app.add_option("--separation-angle", separationAngle,
                 "medial: separation angle theta in degrees (60)")
      ->check(CLI::Range(1.0, 180.0));
  app.add_option("--max-ssvs", maxSsvs, "medial: merge regions until at most N SSVs")
      ->check(CLI::Range(1, 100000));
  std::string stage = "full";
  app.add_option("--stage", stage,
                 "medial: 'medial' stops after the medial axis and writes only it (default full)")
      ->check(CLI::IsMember({"full", "medial"}));
  app.add_option("--similarity", opt.fit.similarityRatio,
                 "PCA similarity ratio for the SSV type, in (0,1] (default 0.5)")
      ->check(CLI::Range(1e-6, 1.0));
  app.add_option("--samples", opt.error.samplesPerSSV,
                 "surface samples per SSV for eps2 / Hausdorff (default 2000)")
      ->check(CLI::Range(1, 10000000));
  app.add_flag("--iou", iou, "also measure the volume IoU of the SSV union vs the mesh");
  app.add_option("--iou-grid", opt.error.iouGrid, "IoU grid cells along the longest axis (128)")
      ->check(CLI::Range(4, 2048));
  app.add_flag("--allow-open", allowOpen, "accept meshes with boundary edges");
  app.add_flag("--json", json, "print the stats as one JSON object on stdout");
  app.add_flag("-q,--quiet", quiet, "no progress on stderr");
  // Batch mode, Bullet export, strict input, threads (approximate_batch.cpp, docs/commands.md).
  std::string bulletPath;
  bool strict = false;
  int jobs = 0, threads = 0;
  app.add_option("--bullet", bulletPath,
                 "also write the SSVs as a btCompoundShape (.bullet, btBulletWorldImporter)");
  app.add_flag("--strict", strict,
               "refuse inconsistently oriented or inward-facing meshes instead of fixing them");
  app.add_option("--jobs", jobs, "MESH is a folder: meshes approximated in parallel (cores)")
      ->check(CLI::Range(1, 1024));
  app.add_option("--threads", threads, "worker threads per mesh (0 = all cores; same output)")
      ->check(CLI::Range(0, 1024));
  if (const int rc = parseCommandLine(app, argc, argv); rc >= 0) return rc;
  if (std::filesystem::is_directory(meshPath)) {
    BatchRequest batch{meshPath, outPath, jobs, json, quiet, {}, app.count("--threads") > 0, mjcfPath};
    std::string error;
    batch.forwarded = batchForwardedOptions(app, &error);
    if (!error.empty()) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return kExitUsage;
    }
    return runApproximateBatch(batch);
  }
  if (jobs > 0) {
    std::fprintf(stderr, "ssv approximate: --jobs needs a folder of meshes, not '%s'\n",
                 meshPath.c_str());
    return kExitUsage;
  }
  // Refuse unwritable outputs before any work (and so never write one file of several).
  for (const std::string* out : {&outPath, &gltfPath, &bulletPath, &mjcfPath}) {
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

  const bool methodGiven = app.count("--method") > 0;
  if (!regionsPath.empty()) {
    if (methodGiven && method != "given") {
      std::fprintf(stderr, "ssv approximate: --regions needs --method given, not '%s'\n",
                   method.c_str());
      return kExitUsage;
    }
    method = "given";
  } else if (method == "given") {
    std::fprintf(stderr, "ssv approximate: --method given needs --regions LABELS.txt\n");
    return kExitUsage;
  }
  opt.method = method == "auto"     ? approx::RegionMethod::kAuto
               : method == "medial" ? approx::RegionMethod::kMedial
               : method == "kmeans" ? approx::RegionMethod::kKMeans
               : method == "given"  ? approx::RegionMethod::kGiven
               : method == "slabs"  ? approx::RegionMethod::kSlabs
                                    : approx::RegionMethod::kComponents;
  opt.error.computeIoU = iou;
  {
    approx::SegmentationLevel lv = approx::SegmentationLevel::kBalanced;
    approx::parseSegmentationLevel(level, &lv);  // validated by IsMember above
    opt.medial = approx::medialPreset(lv);
    if (grid > 0) opt.medial.grid = grid;
    if (separationAngle > 0.0) opt.medial.separationAngleDeg = separationAngle;
    if (maxSsvs > 0) opt.medial.maxSSVs = maxSsvs;
    opt.medial.fit = opt.fit;
  }
  opt.medial.threads = threads;
  opt.progress = !quiet;
  auto progress = [&](const std::string& msg) {
    if (!quiet) std::fprintf(stderr, "[ssv approximate] %s\n", msg.c_str());
  };
  const auto start = std::chrono::steady_clock::now();
  const ExtraOutputs extra{gltfPath, mjcfPath, density};

  io::PrepareMeshOptions prep;
  prep.allowOpen = allowOpen;
  prep.fixOrientation = !strict;  // --strict: refuse instead of re-orienting
  Result<scenes::MeshInput> mesh = scenes::readMeshInput(meshPath, prep, progress);
  if (!mesh.ok()) {
    std::fprintf(stderr, "%s\n", mesh.error().c_str());
    return kExitFailure;
  }
  const TriangleMesh* input = &mesh->input;
  const io::PreparedMesh* prepared = &mesh->prepared;
  if (!editsPath.empty())
    return runApproximateEdits(
        meshPath, *input, *prepared, editsPath, outPath, extra,
        (methodGiven && method != "auto") || !regionsPath.empty() ? method : "medial", level, opt,
        json, quiet);

  if (stage == "medial") {  // --stage medial: the simplified medial axis only (issue 3)
    if (methodGiven && method != "medial" && method != "auto") {
      std::fprintf(stderr, "ssv approximate: --stage medial needs --method medial, not '%s'\n",
                   method.c_str());
      return kExitUsage;
    }
    approx::MedialSegmentationOptions mo = opt.medial;
    mo.stage = approx::MedialStage::kMedialAxis;
    mo.progress = !quiet;
    Result<approx::MedialSegmentationResult> seg = approx::segmentMedial(prepared->mesh, mo);
    if (!seg.ok()) {
      std::fprintf(stderr, "%s: %s\n", meshPath.c_str(), seg.error().c_str());
      return kExitFailure;
    }
    // The .ssv.json layout without SSVs (empty "ssvs" and "triangle_region", so it is not a
    // complete approximation for readApproximation) and "stage":"medial".
    io::ApproximationFile file;
    file.sourcePath = meshPath;
    file.sourceTriangles = input->numTriangles();
    file.sourceVertices = input->numVertices();
    file.error.bboxDiagonal = prepared->mesh.bounds().diagonal();
    io::MedialAxisData axis;
    axis.points = seg->medialAxis.points;
    axis.radius = seg->medialAxis.radius;
    axis.region.assign(axis.points.size(), -1);
    file.medialAxis = std::move(axis);
    file.stats = {{"method", "medial"},
                  {"stage", "medial"},
                  {"level", level},
                  {"grid", mo.grid},
                  {"separation_angle", mo.separationAngleDeg},
                  {"interior_cells", seg->interiorCells},
                  {"medial_points", seg->medialAxis.size()}};
    nlohmann::json doc = io::toJson(file);
    doc["stage"] = "medial";
    progress("writing " + outPath);
    if (Status s = io::writeFileAtomic(outPath, doc.dump() + "\n"); !s.ok()) {
      std::fprintf(stderr, "%s\n", s.error().c_str());
      return kExitFailure;
    }
    if (json) {
      std::cout << file.stats.dump() << "\n";
    } else {
      std::printf("%s: %d triangles -> medial axis of %d points (%d interior cells)\n",
                  meshPath.c_str(), input->numTriangles(), seg->medialAxis.size(),
                  seg->interiorCells);
    }
    return kExitOk;
  }

  if (opt.method == approx::RegionMethod::kGiven) {
    Result<std::vector<int>> labels = readLabels(regionsPath);
    if (!labels.ok()) {
      std::fprintf(stderr, "%s\n", labels.error().c_str());
      return kExitFailure;
    }
    if (labels->size() != input->triangles.size()) {
      std::fprintf(stderr, "%s: %zu labels for %d triangles of %s\n", regionsPath.c_str(),
                   labels->size(), input->numTriangles(), meshPath.c_str());
      return kExitFailure;
    }
    opt.givenRegions.clear();
    for (int t : prepared->originalTriangle) {
      opt.givenRegions.push_back((*labels)[static_cast<std::size_t>(t)]);
    }
  }

  Result<approx::ApproximateResult> res = approximate(prepared->mesh, opt);
  if (!res.ok()) {
    std::fprintf(stderr, "%s: %s\n", meshPath.c_str(), res.error().c_str());
    return kExitFailure;
  }

  const io::ApproximationFile file = scenes::approximationFile(*mesh, *res, opt, level);
  const nlohmann::json& st = file.stats;
  int counts[kSSVKindCount] = {0, 0, 0};
  for (const SSV& s : res->ssvs) ++counts[static_cast<int>(kindOf(s))];
  const double diag = res->error.bboxDiagonal > 0.0 ? res->error.bboxDiagonal : 1.0;

  std::string bulletBytes;  // built before any file is written: no partial output
  if (!bulletPath.empty()) {
    Result<std::string> bytes =
        sim::bulletFileBytes(res->ssvs, std::filesystem::path(meshPath).stem().string());
    if (!bytes.ok()) {
      std::fprintf(stderr, "%s: %s\n", bulletPath.c_str(), bytes.error().c_str());
      return kExitFailure;
    }
    bulletBytes = std::move(*bytes);
  }
  if (!cli::writeApproximationOutputs(outPath, file, extra, meshPath, prepared->mesh, res->ssvs, progress))
    return kExitFailure;
  if (!bulletPath.empty()) {
    progress("writing " + bulletPath);
    if (Status s = io::writeFileAtomic(bulletPath, bulletBytes); !s.ok()) {
      std::fprintf(stderr, "%s\n", s.error().c_str());
      return kExitFailure;
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (json) {
    nlohmann::json j = st;
    j["mesh"] = meshPath;
    j["output"] = outPath;
    if (!gltfPath.empty()) j["gltf"] = gltfPath;
    if (!mjcfPath.empty()) j["mjcf"] = mjcfPath;
    j["seconds"] = seconds;
    std::cout << j.dump() << "\n";
  } else {
    std::printf(
        "%s: %d triangles -> %zu SSVs (%d point, %d line, %d rectangle), eps %.6g (%.3f%% of "
        "diag), union eps %.3f%% of diag, hausdorff %.3f%% of diag%s, %.2f s\n",
        meshPath.c_str(), input->numTriangles(), res->ssvs.size(), counts[0], counts[1], counts[2],
        res->error.epsilon, 100.0 * res->error.epsilon / diag,
        res->error.unionError ? 100.0 * res->error.unionError->epsilon / diag : 0.0,
        100.0 * res->error.hausdorff / diag,
        res->error.iou ? (", iou " + std::to_string(*res->error.iou)).c_str() : "", seconds);
  }
  return kExitOk;
}

}  // namespace ssv::cli
