// Task score functions (model/score_function.hpp): values of every kind at
// hand-checked times, the classification that picks the timing solvers, the
// breakpoint lists of the piecewise-linear kinds, and validation messages.

#include <gtest/gtest.h>

#include <cmath>

#include "model/error.hpp"
#include "model/problem.hpp"

namespace teamtask {
namespace {

Task task_with(ScoreFunction score, double value = 10.0, double start = 100.0, double end = 200.0) {
  return Task{.id = 0, .type = "t", .value = value, .start = start, .end = end, .duration = 1.0,
              .discount = 0.01, .score = std::move(score)};
}

ScoreFunction revisit(ScoreFunction::Shape shape, std::vector<ScorePeak> peaks) {
  return {.kind = ScoreFunction::Kind::revisit, .shape = shape, .peaks = std::move(peaks)};
}

TEST(ScoreFunction, ExponentialIsSpec2Discount) {
  const Task t = task_with({});
  EXPECT_DOUBLE_EQ(reward_at(t, 100.0), 10.0);
  EXPECT_DOUBLE_EQ(reward_at(t, 150.0), 10.0 * std::exp(-0.5));
  EXPECT_TRUE(reward_non_increasing(t));
  EXPECT_FALSE(reward_piecewise_linear(t));
}

TEST(ScoreFunction, LinearFloorsAtZero) {
  const Task t = task_with({.kind = ScoreFunction::Kind::linear, .slope = 0.2});
  EXPECT_DOUBLE_EQ(reward_at(t, 100.0), 10.0);
  EXPECT_DOUBLE_EQ(reward_at(t, 125.0), 5.0);
  EXPECT_DOUBLE_EQ(reward_at(t, 160.0), 0.0);
  EXPECT_TRUE(reward_non_increasing(t));
  const std::vector<ScorePoint> bp = reward_breakpoints(t);
  ASSERT_EQ(bp.size(), 3U);  // start, the floor at 150, end
  EXPECT_DOUBLE_EQ(bp[1].t, 150.0);
  EXPECT_DOUBLE_EQ(bp[2].t, 200.0);
}

TEST(ScoreFunction, RisingLinearIsNotNonIncreasing) {
  const Task t = task_with({.kind = ScoreFunction::Kind::linear, .slope = -0.1});
  EXPECT_DOUBLE_EQ(reward_at(t, 150.0), 15.0);
  EXPECT_FALSE(reward_non_increasing(t));
}

TEST(ScoreFunction, GaussianRevisitPeaksAtItsTime) {
  const Task t = task_with(revisit(ScoreFunction::Shape::gaussian, {{.time = 150.0, .width = 10.0}}));
  EXPECT_DOUBLE_EQ(reward_at(t, 150.0), 10.0);
  EXPECT_DOUBLE_EQ(reward_at(t, 160.0), 10.0 * std::exp(-0.5));
  EXPECT_FALSE(reward_non_increasing(t));
  EXPECT_FALSE(reward_piecewise_linear(t));
}

TEST(ScoreFunction, TriangularRevisitSumsWeightedPeaks) {
  const Task t = task_with(revisit(ScoreFunction::Shape::triangular,
                                   {{.time = 120.0, .width = 10.0}, {.time = 180.0, .width = 20.0, .weight = 2.0}}));
  EXPECT_DOUBLE_EQ(reward_at(t, 120.0), 10.0);
  EXPECT_DOUBLE_EQ(reward_at(t, 125.0), 5.0);
  EXPECT_DOUBLE_EQ(reward_at(t, 150.0), 0.0);
  EXPECT_DOUBLE_EQ(reward_at(t, 170.0), 10.0);  // 10 * 2 * (1 - 10/20)
  EXPECT_TRUE(reward_piecewise_linear(t));
  for (const ScorePoint& p : reward_breakpoints(t)) EXPECT_DOUBLE_EQ(p.r, reward_at(t, p.t));
}

TEST(ScoreFunction, RevisitPeakBeforeTheWindowIsNonIncreasing) {
  const Task t = task_with(revisit(ScoreFunction::Shape::gaussian, {{.time = 90.0, .width = 10.0}}));
  EXPECT_TRUE(reward_non_increasing(t));
}

TEST(ScoreFunction, PiecewiseInterpolatesAndIsFlatOutside) {
  const Task t = task_with({.kind = ScoreFunction::Kind::piecewise,
                            .points = {{.t = 120.0, .r = 2.0}, {.t = 140.0, .r = 6.0}, {.t = 300.0, .r = 1.0}}});
  EXPECT_DOUBLE_EQ(reward_at(t, 100.0), 2.0);
  EXPECT_DOUBLE_EQ(reward_at(t, 130.0), 4.0);
  EXPECT_DOUBLE_EQ(reward_at(t, 400.0), 1.0);
  EXPECT_FALSE(reward_non_increasing(t));
  const std::vector<ScorePoint> bp = reward_breakpoints(t);
  ASSERT_EQ(bp.size(), 4U);  // 100 (start), 120, 140, 200 (end)
  EXPECT_DOUBLE_EQ(bp.front().t, 100.0);
  EXPECT_DOUBLE_EQ(bp.back().t, 200.0);
  EXPECT_DOUBLE_EQ(bp.back().r, reward_at(t, 200.0));
}

TEST(ScoreFunction, NonIncreasingPiecewiseIsDetectedOnTheWindowOnly) {
  // Rises after the window's end only: non-increasing where it matters.
  const Task t = task_with({.kind = ScoreFunction::Kind::piecewise,
                            .points = {{.t = 100.0, .r = 5.0}, {.t = 200.0, .r = 1.0}, {.t = 300.0, .r = 9.0}}});
  EXPECT_TRUE(reward_non_increasing(t));
}

Problem::Data one_task(ScoreFunction score) {
  Problem::Data d;
  d.name = "x";
  d.agents = {Agent{.id = 0, .type = "a"}};
  d.tasks = {task_with(std::move(score))};
  return d;
}

std::string error_path(ScoreFunction score) {
  try {
    const Problem p(one_task(std::move(score)));
  } catch (const ModelError& e) {
    return e.path();
  }
  return "(accepted)";
}

TEST(ScoreFunction, ValidationNamesTheField) {
  EXPECT_EQ(error_path({.kind = ScoreFunction::Kind::revisit}), "tasks[0].score.peaks");
  EXPECT_EQ(error_path(revisit(ScoreFunction::Shape::gaussian, {{.time = 1.0, .width = -1.0}})),
            "tasks[0].score.peaks[0].width");
  EXPECT_EQ(error_path(revisit(ScoreFunction::Shape::gaussian, {{.time = 1.0, .width = 1.0, .weight = -2.0}})),
            "tasks[0].score.peaks[0].weight");
  EXPECT_EQ(error_path({.kind = ScoreFunction::Kind::piecewise}), "tasks[0].score.points");
  EXPECT_EQ(error_path({.kind = ScoreFunction::Kind::piecewise, .points = {{.t = 5.0, .r = 1.0}, {.t = 5.0, .r = 2.0}}}),
            "tasks[0].score.points[1][0]");
  EXPECT_EQ(error_path({.kind = ScoreFunction::Kind::piecewise, .points = {{.t = 5.0, .r = -1.0}}}),
            "tasks[0].score.points[0][1]");
  EXPECT_EQ(error_path({.kind = ScoreFunction::Kind::linear, .slope = std::nan("")}), "tasks[0].score.slope");
  EXPECT_EQ(error_path({.kind = ScoreFunction::Kind::linear, .slope = -3.0}), "(accepted)");
}

TEST(ScoreFunction, ProblemCachesMonotonicity) {
  EXPECT_TRUE(Problem(one_task({})).rewards_non_increasing());
  const Problem p(one_task({.kind = ScoreFunction::Kind::linear, .slope = -1.0}));
  EXPECT_FALSE(p.rewards_non_increasing());
  EXPECT_FALSE(p.reward_non_increasing(0));
}

}  // namespace
}  // namespace teamtask
