#pragma once
/// \file
/// Area-uniform sampling of SSV surfaces (for the ε₂ error term and IoU/visual checks).

#include <cstdint>
#include <vector>

#include "ssv/geometry/ssv.h"

namespace ssv {

/// Surface area of an SSV.
double ssvSurfaceArea(const SSV& s);

/// `count` points distributed uniformly by area on the SSV surface. Deterministic for a given
/// `seed` (own PRNG, identical on every platform).
std::vector<Vec3> sampleSurface(const SSV& s, int count, std::uint64_t seed = 1);

}  // namespace ssv
