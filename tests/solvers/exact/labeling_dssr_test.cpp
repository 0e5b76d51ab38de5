// The pricing by decremental state-space relaxation (labeling_dssr.cpp)
// against the elementary labeling it replaced (price_elementary, the
// oracle) and the full enumeration: the same best adjusted score on random
// instances and duals (static, re-timed rewards, moving targets, both fuel
// models), elementary columns only, bounds that stay valid when cut short,
// and the same converged root bound as a column generation over the full
// column pool.

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "solvers/exact/column_generation.hpp"
#include "solvers/exact/labeling.hpp"
#include "solvers/exact/labeling_relaxed.hpp"
#include "full_pools.hpp"
#include "tiny.hpp"

namespace teamtask::testing {
namespace {

double tol(double z) { return 1e-9 * std::max(1.0, std::abs(z)); }

/// Best adjusted score over enumerate()'s columns (the brute force over task
/// sets), or 0 for the empty path.
double enumerated_best(const exact::AgentGraph& g, const std::vector<double>& pi) {
  const exact::Deadline deadline(60.0);
  const exact::EnumerationResult all =
      exact::enumerate(g, pi, -std::numeric_limits<double>::infinity(), deadline, 5'000'000);
  EXPECT_TRUE(all.complete);
  double best = 0.0;
  for (const exact::Column& c : all.columns) {
    double a = c.optimistic;
    for (const TaskIndex j : c.order) a -= pi[static_cast<std::size_t>(j)];
    best = std::max(best, a);
  }
  return best;
}

/// Every column is elementary, scores its `adjusted`, beats the floor, and
/// they come best first.
void expect_proper_columns(const exact::AgentGraph& g, const std::vector<double>& pi, double floor,
                           const exact::PricingResult& r) {
  ASSERT_EQ(r.columns.size(), r.adjusted.size());
  for (std::size_t c = 0; c < r.columns.size(); ++c) {
    std::vector<TaskIndex> set = r.columns[c].order;
    std::sort(set.begin(), set.end());
    EXPECT_EQ(std::adjacent_find(set.begin(), set.end()), set.end()) << "a task twice in a column";
    EXPECT_LE(static_cast<int>(set.size()), g.max_bundle);
    double a = r.columns[c].optimistic;
    for (const TaskIndex j : r.columns[c].order) a -= pi[static_cast<std::size_t>(j)];
    EXPECT_NEAR(a, r.adjusted[c], 1e-6 * std::max(1.0, std::abs(a)));
    EXPECT_GT(r.adjusted[c], floor);
    if (c > 0) {
      EXPECT_GE(r.adjusted[c - 1], r.adjusted[c]);
    }
  }
}

struct Comparison {
  int passes = 0;              ///< relaxation passes price() needed
  bool cyclic_optimum = false;  ///< with no critical task the best path repeats a task and beats every elementary one
};

/// price() against price_elementary() and, when `oracle` is finite, the
/// enumeration's best; cut-short variants keep a valid bound.
Comparison compare(const exact::AgentGraph& g, const std::vector<double>& pi, double floor, double oracle) {
  const exact::Deadline deadline(60.0);
  const exact::PricingResult old = exact::price_elementary(g, pi, floor, 4, deadline, 5'000'000);
  const exact::PricingResult r = exact::price(g, pi, floor, 4, deadline, 5'000'000);
  EXPECT_TRUE(old.complete);
  EXPECT_TRUE(r.complete);
  expect_proper_columns(g, pi, floor, r);
  const double best_old = old.columns.empty() ? floor : old.adjusted.front();
  const double best_new = r.columns.empty() ? floor : r.adjusted.front();
  EXPECT_NEAR(best_new, best_old, tol(best_old));
  // Complete: the bound is the best path (or no path beats the floor).
  EXPECT_NEAR(std::max(floor, r.upper_bound), best_new, tol(best_new));
  if (std::isfinite(oracle)) {
    EXPECT_NEAR(std::max(floor, best_new), std::max(floor, oracle), tol(oracle));
  }
  // Cut short by a beam of 2 labels per level or a small label budget: a
  // heuristic, with a bound that still holds.
  for (const exact::PricingResult& cut : {exact::price(g, pi, floor, 4, deadline, 5'000'000, 2),
                                          exact::price(g, pi, floor, 4, deadline, 7),
                                          exact::price(g, pi, floor, 4, deadline, 1)}) {
    expect_proper_columns(g, pi, floor, cut);
    EXPECT_GE(std::max(floor, cut.upper_bound), best_old - tol(best_old));
    if (!cut.columns.empty()) {
      EXPECT_LE(cut.adjusted.front(), best_old + tol(best_old));
    }
  }
  // The first pass (no critical task) alone: its bound holds, and says
  // whether the relaxed optimum was a cycle.
  const exact::detail::RelaxedPricing first = exact::detail::price_relaxed(
      g, pi, floor, 4, deadline, 5'000'000, 0, exact::detail::CriticalSet::none(g));
  EXPECT_GE(std::max(floor, first.result.upper_bound), best_old - tol(best_old));
  return {r.relaxation_passes, first.result.upper_bound > best_old + 1e-6 * std::max(1.0, std::abs(best_old))};
}

TEST(LabelingDssr, TinyInstancesMatchTheElementaryLabeling) {
  std::mt19937_64 rng(11);
  int relaxed = 0;
  int cyclic = 0;
  int agents = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const Problem p = tiny_problem(seed * 29 + 7, {.max_agents = 2, .max_tasks = 8,
                                                   .fuel = seed % 2 ? FuelModel::path : FuelModel::constant});
    SCOPED_TRACE(p.name());
    // Low prices leave long, cycling relaxed paths; high ones short paths.
    const double scale = seed % 3 == 0 ? 5.0 : 60.0;
    std::vector<double> pi(static_cast<std::size_t>(p.num_tasks()));
    for (double& v : pi) v = std::uniform_real_distribution<double>(0, scale)(rng);
    for (AgentIndex i = 0; i < p.num_agents(); ++i) {
      const exact::AgentGraph g = exact::build_agent_graph(p, i);
      const double floor = seed % 4 == 0 ? std::uniform_real_distribution<double>(0, 30)(rng) : 0.0;
      const Comparison c = compare(g, pi, floor, enumerated_best(g, pi));
      relaxed += c.passes > 1 ? 1 : 0;
      cyclic += c.cyclic_optimum ? 1 : 0;
      ++agents;
    }
  }
  // The relaxation needed more than one pass, and its first optimum was a
  // cycle (repaired by the later passes), on a fair share of them.
  EXPECT_GT(relaxed, agents / 10);
  EXPECT_GT(cyclic, agents / 20);
}

TEST(LabelingDssr, RetimedRewardsMatchTheElementaryLabeling) {
  std::mt19937_64 rng(13);
  for (std::uint64_t seed = 1; seed <= 90; ++seed) {
    const Problem p = with_scores(tiny_problem(seed * 31 + 5, {.max_agents = 2, .max_tasks = 7,
                                                               .fuel = seed % 2 ? FuelModel::path : FuelModel::constant}),
                                  seed % 3 == 0 ? ScoreMix::mixed
                                                : (seed % 3 == 1 ? ScoreMix::triangular_two : ScoreMix::linear_rising),
                                  seed);
    SCOPED_TRACE(p.name());
    std::vector<double> pi(static_cast<std::size_t>(p.num_tasks()));
    for (double& v : pi) v = std::uniform_real_distribution<double>(0, seed % 2 ? 5.0 : 40.0)(rng);
    for (AgentIndex i = 0; i < p.num_agents(); ++i) {
      const exact::AgentGraph g = exact::build_agent_graph(p, i);
      compare(g, pi, 0.0, enumerated_best(g, pi));
    }
  }
}

TEST(LabelingDssr, FamilyInstancesMatchTheElementaryLabeling) {
  // Larger graphs (no enumeration oracle): uniform and tight windows, L_t 4
  // and 6, moving targets, prices from small to large.
  std::mt19937_64 rng(17);
  int relaxed = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    instances::GeneratorOptions o{.family = seed % 2 ? instances::Family::uniform : instances::Family::tight_windows,
                                  .agents = 3, .tasks = seed <= 4 ? 25 : 18, .seed = seed,
                                  .fuel_model = seed % 3 == 0 ? FuelModel::path : FuelModel::constant};
    if (seed > 4) o.max_bundle = 6;
    if (seed % 4 == 1) {
      o.moving = 0.5;
      o.fuel_model = FuelModel::constant;
    }
    const Problem p = instances::generate(o);
    SCOPED_TRACE(p.name());
    double top = 0.0;
    for (TaskIndex j = 0; j < p.num_tasks(); ++j) top = std::max(top, p.task(j).value);
    for (const double share : {0.0, 0.05, 0.3}) {
      std::vector<double> pi(static_cast<std::size_t>(p.num_tasks()));
      for (double& v : pi) v = std::uniform_real_distribution<double>(0, share * top)(rng);
      for (AgentIndex i = 0; i < p.num_agents(); ++i) {
        const exact::AgentGraph g = exact::build_agent_graph(p, i);
        relaxed += compare(g, pi, 0.0, std::numeric_limits<double>::quiet_NaN()).cyclic_optimum ? 1 : 0;
      }
    }
  }
  EXPECT_GT(relaxed, 0);
}

TEST(LabelingDssr, CycleOfTheRelaxationIsRepaired) {
  // Two close tasks with wide windows: with no critical task the best relaxed
  // path alternates between them (a b a b); the pricing must add both to the
  // critical set and return the elementary best, a then b.
  Problem::Data d{.name = "cycle", .max_bundle = 4, .fuel_model = FuelModel::constant};
  d.agents.push_back(Agent{.id = 1, .type = "quad", .start = {0, 0, 0}, .velocity = 10, .fuel = 0.0});
  d.tasks.push_back(Task{.id = 1, .type = "track", .value = 100, .start = 0, .end = 1000,
                         .duration = 0, .pos = {10, 0, 0}, .discount = 0.0});
  d.tasks.push_back(Task{.id = 2, .type = "track", .value = 50, .start = 0, .end = 1000,
                         .duration = 0, .pos = {20, 0, 0}, .discount = 0.0});
  const Problem p(std::move(d));
  const exact::AgentGraph g = exact::build_agent_graph(p, 0);
  const std::vector<double> pi = {10.0, 5.0};
  const exact::Deadline deadline(60.0);
  const exact::PricingResult r = exact::price(g, pi, 0.0, 4, deadline, 1'000'000);
  ASSERT_TRUE(r.complete);
  ASSERT_FALSE(r.columns.empty());
  EXPECT_GE(r.relaxation_passes, 2);
  EXPECT_EQ(r.critical_tasks, 2);
  EXPECT_NEAR(r.adjusted.front(), 135.0, 1e-9);
  EXPECT_NEAR(r.upper_bound, 135.0, 1e-9);
  EXPECT_EQ(r.columns.front().order, (std::vector<TaskIndex>{0, 1}));
  // Stopped after the first pass (label budget), the bound is the relaxed
  // one: at least the elementary best.
  const exact::PricingResult cut = exact::price(g, pi, 0.0, 4, deadline, r.labels - 1);
  EXPECT_FALSE(cut.complete);
  EXPECT_GE(cut.upper_bound, 135.0 - 1e-9);
  expect_proper_columns(g, pi, 0.0, cut);
}

TEST(LabelingDssr, RootBoundEqualsTheFullPoolBound) {
  // Converged, the column generation's bound is the LP optimum, whatever
  // the pricing: the relaxation's pricing and a scan of every column agree.
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Problem p = family_problem(seed % 2 ? instances::Family::uniform : instances::Family::clustered,
                                     3, 11, seed, seed % 3 == 0 ? FuelModel::path : FuelModel::constant);
    SCOPED_TRACE(p.name());
    const exact::Deadline deadline(60.0);
    auto [graphs, pool] = full_pools(p, deadline);
    const exact::RootResult by_pool = exact::solve_root(p, graphs, {}, &pool, deadline, {});
    // Every agent by the relaxation (these graphs are small enough for the
    // elementary labeling's rule, RootOptions::elementary_tasks).
    const exact::RootResult by_pricing =
        exact::solve_root(p, graphs, {}, nullptr, deadline, {.elementary_tasks = 0});
    ASSERT_TRUE(by_pool.converged);
    ASSERT_TRUE(by_pricing.converged);
    EXPECT_NEAR(by_pricing.bound, by_pool.bound, 1e-6 * std::max(1.0, by_pool.bound));
  }
}

}  // namespace
}  // namespace teamtask::testing
