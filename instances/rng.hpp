#pragma once
// The generators' own seeded random number generator: xoshiro256**
// (Blackman & Vigna 2018, "Scrambled linear pseudorandom number generators")
// seeded through SplitMix64 (Steele, Lea & Flood 2014), as recommended by the
// xoshiro authors. Every draw is integer arithmetic or one exact IEEE
// operation, so the same seed gives the same sequence with every compiler,
// standard library and libm; std::uniform_*_distribution and std::shuffle are
// avoided on purpose (their outputs are implementation-defined).

#include <cstdint>
#include <utility>
#include <vector>

namespace teamtask::instances {

/// SplitMix64 finaliser (the output function of SplitMix64, applied to `z`).
std::uint64_t splitmix64_mix(std::uint64_t z);

/// SplitMix64: a 64-bit state advanced by the golden gamma 0x9E3779B97F4A7C15.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();  ///< advance and return the next output

 private:
  std::uint64_t state_;
};

class Rng {
 public:
  /// Seeds the four xoshiro words with the first four SplitMix64 outputs of
  /// `seed ^ splitmix64_mix(stream)`. Stream 0 is plain SplitMix64(seed)
  /// seeding (splitmix64_mix(0) == 0); other streams give independent
  /// sequences for the same user seed (agents, tasks, network).
  explicit Rng(std::uint64_t seed, std::uint64_t stream = 0);

  /// Next raw 64-bit output of xoshiro256**.
  std::uint64_t next();

  /// Uniform double in [0, 1): (next() >> 11) * 2^-53, exact.
  double uniform01();

  /// Uniform double in [a, b) for a < b, computed as a + (b - a) * u; returns
  /// a when a == b (still consuming one draw, so sequences stay aligned).
  double uniform(double a, double b);

  /// Uniform integer in [lo, hi] (lo <= hi), without modulo bias: bitmask
  /// rejection on the top bits of next().
  std::int64_t integer(std::int64_t lo, std::int64_t hi);

  /// Fisher–Yates shuffle (Durstenfeld): for k = n-1 down to 1 swap element k
  /// with element integer(0, k).
  template <class T>
  void shuffle(std::vector<T>& items) {
    for (std::size_t k = items.size(); k > 1; --k) {
      const auto j = static_cast<std::size_t>(integer(0, static_cast<std::int64_t>(k - 1)));
      std::swap(items[k - 1], items[j]);
    }
  }

 private:
  std::uint64_t s_[4];
};

}  // namespace teamtask::instances
