// The pipeline around approx::approximate that `ssv approximate` and the Python module share.
#include "ssv/scenes/approximate_file.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "ssv/io/mesh_io.h"

namespace ssv::scenes {

std::vector<int> regionsOfInput(const TriangleMesh& input, const std::vector<int>& originalTriangle,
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

Result<MeshInput> prepareMeshInput(TriangleMesh input, const std::string& path,
                                   const io::PrepareMeshOptions& options,
                                   const std::function<void(const std::string&)>& say) {
  // Coordinates whose squares overflow / underflow double make every distance meaningless.
  if (const std::string e = checkCoordinateRange(input, path); !e.empty())
    return Result<MeshInput>::failure(e);
  say("validating " + std::to_string(input.numTriangles()) + " triangles");
  Result<io::PreparedMesh> prepared = io::prepareMesh(input, path, options);
  if (!prepared.ok()) return Result<MeshInput>::failure(prepared.error());
  for (const std::string& w : prepared->warnings) say("warning: " + w);
  return MeshInput{path, std::move(input), std::move(*prepared), {}, 1.0};
}

Result<MeshInput> readMeshInput(const std::string& path, const io::PrepareMeshOptions& options,
                                const std::function<void(const std::string&)>& say, double scale) {
  say("reading " + path);
  Result<io::ImportedMesh> read = io::readMeshWithSource(path);
  if (!read.ok()) return Result<MeshInput>::failure(read.error());
  if (scale != 1.0) {
    for (Vec3& v : read->mesh.vertices) v *= scale;
  }
  Result<MeshInput> mesh = prepareMeshInput(std::move(read->mesh), path, options, say);
  if (!mesh.ok()) return mesh;
  mesh->source = std::move(read->source);
  mesh->scale = scale;
  return mesh;
}

void setSource(io::ApproximationFile& file, const MeshInput& mesh) {
  file.sourcePath = mesh.path;
  file.sourceTriangles = mesh.input.numTriangles();
  file.sourceVertices = mesh.input.numVertices();
  file.sourceDefects = mesh.prepared.defects;
  file.sourceFormat = mesh.source.format;
  file.sourceUpAxis = mesh.source.upAxis;
  file.sourceUnitMeters = mesh.source.unitMeters;
  file.sourceScale = mesh.scale;
}

io::ApproximationFile approximationFile(const MeshInput& mesh,
                                        const approx::ApproximateResult& result,
                                        const approx::ApproximateOptions& options,
                                        const std::string& level) {
  io::ApproximationFile file;
  setSource(file, mesh);
  file.ssvs = result.ssvs;
  file.triangleRegion =
      regionsOfInput(mesh.input, mesh.prepared.originalTriangle, result.triangleRegion);
  file.error = result.error;
  file.medialAxis = result.medialAxis;
  int counts[kSSVKindCount] = {0, 0, 0};
  for (const SSV& s : result.ssvs) ++counts[static_cast<int>(kindOf(s))];
  const double diag = result.error.bboxDiagonal > 0.0 ? result.error.bboxDiagonal : 1.0;
  nlohmann::json& st = file.stats;
  st["method"] = approx::methodName(options.method);
  st["decomposition"] = result.decomposition;
  if (result.planarFraction >= 0.0) st["planar_fraction"] = result.planarFraction;
  st["triangles"] = mesh.input.numTriangles();
  st["triangles_used"] = mesh.prepared.mesh.numTriangles();
  st["vertices"] = mesh.input.numVertices();
  st["ssvs"] = result.ssvs.size();
  st["ssv_types"] = {{"point", counts[0]}, {"line", counts[1]}, {"rectangle", counts[2]}};
  st["epsilon"] = result.error.epsilon;
  st["epsilon1"] = result.error.epsilon1;
  st["epsilon2"] = result.error.epsilon2;
  st["hausdorff"] = result.error.hausdorff;
  st["bbox_diagonal"] = result.error.bboxDiagonal;
  st["epsilon_over_diag"] = result.error.epsilon / diag;
  st["epsilon1_over_diag"] = result.error.epsilon1 / diag;
  st["epsilon2_over_diag"] = result.error.epsilon2 / diag;
  st["hausdorff_over_diag"] = result.error.hausdorff / diag;
  if (result.error.iou) st["iou"] = *result.error.iou;
  if (result.error.outsideFraction) st["outside_volume_fraction"] = *result.error.outsideFraction;
  st["refined"] = result.refined;
  st["refine_steps"] = result.refineSteps;
  if (result.enclosed) {
    st["enclosed"] = true;
    st["enclosure_grown"] = result.enclosureGrown;
    st["enclosure_added"] = result.enclosureAdded;
    st["enclosure_uncovered_over_diag"] = result.enclosureWorst / diag;
  }
  if (const auto& u = result.error.unionError) {
    st["union_epsilon"] = u->epsilon;
    st["union_epsilon_over_diag"] = u->epsilon / diag;
    st["union_mesh_to_ssv_over_diag"] = u->meshToSsv / diag;
    st["union_ssv_to_mesh_over_diag"] = u->ssvToMesh / diag;
    st["union_hausdorff_over_diag"] = u->hausdorff / diag;
    st["union_samples"] = u->samples;
    st["union_ssv_to_mesh_max_over_diag"] = u->ssvToMeshMax / diag;
  }
  st["samples_per_ssv"] = options.error.samplesPerSSV;
  st["similarity_ratio"] = options.fit.similarityRatio;
  if (options.method == approx::RegionMethod::kKMeans) st["clusters"] = options.clusters;
  if (options.method == approx::RegionMethod::kMedial ||
      options.method == approx::RegionMethod::kAuto) {
    st["level"] = level;
    st["grid"] = options.medial.grid;
    st["separation_angle"] = options.medial.separationAngleDeg;
    if (options.medial.maxSSVs > 0) st["max_ssvs"] = options.medial.maxSSVs;
  }
  st["warnings"] = mesh.prepared.warnings;
  return file;
}

}  // namespace ssv::scenes
