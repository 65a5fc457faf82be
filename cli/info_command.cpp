// ssv info MESH [--json]: reads a mesh and prints its format, nodes, meshes and parts, its
// validation report (analyzeMesh) and whether `ssv approximate` would accept it (prepareMesh).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/mesh_validate.h"

namespace ssv::cli {

int runInfo(int argc, char** argv) {
  CLI::App app{"Validate a triangle mesh and print its report.", "info"};
  std::string meshPath;
  bool json = false, allowOpen = false;
  app.add_option("mesh", meshPath,
                 "input mesh (OFF, OBJ, STL, PLY, glTF/GLB, or a format of the Open Asset Import "
                 "Library: FBX, COLLADA, .blend, 3DS, X, ...)")
      ->required();
  app.add_flag("--json", json, "print the report as one JSON object");
  app.add_flag("--allow-open", allowOpen, "judge readiness as `approximate --allow-open` would");
  if (const int rc = parseCommandLine(app, argc, argv); rc >= 0) return rc;

  Result<io::ImportedMesh> read = io::readMeshWithSource(meshPath);
  if (!read.ok()) {
    std::fprintf(stderr, "%s\n", read.error().c_str());
    return kExitFailure;
  }
  const TriangleMesh* mesh = &read->mesh;
  const io::MeshSourceInfo& src = read->source;
  const io::MeshReport r = io::analyzeMesh(*mesh);
  io::PrepareMeshOptions prep;
  prep.allowOpen = allowOpen;
  const Result<io::PreparedMesh> prepared = io::prepareMesh(*mesh, meshPath, prep);

  if (json) {
    nlohmann::json j;
    j["mesh"] = meshPath;
    j["format"] = src.format;
    j["nodes"] = src.nodes;
    j["meshes"] = src.meshes;
    j["parts"] = src.partNames;
    j["up_axis"] = src.upAxis.empty() ? nlohmann::json(nullptr) : nlohmann::json(src.upAxis);
    j["unit_m"] = src.unitMeters > 0 ? nlohmann::json(src.unitMeters) : nlohmann::json(nullptr);
    j["vertices"] = r.vertices;
    j["triangles"] = r.triangles;
    j["closed"] = r.closed();
    j["manifold"] = r.manifold();
    j["oriented"] = r.oriented();
    j["boundary_edges"] = r.boundaryEdges;
    j["non_manifold_edges"] = r.nonManifoldEdges;
    j["non_manifold_vertices"] = r.nonManifoldVertices;
    j["inconsistent_edges"] = r.inconsistentEdges;
    j["components"] = r.components;
    j["degenerate_triangles"] = r.degenerateTriangles;
    j["duplicate_triangles"] = r.duplicateTriangles;
    j["non_finite_vertices"] = r.nonFiniteVertices;
    j["genus"] = r.genus >= 0 ? nlohmann::json(r.genus) : nlohmann::json(nullptr);
    j["bbox_diagonal"] = r.bboxDiagonal;
    j["volume"] = r.volume;
    j["area"] = r.area;
    j["ready"] = prepared.ok();
    if (!prepared.ok()) j["refused"] = prepared.error();
    if (prepared.ok()) j["warnings"] = prepared->warnings;
    std::cout << j.dump() << "\n";
    return kExitOk;
  }
  std::printf("%s: %d vertices, %d triangles, %d component(s), %s, %s, %s", meshPath.c_str(),
              r.vertices, r.triangles, r.components, r.closed() ? "closed" : "open",
              r.manifold() ? "manifold" : "non-manifold",
              r.oriented() ? "oriented" : "inconsistently oriented");
  if (r.genus >= 0) std::printf(", genus %d", r.genus);
  std::printf("\n");
  std::printf("  format %s", src.format.c_str());
  if (src.nodes > 0) std::printf(", %d node(s)", src.nodes);
  if (src.meshes > 0) std::printf(", %d mesh(es)", src.meshes);
  if (!src.partNames.empty()) std::printf(", %zu part(s) with triangles", src.partNames.size());
  if (!src.upAxis.empty()) std::printf(", up %s", src.upAxis.c_str());
  if (src.unitMeters > 0) std::printf(", unit %.6g m", src.unitMeters);
  std::printf("\n");
  std::printf(
      "  boundary edges %d, non-manifold edges %d, non-manifold vertices %d, "
      "inconsistent edges %d\n",
      r.boundaryEdges, r.nonManifoldEdges, r.nonManifoldVertices, r.inconsistentEdges);
  std::printf("  degenerate triangles %d, duplicate triangles %d, non-finite vertices %d\n",
              r.degenerateTriangles, r.duplicateTriangles, r.nonFiniteVertices);
  std::printf("  bbox diagonal %.6g, volume %.6g, area %.6g\n", r.bboxDiagonal, r.volume, r.area);
  if (prepared.ok()) {
    std::printf("  approximate: ready");
    for (const std::string& w : prepared->warnings) std::printf("; %s", w.c_str());
    std::printf("\n");
  } else {
    std::printf("  approximate: refused (%s)\n", prepared.error().c_str());
  }
  return kExitOk;
}

}  // namespace ssv::cli
