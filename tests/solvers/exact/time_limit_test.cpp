// --time-limit: exact and lp-bound return within about a second of the limit,
// with a valid incumbent (at least SGA's) and a bound not below it.

#include <chrono>

#include <gtest/gtest.h>

#include "solvers/exact/exact.hpp"
#include "solvers/sga/sga.hpp"
#include "tiny.hpp"

namespace teamtask::testing {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

TEST(TimeLimit, ExactStopsWithValidIncumbent) {
  const Problem p = family_problem(instances::Family::uniform, 12, 90, 7, FuelModel::constant, 6);
  const double limit = 1.0;
  const auto started = std::chrono::steady_clock::now();
  const Solution s = exact::solve(p, {.time_limit_s = limit});
  const double took = seconds_since(started);
  EXPECT_LE(took, limit + 1.0);
  EXPECT_TRUE(s.status == Status::feasible || s.status == Status::optimal);
  EXPECT_EQ(violation(p, s), "");
  EXPECT_GE(s.objective, sga::solve(p).objective - 1e-9);
  ASSERT_TRUE(s.bound.has_value());
  EXPECT_GE(*s.bound, s.objective);
}

TEST(TimeLimit, LpBoundStopsWithValidBound) {
  const Problem p = family_problem(instances::Family::clustered, 12, 90, 3, FuelModel::path, 8);
  const double limit = 0.5;
  const auto started = std::chrono::steady_clock::now();
  const Solution s = exact::lp_bound(p, {.time_limit_s = limit});
  EXPECT_LE(seconds_since(started), limit + 1.0);
  EXPECT_EQ(s.status, Status::bound_only);
  EXPECT_EQ(violation(p, s), "");
  EXPECT_GE(*s.bound, s.objective);
}

TEST(TimeLimit, PricingStopsWithValidBound) {
  const Problem p = family_problem(instances::Family::uniform, 10, 70, 11, FuelModel::constant, 10);
  const double limit = 1.0;
  const auto started = std::chrono::steady_clock::now();
  const Solution s = exact::solve(p, {.time_limit_s = limit, .enumeration_budget = 0});
  EXPECT_LE(seconds_since(started), limit + 1.0);
  EXPECT_EQ(violation(p, s), "");
  EXPECT_GE(*s.bound, s.objective);
}

}  // namespace
}  // namespace teamtask::testing
