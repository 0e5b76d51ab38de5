#include "scoring/repair.hpp"

#include <gtest/gtest.h>

namespace teamtask::scoring {
namespace {

// One agent at the origin (1 m/s), tasks on the x axis.
Problem axis_problem(int agents, DistanceRule rule = {}) {
  Problem::Data d{.name = "axis", .max_bundle = 5};
  for (int i = 0; i < agents; ++i) d.agents.push_back(Agent{.id = i, .type = "u", .velocity = 1});
  for (int j = 0; j < 3; ++j) {
    d.tasks.push_back(Task{.id = j, .type = "t", .value = 10, .start = 0, .end = 1000,
                           .pos = {static_cast<double>(10 * (j + 1)), 0, 0}});
  }
  d.distance = rule;
  return Problem(std::move(d));
}

TEST(Repair, FeasiblePlanIsKept) {
  const Problem p = axis_problem(1);
  const AgentPlan plan{{0, 1}, {10, 25}};
  EXPECT_TRUE(times_feasible(p, 0, plan));
  EXPECT_EQ(repair_plan(p, 0, plan), plan);
}

TEST(Repair, InfeasibleTimesAreReplacedByEarliestTimes) {
  const Problem p = axis_problem(1);
  const AgentPlan plan{{0, 1}, {10, 12}};  // 10 + 10 m travel > 12
  EXPECT_FALSE(times_feasible(p, 0, plan));
  const AgentPlan fixed = repair_plan(p, 0, plan);
  EXPECT_EQ(fixed.path, plan.path);
  EXPECT_EQ(fixed.times, (std::vector<double>{10, 20}));
}

TEST(Repair, RisingRewardsAreRepairedToTheirBestTimes) {
  // Task 1 peaks at t = 200 (triangular, half-width 50): the repaired order
  // waits for the peak instead of starting at its earliest time 20.
  Problem::Data d = axis_problem(1).data();
  d.tasks[1].score = {.kind = ScoreFunction::Kind::revisit, .shape = ScoreFunction::Shape::triangular,
                      .peaks = {{.time = 200.0, .width = 50.0}}};
  const Problem p(std::move(d));
  const AgentPlan fixed = repair_plan(p, 0, AgentPlan{{0, 1}, {10, 12}});
  EXPECT_TRUE(times_feasible(p, 0, fixed));
  EXPECT_EQ(fixed.times, (std::vector<double>{10, 200}));
}

TEST(Repair, ConflictsStayWithTheHighestBidderTiesToLowestIndex) {
  const Problem p = axis_problem(3);
  std::vector<AgentPlan> plans{{{0, 1}, {10, 20}}, {{1}, {20}}, {{0, 2}, {10, 30}}};
  const auto bid = [](AgentIndex i, TaskIndex j) { return j == 1 ? 5.0 : 1.0 + (i == 2 ? 1 : 0); };
  EXPECT_EQ(resolve_conflicts(p, plans, bid), 2);
  EXPECT_EQ(plans[0].path, std::vector<TaskIndex>{1});  // task 1: tie 5 == 5, agent 0 keeps it
  EXPECT_TRUE(plans[1].path.empty());
  EXPECT_EQ(plans[2].path, (std::vector<TaskIndex>{0, 2}));  // task 0: agent 2 bids more
  for (AgentIndex i = 0; i < 3; ++i) EXPECT_TRUE(times_feasible(p, i, plans[i]));
}

}  // namespace
}  // namespace teamtask::scoring
