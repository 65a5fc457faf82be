// ssv approximate MESH -o OUT.ssv.json [--gltf OUT.glb] [--regions LABELS.txt] [--json] ...
// readMesh → prepareMesh (refuses open / non-manifold meshes) → approximate → writeApproximation
// (atomic) and optional writeGltf. Prints a one-line summary (or --json stats) on stdout.
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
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

// One line when the mesh's coordinates are outside what the pipeline can compute with: any
// |coordinate| > 1e100 (squared distances overflow) or a largest bounding-box side < 1e-100
// (squared distances underflow); "" otherwise.
std::string checkCoordinateRange(const TriangleMesh& mesh, const std::string& path) {
  double maxAbs = 0.0;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vec3& v : mesh.vertices) {
    maxAbs = std::max(maxAbs, v.cwiseAbs().maxCoeff());
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  char buf[256];
  if (maxAbs > 1e100) {
    std::snprintf(buf, sizeof buf,
                  "%s: coordinates up to %.3g are too large to compute with (limit 1e100); "
                  "rescale the mesh (e.g. to metres)",
                  path.c_str(), maxAbs);
    return buf;
  }
  const double extent = mesh.vertices.empty() ? 0.0 : (hi - lo).maxCoeff();
  if (extent < 1e-100) {
    std::snprintf(buf, sizeof buf,
                  "%s: mesh is too small (largest bounding-box side %.3g, limit 1e-100) for the "
                  "distance-field grid; rescale the mesh",
                  path.c_str(), extent);
    return buf;
  }
  return "";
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
  app.add_flag("--allow-open", r.allowOpen, "accept meshes with boundary edges");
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

/// The input mesh as read (times --scale) and as prepared for the pipeline.
struct LoadedMesh {
  TriangleMesh input;
  io::PreparedMesh prepared;
  io::MeshSourceInfo source;
};

/// The source keys of the .ssv.json: path, counts, the reader, declared frame, --scale.
void setSource(io::ApproximationFile& file, const ApproximateRequest& r, const LoadedMesh& mesh) {
  file.sourcePath = r.meshPath;
  file.sourceTriangles = mesh.input.numTriangles();
  file.sourceVertices = mesh.input.numVertices();
  file.sourceFormat = mesh.source.format;
  file.sourceUpAxis = mesh.source.upAxis;
  file.sourceUnitMeters = mesh.source.unitMeters;
  file.sourceScale = r.scale;
}

/// Reads, range-checks and prepares r.meshPath (prints the one-line error on failure).
std::optional<LoadedMesh> loadMesh(const ApproximateRequest& r, const Progress& progress) {
  progress("reading " + r.meshPath);
  Result<io::ImportedMesh> read = io::readMeshWithSource(r.meshPath);
  if (!read.ok()) {
    std::fprintf(stderr, "%s\n", read.error().c_str());
    return std::nullopt;
  }
  TriangleMesh* input = &read->mesh;
  if (r.scale != 1.0) {
    for (Vec3& v : input->vertices) v *= r.scale;
  }
  // Coordinates whose squares overflow / underflow double make every distance meaningless.
  if (const std::string e = checkCoordinateRange(*input, r.meshPath); !e.empty()) {
    std::fprintf(stderr, "%s\n", e.c_str());
    return std::nullopt;
  }
  progress("validating " + std::to_string(input->numTriangles()) + " triangles");
  io::PrepareMeshOptions prep;
  prep.allowOpen = r.allowOpen;
  prep.fixOrientation = !r.strict;  // --strict: refuse instead of re-orienting
  Result<io::PreparedMesh> prepared = io::prepareMesh(*input, r.meshPath, prep);
  if (!prepared.ok()) {
    std::fprintf(stderr, "%s\n", prepared.error().c_str());
    return std::nullopt;
  }
  for (const std::string& w : prepared->warnings) progress("warning: " + w);
  return LoadedMesh{std::move(*input), std::move(*prepared), std::move(read->source)};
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
  setSource(file, r, mesh);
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

/// The "stats" object of the .ssv.json (and of --json): method, mesh sizes, SSV counts, the
/// errors absolute and over the bounding-box diagonal, the options that shaped the result.
nlohmann::json approximationStats(const ApproximateRequest& r, const LoadedMesh& mesh,
                                  const approx::ApproximateResult& res) {
  const approx::ApproximateOptions& opt = r.opt;
  const std::array<int, kSSVKindCount> counts = kindCounts(res.ssvs);
  const double diag = res.error.bboxDiagonal > 0.0 ? res.error.bboxDiagonal : 1.0;
  nlohmann::json st;
  st["method"] = approx::methodName(opt.method);
  st["decomposition"] = res.decomposition;
  if (res.planarFraction >= 0.0) st["planar_fraction"] = res.planarFraction;
  st["triangles"] = mesh.input.numTriangles();
  st["triangles_used"] = mesh.prepared.mesh.numTriangles();
  st["vertices"] = mesh.input.numVertices();
  st["ssvs"] = res.ssvs.size();
  st["ssv_types"] = {{"point", counts[0]}, {"line", counts[1]}, {"rectangle", counts[2]}};
  st["epsilon"] = res.error.epsilon;
  st["epsilon1"] = res.error.epsilon1;
  st["epsilon2"] = res.error.epsilon2;
  st["hausdorff"] = res.error.hausdorff;
  st["bbox_diagonal"] = res.error.bboxDiagonal;
  st["epsilon_over_diag"] = res.error.epsilon / diag;
  st["epsilon1_over_diag"] = res.error.epsilon1 / diag;
  st["epsilon2_over_diag"] = res.error.epsilon2 / diag;
  st["hausdorff_over_diag"] = res.error.hausdorff / diag;
  if (res.error.iou) st["iou"] = *res.error.iou;
  if (const auto& u = res.error.unionError) {
    st["union_epsilon"] = u->epsilon;
    st["union_epsilon_over_diag"] = u->epsilon / diag;
    st["union_mesh_to_ssv_over_diag"] = u->meshToSsv / diag;
    st["union_ssv_to_mesh_over_diag"] = u->ssvToMesh / diag;
    st["union_hausdorff_over_diag"] = u->hausdorff / diag;
  }
  st["samples_per_ssv"] = opt.error.samplesPerSSV;
  st["similarity_ratio"] = opt.fit.similarityRatio;
  if (opt.method == approx::RegionMethod::kKMeans) st["clusters"] = opt.clusters;
  if (opt.method == approx::RegionMethod::kMedial || opt.method == approx::RegionMethod::kAuto) {
    st["level"] = r.level;
    st["grid"] = opt.medial.grid;
    st["separation_angle"] = opt.medial.separationAngleDeg;
    if (opt.medial.maxSSVs > 0) st["max_ssvs"] = opt.medial.maxSSVs;
  }
  st["warnings"] = mesh.prepared.warnings;
  return st;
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
  io::ApproximationFile file;
  setSource(file, r, *mesh);
  file.ssvs = res->ssvs;
  file.triangleRegion =
      mapToInput(mesh->input, mesh->prepared.originalTriangle, res->triangleRegion);
  file.error = res->error;
  file.medialAxis = res->medialAxis;
  file.stats = approximationStats(r, *mesh, *res);
  if (!writeOutputs(r, *mesh, file, res->ssvs, progress)) return kExitFailure;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  printSummary(r, *mesh, *res, file.stats, seconds);
  return kExitOk;
}

}  // namespace

int runApproximate(int argc, char** argv) {
  CLI::App app{"Fit swept sphere volumes (Kim et al.) to a closed triangle mesh.", "approximate"};
  ApproximateRequest r;
  addInputAndMethodOptions(app, r);
  addFitErrorAndRunOptions(app, r);
  if (const int rc = parseCommandLine(app, argc, argv); rc >= 0) return rc;
  if (std::filesystem::is_directory(r.meshPath)) return runBatch(app, r);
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
