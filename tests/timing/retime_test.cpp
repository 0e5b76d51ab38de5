// Path re-timing (timing/retime.hpp): every method returns feasible times
// whose reward it reports; the exact DP is never beaten by a grid search, by
// coordinate ascent or by the earliest times; DP, the Clp LP and Ipopt agree
// on concave piecewise-linear paths; earliest times are proved optimal for
// non-increasing rewards.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "random_scores.hpp"
#include "timing/retime.hpp"

namespace teamtask::timing {
namespace {

using teamtask::testing::ScoreCase;

/// One agent at the origin (speed 2, avail 0, optional return deadline) and
/// m tasks along a line with overlapping windows, visited in id order.
Problem line_problem(const std::vector<ScoreCase>& cases, std::mt19937_64& rng, bool with_return) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Problem::Data d;
  d.name = "line";
  d.max_bundle = static_cast<int>(cases.size());
  d.agents = {Agent{.id = 0, .type = "a", .velocity = 2.0}};
  double t0 = 0.0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const double start = t0 + 40.0 * u(rng);
    const double end = start + 50.0 + 200.0 * u(rng);
    Task t = teamtask::testing::random_task(cases[k], rng, start, end);
    t.id = static_cast<int>(k);
    t.pos = Point{.x = 30.0 * static_cast<double>(k + 1) * u(rng), .y = 20.0 * u(rng), .z = 0.0};
    d.tasks.push_back(t);
    t0 = start + 30.0;
  }
  if (with_return) d.agents[0].return_by = t0 + 400.0;
  return Problem(std::move(d));
}

std::vector<TaskIndex> all_in_order(const Problem& p) {
  std::vector<TaskIndex> order(static_cast<std::size_t>(p.num_tasks()));
  for (int k = 0; k < p.num_tasks(); ++k) order[static_cast<std::size_t>(k)] = k;
  return order;
}

/// docs/spec.md §2's constraints, checked from scratch with the 1e-6 tolerance.
bool feasible(const Problem& p, const std::vector<TaskIndex>& order, const std::vector<double>& times) {
  const Agent& a = p.agent(0);
  double ready = a.avail;
  Point at = a.start;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Task& t = p.task(order[k]);
    if (times[k] < ready + p.distance(at, t.pos) / a.velocity - 1e-6) return false;
    if (times[k] < t.start - 1e-6 || times[k] > t.end + 1e-6) return false;
    ready = times[k] + t.duration;
    at = t.pos;
  }
  return !a.return_by || ready + p.distance(at, a.home()) / a.velocity <= *a.return_by + 1e-6;
}

double sum_at(const Problem& p, const std::vector<TaskIndex>& order, const std::vector<double>& times) {
  double s = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) s += reward_at(p.task(order[k]), times[k]);
  return s;
}

/// Best total over a grid of each position's feasible range (n points each).
double grid_max(const Problem& p, const Chain& c, int n) {
  const int m = c.size();
  std::vector<double> times(static_cast<std::size_t>(m));
  double best = -1.0;
  std::function<void(int, double)> walk = [&](int k, double earliest) {
    if (k == m) {
      best = std::max(best, sum_at(p, c.tasks, times));
      return;
    }
    const double lo = std::max(c.lower[k], earliest);
    const double hi = c.upper[k];
    if (lo > hi + 1e-9) return;
    for (int s = 0; s <= n; ++s) {
      times[static_cast<std::size_t>(k)] = lo + (hi - lo) * s / n;
      walk(k + 1, times[static_cast<std::size_t>(k)] + (k + 1 < m ? c.gap[k] : 0.0));
    }
  };
  walk(0, c.lower[0]);
  return best;
}

double tol(double r) { return 1e-6 * std::max(1.0, std::abs(r)); }

void expect_sound(const Problem& p, const std::vector<TaskIndex>& order, const Retimed& r) {
  EXPECT_TRUE(feasible(p, order, r.times)) << to_string(r.method);
  EXPECT_NEAR(r.reward, sum_at(p, order, r.times), 1e-9 * std::max(1.0, r.reward)) << to_string(r.method);
}

TEST(Retime, DynamicProgrammeIsNeverBeatenOnPiecewiseLinearPaths) {
  std::mt19937_64 rng(11);
  int checked = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const int m = 2 + trial % 2;
    std::vector<ScoreCase> cases;
    for (int k = 0; k < m; ++k) {
      const ScoreCase options[] = {ScoreCase::piecewise, ScoreCase::triangular, ScoreCase::linear_rising,
                                   ScoreCase::linear_falling};
      cases.push_back(options[(trial + 3 * k) % 4]);
    }
    const Problem p = line_problem(cases, rng, trial % 3 == 0);
    const auto order = all_in_order(p);
    const auto chain = make_chain(p, 0, order);
    if (!chain) continue;
    ++checked;
    const auto dp = retime_path(p, 0, order, RetimeMethod::dp);
    ASSERT_TRUE(dp.has_value());
    EXPECT_TRUE(dp->proved);
    expect_sound(p, order, *dp);
    EXPECT_GE(dp->reward, grid_max(p, *chain, m == 2 ? 400 : 60) - tol(dp->reward)) << "trial " << trial;
    EXPECT_GE(dp->reward, retime_path(p, 0, order, RetimeMethod::ascent)->reward - tol(dp->reward));
    EXPECT_GE(dp->reward, retime_path(p, 0, order, RetimeMethod::earliest)->reward - tol(dp->reward));
    const auto automatic = retime_path(p, 0, order);
    EXPECT_TRUE(automatic->proved);
    EXPECT_NEAR(automatic->reward, dp->reward, tol(dp->reward));
  }
  EXPECT_GT(checked, 60);
}

TEST(Retime, DpLpAndIpoptAgreeOnConcavePaths) {
  std::mt19937_64 rng(23);
  int checked = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int m = 1 + trial % 5;
    const Problem p = line_problem(std::vector<ScoreCase>(static_cast<std::size_t>(m), ScoreCase::piecewise_concave),
                                   rng, trial % 2 == 0);
    const auto order = all_in_order(p);
    if (!make_chain(p, 0, order)) continue;
    ++checked;
    const auto dp = retime_path(p, 0, order, RetimeMethod::dp);
    const auto lp = retime_path(p, 0, order, RetimeMethod::lp);
    const auto ip = retime_path(p, 0, order, RetimeMethod::ipopt);
    for (const Retimed* r : {&*dp, &*lp, &*ip}) expect_sound(p, order, *r);
    EXPECT_NEAR(lp->reward, dp->reward, tol(dp->reward)) << "trial " << trial;
    EXPECT_NEAR(ip->reward, dp->reward, tol(dp->reward)) << "trial " << trial;
  }
  EXPECT_GT(checked, 30);
}

TEST(Retime, EarliestTimesAreProvedForNonIncreasingRewards) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    const Problem p = line_problem({ScoreCase::exponential, ScoreCase::linear_falling, ScoreCase::exponential}, rng,
                                   false);
    const auto order = all_in_order(p);
    if (!make_chain(p, 0, order)) continue;
    const auto r = retime_path(p, 0, order);
    EXPECT_EQ(r->method, RetimeMethod::earliest);
    EXPECT_TRUE(r->proved);
    expect_sound(p, order, *r);
    EXPECT_GE(r->reward, retime_path(p, 0, order, RetimeMethod::ascent)->reward - tol(r->reward));
  }
}

TEST(Retime, SmoothPathsUseIpoptAndAscentUnproved) {
  std::mt19937_64 rng(31);
  int checked = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Problem p = line_problem({ScoreCase::gaussian_one, ScoreCase::gaussian_several, ScoreCase::exponential},
                                   rng, trial % 2 == 1);
    const auto order = all_in_order(p);
    const auto chain = make_chain(p, 0, order);
    if (!chain) continue;
    ++checked;
    const auto ascent = retime_path(p, 0, order, RetimeMethod::ascent);
    const auto ip = retime_path(p, 0, order, RetimeMethod::ipopt, ascent->times);
    const auto automatic = retime_path(p, 0, order);
    for (const Retimed* r : {&*ascent, &*ip, &*automatic}) expect_sound(p, order, *r);
    EXPECT_FALSE(automatic->proved);
    EXPECT_GE(automatic->reward, ascent->reward - tol(ascent->reward));
    EXPECT_GE(automatic->reward, grid_max(p, *chain, 40) - 0.05 * automatic->reward) << "trial " << trial;
  }
  EXPECT_GT(checked, 15);
}

TEST(Retime, InfeasibleOrdersAndInapplicableMethods) {
  Problem::Data d;
  d.name = "x";
  d.agents = {Agent{.id = 0, .type = "a", .velocity = 1.0}};
  d.tasks = {Task{.id = 0, .type = "t", .value = 1.0, .start = 0.0, .end = 5.0, .pos = {100.0, 0.0, 0.0}},
             Task{.id = 1, .type = "t", .value = 1.0, .start = 0.0, .end = 500.0, .pos = {1.0, 0.0, 0.0},
                  .score = {.kind = ScoreFunction::Kind::revisit, .peaks = {{.time = 50.0, .width = 5.0}}}}};
  d.max_bundle = 2;
  const Problem p(std::move(d));
  EXPECT_FALSE(retime_path(p, 0, std::vector<TaskIndex>{0}).has_value());  // 100 m away, window ends at 5 s
  EXPECT_THROW((void)retime_path(p, 0, std::vector<TaskIndex>{1}, RetimeMethod::dp), std::invalid_argument);
  EXPECT_FALSE(retime_path(p, 0, std::vector<TaskIndex>{1}, RetimeMethod::earliest)->proved);
  const auto r = retime_path(p, 0, std::vector<TaskIndex>{1});
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->times[0], 50.0, 1e-6);
}

}  // namespace
}  // namespace teamtask::timing
