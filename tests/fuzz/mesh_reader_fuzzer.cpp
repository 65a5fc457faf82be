// libFuzzer target for one mesh reader (compiled once per format with SSV_FUZZ_FORMAT = kOff,
// kObj, kStl, kPly, kGltf): readMeshFromMemory must refuse or return a valid mesh, and on
// success analyzeMesh / prepareMesh must not crash and keep their own invariants.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_check.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/mesh_validate.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ssv;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // A name in a folder that does not exist: glTF external URIs cannot reach real files.
  const Result<TriangleMesh> mesh = io::readMeshFromMemory(
      bytes, io::MeshFormat::SSV_FUZZ_FORMAT, "/nonexistent-ssv-fuzz/input");
  if (!mesh.ok()) {
    SSV_FUZZ_CHECK(!mesh.error().empty(), "empty error message");
    return 0;
  }
  fuzz::checkMesh(*mesh);
  if (mesh->numTriangles() > 20000) return 0;  // keep executions fast
  const io::MeshReport report = io::analyzeMesh(*mesh);
  SSV_FUZZ_CHECK(report.triangles == mesh->numTriangles(), "report counts %d triangles",
                 report.triangles);
  io::PrepareMeshOptions options;
  options.allowOpen = true;
  const Result<io::PreparedMesh> prepared = io::prepareMesh(*mesh, "input", options);
  if (prepared.ok()) {
    fuzz::checkMesh(prepared->mesh);
    SSV_FUZZ_CHECK(prepared->originalTriangle.size() == prepared->mesh.triangles.size(),
                   "originalTriangle has %zu entries", prepared->originalTriangle.size());
    for (int t : prepared->originalTriangle) {
      SSV_FUZZ_CHECK(t >= 0 && t < mesh->numTriangles(), "originalTriangle %d", t);
    }
  }
  return 0;
}
