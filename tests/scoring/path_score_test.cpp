#include "scoring/path_score.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace teamtask::scoring {
namespace {

// Agent at the origin, 10 m/s, fuel 0.5 per metre; three tasks on the x axis.
Problem line_problem(FuelModel fuel, std::optional<double> return_by = std::nullopt) {
  Problem::Data d{.name = "line", .max_bundle = 3, .fuel_model = fuel};
  d.agents.push_back(Agent{.id = 0, .type = "uav", .avail = 5, .start = {0, 0, 0},
                           .velocity = 10, .fuel = 0.5, .return_by = return_by});
  d.tasks.push_back(Task{.id = 0, .type = "t", .value = 100, .start = 0, .end = 100,
                         .duration = 2, .pos = {100, 0, 0}, .discount = 0.01});
  d.tasks.push_back(Task{.id = 1, .type = "t", .value = 50, .start = 40, .end = 60,
                         .duration = 0, .pos = {200, 0, 0}, .discount = 0});
  d.tasks.push_back(Task{.id = 2, .type = "t", .value = 10, .start = 0, .end = 20,
                         .duration = 0, .pos = {0, 300, 0}, .discount = 0});
  return Problem(std::move(d));
}

TEST(EarliestTimes, TravelAndWaitingAndWindows) {
  const Problem p = line_problem(FuelModel::constant);
  const std::vector<TaskIndex> path{0, 1};
  const auto times = earliest_times(p, 0, path);
  ASSERT_TRUE(times.has_value());
  EXPECT_DOUBLE_EQ((*times)[0], 15.0);  // avail 5 + 100 m / 10 m/s
  EXPECT_DOUBLE_EQ((*times)[1], 40.0);  // 15 + 2 + 10 = 27, waits for start 40
}

TEST(EarliestTimes, WindowMissedIsInfeasible) {
  const Problem p = line_problem(FuelModel::constant);
  const std::vector<TaskIndex> path{0, 2};  // 15 + 2 + d((100,0),(0,300))/10 > 20
  EXPECT_FALSE(earliest_times(p, 0, path).has_value());
}

TEST(EarliestTimes, ReturnDeadlineBinds) {
  const std::vector<TaskIndex> path{0, 1};
  // Back home at 40 + 200/10 = 60.
  EXPECT_TRUE(earliest_times(line_problem(FuelModel::path, 60.0), 0, path).has_value());
  EXPECT_FALSE(earliest_times(line_problem(FuelModel::path, 59.9), 0, path).has_value());
}

TEST(EvaluatePath, ConstantFuelChargesDistanceFromStart) {
  const Problem p = line_problem(FuelModel::constant);
  const std::vector<TaskIndex> path{0, 1};
  const std::vector<double> times{15.0, 40.0};
  const PathValue v = evaluate_path(p, 0, path, times);
  EXPECT_DOUBLE_EQ(v.reward, 100 * std::exp(-0.01 * 15.0) + 50);
  EXPECT_DOUBLE_EQ(v.fuel, 0.5 * (100 + 200));
}

TEST(EvaluatePath, PathFuelChargesFlownDistanceAndReturnLeg) {
  const std::vector<TaskIndex> path{0, 1};
  const std::vector<double> times{15.0, 40.0};
  EXPECT_DOUBLE_EQ(evaluate_path(line_problem(FuelModel::path), 0, path, times).fuel,
                   0.5 * (100 + 100));
  EXPECT_DOUBLE_EQ(evaluate_path(line_problem(FuelModel::path, 1000.0), 0, path, times).fuel,
                   0.5 * (100 + 100 + 200));
}

TEST(EvaluatePath, IdleAgentScoresZero) {
  const Problem p = line_problem(FuelModel::path, 1000.0);
  EXPECT_DOUBLE_EQ(evaluate_path(p, 0, {}, {}).score(), 0.0);
}

TEST(DistanceRule, FloorAndNearest) {
  EXPECT_DOUBLE_EQ((DistanceRule{Rounding::floor, 1}.apply(12.3456)), 12.3);
  EXPECT_DOUBLE_EQ((DistanceRule{Rounding::nearest, 2}.apply(12.3456)), 12.35);
  EXPECT_DOUBLE_EQ((DistanceRule{Rounding::none, 0}.apply(12.3456)), 12.3456);
}

}  // namespace
}  // namespace teamtask::scoring
