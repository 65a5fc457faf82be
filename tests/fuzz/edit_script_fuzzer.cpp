// libFuzzer target for edit scripts: parseEditScript refuses or accepts a script whose text
// round-trips; accepted cut/merge scripts (no grow edits, at most 3 edits) are applied to a
// small two-capsule mesh and must keep the segmentation valid.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "ssv/approx/edit_script.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/io/edit_script_json.h"

namespace {

const ssv::TriangleMesh& fuzzMesh() {
  static const ssv::TriangleMesh mesh =
      ssv::concatenate(ssv::makeCapsule({-1, 0, 0}, {1, 0, 0}, 0.4, 12, 4),
                       ssv::makeCapsule({0, 1.5, 0}, {0, 1.5, 1.5}, 0.3, 12, 4));
  return mesh;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ssv;
  using namespace ssv::approx;
  using ssv::io::editScriptToText;
  using ssv::io::parseEditScript;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const Result<EditScript> script = parseEditScript(text, "fuzz.edits.json");
  if (!script.ok()) {
    SSV_FUZZ_CHECK(script.error().rfind("fuzz.edits.json", 0) == 0,
                   "error does not name the file: %s", script.error().c_str());
    return 0;
  }
  const std::string once = editScriptToText(*script);
  const Result<EditScript> again = parseEditScript(once, "again.json");
  SSV_FUZZ_CHECK(again.ok(), "own output refused: %s", again.error().c_str());
  SSV_FUZZ_CHECK(editScriptToText(*again) == once, "round trip changed the text");

  if (script->size() > 3) return 0;
  for (const Edit& e : *script) {
    if (e.op == EditOp::kGrow || e.stroke.size() > 64) return 0;  // grow = a full medial run
  }
  const TriangleMesh& mesh = fuzzMesh();
  Segmentation initial;
  initial.triangleRegion.assign(mesh.triangles.size(), 0);
  initial.regionCount = 1;
  const Result<EditScriptResult> applied = applyEditScript(mesh, initial, *script);
  if (!applied.ok()) return 0;
  const Segmentation& s = applied->segmentation;
  SSV_FUZZ_CHECK(s.triangleRegion.size() == mesh.triangles.size(), "%zu labels",
                 s.triangleRegion.size());
  for (int r : s.triangleRegion) {
    SSV_FUZZ_CHECK(r >= 0 && r < s.regionCount, "label %d of %d regions", r, s.regionCount);
  }
  return 0;
}
