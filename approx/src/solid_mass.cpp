// Mass properties of a soup's solid (solid_mass.h): the closed surface, or voxel cells of the
// winding-number solid or of the SSV union, each cell a uniform cube.
#include "ssv/approx/solid_mass.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "ssv/approx/voxelize.h"
#include "ssv/approx/winding_number.h"
#include "ssv/geometry/closest_point.h"

namespace ssv::approx {
namespace {

/// Mass properties of the inside cells of `v` (each a cube of side h, unit density).
MassProperties solidMassOfCells(const VoxelGrid& v) {
  MassProperties mp;
  const GridSpec& g = v.grid;
  const double h = g.cellSize, cell = h * h * h;
  Vec3 sum = Vec3::Zero();
  std::int64_t n = 0;
  for (std::int64_t c = 0; c < g.cellCount(); ++c) {
    if (!v.inside[std::size_t(c)]) continue;
    int i, j, k;
    g.coords(c, &i, &j, &k);
    sum += Vec3(i + 0.5, j + 0.5, k + 0.5);
    ++n;
  }
  if (n == 0) return mp;
  const Vec3 mean = sum / double(n);  // in cell units from the grid origin
  Mat3 second = Mat3::Zero();
  for (std::int64_t c = 0; c < g.cellCount(); ++c) {
    if (!v.inside[std::size_t(c)]) continue;
    int i, j, k;
    g.coords(c, &i, &j, &k);
    const Vec3 r = h * (Vec3(i + 0.5, j + 0.5, k + 0.5) - mean);
    second += r * r.transpose();
  }
  second *= cell;
  mp.volume = cell * double(n);
  mp.centroid = g.origin + h * mean;
  // Point masses at the cell centres plus each cube's own inertia (h²/6 per unit mass).
  mp.inertia =
      second.trace() * Mat3::Identity() - second + (mp.volume * h * h / 6.0) * Mat3::Identity();
  return mp;
}

/// The cells of a grid over the SSVs' box whose centre is inside one of them.
VoxelGrid solidSsvCells(const std::vector<SSV>& ssvs, int gridCells) {
  Aabb box;
  for (const SSV& s : ssvs) box.extend(ssvBounds(s));
  return voxelizeSSVs(ssvs, makeGridSpec(box, gridCells));
}

}  // namespace

SolidMass solidMassProperties(const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                              int gridCells) {
  SolidMass out;
  if (mesh.triangles.empty()) return out;
  if (isClosedConsistent(mesh)) {  // signed: an inward-facing mesh keeps its negative volume
    out.mass = meshMassProperties(mesh);
    out.source = SolidSource::kClosedSurface;
    return out;
  }
  const VoxelGrid solid =
      voxelizeInterior(mesh, makeGridSpec(mesh.bounds(), std::max(gridCells, 1)));
  if (solid.insideCount > 0) {
    out.mass = solidMassOfCells(solid);
    out.source = SolidSource::kWindingNumber;
    return out;
  }
  out.mass = MassProperties{};
  if (ssvs.empty()) return out;
  const VoxelGrid cover = solidSsvCells(ssvs, std::max(gridCells, 1));
  if (cover.insideCount == 0) return out;
  out.mass = solidMassOfCells(cover);
  out.source = SolidSource::kSsvUnion;
  return out;
}

}  // namespace ssv::approx
