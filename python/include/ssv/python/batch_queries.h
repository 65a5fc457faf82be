#pragma once
/// \file
/// Batched queries between SSV sets for planners (the Python module's `ssv.distance` and
/// `ssv.signed_distance`): the geometry core's pure closest-point functions over many poses or
/// points, spread over cores with TBB. Results do not depend on the thread count.

#include <cstddef>
#include <vector>

#include "ssv/geometry/ssv.h"
#include "ssv/geometry/types.h"

namespace ssv::python {

/// The closest pair between two SSV sets at one pose, all in A's frame (metres).
struct SetDistance {
  double distance = 0.0;        ///< signed: min over SSV pairs of core distance − r_a − r_b
  Vec3 pointA = Vec3::Zero();   ///< on A's surface (core point + r_a · normal)
  Vec3 pointB = Vec3::Zero();   ///< on B's surface (core point − r_b · normal)
  Vec3 normal = Vec3::UnitZ();  ///< unit, from A to B (cores touching: centre of A's SSV to B's)
  int ssvA = -1, ssvB = -1;     ///< indices of the closest pair
};

/// The closest pair of `a` and `b` placed by `bInA` (B's frame into A's): B's SSVs moved once,
/// then every SSV pair evaluated with ssv::coreDistance. Both sets must be non-empty.
SetDistance setDistance(const std::vector<SSV>& a, const std::vector<SSV>& b,
                        const Transform& bInA);

/// setDistance for every pose, poses split over `threads` TBB workers (0 = all cores);
/// `out` is resized to poses.size().
void setDistances(const std::vector<SSV>& a, const std::vector<SSV>& b,
                  const std::vector<Transform>& poses, int threads, std::vector<SetDistance>* out);

/// Signed distance of `x` (A's frame) to the SSV union: min over SSVs of |x − core point| − r
/// (exact outside the union; negative inside, where it is minus the depth in the deepest SSV).
/// `ssvs` must be non-empty.
double signedDistance(const std::vector<SSV>& ssvs, const Vec3& x);

/// signedDistance of `count` points (xyz packed, 3·count doubles) into `out` (count doubles),
/// over `threads` TBB workers (0 = all cores).
void signedDistances(const std::vector<SSV>& ssvs, const double* points, std::size_t count,
                     int threads, double* out);

/// A pose from x, y, z, qw, qx, qy, qz (the quaternion need not be normalised; it must not be
/// zero).
Transform poseFromXyzQuat(const double* v);

}  // namespace ssv::python
