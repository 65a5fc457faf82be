#pragma once
/// \file
/// Mass properties of the solid a triangle soup bounds, for bodies whose mesh is open,
/// multi-part or non-manifold (where the divergence theorem's surface integral means nothing).

#include <vector>

#include "ssv/geometry/mass_properties.h"
#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

/// Where solidMassProperties took the solid from.
enum class SolidSource {
  kClosedSurface,  ///< a closed, consistently oriented mesh: its surface (exact, signed)
  kWindingNumber,  ///< the winding-number solid (|w| ≥ ½) on a voxel grid
  kSsvUnion,       ///< the union of the SSVs on a voxel grid (the soup bounds no volume)
  kNone,           ///< neither has volume: volume 0
};

struct SolidMass {
  MassProperties mass;  ///< unit density, mesh frame and units (as meshMassProperties)
  SolidSource source = SolidSource::kNone;
};

/// Mass properties at unit density of the solid of `mesh`: meshMassProperties for a closed,
/// consistently oriented mesh (isClosedConsistent; signed, so an inward-facing one has negative
/// volume, which callers refuse); otherwise the cells of a
/// grid with `gridCells` cells along the longest side of the mesh's box that lie in the
/// winding-number solid (voxelizeInterior), each a cube of the cell's size; when none does (a
/// sheet), the cells inside the union of `ssvs` (on a grid over their box). Deterministic.
SolidMass solidMassProperties(const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                              int gridCells = 128);

}  // namespace ssv::approx
