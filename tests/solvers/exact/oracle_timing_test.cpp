// The oracle's own timing (oracle_timing.hpp) on hand-computed cases: the
// tolerance applied once per upper bound, waiting for rising rewards, the
// raised upper bound, refusals.

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "brute_force.hpp"
#include "oracle_timing.hpp"

namespace teamtask::testing {
namespace {

/// One agent at the origin (speed 1) and tasks on the x axis at x = 10, 20.
Problem line(double end0, double end1, std::optional<double> return_by = std::nullopt) {
  Problem::Data d{.name = "line", .max_bundle = 2};
  d.agents.push_back(Agent{.id = 0, .start = {0, 0, 0}, .velocity = 1, .return_by = return_by});
  d.tasks.push_back(Task{.id = 0, .value = 1, .start = 0, .end = end0, .pos = {10, 0, 0}});
  d.tasks.push_back(Task{.id = 1, .value = 1, .start = 0, .end = end1, .pos = {20, 0, 0}});
  return Problem(std::move(d));
}

const std::vector<TaskIndex> kBoth{0, 1};

TEST(OracleTiming, ToleranceOncePerUpperBound) {
  // Arrivals 10 and 20: each window end may be missed by up to 1e-6, and the
  // slack does not accumulate (the second arrival stays at 20).
  EXPECT_TRUE(oracle::earliest_times(line(10 - 0.9e-6, 20 - 0.9e-6), 0, kBoth).has_value());
  EXPECT_FALSE(oracle::earliest_times(line(10 - 0.9e-6, 20 - 1.1e-6), 0, kBoth).has_value());
  EXPECT_FALSE(oracle::earliest_times(line(10 - 1.1e-6, 30), 0, kBoth).has_value());
  // Home (the start) at 40.
  EXPECT_TRUE(oracle::earliest_times(line(30, 30, 40 - 0.9e-6), 0, kBoth).has_value());
  EXPECT_FALSE(oracle::earliest_times(line(30, 30, 40 - 1.1e-6), 0, kBoth).has_value());
}

TEST(OracleTiming, RisingRewardsWaitUpToTheBindingBound) {
  Problem::Data d = line(15, 40, 50).data();
  for (Task& t : d.tasks) {
    t.score.kind = ScoreFunction::Kind::linear;
    t.score.slope = -0.1;  // reward 1 + 0.1 t
  }
  const Problem p(std::move(d));
  // Task 0 as late as its window allows (15), task 1 as late as the return
  // allows (50 - 20 = 30): rewards 2.5 + 4.
  const auto timed = oracle::best_times(p, 0, kBoth);
  ASSERT_TRUE(timed.has_value());
  EXPECT_NEAR(timed->times[0], 15, 1e-12);
  EXPECT_NEAR(timed->times[1], 30, 1e-12);
  EXPECT_NEAR(timed->reward, 6.5, 1e-12);
}

TEST(OracleTiming, AnUpperBoundMissedWithinTheToleranceIsRaisedToTheEarliestTime) {
  Problem::Data d = line(10 - 0.5e-6, 40).data();
  d.tasks[0].score.kind = ScoreFunction::Kind::linear;
  d.tasks[0].score.slope = -1;  // rising: would like to start later
  const Problem p(std::move(d));
  const auto timed = oracle::best_times(p, 0, kBoth);
  ASSERT_TRUE(timed.has_value());
  EXPECT_EQ(timed->times[0], 10.0);  // the earliest time, no later
}

TEST(OracleTiming, NonlinearRisingRewardsAreRefused) {
  Problem::Data d = line(30, 30).data();
  d.tasks[1].score.kind = ScoreFunction::Kind::revisit;
  d.tasks[1].score.peaks = {{.time = 25, .width = 3}};  // gaussian, peak inside the window
  const Problem p(std::move(d));
  EXPECT_THROW(oracle::best_times(p, 0, kBoth), std::logic_error);
  EXPECT_THROW(brute_force(p), std::logic_error);
  // A peak before the window start: non-increasing, timed at the earliest.
  d = p.data();
  d.tasks[1].score.peaks = {{.time = -1, .width = 3}};
  EXPECT_TRUE(oracle::best_times(Problem(d), 0, kBoth).has_value());
}

TEST(OracleTiming, FuelOfBothModels) {
  Problem::Data d = line(30, 30, 100).data();
  d.agents[0].fuel = 0.5;
  const Problem constant(d);
  EXPECT_DOUBLE_EQ(oracle::fuel(constant, 0, kBoth), 0.5 * (10 + 20));
  d.fuel_model = FuelModel::path;
  const Problem path(d);
  EXPECT_DOUBLE_EQ(oracle::fuel(path, 0, kBoth), 0.5 * (10 + 10 + 20));  // return leg with return_by
  EXPECT_DOUBLE_EQ(oracle::fuel(path, 0, {}), 0.0);
}

}  // namespace
}  // namespace teamtask::testing
