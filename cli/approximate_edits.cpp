// `ssv approximate MESH --edits EDITS.json -o OUT.ssv.json [--gltf OUT.glb]`: the save path of
// `ssv edit` run headless (approx::makeEditBase → approx::approximateWithEdits →
// io::editedApproximationFile), so the output is byte-identical to what the interactive
// session saved with the same edit script.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "approximation_outputs.h"
#include "commands.h"
#include "ssv/approx/approximate.h"
#include "ssv/approx/edit_script.h"
#include "ssv/io/edit_script_json.h"
#include "ssv/io/gltf_export.h"
#include "ssv/io/mesh_validate.h"
#include "ssv/io/ssv_json.h"

namespace ssv::cli {

/// Called by runApproximate when --edits is given. `baseMethod` is "medial" (the editor's
/// default base, using opt.medial) or "components" (`ssv edit --components`); anything else is
/// a usage error.
int runApproximateEdits(const std::string& meshPath, const TriangleMesh& input,
                        const io::PreparedMesh& prepared, const std::string& editsPath,
                        const std::string& outPath, const ExtraOutputs& extra,
                        const std::string& baseMethod, const std::string& level,
                        const approx::ApproximateOptions& opt, bool json, bool quiet) {
  auto progress = [&](const std::string& msg) {
    if (!quiet) std::fprintf(stderr, "[ssv approximate] %s\n", msg.c_str());
  };
  if (baseMethod != "medial" && baseMethod != "components") {
    std::fprintf(stderr,
                 "ssv approximate: --edits starts from the editor's base: --method medial or "
                 "components, not '%s'\n",
                 baseMethod.c_str());
    return kExitUsage;
  }
  auto script = io::readEditScript(editsPath);
  if (!script) {
    std::fprintf(stderr, "%s\n", script.error().c_str());
    return kExitFailure;
  }
  approx::EditBaseOptions bo;
  bo.medial = baseMethod == "medial";
  bo.medialOptions = opt.medial;
  bo.medialOptions.progress = !quiet;
  bo.level = level;
  progress("base segmentation: " + baseMethod);
  approx::EditBase base = approx::makeEditBase(prepared.mesh, bo);
  if (!base.warning.empty()) progress("warning: " + base.warning);
  progress("replaying " + std::to_string(script->size()) + " edits from " + editsPath);
  auto edited = approx::approximateWithEdits(prepared.mesh, base.segmentation, *script, {}, opt.fit,
                                             opt.error);
  if (!edited) {
    std::fprintf(stderr, "%s: %s\n", editsPath.c_str(), edited.error().c_str());
    return kExitFailure;
  }
  for (std::size_t i = 0; i < edited->outcomes.size(); ++i)
    progress("edit " + std::to_string(i) + ": " + edited->outcomes[i].message);
  io::EditSource src;
  src.meshPath = meshPath;
  src.inputTriangles = input.numTriangles();
  src.inputVertices = input.numVertices();
  src.originalTriangle = prepared.originalTriangle;
  src.baseName = base.name;
  src.level = level;
  src.maxSSVs = bo.medial ? opt.medial.maxSSVs : 0;
  const io::ApproximationFile file = io::editedApproximationFile(*edited, src);
  if (!cli::writeApproximationOutputs(outPath, file, extra, meshPath, prepared.mesh, edited->ssvs,
                                      progress))
    return kExitFailure;
  const double diag = edited->error.bboxDiagonal > 0.0 ? edited->error.bboxDiagonal : 1.0;
  if (json) {
    nlohmann::json j = file.stats;
    j["mesh"] = meshPath;
    j["output"] = outPath;
    j["epsilon"] = edited->error.epsilon;
    j["epsilon_over_diag"] = edited->error.epsilon / diag;
    std::cout << j.dump() << "\n";
  } else {
    std::printf("%s: %d edits on %s -> %zu SSVs, eps %.6g (%.3f%% of diag)\n", meshPath.c_str(),
                edited->edits, base.name.c_str(), edited->ssvs.size(), edited->error.epsilon,
                100.0 * edited->error.epsilon / diag);
  }
  return kExitOk;
}

}  // namespace ssv::cli
