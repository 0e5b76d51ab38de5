// Re-timing with moving legs (docs/timing.md#moving-targets): the chain's
// bounds against an independent intercept, every applicable method feasible,
// dp/lp/ipopt refused, automatic = earliest (proved) or ascent (not proved),
// and zero velocities bit-identical to static tasks.

#include <gtest/gtest.h>

#include <random>

#include "random_scores.hpp"
#include "tests/scoring/moving_reference.hpp"
#include "timing/retime.hpp"

namespace teamtask::timing {
namespace {

using teamtask::testing::ScoreCase;
namespace ref = teamtask::testing::reference;

/// One agent at the origin (speed 2) and tasks along a line in id order;
/// with `moving`, every other task drifts at up to 1.5 m/s; `zero`: (0, 0, 0).
Problem line_problem(const std::vector<ScoreCase>& cases, std::mt19937_64& rng, bool with_return,
                     bool moving, bool zero = false) {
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
    t.duration = 10.0 * u(rng);
    const Point v{1.5 * (u(rng) - 0.5), 1.5 * (u(rng) - 0.5), 0.0};
    if (moving && k % 2 == 0) t.vel = zero ? Point{0, 0, 0} : v;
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

double sum_at(const Problem& p, const std::vector<TaskIndex>& order, const std::vector<double>& times) {
  double s = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) s += reward_at(p.task(order[k]), times[k]);
  return s;
}

TEST(MovingRetime, ChainBoundsMatchAnIndependentIntercept) {
  std::mt19937_64 rng(41);
  int checked = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const Problem p = line_problem(std::vector<ScoreCase>(4, ScoreCase::exponential), rng, trial % 2 == 0, true);
    const auto order = all_in_order(p);
    const auto chain = make_chain(p, 0, order);
    if (!chain) continue;
    ++checked;
    EXPECT_TRUE(chain->has_moving_leg());
    // Lower: the earliest times, walked with the bisection intercept.
    double ready = p.agent(0).avail;
    Point at = p.agent(0).start;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const double want = std::max(p.task(order[k]).start, ref::meet(p, 2.0, at, ready, order[k]));
      EXPECT_NEAR(chain->lower[k], want, 1e-6) << "trial " << trial << " k " << k;
      ready = chain->lower[k] + p.task(order[k]).duration;
      at = ref::position(p, order[k], ready);
    }
    // Upper: the latest times are feasible together, and moving any one of
    // them later by 1e-3 s (within its window) is not.
    EXPECT_TRUE(ref::times_ok(p, 0, order, chain->upper)) << "trial " << trial;
    for (std::size_t k = 0; k < order.size(); ++k) {
      if (chain->upper[k] + 1e-3 > p.task(order[k]).end) continue;
      std::vector<double> later = chain->upper;
      later[k] += 1e-3;
      EXPECT_FALSE(ref::times_ok(p, 0, order, later, 0.0)) << "trial " << trial << " k " << k;
    }
  }
  EXPECT_GT(checked, 30);
}

TEST(MovingRetime, MethodsAreFeasibleAndOnlyEarliestAndAscentApply) {
  std::mt19937_64 rng(43);
  int checked = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const std::vector<ScoreCase> cases{ScoreCase::piecewise, ScoreCase::gaussian_one, ScoreCase::triangular,
                                       ScoreCase::linear_rising};
    const Problem p = line_problem(cases, rng, trial % 3 == 0, true);
    const auto order = all_in_order(p);
    const auto chain = make_chain(p, 0, order);
    if (!chain) continue;
    ++checked;
    for (const RetimeMethod m : {RetimeMethod::dp, RetimeMethod::lp, RetimeMethod::ipopt}) {
      EXPECT_FALSE(applicable(p, *chain, m));
      EXPECT_THROW((void)retime_path(p, 0, order, m), std::invalid_argument);
    }
    const auto earliest = retime_path(p, 0, order, RetimeMethod::earliest);
    const auto ascent = retime_path(p, 0, order, RetimeMethod::ascent);
    const auto automatic = retime_path(p, 0, order);
    for (const Retimed* r : {&*earliest, &*ascent, &*automatic}) {
      EXPECT_TRUE(ref::times_ok(p, 0, order, r->times)) << "trial " << trial << " " << to_string(r->method);
      EXPECT_NEAR(r->reward, sum_at(p, order, r->times), 1e-9 * std::max(1.0, r->reward));
    }
    EXPECT_FALSE(automatic->proved);
    EXPECT_EQ(automatic->method, RetimeMethod::ascent);
    EXPECT_GE(ascent->reward, earliest->reward - 1e-9);
    // make_feasible repairs arbitrary times inside the ranges.
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> times(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      times[k] = chain->lower[k] + (chain->upper[k] - chain->lower[k]) * u(rng);
    }
    detail::make_feasible(*chain, times);
    EXPECT_TRUE(ref::times_ok(p, 0, order, times)) << "trial " << trial;
  }
  EXPECT_GT(checked, 20);
}

TEST(MovingRetime, NonIncreasingRewardsAreProvedAtTheEarliestTimes) {
  std::mt19937_64 rng(47);
  for (int trial = 0; trial < 30; ++trial) {
    const Problem p = line_problem({ScoreCase::exponential, ScoreCase::linear_falling, ScoreCase::exponential},
                                   rng, false, true);
    const auto order = all_in_order(p);
    if (!make_chain(p, 0, order)) continue;
    const auto r = retime_path(p, 0, order);
    EXPECT_EQ(r->method, RetimeMethod::earliest);
    EXPECT_TRUE(r->proved);
    EXPECT_GE(r->reward, retime_path(p, 0, order, RetimeMethod::ascent)->reward - 1e-9);
  }
}

TEST(MovingRetime, ZeroVelocityIsBitIdenticalToStatic) {
  for (int trial = 0; trial < 40; ++trial) {
    std::mt19937_64 a(static_cast<unsigned>(100 + trial)), b(static_cast<unsigned>(100 + trial));
    const std::vector<ScoreCase> cases{ScoreCase::piecewise, ScoreCase::gaussian_one, ScoreCase::piecewise_concave};
    const Problem fixed = line_problem(cases, a, trial % 2 == 0, true, true);
    const Problem plain = line_problem(cases, b, trial % 2 == 0, false);
    const auto order = all_in_order(fixed);
    const auto x = make_chain(fixed, 0, order), y = make_chain(plain, 0, order);
    ASSERT_EQ(x.has_value(), y.has_value());
    if (!x) continue;
    EXPECT_FALSE(x->has_moving_leg());
    EXPECT_EQ(x->lower, y->lower);
    EXPECT_EQ(x->upper, y->upper);
    EXPECT_EQ(x->gap, y->gap);
    for (const RetimeMethod m : {RetimeMethod::automatic, RetimeMethod::earliest, RetimeMethod::ascent,
                                 RetimeMethod::dp, RetimeMethod::ipopt}) {
      if (!applicable(plain, *y, m)) continue;
      const auto r = retime_path(fixed, 0, order, m), s = retime_path(plain, 0, order, m);
      EXPECT_EQ(r->times, s->times) << to_string(m);
      EXPECT_EQ(r->reward, s->reward) << to_string(m);
    }
  }
}

}  // namespace
}  // namespace teamtask::timing
