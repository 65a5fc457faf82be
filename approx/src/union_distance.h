#pragma once
// Internal (not installed): min_j signedDistance(ssvs[j], x) over a set of SSVs, skipping the
// SSVs that cannot attain it. sd_j(x) = |x − core_j| − r_j ≥ dist(x, box of core_j) − r_j, so an
// SSV whose bound exceeds the best value so far by more than `slack` (a few ulps of the
// coordinates, covering the rounding of the box and of sd) can neither lower the minimum nor
// tie it; the others are evaluated in index order as in the plain loop, so the value and the
// index (the first SSV attaining the minimum) are the plain loop's.
#include <cmath>
#include <limits>
#include <vector>

#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/ssv.h"

namespace ssv::approx::detail {

/// Per SSV: the box of its core and its radius.
struct CoreBoxes {
  std::vector<Vec3> lo, hi;
  std::vector<double> radius;
};

inline CoreBoxes coreBoxesOf(const std::vector<SSV>& ssvs) {
  CoreBoxes b;
  b.lo.resize(ssvs.size());
  b.hi.resize(ssvs.size());
  b.radius.resize(ssvs.size());
  for (std::size_t j = 0; j < ssvs.size(); ++j) {
    Vec3 lo, hi;
    if (const auto* p = std::get_if<PointSSV>(&ssvs[j])) {
      lo = hi = p->center;
    } else if (const auto* l = std::get_if<LineSSV>(&ssvs[j])) {
      lo = l->a.cwiseMin(l->b);
      hi = l->a.cwiseMax(l->b);
    } else {
      const auto corners = std::get<RectSSV>(ssvs[j]).corners();
      lo = hi = corners[0];
      for (const Vec3& c : corners) {
        lo = lo.cwiseMin(c);
        hi = hi.cwiseMax(c);
      }
    }
    b.lo[j] = lo;
    b.hi[j] = hi;
    b.radius[j] = radiusOf(ssvs[j]);
  }
  return b;
}

/// The slack for points and SSVs of a mesh with bounding box `box`: 1e-9 of its diagonal plus
/// its largest coordinate magnitude (rounding scales with the coordinates, not the distances).
inline double unionDistanceSlack(const Aabb& box) {
  const double far = box.min.cwiseAbs().cwiseMax(box.max.cwiseAbs()).maxCoeff();
  return 1e-9 * (box.diagonal() + far);
}

/// min_j signedDistance(ssvs[j], x) (+∞ without SSVs); *index (optional) the first j attaining
/// it (0 without SSVs).
inline double minSignedDistance(const std::vector<SSV>& ssvs, const CoreBoxes& boxes, const Vec3& x,
                                double slack, int* index = nullptr) {
  double best = std::numeric_limits<double>::infinity();
  int k = 0;
  for (std::size_t j = 0; j < ssvs.size(); ++j) {
    // Skip when dist(x, core box) − r_j > best + slack, i.e. dist > t (dist ≥ 0).
    const double t = best + boxes.radius[j] + slack;
    if (t < 0.0) continue;
    if (t < std::numeric_limits<double>::infinity()) {
      const Vec3 gap = (boxes.lo[j] - x).cwiseMax(x - boxes.hi[j]).cwiseMax(Vec3::Zero().eval());
      if (gap.squaredNorm() > t * t) continue;
    }
    const double sd = signedDistance(ssvs[j], x);
    if (sd < best) {
      best = sd;
      k = int(j);
    }
  }
  if (index) *index = k;
  return best;
}

}  // namespace ssv::approx::detail
