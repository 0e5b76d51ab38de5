// Statistics: quantiles by hand, and the power-law fit recovering a known exponent.

#include "report/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace teamtask::report {
namespace {

TEST(Stats, MeanMedianWorstOfEmptyAreAbsent) {
  EXPECT_FALSE(mean({}).has_value());
  EXPECT_FALSE(median({}).has_value());
  EXPECT_FALSE(worst({}).has_value());
  EXPECT_FALSE(box_stats({}).has_value());
}

TEST(Stats, MedianOfOddAndEvenSamples) {
  EXPECT_DOUBLE_EQ(*median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(*median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_DOUBLE_EQ(*median({7.0}), 7.0);
}

TEST(Stats, QuantilesInterpolateLinearlyBetweenOrderStatistics) {
  const std::vector<double> v = {10.0, 20.0, 30.0, 40.0, 50.0};
  EXPECT_DOUBLE_EQ(*quantile(v, 0.0), 10.0);
  EXPECT_DOUBLE_EQ(*quantile(v, 0.25), 20.0);
  EXPECT_DOUBLE_EQ(*quantile(v, 0.1), 14.0);  // h = 0.4
  EXPECT_DOUBLE_EQ(*quantile(v, 0.9), 46.0);  // h = 3.6
  EXPECT_DOUBLE_EQ(*quantile(v, 1.0), 50.0);
  EXPECT_DOUBLE_EQ(*quantile({1.0, 2.0, 3.0, 4.0}, 0.75), 3.25);  // NumPy's default
}

TEST(Stats, QuantileRejectsProbabilityOutsideUnitInterval) {
  EXPECT_THROW(quantile({1.0}, -0.1), std::invalid_argument);
  EXPECT_THROW(quantile({1.0}, 1.5), std::invalid_argument);
}

TEST(Stats, MeanAndWorst) {
  EXPECT_DOUBLE_EQ(*mean({1.0, 2.0, 6.0}), 3.0);
  EXPECT_DOUBLE_EQ(*worst({0.1, 0.5, 0.2}), 0.5);
}

TEST(Stats, BoxStatsAreTheFiveNumbers) {
  const BoxStats b = *box_stats({5.0, 1.0, 3.0, 2.0, 4.0});
  EXPECT_DOUBLE_EQ(b.min, 1.0);
  EXPECT_DOUBLE_EQ(b.q1, 2.0);
  EXPECT_DOUBLE_EQ(b.median, 3.0);
  EXPECT_DOUBLE_EQ(b.q3, 4.0);
  EXPECT_DOUBLE_EQ(b.max, 5.0);
}

TEST(Stats, FitRecoversExponentOfExactPowerLaw) {
  std::vector<double> x, y;
  for (const double n : {5.0, 10.0, 20.0, 40.0, 80.0}) {
    x.push_back(n);
    y.push_back(0.003 * std::pow(n, 2.3));
  }
  const PowerFit fit = *fit_power_law(x, y);
  EXPECT_NEAR(fit.b, 2.3, 1e-10);
  EXPECT_NEAR(std::exp(fit.a), 0.003, 1e-12);
  EXPECT_NEAR(fit.r_squared, 1.0, 1e-12);
  EXPECT_EQ(fit.points, 5u);
}

TEST(Stats, FitRecoversExponentUnderSymmetricNoise) {
  // Multiplicative noise exp(+-0.1) alternating over repeated sizes averages
  // out in log space, so the exponent is still recovered exactly.
  std::vector<double> x, y;
  for (const double n : {4.0, 8.0, 16.0, 32.0, 64.0, 128.0}) {
    for (const double e : {0.1, -0.1}) {
      x.push_back(n);
      y.push_back(2.0 * std::pow(n, 1.5) * std::exp(e));
    }
  }
  const PowerFit fit = *fit_power_law(x, y);
  EXPECT_NEAR(fit.b, 1.5, 1e-10);
  EXPECT_LT(fit.r_squared, 1.0);
  EXPECT_GT(fit.r_squared, 0.99);
}

TEST(Stats, FitNeedsTwoDistinctSizes) {
  EXPECT_FALSE(fit_power_law({}, {}).has_value());
  EXPECT_FALSE(fit_power_law({10.0, 10.0}, {1.0, 2.0}).has_value());
}

TEST(Stats, FitRejectsNonPositiveValuesAndMismatchedSizes) {
  EXPECT_THROW(fit_power_law({1.0, 0.0}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(fit_power_law({1.0, 2.0}, {1.0, -2.0}), std::invalid_argument);
  EXPECT_THROW(fit_power_law({1.0, 2.0}, {1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace teamtask::report
