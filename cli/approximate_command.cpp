// ssv approximate MESH -o OUT.ssv.json [--gltf OUT.glb] [--regions LABELS.txt] [--json] ...
// readMesh → prepareMesh (refuses open / non-manifold meshes) → approximate → writeApproximation
// (atomic) and optional writeGltf. Prints a one-line summary (or --json stats) on stdout.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include "commands.h"
#include "ssv/approx/approximate.h"
#include "ssv/io/atomic_file.h"
#include "ssv/io/gltf_export.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/mesh_validate.h"
#include "ssv/io/ssv_json.h"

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

// Region of every INPUT triangle: kept triangles get their region; triangles prepareMesh
// dropped (degenerate) take the region of a neighbour through shared vertices (smallest
// region among the neighbours, repeated until stable), and isolated ones that of the nearest
// kept triangle by centroid.
std::vector<int> mapToInput(const TriangleMesh& input, const std::vector<int>& originalTriangle,
                            const std::vector<int>& region) {
  std::vector<int> out(input.triangles.size(), -1);
  for (std::size_t k = 0; k < originalTriangle.size(); ++k) {
    out[static_cast<std::size_t>(originalTriangle[k])] = region[k];
  }
  bool missing = false;
  for (int r : out) missing |= r < 0;
  if (!missing) return out;
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<int> vertexRegion(input.vertices.size(), -1);
    for (std::size_t t = 0; t < out.size(); ++t) {
      if (out[t] < 0) continue;
      for (int v : input.triangles[t]) {
        int& vr = vertexRegion[static_cast<std::size_t>(v)];
        if (vr < 0 || out[t] < vr) vr = out[t];
      }
    }
    for (std::size_t t = 0; t < out.size(); ++t) {
      if (out[t] >= 0) continue;
      int best = -1;
      for (int v : input.triangles[t]) {
        const int vr = vertexRegion[static_cast<std::size_t>(v)];
        if (vr >= 0 && (best < 0 || vr < best)) best = vr;
      }
      if (best >= 0) {
        out[t] = best;
        changed = true;
      }
    }
  }
  for (std::size_t t = 0; t < out.size(); ++t) {
    if (out[t] >= 0) continue;
    const Vec3 c = input.triangleCentroid(static_cast<int>(t));
    double bestD = std::numeric_limits<double>::infinity();
    int best = 0;
    for (std::size_t k = 0; k < originalTriangle.size(); ++k) {
      const double d = (input.triangleCentroid(originalTriangle[k]) - c).squaredNorm();
      if (d < bestD) {
        bestD = d;
        best = region[k];
      }
    }
    out[t] = best;
  }
  return out;
}

}  // namespace

int runApproximate(int argc, char** argv) {
  CLI::App app{"Fit swept sphere volumes (Kim et al.) to a closed triangle mesh.", "approximate"};
  std::string meshPath, outPath, gltfPath, regionsPath, method = "components";
  bool json = false, quiet = false, allowOpen = false, iou = false;
  approx::ApproximateOptions opt;
  app.add_option("mesh", meshPath, "input mesh (OFF, OBJ, STL, PLY, glTF/GLB)")->required();
  app.add_option("-o,--output", outPath, "output .ssv.json")->required();
  app.add_option("--gltf", gltfPath, "also write a .glb with the render mesh and colliders");
  app.add_option("--regions", regionsPath,
                 "one integer label per input triangle, one per line (implies --method given)");
  app.add_option("--method", method, "region method (default components)")
      ->check(CLI::IsMember({"components", "medial", "kmeans", "given"}));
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
  app.add_option("--similarity", opt.fit.similarityRatio,
                 "PCA similarity ratio for the SSV type, in (0,1] (default 0.5)")
      ->check(CLI::Range(1e-6, 1.0));
  app.add_option("--samples", opt.error.samplesPerSSV,
                 "surface samples per SSV for eps2 / Hausdorff (default 2000)")
      ->check(CLI::Range(1, 10000000));
  app.add_flag("--iou", iou, "also measure the volume IoU of the SSV union vs the mesh");
  app.add_option("--iou-grid", opt.error.iouGrid, "IoU grid cells along the longest axis (96)")
      ->check(CLI::Range(4, 2048));
  app.add_flag("--allow-open", allowOpen, "accept meshes with boundary edges");
  app.add_flag("--json", json, "print the stats as one JSON object on stdout");
  app.add_flag("-q,--quiet", quiet, "no progress on stderr");
  if (const int rc = parseCommandLine(app, argc, argv); rc >= 0) return rc;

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
  opt.method = method == "medial"   ? approx::RegionMethod::kMedial
               : method == "kmeans" ? approx::RegionMethod::kKMeans
               : method == "given"  ? approx::RegionMethod::kGiven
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
  opt.progress = !quiet;
  auto progress = [&](const std::string& msg) {
    if (!quiet) std::fprintf(stderr, "[ssv approximate] %s\n", msg.c_str());
  };
  const auto start = std::chrono::steady_clock::now();

  progress("reading " + meshPath);
  Result<TriangleMesh> input = io::readMesh(meshPath);
  if (!input.ok()) {
    std::fprintf(stderr, "%s\n", input.error().c_str());
    return kExitFailure;
  }
  progress("validating " + std::to_string(input->numTriangles()) + " triangles");
  io::PrepareMeshOptions prep;
  prep.allowOpen = allowOpen;
  Result<io::PreparedMesh> prepared = io::prepareMesh(*input, meshPath, prep);
  if (!prepared.ok()) {
    std::fprintf(stderr, "%s\n", prepared.error().c_str());
    return kExitFailure;
  }
  for (const std::string& w : prepared->warnings) progress("warning: " + w);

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

  io::ApproximationFile file;
  file.sourcePath = meshPath;
  file.sourceTriangles = input->numTriangles();
  file.sourceVertices = input->numVertices();
  file.ssvs = res->ssvs;
  file.triangleRegion = mapToInput(*input, prepared->originalTriangle, res->triangleRegion);
  file.error = res->error;
  file.medialAxis = res->medialAxis;
  int counts[kSSVKindCount] = {0, 0, 0};
  for (const SSV& s : res->ssvs) ++counts[static_cast<int>(kindOf(s))];
  const double diag = res->error.bboxDiagonal > 0.0 ? res->error.bboxDiagonal : 1.0;
  nlohmann::json& st = file.stats;
  st["method"] = approx::methodName(opt.method);
  st["triangles"] = input->numTriangles();
  st["triangles_used"] = prepared->mesh.numTriangles();
  st["vertices"] = input->numVertices();
  st["ssvs"] = res->ssvs.size();
  st["ssv_types"] = {{"point", counts[0]}, {"line", counts[1]}, {"rectangle", counts[2]}};
  st["epsilon"] = res->error.epsilon;
  st["epsilon1"] = res->error.epsilon1;
  st["epsilon2"] = res->error.epsilon2;
  st["hausdorff"] = res->error.hausdorff;
  st["bbox_diagonal"] = res->error.bboxDiagonal;
  st["epsilon_over_diag"] = res->error.epsilon / diag;
  st["epsilon1_over_diag"] = res->error.epsilon1 / diag;
  st["epsilon2_over_diag"] = res->error.epsilon2 / diag;
  st["hausdorff_over_diag"] = res->error.hausdorff / diag;
  if (res->error.iou) st["iou"] = *res->error.iou;
  st["samples_per_ssv"] = opt.error.samplesPerSSV;
  st["similarity_ratio"] = opt.fit.similarityRatio;
  if (opt.method == approx::RegionMethod::kKMeans) st["clusters"] = opt.clusters;
  if (opt.method == approx::RegionMethod::kMedial) {
    st["level"] = level;
    st["grid"] = opt.medial.grid;
    st["separation_angle"] = opt.medial.separationAngleDeg;
    if (opt.medial.maxSSVs > 0) st["max_ssvs"] = opt.medial.maxSSVs;
  }
  st["warnings"] = prepared->warnings;

  progress("writing " + outPath);
  if (Status s = io::writeApproximation(outPath, file); !s.ok()) {
    std::fprintf(stderr, "%s\n", s.error().c_str());
    return kExitFailure;
  }
  if (!gltfPath.empty()) {
    progress("writing " + gltfPath);
    io::GltfBody body;
    body.name = std::filesystem::path(meshPath).stem().string();
    body.mesh = &prepared->mesh;
    body.ssvs = res->ssvs;
    if (Status s = io::writeGltf(gltfPath, {body}); !s.ok()) {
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
    j["seconds"] = seconds;
    std::cout << j.dump() << "\n";
  } else {
    std::printf(
        "%s: %d triangles -> %zu SSVs (%d point, %d line, %d rectangle), eps %.6g (%.3f%% of "
        "diag), hausdorff %.3f%% of diag%s, %.2f s\n",
        meshPath.c_str(), input->numTriangles(), res->ssvs.size(), counts[0], counts[1],
        counts[2], res->error.epsilon, 100.0 * res->error.epsilon / diag,
        100.0 * res->error.hausdorff / diag,
        res->error.iou ? (", iou " + std::to_string(*res->error.iou)).c_str() : "", seconds);
  }
  return kExitOk;
}

}  // namespace ssv::cli
