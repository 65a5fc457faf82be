// glTF 2.0 / GLB reader on top of tinygltf: every TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN
// primitive reachable from the default scene (scene 0 when none is marked default; every root
// node when the file has no scenes), with node transforms (matrix or TRS) applied; subtrees
// hidden with KHR_node_visibility are skipped. A mirroring
// transform (negative determinant) reverses the winding so triangles stay outward-facing.
// Images are neither read nor decoded. Every accessor read is bounds-checked here, independently
// of tinygltf, so a malformed file gives an error and never an out-of-range read. External
// files go through the toolkit's own tinygltf::FsCallbacks (GltfFiles below): only the buffers'
// URIs, each a regular file inside the asset's folder of exactly its declared byteLength.
#include <tiny_gltf.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "mesh_readers.h"
#include "ssv/io/asset_path.h"

namespace ssv::io::detail {

namespace {

bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
  return true;
}

std::string oneLine(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  if (s.size() > 300) s = s.substr(0, 300) + "...";
  return s;
}

/// A URI for messages: printable ASCII, at most 120 characters.
std::string shownUri(std::string_view uri) {
  std::string r = "'";
  for (char c : uri.substr(0, 120)) {
    const unsigned char u = static_cast<unsigned char>(c);
    r += (u >= 32 && u < 127) ? c : '?';
  }
  return r + (uri.size() > 120 ? "...'" : "'");
}

/// tinygltf's URI decoding of external file names (dlib::urldecode: '+' is a space, "%XY" a
/// byte, a non-hex digit counting as 0), so the files checked here are the ones it asks for.
std::string urlDecode(std::string_view s) {
  auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return 0;
  };
  std::string r;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      r += ' ';
    } else if (s[i] == '%' && s.size() > i + 2) {
      r += static_cast<char>((hex(s[i + 1]) << 4) | hex(s[i + 2]));
      i += 2;
    } else {
      r += s[i];
    }
  }
  return r;
}

/// The JSON text of a .gltf, or the JSON chunk of a .glb ("" when there is none).
std::string_view gltfJson(std::string_view data, bool binary) {
  if (!binary) return data;
  if (data.size() < 20) return {};
  std::uint32_t length = 0;
  std::memcpy(&length, data.data() + 12, 4);
  if (data.substr(16, 4) != "JSON" || length > data.size() - 20) return {};
  return data.substr(20, length);
}

/// The external files a glTF may read (tinygltf::FsCallbacks user data): every buffer URI that
/// is not a data URI, checked with resolveAssetReference against the asset's folder and its
/// declared byteLength before tinygltf allocates anything for it. The callbacks open nothing
/// else: image URIs and tinygltf's fallback search in "." find no file.
class GltfFiles {
 public:
  /// Checks the buffers of `json`; a refusal names the buffer and its URI. A JSON that does not
  /// parse allows no external file (tinygltf then reports the syntax error).
  Status check(std::string_view json, const std::string& baseDir, const std::string& name) {
    const nlohmann::json j = nlohmann::json::parse(json.begin(), json.end(), nullptr, false);
    if (!j.is_object() || !j.contains("buffers") || !j["buffers"].is_array()) return {};
    const nlohmann::json& buffers = j["buffers"];
    for (size_t i = 0; i < buffers.size(); ++i) {
      const nlohmann::json& b = buffers[i];
      if (!b.is_object() || !b.contains("uri") || !b["uri"].is_string()) continue;
      const std::string uri = b["uri"].get<std::string>();
      if (tinygltf::IsDataURI(uri)) continue;
      const std::string what = name + ": buffer " + std::to_string(i) + " uri " + shownUri(uri);
      if (!b.contains("byteLength") || !b["byteLength"].is_number_unsigned()) {
        return Status::failure(what + " has no valid byteLength");
      }
      const std::uintmax_t declared = b["byteLength"].get<std::uintmax_t>();
      Result<std::filesystem::path> file = resolveAssetReference(baseDir, urlDecode(uri), declared);
      if (!file) return Status::failure(what + " " + file.error());
      std::error_code ec;
      const std::uintmax_t size = std::filesystem::file_size(*file, ec);
      if (ec || size != declared) {
        return Status::failure(what + " has " + std::to_string(size) +
                               " bytes but byteLength declares " + std::to_string(declared));
      }
      allowed_[file->string()] = declared;
    }
    return {};
  }

  tinygltf::FsCallbacks callbacks() { return {&exists, &expand, &read, &write, this}; }

 private:
  // The allowed entry for a path tinygltf asks for (canonical paths compared), or nullptr.
  const std::pair<const std::string, std::uintmax_t>* find(const std::string& path) const {
    if (path.find('\0') != std::string::npos) return nullptr;
    std::error_code ec;
    const std::filesystem::path c = std::filesystem::canonical(path, ec);
    if (ec) return nullptr;
    const auto it = allowed_.find(c.string());
    return it == allowed_.end() ? nullptr : &*it;
  }
  static bool exists(const std::string& path, void* self) {
    return static_cast<GltfFiles*>(self)->find(path) != nullptr;
  }
  static std::string expand(const std::string& path, void*) { return path; }  // no ~ or $VAR
  static bool read(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void* self) {
    const auto* entry = static_cast<GltfFiles*>(self)->find(path);
    std::error_code ec;
    if (!entry || !std::filesystem::is_regular_file(entry->first, ec) ||
        std::filesystem::file_size(entry->first, ec) != entry->second) {
      if (err) *err = "not a file this asset may read";
      return false;
    }
    std::ifstream in(entry->first, std::ios::binary);
    out->resize(static_cast<size_t>(entry->second));
    in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(out->size()));
    if (!in || in.gcount() != static_cast<std::streamsize>(out->size())) {
      out->clear();
      if (err) *err = "read error";
      return false;
    }
    return true;
  }
  static bool write(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
    return false;
  }

  std::map<std::string, std::uintmax_t> allowed_;
};

Eigen::Matrix4d nodeMatrix(const tinygltf::Node& n) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (n.matrix.size() == 16) {
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) m(r, c) = n.matrix[static_cast<size_t>(4 * c + r)];
    }
    return m;
  }
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity(), r = Eigen::Matrix4d::Identity(),
                  s = Eigen::Matrix4d::Identity();
  if (n.translation.size() == 3)
    t.block<3, 1>(0, 3) = Vec3(n.translation[0], n.translation[1], n.translation[2]);
  if (n.rotation.size() == 4) {
    Quat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);  // glTF: x, y, z, w
    if (q.norm() > 0) q.normalize();
    r.block<3, 3>(0, 0) = q.toRotationMatrix();
  }
  if (n.scale.size() == 3) s.diagonal().head<3>() = Vec3(n.scale[0], n.scale[1], n.scale[2]);
  return t * r * s;
}

/// The mesh built from a glTF takes at most this many times the bytes of the file and its buffers.
constexpr size_t kBudgetFactor = 64;

class GltfMeshBuilder {
 public:
  /// `budgetBytes`: the most the triangles and vertices built may take (instancing a mesh
  /// from many nodes or primitives must not make a small file allocate without bound).
  GltfMeshBuilder(const tinygltf::Model& model, const std::string& name, size_t budgetBytes)
      : model_(model), name_(name), budgetBytes_(budgetBytes) {}

  Status addNode(int nodeIndex, const Eigen::Matrix4d& parent, int depth) {
    if (nodeIndex < 0 || nodeIndex >= static_cast<int>(model_.nodes.size())) {
      return fail("node index " + std::to_string(nodeIndex) + " out of range");
    }
    if (++visits_ > 16 * model_.nodes.size() + 1024) {
      return fail("node hierarchy is not a tree (a node has several parents)");
    }
    if (depth > 256 || !onPath_.insert(nodeIndex).second) {
      return fail("node hierarchy has a cycle through node " + std::to_string(nodeIndex));
    }
    const tinygltf::Node& node = model_.nodes[static_cast<size_t>(nodeIndex)];
    // Hidden subtrees (KHR_node_visibility "visible": false, e.g. collider hulls written by
    // writeGltf) are not part of the visible surface.
    if (auto vis = node.extensions.find("KHR_node_visibility");
        vis != node.extensions.end() && vis->second.IsObject() && vis->second.Has("visible")) {
      const tinygltf::Value& v = vis->second.Get("visible");
      if (v.IsBool() && !v.Get<bool>()) {
        onPath_.erase(nodeIndex);
        return {};
      }
    }
    const Eigen::Matrix4d world = parent * nodeMatrix(node);
    if (!world.allFinite())
      return fail("node " + std::to_string(nodeIndex) + " has a non-finite transform");
    if (node.mesh >= 0) {
      if (node.mesh >= static_cast<int>(model_.meshes.size())) {
        return fail("node " + std::to_string(nodeIndex) + " references mesh " +
                    std::to_string(node.mesh) + " but the file has " +
                    std::to_string(model_.meshes.size()));
      }
      const tinygltf::Mesh& mesh = model_.meshes[static_cast<size_t>(node.mesh)];
      for (size_t p = 0; p < mesh.primitives.size(); ++p) {
        Status s =
            addPrimitive(mesh.primitives[p], world,
                         "mesh " + std::to_string(node.mesh) + " primitive " + std::to_string(p));
        if (!s) return s;
      }
    }
    for (int c : node.children) {
      Status s = addNode(c, world, depth + 1);
      if (!s) return s;
    }
    onPath_.erase(nodeIndex);
    return {};
  }

  TriangleMesh take() { return std::move(out_); }

 private:
  Status fail(const std::string& msg) const { return Status::failure(name_ + ": " + msg); }

  Status charge(size_t bytes, const std::string& what) {
    used_ += bytes;
    if (used_ <= budgetBytes_) return {};
    return fail(what + ": the scene instances its meshes beyond " + std::to_string(kBudgetFactor) +
                " times the file's size, which is not supported");
  }

  struct View {
    const unsigned char* data = nullptr;  // nullptr: accessor without bufferView (all zeros)
    size_t stride = 0;
    size_t count = 0;
    int componentType = 0;
    int components = 0;
    bool normalized = false;
  };

  Status view(int accessorIndex, const std::string& what, View& v) const {
    if (accessorIndex < 0 || accessorIndex >= static_cast<int>(model_.accessors.size())) {
      return fail(what + " uses accessor " + std::to_string(accessorIndex) +
                  " which does not exist");
    }
    const tinygltf::Accessor& a = model_.accessors[static_cast<size_t>(accessorIndex)];
    const std::string acc = what + " (accessor " + std::to_string(accessorIndex) + ")";
    if (a.sparse.isSparse) return fail(acc + " is sparse, which is not supported");
    const int compSize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
    const int comps = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
    if (compSize <= 0 || comps <= 0) return fail(acc + " has an invalid component type or type");
    v.count = a.count;
    v.componentType = a.componentType;
    v.components = comps;
    v.normalized = a.normalized;
    const size_t elemSize = static_cast<size_t>(compSize) * static_cast<size_t>(comps);
    if (a.bufferView < 0) {
      // All zeros unless sparse (unsupported): no geometry. Refuse rather than allocate `count`.
      return fail(acc + " has no bufferView (an all-zero accessor), which is not supported");
    }
    if (a.bufferView >= static_cast<int>(model_.bufferViews.size())) {
      return fail(acc + " references bufferView " + std::to_string(a.bufferView) +
                  " which does not exist");
    }
    const tinygltf::BufferView& bv = model_.bufferViews[static_cast<size_t>(a.bufferView)];
    if (bv.buffer < 0 || bv.buffer >= static_cast<int>(model_.buffers.size())) {
      return fail("bufferView " + std::to_string(a.bufferView) + " references buffer " +
                  std::to_string(bv.buffer) + " which does not exist");
    }
    const tinygltf::Buffer& buf = model_.buffers[static_cast<size_t>(bv.buffer)];
    if (bv.byteOffset > buf.data.size() || bv.byteLength > buf.data.size() - bv.byteOffset) {
      return fail("bufferView " + std::to_string(a.bufferView) +
                  " extends past the end of buffer " + std::to_string(bv.buffer) + " (" +
                  std::to_string(buf.data.size()) + " bytes)");
    }
    v.stride = bv.byteStride ? bv.byteStride : elemSize;
    if (v.stride < elemSize) return fail(acc + " has a byteStride smaller than its element");
    if (v.count > 0) {
      const size_t need = a.byteOffset + v.stride * (v.count - 1) + elemSize;
      if (a.byteOffset > bv.byteLength || (v.count - 1) > (bv.byteLength / v.stride) ||
          need > bv.byteLength) {
        return fail(acc + " reads past the end of bufferView " + std::to_string(a.bufferView));
      }
    }
    v.data = buf.data.data() + bv.byteOffset + a.byteOffset;
    return {};
  }

  static double component(const View& v, size_t i, int c) {
    if (!v.data) return 0.0;
    const unsigned char* p = v.data + v.stride * i;
    switch (v.componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float x;
        std::memcpy(&x, p + 4 * c, 4);
        return x;
      }
      case TINYGLTF_COMPONENT_TYPE_DOUBLE: {
        double x;
        std::memcpy(&x, p + 8 * c, 8);
        return x;
      }
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        std::int8_t x;
        std::memcpy(&x, p + c, 1);
        return v.normalized ? std::max(x / 127.0, -1.0) : x;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
        std::uint8_t x = p[c];
        return v.normalized ? x / 255.0 : x;
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t x;
        std::memcpy(&x, p + 2 * c, 2);
        return v.normalized ? std::max(x / 32767.0, -1.0) : x;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t x;
        std::memcpy(&x, p + 2 * c, 2);
        return v.normalized ? x / 65535.0 : x;
      }
      case TINYGLTF_COMPONENT_TYPE_INT: {
        std::int32_t x;
        std::memcpy(&x, p + 4 * c, 4);
        return x;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        std::uint32_t x;
        std::memcpy(&x, p + 4 * c, 4);
        return x;
      }
      default:
        return 0.0;
    }
  }

  Status addPrimitive(const tinygltf::Primitive& prim, const Eigen::Matrix4d& world,
                      const std::string& what) {
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      return {};  // points and lines carry no surface
    }
    if (prim.extensions.count("KHR_draco_mesh_compression")) {
      return fail(what + " is Draco-compressed, which is not supported (decompress it first)");
    }
    const auto pos = prim.attributes.find("POSITION");
    if (pos == prim.attributes.end()) return fail(what + " has no POSITION attribute");
    View pv;
    if (Status s = view(pos->second, what + " POSITION", pv); !s) return s;
    if (pv.components != 3) return fail(what + " POSITION is not a VEC3");
    const int base = static_cast<int>(out_.vertices.size());
    if (pv.count > static_cast<size_t>(INT32_MAX) - static_cast<size_t>(base)) {
      return fail(what + " has too many vertices");
    }
    if (Status s = charge(pv.count * sizeof(Vec3), what); !s) return s;
    const Mat3 lin = world.block<3, 3>(0, 0);
    const Vec3 off = world.block<3, 1>(0, 3);
    for (size_t i = 0; i < pv.count; ++i) {
      const Vec3 p(component(pv, i, 0), component(pv, i, 1), component(pv, i, 2));
      if (!finite3(p)) {
        return fail(what + " vertex " + std::to_string(i) + " has a non-finite coordinate");
      }
      out_.vertices.push_back(lin * p + off);
    }
    std::vector<std::int64_t> idx;
    if (prim.indices >= 0) {
      View iv;
      if (Status s = view(prim.indices, what + " indices", iv); !s) return s;
      if (iv.components != 1 || (iv.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                 iv.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                                 iv.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
        return fail(what + " indices must be unsigned integer scalars");
      }
      idx.resize(iv.count);
      for (size_t i = 0; i < iv.count; ++i) {
        idx[i] = static_cast<std::int64_t>(component(iv, i, 0));
        if (idx[i] >= static_cast<std::int64_t>(pv.count)) {
          return fail(what + " index " + std::to_string(i) + " references vertex " +
                      std::to_string(idx[i]) + " but the primitive has " +
                      std::to_string(pv.count));
        }
      }
    } else {
      idx.resize(pv.count);
      for (size_t i = 0; i < pv.count; ++i) idx[i] = static_cast<std::int64_t>(i);
    }
    if (Status s = charge(idx.size() * sizeof(std::array<int, 3>), what); !s) return s;
    const bool mirror = lin.determinant() < 0;
    auto emit = [&](std::int64_t a, std::int64_t b, std::int64_t c) {
      std::array<int, 3> t = {base + static_cast<int>(a), base + static_cast<int>(b),
                              base + static_cast<int>(c)};
      if (mirror) std::swap(t[1], t[2]);
      out_.triangles.push_back(t);
    };
    const size_t n = idx.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      for (size_t i = 0; i + 2 < n; i += 3) emit(idx[i], idx[i + 1], idx[i + 2]);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (size_t i = 0; i + 2 < n; ++i) {
        if (i % 2 == 0)
          emit(idx[i], idx[i + 1], idx[i + 2]);
        else
          emit(idx[i + 1], idx[i], idx[i + 2]);
      }
    } else {
      for (size_t i = 1; i + 1 < n; ++i) emit(idx[0], idx[i], idx[i + 1]);
    }
    return {};
  }

  const tinygltf::Model& model_;
  const std::string& name_;
  TriangleMesh out_;
  std::set<int> onPath_;
  size_t visits_ = 0;
  size_t budgetBytes_ = 0;
  size_t used_ = 0;
};

}  // namespace

Result<TriangleMesh> parseGltf(std::string_view data, const std::string& name,
                               const std::string& baseDir) {
  using R = Result<TriangleMesh>;
  if (data.size() > 0xFFFFFFFFull) return R::failure(name + ": file too large for glTF");
  const bool binary = data.size() >= 4 && data.substr(0, 4) == "glTF";
  GltfFiles files;
  if (Status s = files.check(gltfJson(data, binary), baseDir, name); !s) {
    return R::failure(s.error());
  }
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&skipImage, nullptr);
  loader.SetFsCallbacks(files.callbacks());
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  if (binary) {
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn,
                                     reinterpret_cast<const unsigned char*>(data.data()),
                                     static_cast<unsigned int>(data.size()), baseDir);
  } else {
    ok = loader.LoadASCIIFromString(&model, &err, &warn, data.data(),
                                    static_cast<unsigned int>(data.size()), baseDir);
  }
  if (!ok) {
    return R::failure(name + ": malformed glTF (" + oneLine(err.empty() ? "unknown error" : err) +
                      ")");
  }
  for (const std::string& ext : model.extensionsRequired) {
    if (ext == "KHR_draco_mesh_compression" || ext == "EXT_meshopt_compression") {
      return R::failure(name + ": requires the glTF extension " + ext + ", which is not supported");
    }
  }
  size_t inputBytes = data.size();
  for (const tinygltf::Buffer& b : model.buffers) inputBytes += b.data.size();
  GltfMeshBuilder builder(model, name, kBudgetFactor * inputBytes);
  std::vector<int> roots;
  if (!model.scenes.empty()) {
    int s = model.defaultScene;
    if (s < 0 || s >= static_cast<int>(model.scenes.size())) s = 0;
    roots = model.scenes[static_cast<size_t>(s)].nodes;
  } else {
    std::vector<char> isChild(model.nodes.size(), 0);
    for (const auto& n : model.nodes) {
      for (int c : n.children) {
        if (c >= 0 && c < static_cast<int>(isChild.size())) isChild[static_cast<size_t>(c)] = 1;
      }
    }
    for (size_t i = 0; i < model.nodes.size(); ++i) {
      if (!isChild[i]) roots.push_back(static_cast<int>(i));
    }
  }
  for (int r : roots) {
    Status s = builder.addNode(r, Eigen::Matrix4d::Identity(), 0);
    if (!s) return R::failure(s.error());
  }
  TriangleMesh mesh = builder.take();
  if (mesh.triangles.empty()) {
    return R::failure(name + ": glTF scene has no triangle primitives");
  }
  return mesh;
}

}  // namespace ssv::io::detail
