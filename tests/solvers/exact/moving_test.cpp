// Moving targets (docs/spec.md §4, docs/exact.md "Moving targets"): exact,
// lp-bound and assignment against an independent brute force
// (moving_oracle.cpp: its own intercepts by bisection, earliest times, every
// assignment and order) on tiny random instances with 50-100 % moving
// targets; zero velocities give exactly the static results; the refused
// cases (path fuel, rising rewards) say why.

#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "model/error.hpp"
#include "moving_oracle.hpp"
#include "solvers/exact/exact.hpp"
#include "solvers/sga/sga.hpp"
#include "tiny.hpp"
#ifdef TEAMTASK_TEST_CBBA
#include "solvers/cbba/cbba.hpp"
#endif
#ifdef TEAMTASK_TEST_CNP
#include "solvers/cnp/cnp.hpp"
#endif

namespace teamtask::testing {
namespace {

double tol(double z) { return 1e-6 * std::max(1.0, std::abs(z)); }

struct MovingOptions {
  int min_tasks = 4;
  int max_tasks = 6;
  int max_bundle = 0;  ///< 0: random in 1..4
  double moving = 0.5;  ///< least fraction of moving tasks
};

/// 2-3 agents, 4-6 tasks, constant fuel, at least `moving` of the tasks
/// moving (random direction, speed up to 1.2 x the slowest agent's: some
/// pairs are then incompatible by the speed rule), windows, durations,
/// discounts, return deadlines.
Problem moving_problem(std::uint64_t seed, const MovingOptions& o = {}) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto integer = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  Problem::Data d{.name = "moving-" + std::to_string(seed),
                  .max_bundle = o.max_bundle > 0 ? o.max_bundle : integer(1, 4),
                  .fuel_model = FuelModel::constant};
  const int na = integer(2, 3);
  const int nt = integer(o.min_tasks, o.max_tasks);
  double slowest = 1e9;
  for (int i = 0; i < na; ++i) {
    Agent a{.id = 10 + 3 * i,
            .type = "quad",
            .avail = integer(0, 3) == 0 ? uniform(0, 30) : 0.0,
            .start = {uniform(0, 100), uniform(0, 100), uniform(0, 5)},
            .velocity = uniform(1, 4),
            .fuel = integer(0, 2) == 0 ? 0.0 : uniform(0, 0.3)};
    if (integer(0, 2) == 0) a.return_by = uniform(80, 300);
    if (a.return_by && integer(0, 1) == 0) a.return_to = Point{uniform(0, 100), uniform(0, 100), 0};
    slowest = std::min(slowest, a.velocity);
    d.agents.push_back(a);
  }
  const int moving = std::max(1, static_cast<int>(std::ceil(o.moving * nt)));
  for (int j = 0; j < nt; ++j) {
    const double start = uniform(0, 120);
    Task t{.id = 5 * j + 1,
           .type = "track",
           .value = uniform(5, 100),
           .start = start,
           .end = start + (integer(0, 4) == 0 ? 0.0 : uniform(0, 150)),
           .duration = integer(0, 3) == 0 ? 0.0 : uniform(0, 20),
           .pos = {uniform(0, 100), uniform(0, 100), 0},
           .discount = integer(0, 2) == 0 ? 0.0 : uniform(0, 0.05)};
    if (j < moving || integer(0, 1) == 0) {
      const double speed = uniform(0.05, 1.2) * slowest;
      const double heading = uniform(0, 6.283185307179586);
      t.vel = Point{speed * std::cos(heading), speed * std::sin(heading), integer(0, 3) == 0 ? uniform(-0.2, 0.2) : 0.0};
    }
    d.tasks.push_back(t);
  }
  return Problem(std::move(d));
}

/// `p` with every velocity (0, 0, 0).
Problem frozen(const Problem& p) {
  Problem::Data d = p.data();
  for (Task& t : d.tasks) t.vel = Point{0.0, 0.0, 0.0};
  return Problem(std::move(d));
}

struct Mode {
  bool pricing;
  std::string name;
};

class MovingOracle : public ::testing::TestWithParam<Mode> {};

TEST_P(MovingOracle, ExactEqualsBruteForce) {
  exact::Options options{.time_limit_s = 30.0};
  if (GetParam().pricing) options.enumeration_budget = 0;
  int nonzero = 0;
  for (std::uint64_t seed = 1; seed <= 80; ++seed) {
    const Problem p = moving_problem(seed * 7919 + (GetParam().pricing ? 1 : 0),
                                     {.moving = seed % 2 == 0 ? 1.0 : 0.5});
    ASSERT_TRUE(p.has_moving_tasks());
    SCOPED_TRACE(p.name());
    const double optimum = moving::brute_force(p);
    nonzero += optimum > 0.0 ? 1 : 0;
    const Solution s = exact::solve(p, options);
    ASSERT_EQ(s.status, Status::optimal);
    EXPECT_NEAR(s.objective, optimum, tol(optimum));
    ASSERT_TRUE(s.bound.has_value());
    EXPECT_GE(*s.bound, optimum - tol(optimum));
    EXPECT_EQ(moving::check(p, s), "");
    EXPECT_EQ(violation(p, s), "");  // the checker's own pursuit code
  }
  EXPECT_GT(nonzero, 60);  // the instances are not trivially empty
}

TEST_P(MovingOracle, LpBoundNeverBelowOptimum) {
  exact::Options options{.time_limit_s = 30.0};
  if (GetParam().pricing) options.enumeration_budget = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const Problem p = moving_problem(seed * 104729 + 3);
    SCOPED_TRACE(p.name());
    const double optimum = moving::brute_force(p);
    const Solution s = exact::lp_bound(p, options);
    EXPECT_EQ(s.status, Status::bound_only);
    ASSERT_TRUE(s.bound.has_value());
    EXPECT_GE(*s.bound, optimum - tol(optimum));
    EXPECT_LE(s.objective, optimum + tol(optimum));
    EXPECT_EQ(moving::check(p, s), "");
  }
}

INSTANTIATE_TEST_SUITE_P(Exact, MovingOracle,
                         ::testing::Values(Mode{false, "enumeration"}, Mode{true, "pricing"}),
                         [](const auto& param_info) { return param_info.param.name; });

TEST(Moving, LongBundlesUseEveryOrder) {
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    const Problem p = moving_problem(seed * 13 + 7, {.min_tasks = 6, .max_tasks = 6, .max_bundle = 6, .moving = 1.0});
    SCOPED_TRACE(p.name());
    const double optimum = moving::brute_force(p);
    for (const long long budget : {100000LL, 0LL}) {
      const Solution s = exact::solve(p, {.time_limit_s = 30.0, .enumeration_budget = budget});
      ASSERT_EQ(s.status, Status::optimal);
      EXPECT_NEAR(s.objective, optimum, tol(optimum));
      EXPECT_EQ(moving::check(p, s), "");
    }
  }
}

TEST(Moving, AssignmentEqualsBruteForce) {
  ASSERT_TRUE(exact::have_flow_assignment());
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    Problem p = moving_problem(seed * 31 + 5, {.max_bundle = 1});
    // Rising linear rewards on every other instance: the best time of a
    // single moving task is still exact (docs/exact.md "Moving targets").
    if (seed % 2 == 0) p = with_scores(p, ScoreMix::linear_rising, seed);
    SCOPED_TRACE(p.name());
    const double optimum = moving::brute_force(p, true);
    const Solution flow = exact::assignment_flow(p);
    const Solution cbc = exact::assignment_cbc(p);
    EXPECT_EQ(flow.status, Status::optimal);
    EXPECT_NEAR(flow.objective, optimum, tol(optimum));
    EXPECT_NEAR(cbc.objective, optimum, tol(optimum));
    EXPECT_EQ(moving::check(p, flow), "");
    EXPECT_EQ(moving::check(p, cbc), "");
    EXPECT_EQ(violation(p, flow), "");
    if (seed % 2 == 1) {
      EXPECT_NEAR(exact::solve(p).objective, optimum, tol(optimum));
    }
  }
}

TEST(Moving, ZeroVelocityGivesTheStaticResultsExactly) {
  // Static tiny instances (both fuel models, rounding, every feature) with
  // velocity (0, 0, 0) on every task: static in every respect.
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Problem p = tiny_problem(seed * 211 + 1, {.fuel = seed % 2 == 0 ? FuelModel::path : FuelModel::constant});
    const Problem z = frozen(p);
    ASSERT_FALSE(z.has_moving_tasks());
    SCOPED_TRACE(p.name());
    for (const long long budget : {100000LL, 0LL}) {
      const exact::Options o{.time_limit_s = 30.0, .enumeration_budget = budget};
      const Solution a = exact::solve(p, o);
      const Solution b = exact::solve(z, o);
      EXPECT_EQ(a.objective, b.objective);
      EXPECT_EQ(a.bound, b.bound);
      EXPECT_EQ(a.plans, b.plans);
      const Solution la = exact::lp_bound(p, o);
      const Solution lb = exact::lp_bound(z, o);
      EXPECT_EQ(la.bound, lb.bound);
      EXPECT_EQ(la.objective, lb.objective);
    }
    if (p.max_bundle() == 1) {
      EXPECT_EQ(exact::assignment(p).plans, exact::assignment(z).plans);
    }
  }
}

/// Compares `run`'s solution with the proved optimum `s` when the method
/// accepts the instance; returns whether it did.
bool not_above(const Problem& p, const Solution& s, const char* name, const std::function<Solution()>& run) {
  try {
    const Solution h = run();
    EXPECT_EQ(moving::check(p, h), "") << name;
    EXPECT_EQ(violation(p, h), "") << name;
    EXPECT_LE(h.objective, s.objective + tol(s.objective)) << name;
    return true;
  } catch (const UnsupportedError&) {
    return false;  // the method does not take moving targets (yet)
  }
}

TEST(Moving, NoHeuristicAboveTheProvedOptimum) {
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Problem p = moving_problem(seed * 977 + 11);
    SCOPED_TRACE(p.name());
    const Solution s = exact::solve(p, {.time_limit_s = 30.0});
    ASSERT_EQ(s.status, Status::optimal);
    compared += not_above(p, s, "sga", [&] { return sga::solve(p); }) ? 1 : 0;
#ifdef TEAMTASK_TEST_CBBA
    compared += not_above(p, s, "cbba", [&] { return cbba::solve(p); }) ? 1 : 0;
#endif
#ifdef TEAMTASK_TEST_CNP
    compared += not_above(p, s, "cnp", [&] { return cnp::solve(p); }) ? 1 : 0;
#endif
  }
  if (compared == 0) GTEST_SKIP() << "no heuristic of this build accepts moving targets";
}

TEST(Moving, RefusesPathFuel) {
  Problem::Data d = moving_problem(5).data();
  d.fuel_model = FuelModel::path;
  const Problem p(std::move(d));
  for (const auto& run : std::vector<std::function<void()>>{
           [&] { exact::solve(p); }, [&] { exact::lp_bound(p); }}) {
    try {
      run();
      ADD_FAILURE() << "accepted path fuel with moving targets";
    } catch (const UnsupportedError& e) {
      EXPECT_EQ(e.path(), "fuel_model");
      EXPECT_NE(std::string(e.what()).find("path fuel model with moving targets"), std::string::npos) << e.what();
    }
  }
  Problem::Data one = p.data();
  one.max_bundle = 1;
  EXPECT_THROW(exact::assignment(Problem(std::move(one))), UnsupportedError);
}

TEST(Moving, RefusesRisingRewardsForAnAgentThatMayServeAMovingTarget) {
  const Problem p = with_scores(moving_problem(9, {.max_bundle = 2}), ScoreMix::linear_rising, 9);
  for (const auto& run : std::vector<std::function<void()>>{
           [&] { exact::solve(p); }, [&] { exact::lp_bound(p); }}) {
    try {
      run();
      ADD_FAILURE() << "accepted a rising reward with moving targets";
    } catch (const UnsupportedError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("may serve moving task"), std::string::npos) << what;
      EXPECT_NE(what.find("fixed separations"), std::string::npos) << what;
      EXPECT_NE(e.path().find(".score"), std::string::npos) << e.path();
    }
  }
  // The same rewards without motion are accepted.
  EXPECT_EQ(exact::solve(frozen(p)).status, Status::optimal);
}

}  // namespace
}  // namespace teamtask::testing
