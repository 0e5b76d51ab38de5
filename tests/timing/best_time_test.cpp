// eq. 2.2's 1-D timing solvers (timing/best_time.hpp): on random windows of
// every score kind, the closed forms and NLopt's global method agree and are
// never beaten by dense sampling; ties go to the earliest time.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "random_scores.hpp"
#include "timing/best_time.hpp"

namespace teamtask::timing {
namespace {

using teamtask::testing::ScoreCase;

double tol(double r) { return 1e-6 * std::max(1.0, std::abs(r)); }

class BestTime : public ::testing::TestWithParam<ScoreCase> {};

TEST_P(BestTime, ClosedFormGlobalAndSamplingAgree) {
  std::mt19937_64 rng(17 + static_cast<int>(GetParam()));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double start = 1000.0 * u(rng);
    const double end = start + 10.0 + 2000.0 * u(rng);
    const Task task = teamtask::testing::random_task(GetParam(), rng, start, end);
    const double lo = start + (end - start) * 0.6 * u(rng);
    const double hi = lo + (end - lo) * u(rng);
    const TimedReward global = best_time_global(task, lo, hi);
    const double sampled = teamtask::testing::sampled_max(task, lo, hi);
    ASSERT_GE(global.time, lo);
    ASSERT_LE(global.time, hi);
    EXPECT_DOUBLE_EQ(global.reward, reward_at(task, global.time));
    EXPECT_GE(global.reward, sampled - tol(sampled)) << "trial " << trial;
    const TimedReward chosen = best_time(task, lo, hi);
    EXPECT_GE(chosen.reward, sampled - tol(sampled)) << "trial " << trial;
    EXPECT_GE(chosen.reward, global.reward - tol(global.reward)) << "trial " << trial;
    if (has_closed_form(task)) {
      const TimedReward closed = best_time(task, lo, hi, TimingSolver::closed_form);
      ASSERT_GE(closed.time, lo);
      ASSERT_LE(closed.time, hi);
      // The closed form is the exact maximum: nothing sampled beats it.
      EXPECT_GE(closed.reward, sampled - 1e-12 * std::max(1.0, sampled)) << "trial " << trial;
      EXPECT_NEAR(closed.reward, global.reward, tol(closed.reward)) << "trial " << trial;
    } else {
      EXPECT_THROW((void)best_time(task, lo, hi, TimingSolver::closed_form), std::invalid_argument);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryKind, BestTime, ::testing::ValuesIn(teamtask::testing::all_score_cases()),
                         [](const auto& p) { return teamtask::testing::name(p.param); });

TEST(BestTimeRules, NonIncreasingRewardsStartAtLo) {
  std::mt19937_64 rng(3);
  const Task t = teamtask::testing::random_task(ScoreCase::exponential, rng, 0.0, 100.0);
  EXPECT_EQ(best_time(t, 20.0, 80.0).time, 20.0);
  EXPECT_EQ(preferred_solver(t), TimingSolver::closed_form);
}

TEST(BestTimeRules, PlateauTiesGoToTheEarliestTime) {
  const Task t{.value = 5.0, .start = 0.0, .end = 100.0,
               .score = {.kind = ScoreFunction::Kind::piecewise,
                         .points = {{.t = 0.0, .r = 1.0}, {.t = 30.0, .r = 4.0}, {.t = 60.0, .r = 4.0}, {.t = 90.0, .r = 0.0}}}};
  EXPECT_EQ(best_time(t, 10.0, 100.0).time, 30.0);
  EXPECT_EQ(best_time(t, 40.0, 100.0).time, 40.0);  // already on the plateau
}

TEST(BestTimeRules, WindowBelowToleranceIsTheSinglePointLo) {
  std::mt19937_64 rng(5);
  const Task t = teamtask::testing::random_task(ScoreCase::linear_rising, rng, 0.0, 100.0);
  EXPECT_EQ(best_time(t, 50.0, 50.0 - 5e-7).time, 50.0);
  EXPECT_EQ(best_time_global(t, 50.0, 50.0 - 5e-7).time, 50.0);
}

TEST(BestTimeRules, OnePeakGaussianIsClampedPeak) {
  const Task t{.value = 5.0, .start = 0.0, .end = 100.0,
               .score = {.kind = ScoreFunction::Kind::revisit, .peaks = {{.time = 70.0, .width = 5.0}}}};
  EXPECT_EQ(best_time(t, 0.0, 100.0).time, 70.0);
  EXPECT_EQ(best_time(t, 80.0, 100.0).time, 80.0);
  EXPECT_EQ(best_time(t, 0.0, 60.0).time, 60.0);
}

TEST(BestTimeRules, SeveralGaussianPeaksUseTheGlobalSolver) {
  const Task t{.value = 5.0, .start = 0.0, .end = 100.0,
               .score = {.kind = ScoreFunction::Kind::revisit,
                         .peaks = {{.time = 20.0, .width = 3.0, .weight = 0.5}, {.time = 80.0, .width = 3.0}}}};
  EXPECT_EQ(preferred_solver(t), TimingSolver::global);
  EXPECT_NEAR(best_time(t, 0.0, 100.0).time, 80.0, 1e-3);  // the higher peak, not the first
}

}  // namespace
}  // namespace teamtask::timing
