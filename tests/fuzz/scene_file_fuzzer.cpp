// libFuzzer target for scene files: readSceneFile (path API, so the bytes go through a file in
// the temporary folder) refuses or returns a spec whose numbers are in range.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "fuzz_check.h"
#include "ssv/scenes/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ssv;
  static const std::string path =
      (std::filesystem::temp_directory_path() /
       ("ssv_fuzz_scene_" + std::to_string(::getpid()) + ".json"))
          .string();
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    if (size > 0) std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    return 0;
  }
  const Result<scenes::SceneSpec> spec = scenes::readSceneFile(path);
  if (!spec.ok()) {
    SSV_FUZZ_CHECK(spec.error().rfind(path, 0) == 0, "error does not name the file: %s",
                   spec.error().c_str());
    return 0;
  }
  SSV_FUZZ_CHECK(!spec->bodies.empty(), "accepted a scene without bodies");
  for (const scenes::BodySpec& b : spec->bodies) {
    SSV_FUZZ_CHECK(!b.mesh.empty(), "empty mesh name");
    SSV_FUZZ_CHECK(b.density > 0 && std::isfinite(b.density), "density %g", b.density);
    SSV_FUZZ_CHECK(b.maxSSVs >= 1, "max_ssvs %d", b.maxSSVs);
    SSV_FUZZ_CHECK(b.pose.p.allFinite() && b.pose.R.allFinite(), "non-finite pose");
    const double orth = (b.pose.R.transpose() * b.pose.R - Mat3::Identity()).norm();
    SSV_FUZZ_CHECK(orth < 1e-9, "rotation not orthonormal (%g)", orth);
  }
  for (const scenes::WallSpec& w : spec->walls) {
    SSV_FUZZ_CHECK((w.halfExtents.array() > 0).all() && w.halfExtents.allFinite(),
                   "wall half extents");
    SSV_FUZZ_CHECK(w.pose.p.allFinite() && w.pose.R.allFinite(), "non-finite wall pose");
  }
  return 0;
}
