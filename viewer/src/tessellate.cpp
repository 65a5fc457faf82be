#include "ssv/viewer/tessellate.h"

#include <utility>

#include "ssv/geometry/ssv_mesh.h"

namespace ssv::viewer {

ShadedMesh tessellateSSV(const SSV& s, int segments) {
  SSVSurfaceMesh surface = meshSSVSurface(s, {SSVMeshLayout::kShaded, segments});
  return {std::move(surface.mesh.vertices), std::move(surface.normals),
          std::move(surface.mesh.triangles)};
}

std::vector<Vec3> vertexNormals(const TriangleMesh& mesh) {
  std::vector<Vec3> n(mesh.vertices.size(), Vec3::Zero());
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const Vec3 fn = mesh.triangleNormal(t);
    for (int k = 0; k < 3; ++k) n[static_cast<std::size_t>(mesh.triangles[t][k])] += fn;
  }
  for (Vec3& v : n) {
    const double l = v.norm();
    v = l > 0 ? Vec3(v / l) : Vec3(Vec3::UnitY());
  }
  return n;
}

}  // namespace ssv::viewer
