#include "ssv/io/mesh_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <numeric>

#include "mesh_readers.h"
#include "ssv/io/atomic_file.h"
#include "ssv/io/mesh_validate.h"

namespace ssv::io {

namespace {

std::string lowerExtension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string folderOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

void appendNumber(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  out.append(buf, r.ptr);
}

}  // namespace

namespace detail {

void weldCoincidentVertices(TriangleMesh& mesh) {
  const size_t n = mesh.vertices.size();
  if (n == 0) return;
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  const auto& v = mesh.vertices;
  // By coordinates, then index (the order of a stable sort, without its buffer).
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const Vec3& p = v[static_cast<size_t>(a)];
    const Vec3& q = v[static_cast<size_t>(b)];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  });
  // canon[i]: the lowest original index with the same coordinates (sorted first of its run).
  std::vector<int> canon(n);
  for (size_t i = 0; i < n;) {
    size_t j = i + 1;
    const Vec3& p = v[static_cast<size_t>(order[i])];
    while (j < n && v[static_cast<size_t>(order[j])] == p) ++j;
    for (size_t k = i; k < j; ++k) canon[static_cast<size_t>(order[k])] = order[i];
    i = j;
  }
  // Keep the canonical vertices in their original relative order.
  std::vector<int> newIndex(n, -1);
  std::vector<Vec3> kept;
  kept.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    if (canon[i] == static_cast<int>(i)) {
      newIndex[i] = static_cast<int>(kept.size());
      kept.push_back(v[i]);
    }
  }
  if (kept.size() == n) return;
  for (auto& t : mesh.triangles) {
    for (int& c : t) c = newIndex[static_cast<size_t>(canon[static_cast<size_t>(c)])];
  }
  mesh.vertices = std::move(kept);
}

}  // namespace detail

std::optional<MeshFormat> meshFormatFromPath(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".off") return MeshFormat::kOff;
  if (ext == ".obj") return MeshFormat::kObj;
  if (ext == ".stl") return MeshFormat::kStl;
  if (ext == ".ply") return MeshFormat::kPly;
  if (ext == ".gltf" || ext == ".glb") return MeshFormat::kGltf;
  if (isImportedFormat(path)) return MeshFormat::kImported;
  return std::nullopt;
}

Result<TriangleMesh> readMeshFromMemory(std::string_view bytes, MeshFormat format,
                                        const std::string& name, const ReadMeshOptions& options) {
  using R = Result<TriangleMesh>;
  if (bytes.empty()) return R::failure(name + ": file is empty");
  if (bytes.size() > static_cast<size_t>(INT32_MAX)) {
    return R::failure(name + ": file is larger than 2 GiB, which is not supported");
  }
  R r = R::failure(name + ": unknown format");
  switch (format) {
    case MeshFormat::kOff:
      r = detail::parseOff(bytes, name);
      break;
    case MeshFormat::kObj:
      r = detail::parseObj(bytes, name);
      break;
    case MeshFormat::kStl:
      r = detail::parseStl(bytes, name);
      break;
    case MeshFormat::kPly:
      r = detail::parsePly(bytes, name);
      break;
    case MeshFormat::kGltf:
      r = detail::parseGltf(bytes, name, folderOf(name));
      break;
    case MeshFormat::kImported: {
      Result<ImportedMesh> imported = importAssetFromMemory(bytes, name);
      if (!imported) return R::failure(imported.error());
      r = std::move(imported->mesh);
      break;
    }
  }
  if (!r) return r;
  const bool alwaysWeld =
      format == MeshFormat::kStl || format == MeshFormat::kGltf || format == MeshFormat::kImported;
  if (alwaysWeld) {
    detail::weldCoincidentVertices(*r);
  } else if (options.weldCoincident) {
    // Files with shared vertices: weld only when it does not make the topology worse, i.e. adds
    // no more defects (non-manifold edges and vertices, boundary edges) than it removes: two
    // distinct vertices at one position can be a deliberate pinch, which welding would turn
    // into a non-manifold vertex of an otherwise closed manifold mesh, while an exporter that
    // splits every vertex by its normals (Blender's PLY) leaves every edge a boundary edge.
    TriangleMesh welded = *r;
    detail::weldCoincidentVertices(welded);
    if (welded.numVertices() != r->numVertices()) {
      // A welded mesh without defects cannot be worse: the input's counts are then not needed.
      const TopologyDefects after = countTopologyDefects(welded);
      bool worse = false;
      if (after.nonManifoldEdges + after.nonManifoldVertices + after.boundaryEdges > 0) {
        const TopologyDefects before = countTopologyDefects(*r);
        worse = after.nonManifoldEdges + after.nonManifoldVertices + after.boundaryEdges >
                before.nonManifoldEdges + before.nonManifoldVertices + before.boundaryEdges;
      }
      if (!worse) *r = std::move(welded);
    }
  }
  return r;
}

namespace {

/// A glTF 1.0 file (GLB container version 1, or JSON whose asset.version is below 2 or absent):
/// the toolkit reads glTF 2.0 only, the library reads 1.0.
bool isGltf1(std::string_view bytes) {
  if (bytes.size() >= 8 && bytes.substr(0, 4) == "glTF") {
    return static_cast<unsigned char>(bytes[4]) == 1 && bytes[5] == 0 && bytes[6] == 0 &&
           bytes[7] == 0;
  }
  const nlohmann::json j = nlohmann::json::parse(bytes, nullptr, false);
  if (!j.is_object()) return false;
  const auto asset = j.find("asset");
  if (asset == j.end() || !asset->is_object() || !asset->contains("version")) return true;
  const nlohmann::json& v = (*asset)["version"];
  return v.is_string() && !v.get<std::string>().empty() && v.get<std::string>()[0] < '2';
}

const char* formatName(MeshFormat f) {
  switch (f) {
    case MeshFormat::kOff:
      return "OFF";
    case MeshFormat::kObj:
      return "Wavefront OBJ";
    case MeshFormat::kStl:
      return "STL";
    case MeshFormat::kPly:
      return "PLY";
    case MeshFormat::kGltf:
      return "glTF";
    case MeshFormat::kImported:
      break;
  }
  return "imported";
}

}  // namespace

Result<ImportedMesh> readMeshWithSource(const std::string& path, const ReadMeshOptions& options) {
  using R = Result<ImportedMesh>;
  const std::optional<MeshFormat> format = meshFormatFromPath(path);
  if (!format) {
    const std::string ext = lowerExtension(path);
    return R::failure(path + ": unknown mesh format " +
                      (ext.empty() ? std::string("(no extension)") : "'" + ext + "'") +
                      "; supported: .off .obj .stl .ply .gltf .glb and " + importedFormatList());
  }
  if (*format == MeshFormat::kImported) {
    Result<ImportedMesh> r = importAsset(path, options.import);
    if (r) detail::weldCoincidentVertices(r->mesh);  // keeps the triangle order (trianglePart)
    return r;
  }
  Result<std::string> bytes = readFile(path);
  if (!bytes) return R::failure(bytes.error());
  Result<TriangleMesh> mesh = readMeshFromMemory(*bytes, *format, path, options);
  if (!mesh && *format == MeshFormat::kGltf && isGltf1(*bytes)) {
    Result<ImportedMesh> r = importAsset(path, options.import);
    if (r) detail::weldCoincidentVertices(r->mesh);
    return r;
  }
  if (!mesh) return R::failure(mesh.error());
  ImportedMesh out;
  out.mesh = std::move(*mesh);
  out.source.format = formatName(*format);
  return out;
}

Result<TriangleMesh> readMesh(const std::string& path, const ReadMeshOptions& options) {
  Result<ImportedMesh> r = readMeshWithSource(path, options);
  if (!r) return Result<TriangleMesh>::failure(r.error());
  return std::move(r->mesh);
}

Status writeMesh(const std::string& path, const TriangleMesh& mesh) {
  const std::string ext = lowerExtension(path);
  const int nv = mesh.numVertices();
  for (int i = 0; i < nv; ++i) {
    if (!detail::finite3(mesh.vertices[static_cast<size_t>(i)])) {
      return Status::failure(path + ": cannot write vertex " + std::to_string(i) +
                             " (non-finite coordinate)");
    }
  }
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    for (int c : mesh.triangles[static_cast<size_t>(t)]) {
      if (c < 0 || c >= nv) {
        return Status::failure(path + ": cannot write triangle " + std::to_string(t) +
                               " (vertex index " + std::to_string(c) + " out of range)");
      }
    }
  }
  std::string out;
  if (ext == ".off") {
    out = "OFF\n" + std::to_string(nv) + " " + std::to_string(mesh.numTriangles()) + " 0\n";
    for (const Vec3& p : mesh.vertices) {
      appendNumber(out, p.x()), out += ' ', appendNumber(out, p.y()), out += ' ';
      appendNumber(out, p.z()), out += '\n';
    }
    for (const auto& t : mesh.triangles) {
      out += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
             "\n";
    }
  } else if (ext == ".obj") {
    out = "# written by ssv-toolkit\n";
    for (const Vec3& p : mesh.vertices) {
      out += "v ";
      appendNumber(out, p.x()), out += ' ', appendNumber(out, p.y()), out += ' ';
      appendNumber(out, p.z()), out += '\n';
    }
    for (const auto& t : mesh.triangles) {
      out += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
             std::to_string(t[2] + 1) + "\n";
    }
  } else if (ext == ".stl") {
    out.assign(80, ' ');
    const char* tag = "binary STL written by ssv-toolkit";
    std::memcpy(out.data(), tag, std::strlen(tag));
    auto putU32 = [&](std::uint32_t u) {
      for (int k = 0; k < 4; ++k) out += static_cast<char>((u >> (8 * k)) & 0xFF);
    };
    auto putF32 = [&](double d) {
      const float f = static_cast<float>(d);
      std::uint32_t u;
      std::memcpy(&u, &f, 4);
      putU32(u);
    };
    putU32(static_cast<std::uint32_t>(mesh.numTriangles()));
    for (int t = 0; t < mesh.numTriangles(); ++t) {
      Vec3 nrm = mesh.triangleNormal(t);
      nrm = nrm.norm() > 0 ? Vec3(nrm.normalized()) : Vec3::Zero();
      for (int k = 0; k < 3; ++k) putF32(nrm[k]);
      for (int c : mesh.triangles[static_cast<size_t>(t)]) {
        for (int k = 0; k < 3; ++k) putF32(mesh.vertices[static_cast<size_t>(c)][k]);
      }
      out += '\0', out += '\0';
    }
  } else {
    return Status::failure(path + ": cannot write mesh format " +
                           (ext.empty() ? std::string("(no extension)") : "'" + ext + "'") +
                           "; supported: .off .obj .stl");
  }
  return writeFileAtomic(path, out);
}

}  // namespace ssv::io
