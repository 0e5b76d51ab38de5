// Soundness of `exact` and `lp-bound` at the tolerance edges (docs/exact.md,
// "Tolerances"): CBC's cutoff increment, the triangle-inequality slack of
// floored distances, the consistency check of bounds against verified
// objectives (no clamping), the status of the restricted master LP.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "brute_force.hpp"
#include "model/error.hpp"
#include "solvers/exact/column_generation.hpp"
#include "solvers/exact/exact.hpp"
#include "solvers/exact/master.hpp"
#include "solvers/exact/tolerance.hpp"
#include "tiny.hpp"

namespace teamtask::testing {
namespace {

Task task_at(int id, double value, double start, double end, double x) {
  return Task{.id = id, .type = "t", .value = value, .start = start, .end = end, .duration = 0.0,
              .pos = {x, 0, 0}, .discount = 0.0};
}

/// One agent at 0 on a line, three tasks with zero-width windows: {0} (1.0)
/// or {1, 2} (0.6 + 0.400005 = 1.000005), nothing else is feasible. The
/// improvement 5e-6 is below CBC's default cutoff increment (1e-5).
Problem cutoff_instance() {
  Problem::Data d{.name = "cbc-cutoff", .max_bundle = 3};
  d.agents.push_back(Agent{.id = 0, .type = "quad", .start = {0, 0, 0}, .velocity = 1.0});
  d.tasks.push_back(task_at(0, 1.0, 1, 1, 1));
  d.tasks.push_back(task_at(1, 0.6, 1, 1, -1));
  d.tasks.push_back(task_at(2, 0.400005, 2, 2, -2));
  return Problem(std::move(d));
}

/// Distances floored to 6 decimals, zero durations. Tasks 0 and 1 lie just
/// beyond 10 on the agent's line: floor(d(start,0)) + floor(d(0,1)) = 10 +
/// 0 < floor(d(start,1)) = 10.000001, a triangle violation of 1e-6. Task 1's
/// window closes 0.5e-6 before 10, so it is late by 1.5e-6 > 1e-6 when flown
/// to directly but on time (0.5e-6 late) through task 0: {0, 1} is worth 12.
/// Task 2 (10) is far away and excludes the others; SGA takes it.
Problem triangle_instance() {
  Problem::Data d{.name = "triangle-slack", .max_bundle = 2,
                  .distance = DistanceRule{.round = Rounding::floor, .decimals = 6}};
  d.agents.push_back(Agent{.id = 0, .type = "quad", .start = {0, 0, 0}, .velocity = 1.0});
  d.tasks.push_back(task_at(0, 6, 10, 15, 10.0000007));
  d.tasks.push_back(task_at(1, 6, 9.9999995, 9.9999995, 10.0000014));
  d.tasks.push_back(task_at(2, 10, 50, 50, -50));
  return Problem(std::move(d));
}

void expect_proved(const Problem& p, double optimum, const exact::Options& options) {
  SCOPED_TRACE(p.name() + (options.enumeration_budget == 0 ? " (pricing)" : " (pool)"));
  EXPECT_NEAR(brute_force(p).objective, optimum, 1e-9);
  const Solution s = exact::solve(p, options);
  EXPECT_EQ(s.status, Status::optimal);
  EXPECT_NEAR(s.objective, optimum, 1e-9);
  EXPECT_EQ(violation(p, s), "");
  const Solution b = exact::lp_bound(p, options);
  ASSERT_TRUE(b.bound.has_value());
  EXPECT_GE(*b.bound, optimum - exact::objective_tolerance(optimum));
}

TEST(Soundness, CbcCutoffIncrementDoesNotHideASmallImprovement) {
  const Problem p = cutoff_instance();
  expect_proved(p, 1.000005, {});
  expect_proved(p, 1.000005, {.enumeration_budget = 0});
}

TEST(Soundness, MasterMipFindsImprovementBelowDefaultCutoff) {
  // Columns of the instance above: {0} worth 1, {1, 2} worth 1.000005, the
  // first as start. CBC must not call the start optimal.
  const std::vector<exact::Column> columns{
      {.agent = 0, .order = {0}, .times = {1}, .score = 1.0, .optimistic = 1.0},
      {.agent = 0, .order = {1, 2}, .times = {1, 2}, .score = 1.000005, .optimistic = 1.000005}};
  const exact::MipResult r = exact::solve_master_mip(3, 1, columns, {.seconds = 10, .start = {0}});
  EXPECT_TRUE(r.optimal);
  EXPECT_NEAR(r.objective, 1.000005, 1e-12);
  EXPECT_EQ(r.chosen, std::vector<int>{1});
  EXPECT_GE(r.bound, r.objective);
  EXPECT_LE(r.bound, r.objective + exact::objective_tolerance(r.objective));
}

TEST(Soundness, TriangleSlackOfFlooredDistancesIsNotCountedTwice) {
  const Problem p = triangle_instance();
  expect_proved(p, 12.0, {});
  expect_proved(p, 12.0, {.enumeration_budget = 0});
}

TEST(Soundness, ConsistencyCheckThrowsWithBothNumbers) {
  EXPECT_NO_THROW(exact::require_consistent(10.0, 10.0, "x"));
  EXPECT_NO_THROW(exact::require_consistent(10.0 - 5e-6, 10.0, "x"));  // within tol(10) = 1e-5
  EXPECT_NO_THROW(exact::require_consistent(std::numeric_limits<double>::infinity(), 10.0, "x"));
  try {
    exact::require_consistent(9.5, 10.25, "exact: the proved bound");
    FAIL() << "no InternalError";
  } catch (const InternalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("exact: the proved bound"), std::string::npos) << what;
    EXPECT_NE(what.find("9.5"), std::string::npos) << what;
    EXPECT_NE(what.find("10.25"), std::string::npos) << what;
  }
  EXPECT_THROW(exact::require_consistent(std::nan(""), 1.0, "x"), InternalError);
  EXPECT_THROW(exact::require_consistent(1.0 - 2e-6, 1.0, "x"), InternalError);  // tol(1) = 1e-6
}

TEST(Soundness, NonOptimalMasterLpClaimsNoBound) {
  const Problem p = family_problem(instances::Family::uniform, 6, 30, 3, FuelModel::constant, 4);
  std::vector<exact::AgentGraph> graphs;
  for (AgentIndex i = 0; i < p.num_agents(); ++i) graphs.push_back(exact::build_agent_graph(p, i));
  // Single-task columns of every agent: the first master needs many pivots.
  std::vector<exact::Column> initial;
  for (const exact::AgentGraph& g : graphs) {
    for (const TaskIndex j : g.tasks) initial.push_back({.agent = g.agent, .order = {j}, .times = {0},
                                                         .score = 1.0 + j, .optimistic = 1.0 + j});
  }
  const exact::Deadline deadline(30.0);
  const exact::RootResult stopped =
      exact::solve_root(p, graphs, initial, nullptr, deadline, {.lp_iteration_limit = 1});
  EXPECT_NE(stopped.lp_status, 0);
  EXPECT_FALSE(stopped.converged);
  EXPECT_TRUE(std::isinf(stopped.bound)) << stopped.bound;  // no bound from a non-optimal LP
  const exact::RootResult full = exact::solve_root(p, graphs, initial, nullptr, deadline, {});
  EXPECT_EQ(full.lp_status, 0);
  EXPECT_TRUE(full.converged);
  EXPECT_TRUE(std::isfinite(full.bound));
}

TEST(Soundness, MasterMipKeepsItsTimeLimitOnALargeMaster) {
  // 400 000 random columns (4 of 200 tasks, 20 agents): CBC alone spends
  // seconds in its root LP whatever its time limit (6 s measured with a
  // 0.05 s limit); the root LP is now solved by Clp under the limit first
  // (0.6 s measured on the loaded machine).
  std::mt19937_64 rng(11);
  std::vector<exact::Column> columns(400'000);
  for (exact::Column& c : columns) {
    c.agent = static_cast<AgentIndex>(rng() % 20);
    while (c.order.size() < 4) {
      const auto j = static_cast<TaskIndex>(rng() % 200);
      if (std::find(c.order.begin(), c.order.end(), j) == c.order.end()) c.order.push_back(j);
    }
    c.times.assign(4, 0.0);
    c.score = c.optimistic = 1.0 + std::uniform_real_distribution<double>(0, 99)(rng);
  }
  const double limit = 0.05;
  const exact::MipResult r = exact::solve_master_mip(200, 20, columns, {.seconds = limit});
  // Root LP and branch and bound, without building the master (about 1 s).
  EXPECT_LE(r.solve_seconds, limit + 2.0);
  EXPECT_TRUE(r.time_limited);
  EXPECT_FALSE(r.optimal);
  EXPECT_GE(r.bound, r.objective);
}

}  // namespace
}  // namespace teamtask::testing
