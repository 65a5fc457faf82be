// libFuzzer target for the Open Asset Import Library path (asset_import.h), in this process (the
// crash is the finding): the first byte picks the importer by an extension of kExtensions, the
// rest is the file. importAssetFromMemory must refuse in one line or return a valid mesh whose
// parts cover its triangles. The input is named inside an empty scratch folder (made once,
// removed at exit), so a reference in the file reaches nothing. Seeds: tests/fuzz/corpus/assimp
// (make_seeds.py: the invalid/ models of Debian's assimp-testmodels and small valid files).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "ssv/io/asset_import.h"

namespace {

/// Formats of games and film tools; the order is the seeds' first byte (make_seeds.py).
constexpr const char* kExtensions[] = {
    ".3ds", ".ase", ".lwo", ".md5mesh", ".raw", ".smd", ".x",   ".xml",  ".dae", ".fbx", ".blend",
    ".b3d", ".md2", ".iqm", ".ms3d",    ".ac",  ".cob", ".x3d", ".ogex", ".amf", ".nff", ".3mf"};
constexpr std::size_t kNumExtensions = sizeof kExtensions / sizeof kExtensions[0];

std::string& scratchFolder() {
  static std::string folder;
  return folder;
}

void removeScratch() {
  std::error_code ec;
  std::filesystem::remove_all(scratchFolder(), ec);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::string tmpl = (std::filesystem::temp_directory_path() / "ssv_fuzz_assimp_XXXXXX").string();
  if (::mkdtemp(tmpl.data()) == nullptr) std::abort();
  scratchFolder() = tmpl;
  std::atexit(removeScratch);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ssv;
  if (size < 2) return 0;
  const std::string name = scratchFolder() + "/input" + kExtensions[data[0] % kNumExtensions];
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  const Result<io::ImportedMesh> r = io::importAssetFromMemory(bytes, name);
  if (!r.ok()) {
    SSV_FUZZ_CHECK(!r.error().empty(), "empty error message");
    SSV_FUZZ_CHECK(r.error().find('\n') == std::string::npos, "a multi-line error");
    return 0;
  }
  fuzz::checkMesh(r->mesh);
  const io::MeshSourceInfo& s = r->source;
  SSV_FUZZ_CHECK(s.trianglePart.size() == r->mesh.triangles.size(), "%zu parts for %zu triangles",
                 s.trianglePart.size(), r->mesh.triangles.size());
  for (int p : s.trianglePart) {
    SSV_FUZZ_CHECK(p >= 0 && static_cast<std::size_t>(p) < s.partNames.size(), "part %d", p);
  }
  return 0;
}
