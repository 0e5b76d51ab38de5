#include "instances/rng.hpp"

#include <cassert>

namespace teamtask::instances {
namespace {

constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ULL;

constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// Number of bits needed to represent v (0 for v == 0).
int bit_width(std::uint64_t v) {
  int bits = 0;
  while (v != 0) {
    ++bits;
    v >>= 1;
  }
  return bits;
}

}  // namespace

std::uint64_t splitmix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t SplitMix64::next() {
  state_ += kGoldenGamma;
  return splitmix64_mix(state_);
}

Rng::Rng(std::uint64_t seed, std::uint64_t stream) {
  SplitMix64 sm(seed ^ splitmix64_mix(stream));
  for (auto& word : s_) word = sm.next();
}

std::uint64_t Rng::next() {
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

double Rng::uniform01() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

double Rng::uniform(double a, double b) {
  assert(a <= b);
  const double u = uniform01();
  if (a == b) return a;
  return a + (b - a) * u;
}

std::int64_t Rng::integer(std::int64_t lo, std::int64_t hi) {
  assert(lo <= hi);
  // Width of the range minus one, in unsigned arithmetic (no overflow).
  const std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
  if (span == 0) {
    next();  // keep one draw per call
    return lo;
  }
  const int bits = bit_width(span);
  std::uint64_t x = 0;
  do {
    x = bits == 64 ? next() : next() >> (64 - bits);
  } while (x > span);
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + x);
}

}  // namespace teamtask::instances
