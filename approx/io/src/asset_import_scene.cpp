// The walk over an imported scene: node transforms composed from the root, every triangle face
// of every mesh a node references, one part per node holding triangles.
#include <assimp/scene.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "asset_import_detail.h"

namespace ssv::io::detail {

namespace {

/// Deeper node graphs are refused (a hostile file cannot exhaust the stack).
constexpr int kMaxNodeDepth = 1024;

struct Walk {
  const aiScene& scene;
  ImportedMesh& out;
  int nodes = 0, points = 0, lines = 0;
};

/// A numeric metadata entry of the scene, whatever its stored type; NaN when absent.
double metaNumber(const aiScene& scene, const char* key) {
  const aiMetadata* m = scene.mMetaData;
  if (m == nullptr) return NAN;
  for (unsigned i = 0; i < m->mNumProperties; ++i) {
    if (std::string(m->mKeys[i].C_Str()) != key || m->mValues[i].mData == nullptr) continue;
    const void* d = m->mValues[i].mData;
    switch (m->mValues[i].mType) {
      case AI_BOOL:
        return *static_cast<const bool*>(d) ? 1 : 0;
      case AI_INT32:
        return *static_cast<const std::int32_t*>(d);
      case AI_UINT64:
        return static_cast<double>(*static_cast<const std::uint64_t*>(d));
      case AI_FLOAT:
        return *static_cast<const float*>(d);
      case AI_DOUBLE:
        return *static_cast<const double*>(d);
      default:
        return NAN;
    }
  }
  return NAN;
}

/// The up axis and unit of the imported coordinates: FBX's global settings (UpAxis 0/1/2 =
/// X/Y/Z with UpAxisSign, UnitScaleFactor in centimetres per unit; the coordinates stay in the
/// file's units); the COLLADA importer itself converts <unit> and <up_axis> to metres, +Y up.
void readDeclaredFrame(const aiScene& scene, MeshSourceInfo& info) {
  if (info.format.find("Collada") != std::string::npos) {
    info.upAxis = "+Y", info.unitMeters = 1;
    return;
  }
  const double axis = metaNumber(scene, "UpAxis");
  if (axis == 0 || axis == 1 || axis == 2) {
    const double sign = metaNumber(scene, "UpAxisSign");
    info.upAxis = std::string(sign < 0 ? "-" : "+") + "XYZ"[static_cast<int>(axis)];
  }
  const double cm = metaNumber(scene, "UnitScaleFactor");
  if (std::isfinite(cm) && cm > 0) info.unitMeters = cm / 100.0;
}

/// Appends the triangle faces of `mesh` under transform `m` (with its vertices, only when it
/// has any); points and lines are counted for the message of a file without triangles.
Status addMesh(Walk& w, const aiMesh& mesh, const aiMatrix4x4& m, int part) {
  if (mesh.mNumFaces > 0 && mesh.mFaces == nullptr) return Status::failure("a mesh has no faces");
  unsigned triangles = 0;
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const unsigned n = mesh.mFaces[f].mNumIndices;
    w.points += n == 1, w.lines += n == 2, triangles += n == 3;
  }
  if (triangles == 0) return Status();
  if (mesh.mVertices == nullptr) return Status::failure("a mesh has no vertex array");
  TriangleMesh& out = w.out.mesh;
  if (out.vertices.size() + mesh.mNumVertices > static_cast<size_t>(INT32_MAX))
    return Status::failure("more than 2^31 vertices");
  const int base = out.numVertices();
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    const aiVector3D p = m * mesh.mVertices[v];
    out.vertices.emplace_back(p.x, p.y, p.z);
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;
    if (face.mIndices == nullptr) return Status::failure("a face has no index array");
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k) {
      const unsigned idx = face.mIndices[k];
      if (idx >= mesh.mNumVertices) return Status::failure("a face index is out of range");
      t[static_cast<size_t>(k)] = base + static_cast<int>(idx);
    }
    out.triangles.push_back(t);
    w.out.source.trianglePart.push_back(part);
  }
  return Status();
}

Status walkNode(Walk& w, const aiNode& node, const aiMatrix4x4& parent, int depth) {
  if (depth > kMaxNodeDepth) return Status::failure("the node graph is deeper than 1024 levels");
  ++w.nodes;
  if ((node.mNumMeshes > 0 && node.mMeshes == nullptr) ||
      (node.mNumChildren > 0 && node.mChildren == nullptr))
    return Status::failure("a node has a missing array");
  const aiMatrix4x4 m = parent * node.mTransformation;
  const int part = static_cast<int>(w.out.source.partNames.size());
  const int before = w.out.mesh.numTriangles();
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const unsigned idx = node.mMeshes[i];
    if (idx >= w.scene.mNumMeshes || w.scene.mMeshes[idx] == nullptr)
      return Status::failure("a node references a missing mesh");
    if (Status s = addMesh(w, *w.scene.mMeshes[idx], m, part); !s) return s;
  }
  if (w.out.mesh.numTriangles() > before) {
    const std::string name = node.mName.C_Str();
    w.out.source.partNames.push_back(name.empty() ? "node" + std::to_string(w.nodes - 1) : name);
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    if (node.mChildren[c] == nullptr) return Status::failure("a node has a missing child");
    if (Status s = walkNode(w, *node.mChildren[c], m, depth + 1); !s) return s;
  }
  return Status();
}

}  // namespace

Status collectScene(const aiScene& scene, ImportedMesh& out) {
  Walk w{scene, out};
  out.source.meshes = static_cast<int>(scene.mNumMeshes);
  readDeclaredFrame(scene, out.source);
  if (scene.mNumMeshes > 0 && scene.mMeshes == nullptr)
    return Status::failure("the scene has no mesh array");
  if (scene.mRootNode != nullptr) {
    if (Status s = walkNode(w, *scene.mRootNode, aiMatrix4x4(), 0); !s) return s;
  }
  out.source.nodes = w.nodes;
  for (const Vec3& p : out.mesh.vertices) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      return Status::failure("a vertex has a non-finite coordinate (after its node transform)");
  }
  if (out.mesh.numTriangles() > 0) return Status();
  if (scene.mNumMeshes == 0) {
    return Status::failure(
        "no triangles: no meshes in the file (cameras, lights, skeletons or "
        "animation only)");
  }
  if (w.points > 0 && w.lines == 0) return Status::failure("no triangles: a point cloud");
  if (w.lines > 0) return Status::failure("no triangles: only points and lines");
  return Status::failure("no triangles: no node references a mesh with faces");
}

}  // namespace ssv::io::detail
