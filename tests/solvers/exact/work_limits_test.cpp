// Deterministic work limits (docs/exact.md, "Work limits"): a run stopped by
// --max-labels / --max-nodes / --max-columns / --max-cg-rounds gives the same
// status, bound and objective whatever the wall-clock limit, the threads and
// the load of the machine.

#include <atomic>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "solvers/exact/exact.hpp"
#include "tiny.hpp"

namespace teamtask::testing {
namespace {

/// Runs `f` while `hogs` threads spin (time pressure on the 2-core machine).
template <class F>
Solution under_load(int hogs, F f) {
  std::atomic<bool> stop{false};
  std::vector<std::thread> spinners;
  for (int k = 0; k < hogs; ++k) {
    spinners.emplace_back([&stop] {
      volatile double x = 1.0;
      while (!stop.load(std::memory_order_relaxed)) x = x * 1.0000001 + 1e-9;
    });
  }
  Solution s = f();
  stop = true;
  for (std::thread& t : spinners) t.join();
  return s;
}

void expect_same(const Solution& a, const Solution& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.objective, b.objective);
  ASSERT_TRUE(a.bound.has_value());
  ASSERT_TRUE(b.bound.has_value());
  EXPECT_EQ(*a.bound, *b.bound);
  EXPECT_EQ(a.plans.size(), b.plans.size());
  for (std::size_t i = 0; i < a.plans.size() && i < b.plans.size(); ++i) {
    EXPECT_EQ(a.plans[i].path, b.plans[i].path);
  }
  EXPECT_EQ(a.stats.extra.at("labels"), b.stats.extra.at("labels"));
  EXPECT_EQ(a.stats.extra.at("cg_rounds"), b.stats.extra.at("cg_rounds"));
  EXPECT_EQ(a.stats.extra.at("mip_nodes"), b.stats.extra.at("mip_nodes"));
}

TEST(WorkLimits, ExactStoppedByLabelsIsTheSameUnderAnyLoad) {
  // The instance of TimeLimit.ExactStopsWithValidIncumbent, which the wall
  // clock stops at an unpredictable point; here the label limit stops it.
  const Problem p = family_problem(instances::Family::uniform, 12, 90, 7, FuelModel::constant, 6);
  const exact::Options options{.time_limit_s = 120.0, .max_labels = 100'000, .max_nodes = 200};
  const Solution a = exact::solve(p, options);
  EXPECT_EQ(a.stats.extra.at("work_limited"), 1.0);
  EXPECT_EQ(a.stats.extra.at("time_limited"), 0.0);
  EXPECT_LE(a.stats.extra.at("labels"), 100'000.0);
  EXPECT_EQ(violation(p, a), "");
  const Solution b = under_load(3, [&] {
    exact::Options o = options;
    o.time_limit_s = 60.0;
    o.threads = 2;
    return exact::solve(p, o);
  });
  expect_same(a, b);
}

TEST(WorkLimits, LpBoundStoppedByRoundsIsTheSameUnderAnyLoad) {
  const Problem p = family_problem(instances::Family::clustered, 12, 90, 3, FuelModel::path, 8);
  const exact::Options options{
      .time_limit_s = 120.0, .max_labels = 400'000, .max_nodes = 100, .max_cg_rounds = 4};
  const Solution a = exact::lp_bound(p, options);
  EXPECT_LE(a.stats.extra.at("cg_rounds"), 4.0);
  EXPECT_EQ(a.stats.extra.at("work_limited"), 1.0);
  EXPECT_EQ(a.stats.extra.at("time_limited"), 0.0);
  const Solution b = under_load(3, [&] { return exact::lp_bound(p, options); });
  expect_same(a, b);
  EXPECT_GE(*a.bound, a.objective);
}

TEST(WorkLimits, ColumnLimitStopsTheProofNotTheSolution) {
  const Problem p = family_problem(instances::Family::uniform, 6, 30, 2, FuelModel::path, 4);
  const Solution full = exact::solve(p, {.time_limit_s = 60.0});
  ASSERT_EQ(full.status, Status::optimal);
  const Solution capped = exact::solve(p, {.time_limit_s = 60.0, .max_columns = 5});
  EXPECT_LE(capped.objective, full.objective + 1e-9);
  ASSERT_TRUE(capped.bound.has_value());
  EXPECT_GE(*capped.bound, full.objective - 1e-6 * full.objective);
  if (capped.status == Status::feasible) {
    EXPECT_EQ(capped.stats.extra.at("work_limited"), 1.0);
  }
  EXPECT_EQ(violation(p, capped), "");
}

TEST(WorkLimits, NegativeLimitsAreRefused) {
  const Problem p = family_problem(instances::Family::uniform, 2, 4, 1, FuelModel::constant, 2);
  EXPECT_THROW(exact::solve(p, {.max_labels = -1}), std::invalid_argument);
  EXPECT_THROW(exact::solve(p, {.max_nodes = -1}), std::invalid_argument);
  EXPECT_THROW(exact::lp_bound(p, {.max_columns = -1}), std::invalid_argument);
  EXPECT_THROW(exact::lp_bound(p, {.max_cg_rounds = -1}), std::invalid_argument);
}

}  // namespace
}  // namespace teamtask::testing
