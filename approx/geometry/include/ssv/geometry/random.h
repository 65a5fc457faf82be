#pragma once
/// \file
/// Rng: the toolkit's own deterministic pseudo-random generator (xoshiro256** seeded through
/// splitmix64; Blackman & Vigna 2018). Unlike std::uniform_*_distribution, whose output differs
/// between standard-library versions, every method here is specified bit for bit: the same seed
/// gives the same sequence on every platform. Not for cryptography.

#include <cstdint>

namespace ssv {

/// One step of splitmix64 (Steele, Lea & Flood 2014): advances `state` and returns a well-mixed
/// 64-bit value. Also useful on its own as a hash of a counter.
inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// xoshiro256** generator. Cheap to copy; copies continue the same sequence independently.
class Rng {
 public:
  /// Seeds the 256-bit state with four splitmix64 outputs of `seed` (any seed, including 0).
  explicit Rng(std::uint64_t seed) {
    std::uint64_t x = seed;
    for (std::uint64_t& s : s_) s = splitmix64(x);
  }

  /// Next 64 uniformly distributed bits.
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  /// Uniform double in [0, 1) with 53 random bits (multiples of 2^-53).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  /// Uniform double in [lo, hi) (lo + (hi − lo) · uniform()).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  /// Uniform integer in [0, n), without modulo bias (rejection). Requires n > 0.
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n
    for (;;) {
      const std::uint64_t r = next();
      if (r >= threshold) return r % n;
    }
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace ssv
