#include "ssv/geometry/sampling.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include "core_frame.h"
#include "ssv/geometry/random.h"

namespace ssv {
namespace {

enum Piece : int { kTopFace = 0, kBottomFace, kStripsAlongU, kStripsAlongV, kBall, kPieceCount };

std::array<double, kPieceCount> pieceAreas(const detail::CoreFrame& f) {
  const double a = 2.0 * f.halfA, b = 2.0 * f.halfB, r = f.radius;
  return {a * b, a * b, 2.0 * kPi * r * a, 2.0 * kPi * r * b, 4.0 * kPi * r * r};
}

/// Uniform unit vector in the plane (rejection from the square: only +, ×, √).
Vec2 unitCircle(Rng& rng) {
  for (;;) {
    const double x = rng.uniform(-1.0, 1.0), y = rng.uniform(-1.0, 1.0);
    const double q = x * x + y * y;
    if (q > 1e-12 && q <= 1.0) return Vec2(x, y) / std::sqrt(q);
  }
}

/// Uniform unit vector in space (rejection from the cube).
Vec3 unitSphere(Rng& rng) {
  for (;;) {
    const Vec3 p(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
    const double q = p.squaredNorm();
    if (q > 1e-12 && q <= 1.0) return p / std::sqrt(q);
  }
}

double signOf(double x) { return x >= 0.0 ? 1.0 : -1.0; }

SurfaceSample samplePiece(const detail::CoreFrame& f, Piece piece, Rng& rng) {
  const double A = f.halfA, B = f.halfB, r = f.radius;
  SurfaceSample out;
  switch (piece) {
    case kTopFace:
    case kBottomFace: {
      const double s = rng.uniform(-A, A), t = rng.uniform(-B, B);
      out.normal = piece == kTopFace ? f.w : Vec3(-f.w);
      out.point = f.center + s * f.u + t * f.v + r * out.normal;
      break;
    }
    case kStripsAlongU: {  // half-cylinders around the edges v = ±B
      const double s = rng.uniform(-A, A);
      const Vec2 d = unitCircle(rng);  // (v, w) components
      out.normal = d.x() * f.v + d.y() * f.w;
      out.point = f.center + s * f.u + signOf(d.x()) * B * f.v + r * out.normal;
      break;
    }
    case kStripsAlongV: {  // half-cylinders around the edges u = ±A
      const double t = rng.uniform(-B, B);
      const Vec2 d = unitCircle(rng);  // (u, w) components
      out.normal = d.x() * f.u + d.y() * f.w;
      out.point = f.center + signOf(d.x()) * A * f.u + t * f.v + r * out.normal;
      break;
    }
    case kBall:
    default: {  // corner caps: the octant of the direction picks the corner
      const Vec3 d = unitSphere(rng);
      out.normal = d.x() * f.u + d.y() * f.v + d.z() * f.w;
      out.point = f.center + signOf(d.x()) * A * f.u + signOf(d.y()) * B * f.v + r * out.normal;
      break;
    }
  }
  return out;
}

}  // namespace

double ssvSurfaceArea(const SSV& s) {
  double total = 0.0;
  for (double a : pieceAreas(detail::coreFrame(s))) total += a;
  return total;
}

std::vector<SurfaceSample> sampleSurfaceWithNormals(const SSV& s, int count, std::uint64_t seed) {
  std::vector<SurfaceSample> out;
  if (count <= 0) return out;
  const detail::CoreFrame f = detail::coreFrame(s);
  const std::array<double, kPieceCount> areas = pieceAreas(f);
  double total = 0.0;
  for (double a : areas) total += a;
  out.reserve(count);
  if (!(total > 0.0)) {
    out.assign(count, SurfaceSample{f.center, f.w});
    return out;
  }
  // Largest-remainder allocation of `count` over the pieces (ties → lower piece index).
  std::array<int, kPieceCount> n{};
  std::array<std::pair<double, int>, kPieceCount> remainder{};
  int assigned = 0;
  for (int i = 0; i < kPieceCount; ++i) {
    const double exact = count * (areas[i] / total);
    n[i] = static_cast<int>(std::floor(exact));
    assigned += n[i];
    remainder[i] = {-(exact - n[i]), i};
  }
  std::sort(remainder.begin(), remainder.end());
  for (int k = 0; assigned < count; ++k, ++assigned) ++n[remainder[k % kPieceCount].second];

  Rng rng(seed);
  for (int i = 0; i < kPieceCount; ++i) {
    for (int k = 0; k < n[i]; ++k) out.push_back(samplePiece(f, static_cast<Piece>(i), rng));
  }
  for (std::size_t i = out.size() - 1; i > 0; --i) {
    std::swap(out[i], out[rng.below(i + 1)]);
  }
  return out;
}

std::vector<Vec3> sampleSurface(const SSV& s, int count, std::uint64_t seed) {
  const std::vector<SurfaceSample> samples = sampleSurfaceWithNormals(s, count, seed);
  std::vector<Vec3> points;
  points.reserve(samples.size());
  for (const SurfaceSample& x : samples) points.push_back(x.point);
  return points;
}

}  // namespace ssv
