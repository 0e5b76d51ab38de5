// The critical set carried between pricing calls (labeling.hpp CriticalTasks,
// docs/exact.md "Pricing: decremental state-space relaxation"): price() from
// any starting set gives the elementary labeling's best path and a valid
// bound; the carried set only grows and holds each task once; a second call
// with the same prices needs one pass; column generation that carries it
// converges to the full pool's bound.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "solvers/exact/column_generation.hpp"
#include "solvers/exact/labeling.hpp"
#include "full_pools.hpp"
#include "tiny.hpp"

namespace teamtask::testing {
namespace {

double tol(double z) { return 1e-9 * std::max(1.0, std::abs(z)); }

double best_of(const exact::PricingResult& r, double floor) {
  return r.columns.empty() ? floor : r.adjusted.front();
}

/// Elementary columns, adjusted scores as claimed, best first, above the floor.
void expect_proper_columns(const std::vector<double>& pi, double floor, const exact::PricingResult& r) {
  ASSERT_EQ(r.columns.size(), r.adjusted.size());
  for (std::size_t c = 0; c < r.columns.size(); ++c) {
    std::vector<TaskIndex> set = r.columns[c].order;
    std::sort(set.begin(), set.end());
    EXPECT_EQ(std::adjacent_find(set.begin(), set.end()), set.end()) << "a task twice in a column";
    double a = r.columns[c].optimistic;
    for (const TaskIndex j : r.columns[c].order) a -= pi[static_cast<std::size_t>(j)];
    EXPECT_NEAR(a, r.adjusted[c], 1e-6 * std::max(1.0, std::abs(a)));
    EXPECT_GT(r.adjusted[c], floor);
    if (c > 0) {
      EXPECT_GE(r.adjusted[c - 1], r.adjusted[c]);
    }
  }
}

/// `after` starts with `before`, holds no task twice, and its new tasks are in the graph.
void expect_grown(const exact::AgentGraph& g, const std::vector<TaskIndex>& before,
                  const std::vector<TaskIndex>& after) {
  ASSERT_GE(after.size(), before.size());
  EXPECT_TRUE(std::equal(before.begin(), before.end(), after.begin()));
  std::vector<TaskIndex> sorted = after;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
  for (std::size_t k = before.size(); k < after.size(); ++k) {
    EXPECT_NE(g.usable[static_cast<std::size_t>(after[k])], 0);
  }
}

TEST(CarriedCriticalSet, AnyStartingSetMatchesTheElementaryLabeling) {
  std::mt19937_64 rng(23);
  int grown = 0;
  int calls = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const Problem p = tiny_problem(seed * 37 + 3, {.max_agents = 2, .max_tasks = 8,
                                                   .fuel = seed % 2 ? FuelModel::path : FuelModel::constant});
    SCOPED_TRACE(p.name());
    const double scale = seed % 3 == 0 ? 5.0 : 60.0;
    std::vector<double> pi(static_cast<std::size_t>(p.num_tasks()));
    for (double& v : pi) v = std::uniform_real_distribution<double>(0, scale)(rng);
    const exact::Deadline deadline(60.0);
    for (AgentIndex i = 0; i < p.num_agents(); ++i) {
      const exact::AgentGraph g = exact::build_agent_graph(p, i);
      // A random starting set over every task of the problem, usable or not.
      exact::CriticalTasks carried;
      for (TaskIndex k = 0; k < p.num_tasks(); ++k) {
        if (rng() % 3 == 0) carried.tasks.push_back(k);
      }
      std::shuffle(carried.tasks.begin(), carried.tasks.end(), rng);
      const double floor = seed % 4 == 0 ? std::uniform_real_distribution<double>(0, 30)(rng) : 0.0;
      const exact::PricingResult oracle = exact::price_elementary(g, pi, floor, 4, deadline, 5'000'000);
      ASSERT_TRUE(oracle.complete);
      const double best = best_of(oracle, floor);
      // Cut short from a carried set: the bound still holds.
      for (const long long budget : {1LL, 7LL}) {
        exact::CriticalTasks copy = carried;
        const exact::PricingResult cut = exact::price(g, pi, floor, 4, deadline, budget, 0, &copy);
        expect_proper_columns(pi, floor, cut);
        EXPECT_GE(std::max(floor, cut.upper_bound), best - tol(best));
        expect_grown(g, carried.tasks, copy.tasks);
      }
      const std::vector<TaskIndex> before = carried.tasks;
      const exact::PricingResult r = exact::price(g, pi, floor, 4, deadline, 5'000'000, 0, &carried);
      ASSERT_TRUE(r.complete);
      expect_proper_columns(pi, floor, r);
      EXPECT_NEAR(best_of(r, floor), best, tol(best));
      EXPECT_NEAR(std::max(floor, r.upper_bound), best, tol(best));
      expect_grown(g, before, carried.tasks);
      grown += carried.tasks.size() > before.size() ? 1 : 0;
      ++calls;
      // The same prices again: the carried set already makes every recorded
      // path elementary, so one pass gives the same best path.
      const std::vector<TaskIndex> kept = carried.tasks;
      const exact::PricingResult again = exact::price(g, pi, floor, 4, deadline, 5'000'000, 0, &carried);
      EXPECT_EQ(again.relaxation_passes, 1);
      EXPECT_EQ(carried.tasks, kept);
      EXPECT_NEAR(best_of(again, floor), best, tol(best));
    }
  }
  // The draw does exercise the growth of the carried set.
  EXPECT_GT(grown, calls / 20);
}

TEST(CarriedCriticalSet, ColumnGenerationCarriesItAcrossRounds) {
  // Converged, the bound is the LP optimum whatever the critical sets: the
  // pricing that carries them agrees with a scan of every column; the sets
  // hold usable tasks once each, and some grow.
  int grown = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Problem p = family_problem(seed % 2 ? instances::Family::uniform : instances::Family::clustered,
                                     3, 11, seed, seed % 3 == 0 ? FuelModel::path : FuelModel::constant,
                                     seed > 3 ? 6 : 0);
    SCOPED_TRACE(p.name());
    const exact::Deadline deadline(60.0);
    auto [graphs, pool] = full_pools(p, deadline);
    const exact::RootResult by_pool = exact::solve_root(p, graphs, {}, &pool, deadline, {});
    std::vector<exact::CriticalTasks> critical;
    exact::RootOptions options;
    options.critical = &critical;
    options.elementary_tasks = 0;  // the relaxation for every agent, small graphs too
    const exact::RootResult carried = exact::solve_root(p, graphs, {}, nullptr, deadline, options);
    ASSERT_TRUE(by_pool.converged);
    ASSERT_TRUE(carried.converged);
    EXPECT_NEAR(carried.bound, by_pool.bound, 1e-6 * std::max(1.0, by_pool.bound));
    ASSERT_EQ(critical.size(), graphs.size());
    long long carried_tasks = 0;
    for (std::size_t i = 0; i < graphs.size(); ++i) {
      expect_grown(graphs[i], {}, critical[i].tasks);
      carried_tasks += static_cast<long long>(critical[i].tasks.size());
    }
    EXPECT_GE(carried.passes, static_cast<long long>(carried.rounds) * p.num_agents());
    grown += carried_tasks > 0 ? 1 : 0;
    // Starting again from the carried sets and the columns found, the bound is the same.
    const exact::RootResult again = exact::solve_root(p, graphs, carried.columns, nullptr, deadline, options);
    ASSERT_TRUE(again.converged);
    EXPECT_NEAR(again.bound, by_pool.bound, 1e-6 * std::max(1.0, by_pool.bound));
    // The default rule (the elementary labeling for these small graphs with
    // long enough routes, the relaxation for the others): the same bound.
    const exact::RootResult by_rule = exact::solve_root(p, graphs, {}, nullptr, deadline, {});
    ASSERT_TRUE(by_rule.converged);
    EXPECT_NEAR(by_rule.bound, by_pool.bound, 1e-6 * std::max(1.0, by_pool.bound));
  }
  EXPECT_GT(grown, 0);
}

}  // namespace
}  // namespace teamtask::testing
