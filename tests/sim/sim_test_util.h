#pragma once
// Shared helpers of the ssv::sim tests: a seeded PRNG (splitmix64) and random SSVs / poses.

#include <cmath>
#include <cstdint>
#include <vector>

#include "ssv/geometry/ssv.h"

namespace ssv::sim::test {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(next() >> 11) * 0x1.0p-53); }
  Vec3 vec(double lo, double hi) { return Vec3(uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)); }
  Vec3 unit() {
    for (;;) {
      const Vec3 v = vec(-1.0, 1.0);
      const double n = v.norm();
      if (n > 0.1 && n <= 1.0) return v / n;
    }
  }
  Mat3 rotation() {
    Quat q(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    while (q.norm() < 0.1) q = Quat(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    return q.normalized().toRotationMatrix();
  }

 private:
  std::uint64_t state_;
};

/// A random SSV of kind `kind` near the origin (core size ≤ 1, radius in [0.1, 0.4]).
inline SSV randomSSV(SplitMix64& rng, int kind) {
  const double r = rng.uniform(0.1, 0.4);
  if (kind == 0) return PointSSV{rng.vec(-0.2, 0.2), r};
  if (kind == 1) {
    const Vec3 c = rng.vec(-0.2, 0.2);
    const Vec3 d = rng.unit() * rng.uniform(0.1, 1.0);
    return LineSSV{c - 0.5 * d, c + 0.5 * d, r};
  }
  const Vec3 e0 = rng.unit();
  Vec3 e1 = e0.unitOrthogonal();
  e1 = Eigen::AngleAxisd(rng.uniform(0, 6.283), e0) * e1;
  const double l0 = rng.uniform(0.1, 1.0), l1 = rng.uniform(0.1, 1.0);
  const Vec3 c = rng.vec(-0.2, 0.2);
  return RectSSV{c - 0.5 * (l0 * e0 + l1 * e1), l0 * e0, l1 * e1, r};
}

/// HAND-BUILT ring of 8 LSS approximating the torus (R, r) in the XY plane — a stand-in until the
/// pipeline's `ssv approximate --max-ssvs 8` exists. Endpoints on the circle of radius ρ with
/// ρ (1 + cos 22.5°) / 2 = R.
inline std::vector<SSV> torusRingSSVs(double R, double r) {
  const double half = 3.14159265358979323846 / 8.0;
  const double rho = 2.0 * R / (1.0 + std::cos(half));
  std::vector<SSV> out;
  for (int k = 0; k < 8; ++k) {
    const double a0 = 2.0 * half * k, a1 = 2.0 * half * (k + 1);
    out.push_back(LineSSV{Vec3(rho * std::cos(a0), rho * std::sin(a0), 0.0),
                          Vec3(rho * std::cos(a1), rho * std::sin(a1), 0.0), r});
  }
  return out;
}

}  // namespace ssv::sim::test
