// libFuzzer target for one mesh reader (compiled once per format with SSV_FUZZ_FORMAT = kOff,
// kObj, kStl, kPly, kGltf): readMeshFromMemory must refuse or return a valid mesh, and on
// success prepareMesh (which runs analyzeMesh first) must not crash and keep its invariants.
// The input is named inside a scratch folder (made once, removed at exit) that holds what a
// glTF's external URIs may decode to: a valid buffer a.bin (one triangle: 3 float VEC3 + 3
// ushort indices, 42 bytes) also as "a b.bin" and sub/a.bin, folders data/ and sub/, links to
// /etc/hostname, /etc, .., sub, /dev/zero and /dev/urandom (no fifo: opening one blocks).
// The reader may read a.bin, "a b.bin", sub/a.bin and inlink/a.bin, and nothing else.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/mesh_validate.h"

namespace {

std::string& scratchFolder() {
  static std::string folder;
  return folder;
}

void removeScratch() {
  std::error_code ec;
  std::filesystem::remove_all(scratchFolder(), ec);
}

void makeScratch() {
  namespace fs = std::filesystem;
  std::string tmpl = (fs::temp_directory_path() / "ssv_fuzz_XXXXXX").string();
  if (::mkdtemp(tmpl.data()) == nullptr) std::abort();
  const fs::path d = tmpl;
  scratchFolder() = tmpl;
  std::atexit(removeScratch);
  const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::uint16_t idx[3] = {0, 1, 2};
  fs::create_directories(d / "data");
  fs::create_directories(d / "sub" / "data");
  for (const fs::path& p : {d / "a.bin", d / "a b.bin", d / "sub" / "a.bin"}) {
    std::ofstream f(p, std::ios::binary);
    f.write(reinterpret_cast<const char*>(v), sizeof v);
    f.write(reinterpret_cast<const char*>(idx), sizeof idx);
  }
  std::error_code ec;  // links whose target is missing on this machine are still made
  fs::create_symlink("/etc/hostname", d / "host", ec);
  fs::create_directory_symlink("/etc", d / "outdir", ec);
  fs::create_directory_symlink("..", d / "up", ec);
  fs::create_directory_symlink("sub", d / "inlink", ec);
  fs::create_symlink("/dev/zero", d / "zero", ec);
  fs::create_symlink("/dev/urandom", d / "urandom", ec);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  makeScratch();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ssv;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const Result<TriangleMesh> mesh =
      io::readMeshFromMemory(bytes, io::MeshFormat::SSV_FUZZ_FORMAT, scratchFolder() + "/input");
  if (!mesh.ok()) {
    SSV_FUZZ_CHECK(!mesh.error().empty(), "empty error message");
    return 0;
  }
  fuzz::checkMesh(*mesh);
  // The reader (with its weld check) runs on every input, the analysis up to 256 triangles: it
  // costs 5-10 us a triangle in this build and no branch of it needs a larger mesh, while an
  // 8 KiB OBJ fan (2 bytes a triangle) would spend 20-40 ms an input there and cut the campaign's
  // executions by half (the readers' size checks still see every input).
  if (mesh->numTriangles() > 256) return 0;
  // prepareMesh starts with analyzeMesh(*mesh) on every mesh (its report is prepared->report),
  // so analyzing the mesh here as well would only run the same code twice.
  io::PrepareMeshOptions options;
  options.allowOpen = true;
  const Result<io::PreparedMesh> prepared = io::prepareMesh(*mesh, "input", options);
  if (!prepared.ok()) {
    SSV_FUZZ_CHECK(!prepared.error().empty(), "empty prepareMesh error message");
  } else {
    SSV_FUZZ_CHECK(prepared->report.triangles == mesh->numTriangles(), "report counts %d triangles",
                   prepared->report.triangles);
    fuzz::checkMesh(prepared->mesh);
    SSV_FUZZ_CHECK(prepared->originalTriangle.size() == prepared->mesh.triangles.size(),
                   "originalTriangle has %zu entries", prepared->originalTriangle.size());
    for (int t : prepared->originalTriangle) {
      SSV_FUZZ_CHECK(t >= 0 && t < mesh->numTriangles(), "originalTriangle %d", t);
    }
  }
  return 0;
}
