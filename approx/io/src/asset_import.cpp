// Assets through the Open Asset Import Library: a folder-confined IOSystem, the walk over the
// node graph (transforms applied, one part per node with triangles), and the import in a forked
// child that sends the mesh back through a pipe (asset_import_isolated.cpp).
#include "ssv/io/asset_import.h"

#include <assimp/DefaultIOSystem.h>

#include <assimp/importerdesc.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <set>

#include "asset_import_detail.h"
#include "ssv/io/asset_path.h"

namespace ssv::io {

namespace fs = std::filesystem;

namespace {

std::string lowerExtensionOf(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

/// The extensions the toolkit reads itself (mesh_io.h).
bool isNativeExtension(const std::string& ext) {
  static const std::set<std::string> kNative = {".off", ".obj", ".stl", ".ply", ".gltf", ".glb"};
  return kNative.count(ext) > 0;
}

/// Opens only regular files inside one folder (resolveAssetReference), read-only: a hostile
/// asset cannot make the library read /etc/..., a device, a fifo or a folder.
class FolderIOSystem : public Assimp::DefaultIOSystem {
 public:
  explicit FolderIOSystem(fs::path folder) : folder_(std::move(folder)) {}

  bool Exists(const char* file) const override { return resolve(file).has_value(); }

  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (mode == nullptr || std::string_view(mode).find_first_of("wa+") != std::string_view::npos)
      return nullptr;
    const std::optional<fs::path> p = resolve(file);
    if (!p) return nullptr;
    return Assimp::DefaultIOSystem::Open(p->c_str(), "rb");
  }

 private:
  std::optional<fs::path> resolve(const char* file) const {
    if (file == nullptr) return std::nullopt;
    return detail::resolveImportedFile(folder_, file);
  }

  fs::path folder_;
};

/// One line of printable text from the library's error string.
std::string oneLine(const std::string& s) {
  std::string r;
  for (char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '\n' || c == '\r' || c == '\t') {
      if (!r.empty() && r.back() != ' ') r += ' ';
    } else {
      r += (u >= 32 && u < 127) ? c : '?';
    }
    if (r.size() >= 200) return r + "...";
  }
  while (!r.empty() && r.back() == ' ') r.pop_back();
  return r;
}

/// Polygons triangulated, points and lines in meshes of their own. The library's own validation
/// step is not run: it refuses whole files for a light without a node; collectScene checks what
/// the walk reads (indices, pointers, depth) instead.
constexpr unsigned kPostProcess = aiProcess_Triangulate | aiProcess_SortByPType;

void configure(Assimp::Importer& importer) {
  // A skeleton-only file (BVH, MD5 without mesh) gets no made-up bone geometry.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
}

}  // namespace

bool isImportedFormat(const std::string& path) {
  const std::string ext = lowerExtensionOf(path);
  if (ext.size() < 2 || isNativeExtension(ext)) return false;
  const Assimp::Importer importer;
  return importer.IsExtensionSupported(ext);
}

std::string importedFormatList() {
  const Assimp::Importer importer;
  std::string all;
  importer.GetExtensionList(all);  // "*.3d;*.3ds;..."
  std::string out;
  size_t b = 0;
  while (b < all.size()) {
    size_t e = all.find(';', b);
    if (e == std::string::npos) e = all.size();
    const std::string item = all.substr(b, e - b);
    if (item.size() > 2 && !isNativeExtension(item.substr(1)))
      out += (out.empty() ? "" : " ") + item;
    b = e + 1;
  }
  return out;
}

namespace detail {

std::optional<fs::path> resolveImportedFile(const fs::path& folder, const std::string& file) {
  fs::path p(file);
  if (p.is_absolute()) {
    std::error_code ec;
    p = fs::weakly_canonical(p, ec);
    if (ec || !isInsideFolder(folder, p)) return std::nullopt;
    p = p.lexically_relative(folder);
    if (p.empty()) return std::nullopt;
  }
  Result<fs::path> r = resolveAssetReference(folder, p.string());
  if (!r) return std::nullopt;
  return *r;
}

Result<ImportedMesh> importInProcess(const std::string& path, std::string_view bytes,
                                     bool fromMemory) {
  using R = Result<ImportedMesh>;
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  const fs::path folder = fs::weakly_canonical(absolute.parent_path(), ec);
  if (ec) return R::failure(path + ": cannot resolve its folder (" + ec.message() + ")");
  Assimp::Importer importer;
  configure(importer);
  importer.SetIOHandler(new FolderIOSystem(folder));  // the importer owns it
  const aiScene* scene = nullptr;
  try {
    if (fromMemory) {
      const std::string hint = lowerExtensionOf(path).substr(std::min<size_t>(1, path.size()));
      scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), kPostProcess, hint.c_str());
    } else {
      scene = importer.ReadFile((folder / absolute.filename()).string(), kPostProcess);
    }
  } catch (const std::exception& e) {
    return R::failure(path + ": " + oneLine(e.what()));
  }
  if (scene == nullptr) {
    const std::string why = oneLine(importer.GetErrorString());
    return R::failure(path + ": the Open Asset Import Library cannot read it" +
                      (why.empty() ? std::string() : " (" + why + ")"));
  }
  ImportedMesh out;
  const size_t index = importer.GetImporterIndex(lowerExtensionOf(path).c_str());
  const aiImporterDesc* desc = importer.GetImporterInfo(index);
  out.source.format = desc != nullptr && desc->mName != nullptr ? desc->mName : "unknown";
  if (Status s = collectScene(*scene, out); !s) return R::failure(path + ": " + s.error());
  return out;
}

}  // namespace detail

Result<ImportedMesh> importAssetFromMemory(std::string_view bytes, const std::string& name) {
  using R = Result<ImportedMesh>;
  if (bytes.empty()) return R::failure(name + ": file is empty");
  return detail::importInProcess(name, bytes, true);
}

Result<ImportedMesh> importAsset(const std::string& path, const ImportOptions& options) {
  using R = Result<ImportedMesh>;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || st.type() == fs::file_type::not_found) return R::failure(path + ": does not exist");
  if (st.type() != fs::file_type::regular) {
    return R::failure(path + ": not a regular file (a folder, device, fifo or socket)");
  }
  if (fs::file_size(path, ec) == 0 && !ec) return R::failure(path + ": file is empty");
  if (!options.isolate) return detail::importInProcess(path, {}, false);
  return detail::importIsolated(path, options.timeoutSeconds);
}

}  // namespace ssv::io
