#include "ssv/python/batch_queries.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <Eigen/Geometry>
#include <limits>

#include "ssv/geometry/assert.h"
#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/distance.h"

namespace ssv::python {
namespace {

Vec3 ssvCentre(const SSV& s) {
  switch (kindOf(s)) {
    case SSVKind::kPoint:
      return std::get<PointSSV>(s).center;
    case SSVKind::kLine:
      return 0.5 * (std::get<LineSSV>(s).a + std::get<LineSSV>(s).b);
    case SSVKind::kRect:
      return std::get<RectSSV>(s).center();
  }
  return Vec3::Zero();
}

// Runs body(begin, end) over [0, n) on `threads` workers (0 = all cores).
template <class F>
void parallelOver(std::size_t n, int threads, F&& body) {
  auto run = [&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 64),
                      [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
  };
  if (threads > 0) {
    tbb::task_arena arena(threads);
    arena.execute(run);
  } else {
    run();
  }
}

}  // namespace

SetDistance setDistance(const std::vector<SSV>& a, const std::vector<SSV>& b,
                        const Transform& bInA) {
  SSV_ASSERT(!a.empty() && !b.empty());
  SetDistance best;
  best.distance = std::numeric_limits<double>::infinity();
  CoreDistance bestCore;
  for (std::size_t j = 0; j < b.size(); ++j) {
    const SSV bj = transformed(b[j], bInA);
    const double rb = radiusOf(bj);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const CoreDistance c = coreDistance(a[i], bj);
      const double d = c.distance - radiusOf(a[i]) - rb;
      if (d < best.distance) {
        best.distance = d;
        best.ssvA = int(i);
        best.ssvB = int(j);
        bestCore = c;
      }
    }
  }
  const SSV& sa = a[std::size_t(best.ssvA)];
  Vec3 n = bestCore.pointB - bestCore.pointA;
  if (bestCore.distance > 0.0) {
    n /= bestCore.distance;
  } else {  // cores touch: no unique direction; centre to centre, else +z
    n = bInA.apply(ssvCentre(b[std::size_t(best.ssvB)])) - ssvCentre(sa);
    n = n.norm() > 0.0 ? Vec3(n.normalized()) : Vec3(Vec3::UnitZ());
  }
  best.normal = n;
  best.pointA = bestCore.pointA + radiusOf(sa) * n;
  best.pointB = bestCore.pointB - radiusOf(b[std::size_t(best.ssvB)]) * n;
  return best;
}

void setDistances(const std::vector<SSV>& a, const std::vector<SSV>& b,
                  const std::vector<Transform>& poses, int threads, std::vector<SetDistance>* out) {
  out->resize(poses.size());
  parallelOver(poses.size(), threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) (*out)[k] = setDistance(a, b, poses[k]);
  });
}

double signedDistance(const std::vector<SSV>& ssvs, const Vec3& x) {
  SSV_ASSERT(!ssvs.empty());
  double best = std::numeric_limits<double>::infinity();
  for (const SSV& s : ssvs)
    best = std::min(best, (x - closestPointOnCore(s, x)).norm() - radiusOf(s));
  return best;
}

void signedDistances(const std::vector<SSV>& ssvs, const double* points, std::size_t count,
                     int threads, double* out) {
  parallelOver(count, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k)
      out[k] = signedDistance(ssvs, Vec3(points[3 * k], points[3 * k + 1], points[3 * k + 2]));
  });
}

Transform poseFromXyzQuat(const double* v) {
  const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  SSV_ASSERT(q.norm() > 0.0);
  Transform t;
  t.R = q.normalized().toRotationMatrix();
  t.p = Vec3(v[0], v[1], v[2]);
  return t;
}

}  // namespace ssv::python
