// The time-resource completion bound (labeling_time_bound.hpp): on random
// long-route instances (L_t = N_t, a tight horizon: the OPTW shape where it
// prunes) of every kind the exact solver accepts (both fuel models, return
// deadlines, rounded distances, re-timed rewards, moving targets):
// - the knapsack bound of every label is at least the best elementary
//   completion found by brute force, and it is tighter than the count bound
//   on a fair share of labels;
// - price() and price_elementary() with the bound find the same best path
//   and value as the elementary labeling without it and the enumeration;
// - exact == brute force.

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "brute_force.hpp"
#include "moving_oracle.hpp"
#include "solvers/exact/exact.hpp"
#include "solvers/exact/labeling.hpp"
#include "solvers/exact/labeling_detail.hpp"
#include "solvers/exact/labeling_relaxed.hpp"
#include "solvers/exact/labeling_time_bound.hpp"
#include "tiny.hpp"

namespace teamtask::testing {
namespace {

double tol(double z) { return 1e-9 * std::max(1.0, std::abs(z)); }

struct LongRoutes {
  int min_tasks = 5;
  int max_tasks = 8;
  int max_agents = 1;
  FuelModel fuel = FuelModel::constant;
  bool moving = false;  ///< half the tasks move (constant fuel only)
};

/// Agents with routes as long as the task list (L_t = N_t) and a horizon
/// (return deadline or window ends) that only a few tasks fit in: the
/// knapsack's shape. Windows, durations, discounts, fuel, separate end
/// depots, floored distances as in tiny_problem.
Problem long_route_problem(std::uint64_t seed, const LongRoutes& o) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto integer = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const int nt = integer(o.min_tasks, o.max_tasks);
  Problem::Data d{.name = "long-" + std::to_string(seed), .max_bundle = nt, .fuel_model = o.fuel};
  const int na = integer(1, o.max_agents);
  for (int i = 0; i < na; ++i) {
    Agent a{.id = 10 + 3 * i,
            .type = "quad",
            .avail = integer(0, 3) == 0 ? uniform(0, 10) : 0.0,
            .start = {uniform(0, 40), uniform(0, 40), 0},
            .velocity = uniform(1, 3),
            .fuel = integer(0, 2) == 0 ? 0.0 : uniform(0, 0.3)};
    if (integer(0, 3) != 0) a.return_by = uniform(30, 90);
    if (a.return_by && integer(0, 2) == 0) a.return_to = Point{uniform(0, 40), uniform(0, 40), 0};
    d.agents.push_back(a);
  }
  for (int j = 0; j < nt; ++j) {
    const double start = integer(0, 1) == 0 ? 0.0 : uniform(0, 60);
    Task t{.id = 5 * j + 1,
           .type = "quad",
           .value = uniform(5, 100),
           .start = start,
           .end = start + uniform(0, 80),
           .duration = integer(0, 3) == 0 ? 0.0 : uniform(0, 12),
           .pos = {uniform(0, 40), uniform(0, 40), 0},
           .discount = integer(0, 2) == 0 ? 0.0 : uniform(0, 0.03)};
    if (o.moving && j % 2 == 0) {
      const double heading = uniform(0, 6.283185307179586);
      const double speed = uniform(0.1, 0.5);
      t.vel = Point{speed * std::cos(heading), speed * std::sin(heading), 0};
    }
    d.tasks.push_back(t);
  }
  if (!o.moving && integer(0, 3) == 0) d.distance = DistanceRule{.round = Rounding::floor, .decimals = 1};
  return Problem(std::move(d));
}

/// The instances of the tests: static (both fuel models), re-timed rewards,
/// moving targets.
std::vector<Problem> cases(std::uint64_t count, int max_agents, int max_tasks) {
  std::vector<Problem> out;
  for (std::uint64_t seed = 1; seed <= count; ++seed) {
    const LongRoutes o{.max_tasks = max_tasks, .max_agents = max_agents,
                       .fuel = seed % 2 == 0 ? FuelModel::path : FuelModel::constant};
    switch (seed % 4) {
      case 0:
      case 1: out.push_back(long_route_problem(seed, o)); break;
      case 2:
        out.push_back(with_scores(long_route_problem(seed, o),
                                  seed % 8 == 2 ? ScoreMix::linear_rising : ScoreMix::triangular_two, seed));
        break;
      default: {
        LongRoutes m = o;
        m.fuel = FuelModel::constant;
        m.moving = true;
        out.push_back(long_route_problem(seed, m));
      }
    }
  }
  return out;
}

/// Best adjusted gain over every elementary feasible completion of `from`
/// (tasks not on its path) that closes, minus from.adjusted; -inf when none.
double best_completion(const exact::AgentGraph& g, const std::vector<double>& pi,
                       const exact::detail::Label& from, std::vector<char>& on_path) {
  double best = -std::numeric_limits<double>::infinity();
  if (exact::detail::can_close(g, from)) best = -exact::detail::closing_fuel(g, from);
  if (from.count >= g.max_bundle) return best;
  for (const TaskIndex k : g.tasks) {
    if (on_path[static_cast<std::size_t>(k)] != 0) continue;
    exact::detail::Label next;
    if (!exact::detail::extend(g, pi, &from, 0, k, next)) continue;
    on_path[static_cast<std::size_t>(k)] = 1;
    const double rest = best_completion(g, pi, next, on_path);
    on_path[static_cast<std::size_t>(k)] = 0;
    best = std::max(best, next.adjusted - from.adjusted + rest);
  }
  return best;
}

struct BoundCounts {
  int labels = 0;
  int tighter = 0;  ///< knapsack below the count bound
};

/// Every label of every feasible path (depth-first from the start): the
/// knapsack bound >= its best completion.
void check_labels(const exact::AgentGraph& g, const std::vector<double>& pi, const exact::detail::TimeKnapsack& kn,
                  const exact::detail::Label* from, std::vector<char>& on_path, BoundCounts& counts) {
  for (const TaskIndex k : g.tasks) {
    if (on_path[static_cast<std::size_t>(k)] != 0) continue;
    exact::detail::Label l;
    if (!exact::detail::extend(g, pi, from, 0, k, l)) continue;
    on_path[static_cast<std::size_t>(k)] = 1;
    const double best = best_completion(g, pi, l, on_path);
    const double bound = kn.bound(l.ready, [&](TaskIndex m) { return on_path[static_cast<std::size_t>(m)] == 0; });
    EXPECT_GE(bound, 0.0);
    if (std::isfinite(best)) {
      EXPECT_GE(bound, best - tol(best)) << "path of " << l.count << " tasks ending at task " << k;
    }
    // The count bound: the L_t - count largest open static gains.
    std::vector<double> gains;
    for (const auto& item : kn.items()) {
      if (on_path[static_cast<std::size_t>(item.task)] == 0) gains.push_back(item.gain);
    }
    const double count_bound = exact::detail::top_sum(gains, g.max_bundle - l.count);
    // Stopped at the count bound, as the pricing calls it: still a bound.
    const double capped =
        kn.bound(l.ready, [&](TaskIndex m) { return on_path[static_cast<std::size_t>(m)] == 0; }, count_bound);
    if (std::isfinite(best)) {
      EXPECT_GE(std::min(count_bound, capped), best - tol(best));
    }
    ++counts.labels;
    counts.tighter += bound < count_bound - 1e-9 ? 1 : 0;
    if (l.count < g.max_bundle) check_labels(g, pi, kn, &l, on_path, counts);
    on_path[static_cast<std::size_t>(k)] = 0;
  }
}

TEST(LabelingTimeBound, KnapsackBoundsEveryElementaryCompletion) {
  std::mt19937_64 rng(5);
  BoundCounts counts;
  for (const Problem& p : cases(80, 1, 7)) {
    SCOPED_TRACE(p.name());
    std::vector<double> pi(static_cast<std::size_t>(p.num_tasks()));
    for (double& v : pi) v = std::uniform_real_distribution<double>(0, 20)(rng);
    const exact::AgentGraph g = exact::build_agent_graph(p, 0);
    const exact::detail::TimeKnapsack kn(g, pi);
    std::vector<char> on_path(static_cast<std::size_t>(p.num_tasks()), 0);
    check_labels(g, pi, kn, nullptr, on_path, counts);
  }
  EXPECT_GT(counts.labels, 1000);
  // Not a bound that never binds: below the count bound on a fair share.
  EXPECT_GT(counts.tighter, counts.labels / 10);
}

TEST(LabelingTimeBound, ItemsHorizonAndCutItemByHand) {
  // Tasks a (10 m out) and b (20 m out) on a line, durations 10, speed 1,
  // home by 60: each weighs 10 (the leg from the other) + 10; the latest
  // finish is 60 - 10 (the shorter way home, from a).
  Problem::Data d{.name = "two", .max_bundle = 2, .fuel_model = FuelModel::constant};
  d.agents.push_back(Agent{.id = 1, .type = "quad", .start = {0, 0, 0}, .velocity = 1, .fuel = 0.0,
                           .return_by = 60.0});
  d.tasks.push_back(Task{.id = 1, .type = "quad", .value = 30, .start = 0, .end = 100, .duration = 10,
                         .pos = {10, 0, 0}, .discount = 0.0});
  d.tasks.push_back(Task{.id = 2, .type = "quad", .value = 50, .start = 0, .end = 100, .duration = 10,
                         .pos = {20, 0, 0}, .discount = 0.0});
  const Problem p(std::move(d));
  const exact::AgentGraph g = exact::build_agent_graph(p, 0);
  const std::vector<double> pi = {0.0, 5.0};
  const exact::detail::TimeKnapsack kn(g, pi);
  ASSERT_EQ(kn.items().size(), 2U);
  EXPECT_EQ(kn.items().front().task, 1);  // 45 / 20 before 30 / 20
  EXPECT_NEAR(kn.items().front().weight, 20.0, 1e-12);
  EXPECT_NEAR(kn.items().back().weight, 20.0, 1e-12);
  EXPECT_NEAR(kn.horizon(), 50.0, 1e-5);
  const auto only_b = [](TaskIndex m) { return m == 1; };
  EXPECT_NEAR(kn.bound(20.0, only_b), 45.0, 1e-9);      // a done at 20: b fits (20 <= 30)
  EXPECT_NEAR(kn.bound(40.0, only_b), 45.0 / 2, 1e-5);  // room 10 of 20: half of b
  EXPECT_EQ(kn.bound(55.0, only_b), 0.0);               // past the horizon
  const auto both = [](TaskIndex) { return true; };
  EXPECT_NEAR(kn.bound(0.0, both), 75.0, 1e-9);                         // both fit (40 <= 50)
  EXPECT_NEAR(kn.bound(20.0, both), 45.0 + 30.0 * (10.0 / 20.0), 1e-5);  // b whole, half of a
  EXPECT_NEAR(kn.bound(20.0, both, 40.0), 45.0, 1e-9);  // stopped once the sum reaches 40
}

TEST(LabelingTimeBound, PricingMatchesTheElementaryLabelingWithoutIt) {
  // Up to 16 tasks (no brute force: the oracle is the elementary labeling
  // without the time bound). Floors as the column generation sets them:
  // 0, and near the best path (OPTW's convexity dual is the incumbent's
  // value), where the bound prunes.
  std::mt19937_64 rng(7);
  long long with_bound = 0;
  long long without = 0;
  for (const Problem& p : cases(120, 2, 16)) {
    SCOPED_TRACE(p.name());
    const exact::Deadline deadline(60.0);
    for (const double scale : {0.0, 10.0}) {
      std::vector<double> pi(static_cast<std::size_t>(p.num_tasks()));
      for (double& v : pi) v = std::uniform_real_distribution<double>(0, scale)(rng);
      for (AgentIndex i = 0; i < p.num_agents(); ++i) {
        const exact::AgentGraph g = exact::build_agent_graph(p, i);
        const auto oracle = [&](double floor) {
          // Every task critical, no time bound.
          return exact::detail::price_relaxed(g, pi, floor, 4, deadline, 5'000'000, 0,
                                              exact::detail::CriticalSet::all(g), nullptr, false).result;
        };
        const exact::PricingResult top = oracle(0.0);
        ASSERT_TRUE(top.complete);
        const double best_path = top.columns.empty() ? 0.0 : top.adjusted.front();
        for (const double floor : {0.0, 0.9 * best_path, best_path - 1e-3}) {
          const exact::PricingResult want_r = oracle(floor);
          const exact::PricingResult elementary = exact::price_elementary(g, pi, floor, 4, deadline, 5'000'000);
          const exact::PricingResult relaxed = exact::price(g, pi, floor, 4, deadline, 5'000'000);
          ASSERT_TRUE(want_r.complete);
          ASSERT_TRUE(elementary.complete);
          ASSERT_TRUE(relaxed.complete);
          const auto best = [&](const exact::PricingResult& r) { return r.columns.empty() ? floor : r.adjusted.front(); };
          const double want = best(want_r);
          EXPECT_NEAR(best(elementary), want, tol(want));
          EXPECT_NEAR(best(relaxed), want, tol(want));
          EXPECT_NEAR(std::max(floor, elementary.upper_bound), want, tol(want));
          EXPECT_NEAR(std::max(floor, relaxed.upper_bound), want, tol(want));
          // The same best path, when it is unique among the oracle's columns.
          if (want_r.columns.size() == 1 || (want_r.columns.size() > 1 && want_r.adjusted[1] < want - 1e-6)) {
            ASSERT_FALSE(elementary.columns.empty());
            ASSERT_FALSE(relaxed.columns.empty());
            EXPECT_EQ(elementary.columns.front().order, want_r.columns.front().order);
            EXPECT_EQ(relaxed.columns.front().order, want_r.columns.front().order);
          }
          with_bound += elementary.labels;
          without += want_r.labels;
        }
      }
    }
  }
  // The bound prunes on these instances (printed for the docs' record).
  std::printf("labels: %lld with the time bound, %lld without\n", with_bound, without);
  EXPECT_LT(with_bound, without);
}

TEST(LabelingTimeBound, ExactEqualsBruteForceOnLongRoutes) {
  for (const Problem& p : cases(48, 2, 7)) {
    SCOPED_TRACE(p.name());
    const bool moving = p.has_moving_tasks();
    const double optimum = moving ? moving::brute_force(p) : brute_force(p).objective;
    for (const long long enumeration : {100000LL, 0LL}) {  // full pool, then pricing + gap enumeration
      const Solution s = exact::solve(p, {.time_limit_s = 30.0, .enumeration_budget = enumeration});
      ASSERT_EQ(s.status, Status::optimal);
      EXPECT_NEAR(s.objective, optimum, 1e-6 * std::max(1.0, optimum));
      ASSERT_TRUE(s.bound.has_value());
      EXPECT_GE(*s.bound, optimum - 1e-6 * std::max(1.0, optimum));
      EXPECT_EQ(violation(p, s), "");
      if (moving) {
        EXPECT_EQ(moving::check(p, s), "");
      }
    }
  }
}

}  // namespace
}  // namespace teamtask::testing
