// libFuzzer target for the pair collide functions: two SSVs of any kinds (including degenerate
// zero-length / zero-size cores and zero radii) and a pose of B in A, all decoded from the
// bytes. Invariants: finite output, unit normal, at most kMaxManifoldPoints points, each point's
// separation = dot(pointB − pointA, normal), points exactly when the SSV distance is below the
// speculative margin (up to a tolerance at the boundary), the deepest point at the SSV
// distance, and swapping A and B flips the normal.
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>

#include "fuzz_check.h"
#include "ssv/geometry/collide.h"
#include "ssv/geometry/distance.h"

namespace {

using namespace ssv;

double coord(FuzzedDataProvider& in, double range) {
  return in.ConsumeFloatingPointInRange<double>(-range, range);
}

Vec3 vec(FuzzedDataProvider& in, double range) {
  const double x = coord(in, range), y = coord(in, range), z = coord(in, range);
  return {x, y, z};
}

SSV makeSSV(FuzzedDataProvider& in) {
  const int kind = in.ConsumeIntegralInRange<int>(0, 2);
  const double radius = in.ConsumeFloatingPointInRange<double>(0.0, 2.0);
  const Vec3 origin = vec(in, 3.0);
  if (kind == 0) return PointSSV{origin, radius};
  const Vec3 e0 = vec(in, 3.0);
  if (kind == 1) return LineSSV{origin, origin + e0, radius};
  // e1 ⟂ e0: project a free vector off e0 (a zero e0 leaves it as is).
  Vec3 e1 = vec(in, 3.0);
  const double n0 = e0.squaredNorm();
  // Twice: one projection of a nearly parallel e1 cancels catastrophically and leaves edges
  // that are orthogonal only to ~1e-8 (RectSSV assumes orthogonal edges; the fitter's come
  // from PCA axes, orthonormal to machine precision).
  if (n0 > 0.0) e1 -= (e1.dot(e0) / n0) * e0;
  if (n0 > 0.0) e1 -= (e1.dot(e0) / n0) * e0;
  return RectSSV{origin, e0, e1, radius};
}

Transform makePose(FuzzedDataProvider& in) {
  Transform x;
  const double qx = coord(in, 1.0), qy = coord(in, 1.0), qz = coord(in, 1.0), qw = coord(in, 1.0);
  Quat q(qw, qx, qy, qz);
  if (q.squaredNorm() > 1e-6) x.R = q.normalized().toRotationMatrix();
  x.p = vec(in, 6.0);
  return x;
}

std::string describe(const SSV& s) {
  char buf[512];
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, PointSSV>) {
          std::snprintf(buf, sizeof buf, "PointSSV{{%.17g, %.17g, %.17g}, %.17g}", v.center.x(),
                        v.center.y(), v.center.z(), v.radius);
        } else if constexpr (std::is_same_v<T, LineSSV>) {
          std::snprintf(buf, sizeof buf, "LineSSV{{%.17g, %.17g, %.17g}, {%.17g, %.17g, %.17g}, %.17g}",
                        v.a.x(), v.a.y(), v.a.z(), v.b.x(), v.b.y(), v.b.z(), v.radius);
        } else {
          std::snprintf(buf, sizeof buf,
                        "RectSSV{{%.17g, %.17g, %.17g}, {%.17g, %.17g, %.17g}, {%.17g, %.17g, "
                        "%.17g}, %.17g}",
                        v.origin.x(), v.origin.y(), v.origin.z(), v.edge0.x(), v.edge0.y(),
                        v.edge0.z(), v.edge1.x(), v.edge1.y(), v.edge1.z(), v.radius);
        }
      },
      s);
  return buf;
}

std::string describe(const Transform& x) {
  char buf[512];
  const Quat q(x.R);
  std::snprintf(buf, sizeof buf, "pose q(w,x,y,z) = (%.17g, %.17g, %.17g, %.17g), p = (%.17g, %.17g, %.17g)",
                q.w(), q.x(), q.y(), q.z(), x.p.x(), x.p.y(), x.p.z());
  return buf;
}

double sizeOf(const SSV& s) {
  return std::visit(
      [](const auto& v) -> double {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, PointSSV>) {
          return v.center.norm() + v.radius;
        } else if constexpr (std::is_same_v<T, LineSSV>) {
          return std::max(v.a.norm(), v.b.norm()) + v.radius;
        } else {
          return v.origin.norm() + v.edge0.norm() + v.edge1.norm() + v.radius;
        }
      },
      s);
}

// `coreDist` = distance of the cores: when they touch or cross (≤ tol) the normal is a choice
// and the deepest separation along it need not equal the SSV distance −(r_a + r_b).
void checkManifold(const Manifold& m, double speculative, double dist, double coreDist,
                   double tol) {
  SSV_FUZZ_CHECK(m.normal.allFinite(), "non-finite normal");
  // (Found by this target, fixed at the source: normals from the manifold's own closest points,
  // near-parallel closest points in the cross-product form, no cone clip along unresolvable
  // edges; regressions in tests/geometry/collide_{rect_rect,line_line}_test.cpp.)
  SSV_FUZZ_CHECK(std::abs(m.normal.norm() - 1.0) < 1e-9, "|normal| = %.17g", m.normal.norm());
  SSV_FUZZ_CHECK(m.pointCount >= 0 && m.pointCount <= kMaxManifoldPoints, "pointCount %d",
                 m.pointCount);
  double deepest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < m.pointCount; ++k) {
    const ManifoldPoint& p = m.points[static_cast<std::size_t>(k)];
    SSV_FUZZ_CHECK(p.pointA.allFinite() && p.pointB.allFinite() && std::isfinite(p.separation),
                   "non-finite point %d", k);
    const double gap = (p.pointB - p.pointA).dot(m.normal);
    SSV_FUZZ_CHECK(std::abs(gap - p.separation) <= tol, "point %d separation %.17g vs gap %.17g",
                   k, p.separation, gap);
    SSV_FUZZ_CHECK(p.separation <= speculative + tol, "point %d separation %.17g > speculative", k,
                   p.separation);
    deepest = std::min(deepest, p.separation);
  }
  if (dist < speculative - tol) {
    SSV_FUZZ_CHECK(m.pointCount > 0, "no points at SSV distance %.17g", dist);
  }
  if (dist > speculative + tol) {
    SSV_FUZZ_CHECK(m.pointCount == 0, "%d points at SSV distance %.17g", m.pointCount, dist);
  }
  if (m.pointCount > 0 && coreDist > tol) {
    SSV_FUZZ_CHECK(std::abs(deepest - dist) <= tol, "deepest separation %.17g, distance %.17g",
                   deepest, dist);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const SSV a = makeSSV(in);
  const SSV b = makeSSV(in);
  const Transform bInA = makePose(in);
  const double speculative = in.ConsumeBool() ? kSpeculativeDistance : 0.3;
  fuzz::context() = "a = " + describe(a) + "\nb = " + describe(b) + "\n" + describe(bInA) +
                    "\nspeculative = " + std::to_string(speculative);
  const double dist = ssvDistance(a, b, bInA);
  SSV_FUZZ_CHECK(std::isfinite(dist), "non-finite SSV distance");
  const double tol = 1e-7 * (1.0 + sizeOf(a) + sizeOf(b) + bInA.p.norm());
  const Manifold m = collide(a, b, bInA, speculative);
  const double coreDist = coreDistance(a, b, bInA).distance;
  checkManifold(m, speculative, dist, coreDist, tol);
  const Transform aInB = bInA.inverse();
  const Manifold w = collide(b, a, aInB, speculative);
  checkManifold(w, speculative, ssvDistance(b, a, aInB), coreDistance(b, a, aInB).distance, tol);
  if (m.pointCount > 0 && w.pointCount > 0 && coreDist > tol) {
    SSV_FUZZ_CHECK((bInA.R * w.normal).dot(m.normal) < -1.0 + 1e-6,
                   "swapped normal not flipped (dot %.17g)", (bInA.R * w.normal).dot(m.normal));
  }
  return 0;
}
