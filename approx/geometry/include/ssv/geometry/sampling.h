#pragma once
/// \file
/// Area-uniform sampling of SSV surfaces (for the ε₂ error term and IoU/visual checks).
///
/// Every SSV surface is split into pieces in its core frame (u ∥ edge0 / segment, v ∥ edge1,
/// w = normal; half-lengths A, B, radius r): two flat faces (area 4AB each), the two strips of
/// half-cylinders along u (together one cylinder, area 2πr·2A) and along v (2πr·2B), and the four
/// corner caps, which together form one sphere (4πr²). A LineSSV has B = 0, a PointSSV A = B = 0.

#include <cstdint>
#include <vector>

#include "ssv/geometry/ssv.h"

namespace ssv {

/// Exact surface area of an SSV: 2ab + 2πr(a + b) + 4πr² with core edge lengths a, b
/// (sphere 4πr², capsule 2πrL + 4πr²).
double ssvSurfaceArea(const SSV& s);

/// A point on an SSV surface with its outward unit normal.
struct SurfaceSample {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
};

/// `count` points distributed uniformly by area on the SSV surface, with outward normals.
/// Stratified by piece: each piece gets round(count · area/total) points (largest-remainder
/// rounding, exact total), each drawn independently and uniformly within its piece; the result is
/// then shuffled (Fisher–Yates) so that the order carries no piece information. Deterministic for
/// a given `seed` (ssv::Rng; directions by rejection sampling, so only +, ×, √ are involved and
/// the output is identical on every IEEE-754 platform). Every point lies on the surface up to
/// rounding (|signedDistance| ≲ 1e-15 · size). count ≤ 0 gives an empty vector; a zero-area SSV
/// (point, radius 0) gives `count` copies of its centre.
std::vector<SurfaceSample> sampleSurfaceWithNormals(const SSV& s, int count,
                                                    std::uint64_t seed = 1);

/// The points of sampleSurfaceWithNormals(s, count, seed).
std::vector<Vec3> sampleSurface(const SSV& s, int count, std::uint64_t seed = 1);

}  // namespace ssv
