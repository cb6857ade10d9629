// A small deterministic random source for virtual operators: the same seed gives the same integer
// and uniform streams on every platform and standard library (std::normal_distribution is
// implementation-defined); normals go through libm's log, sin and cos, so they are bit-identical
// wherever libm is (same machine and distribution), which is what trial reproducibility needs.
// xoshiro256** seeded through SplitMix64 (Vigna, https://prng.di.unimi.it/), normals by Box-Muller.
#pragma once

#include <cmath>
#include <cstdint>

namespace tov {

/// One step of SplitMix64: a good 64-bit mix of `x` (also used to derive per-trial seeds).
inline std::uint64_t splitMix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// The seed of stream `index` (a trial) of a batch seeded with `seed`.
inline std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t x = seed ^ (0xD1B54A32D192ED03ull * (index + 1));
  return splitMix64(x);
}

class Random {
 public:
  explicit Random(std::uint64_t seed) {
    for (auto& s : s_) s = splitMix64(seed);
  }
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
  /// Uniform in [0, 1): the top 53 bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box-Muller; the second value of each pair is kept for the next call).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(6.283185307179586 * u2);
    has_spare_ = true;
    return r * std::cos(6.283185307179586 * u2);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace tov
