// Known-answer tests pin the generator bit for bit: if any of these change,
// every generated instance changes on that platform.
#include "instances/rng.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

namespace teamtask::instances {
namespace {

TEST(SplitMix64, MatchesThePublishedSequenceForSeedZero) {
  // Reference outputs of Vigna's splitmix64.c with state 0.
  SplitMix64 sm(0);
  EXPECT_EQ(sm.next(), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(sm.next(), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(sm.next(), 0x06C45D188009454FULL);
}

TEST(Rng, KnownAnswerSequenceForSeedOne) {
  // xoshiro256** seeded with the first four SplitMix64(1) outputs, computed by
  // an independent transcription of the reference C code.
  Rng rng(1);
  const std::array<std::uint64_t, 5> expected{0xB3F2AF6D0FC710C5ULL, 0x853B559647364CEAULL,
                                              0x92F89756082A4514ULL, 0x642E1C7BC266A3A7ULL,
                                              0xB27A48E29A233673ULL};
  for (const std::uint64_t e : expected) EXPECT_EQ(rng.next(), e);
}

TEST(Rng, StreamZeroIsPlainSeeding) {
  Rng a(1);
  Rng b(1, 0);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(a.next(), b.next());
  Rng c(1, 3);
  EXPECT_EQ(c.next(), 0x285E002A875A6151ULL);
}

TEST(Rng, Uniform01IsTheTop53BitsScaled) {
  Rng rng(1);
  EXPECT_EQ(rng.uniform01(), static_cast<double>(0xB3F2AF6D0FC710C5ULL >> 11) * 0x1.0p-53);
  EXPECT_EQ(rng.uniform01(), static_cast<double>(0x853B559647364CEAULL >> 11) * 0x1.0p-53);
  Rng many(7);
  for (int k = 0; k < 100000; ++k) {
    const double u = many.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(Rng, UniformStaysInRangeAndDegenerateRangeIsConstant) {
  Rng rng(3);
  for (int k = 0; k < 10000; ++k) {
    const double x = rng.uniform(-2.0, 5.5);
    ASSERT_GE(x, -2.0);
    ASSERT_LE(x, 5.5);
  }
  EXPECT_EQ(rng.uniform(4.0, 4.0), 4.0);
}

TEST(Rng, IntegerKnownAnswersAndBounds) {
  Rng rng(1);
  const std::array<std::int64_t, 8> expected{6, 5, 5, 4, 6, 2, 1, 4};
  for (const std::int64_t e : expected) EXPECT_EQ(rng.integer(1, 6), e);
  EXPECT_EQ(rng.integer(9, 9), 9);
  constexpr auto lo = std::numeric_limits<std::int64_t>::min();
  constexpr auto hi = std::numeric_limits<std::int64_t>::max();
  for (int k = 0; k < 100; ++k) {
    const std::int64_t x = rng.integer(lo, hi);  // full range: no overflow
    EXPECT_GE(x, lo);
  }
}

TEST(Rng, IntegerIsUnbiasedOnANonPowerOfTwoRange) {
  // With modulo reduction of a 2-bit draw, 0 would come up twice as often as
  // 1 or 2; rejection keeps the three counts within a few percent.
  Rng rng(11);
  std::array<int, 3> counts{};
  constexpr int kDraws = 300000;
  for (int k = 0; k < kDraws; ++k) ++counts[static_cast<std::size_t>(rng.integer(0, 2))];
  for (const int c : counts) EXPECT_NEAR(c, kDraws / 3, kDraws / 100);
}

TEST(Rng, ShuffleKnownAnswerAndPermutation) {
  Rng rng(1);
  std::vector<int> v(10);
  std::iota(v.begin(), v.end(), 0);
  rng.shuffle(v);
  EXPECT_EQ(v, (std::vector<int>{7, 9, 2, 4, 3, 0, 1, 5, 6, 8}));
  std::vector<int> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> identity(10);
  std::iota(identity.begin(), identity.end(), 0);
  EXPECT_EQ(sorted, identity);
  std::vector<int> empty;
  rng.shuffle(empty);
  EXPECT_TRUE(empty.empty());
}

}  // namespace
}  // namespace teamtask::instances
