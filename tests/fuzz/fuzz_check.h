#pragma once
// Invariant checks of the libFuzzer targets: a broken invariant prints one line and aborts, so
// libFuzzer reports the input as a crash and saves it (crash-<sha1>).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "ssv/geometry/triangle_mesh.h"

#define SSV_FUZZ_CHECK(cond, ...)                                            \
  do {                                                                       \
    if (!(cond)) {                                                           \
      std::fprintf(stderr, "fuzz invariant failed: %s: ", #cond);            \
      std::fprintf(stderr, __VA_ARGS__);                                     \
      std::fprintf(stderr, "\n%s\n", ssv::fuzz::context().c_str());         \
      std::abort();                                                          \
    }                                                                        \
  } while (0)

namespace ssv::fuzz {

/// Text printed with a failed invariant (e.g. the decoded input of a structured fuzzer).
inline std::string& context() {
  static std::string text;
  return text;
}

/// What every reader promises on success: at least one triangle, finite coordinates, indices
/// in range.
inline void checkMesh(const TriangleMesh& mesh) {
  SSV_FUZZ_CHECK(mesh.numTriangles() > 0, "accepted a mesh with no triangles");
  for (const Vec3& v : mesh.vertices) {
    SSV_FUZZ_CHECK(v.allFinite(), "accepted a non-finite vertex");
  }
  for (const auto& t : mesh.triangles) {
    for (int i : t) {
      SSV_FUZZ_CHECK(i >= 0 && i < mesh.numVertices(), "index %d of %d vertices", i,
                     mesh.numVertices());
    }
  }
}

}  // namespace ssv::fuzz
