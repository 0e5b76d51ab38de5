// The checker on moving targets (docs/spec.md §4), on the hand-checked
// instance of fixtures.hpp with task 10 coming towards agent 0 at 5 m/s:
//   intercept from the origin at 0: 100 m closing at 15 m/s, u = 20/3 s, at x = 200/3;
//   agent 0 starts 10 at 10, leaves it at 15 from x = 100 - 5 * 15 = 25,
//   reaches task 11 (static, x = 200) at 15 + 175 / 10 = 32.5.
// Path fuel: 200/3 (leg) + 5 * (10 - 20/3) (shadowing) + 5 * 5 (following)
//   + 175 = 850/3 m, against 200 m when static.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/verify/fixtures.hpp"
#include "verify/check.hpp"
#include "verify/detail.hpp"
#include "verify/timing.hpp"

namespace teamtask::verify {
namespace {

using ::testing::HasSubstr;
using testing::agent;
using testing::kind_of;
using testing::tiny_problem;
using testing::valid_solution;
using testing::with_consistent_objective;

void coming(Problem::Data& d) { d.tasks[0].vel = Point{-5.0, 0.0, 0.0}; }

constexpr double kIntercept = 100.0 / 15.0;

TEST(MovingTargets, TheValidSolutionIsAcceptedWithTheListedPositionsFuel) {
  const Problem p = tiny_problem(coming);
  const CheckReport r = check(p, valid_solution());
  EXPECT_EQ(kind_of(r), "ok") << (r.violation ? r.violation->message : "");
  // constant fuel: fuel * d(start, listed position), as for a static task
  EXPECT_DOUBLE_EQ(r.objective, testing::kConstantObjective);
}

TEST(MovingTargets, AStartBeforeTheInterceptIsAnArrivalViolation) {
  const Problem p = tiny_problem([](Problem::Data& d) {
    coming(d);
    d.tasks[0].start = 0.0;
  });
  SolutionRecord s = valid_solution();
  agent(s, 0).times[0] = kIntercept - 1e-3;
  const CheckReport r = check(p, with_consistent_objective(p, s));
  EXPECT_EQ(kind_of(r), "arrival");
  EXPECT_THAT(r.violation->message, HasSubstr("earliest intercept"));
  agent(s, 0).times[0] = kIntercept;
  EXPECT_EQ(kind_of(check(p, with_consistent_objective(p, s))), "ok");
  agent(s, 0).times[0] = kIntercept - 0.5e-6;  // within the tolerance
  EXPECT_EQ(kind_of(check(p, with_consistent_objective(p, s))), "ok");
}

TEST(MovingTargets, TheNextLegLeavesFromTheTargetsPositionAtTheEndOfService) {
  const Problem p = tiny_problem([](Problem::Data& d) {
    coming(d);
    d.tasks[1].start = 0.0;
  });
  SolutionRecord s = valid_solution();
  agent(s, 0).times[1] = 32.5 - 1e-3;  // static geometry would demand 25
  const CheckReport r = check(p, with_consistent_objective(p, s));
  EXPECT_EQ(kind_of(r), "arrival");
  EXPECT_THAT(r.violation->message, HasSubstr("leaving task 10 at 15 from (25, 0, 0)"));
  agent(s, 0).times[1] = 32.5;
  EXPECT_EQ(kind_of(check(p, with_consistent_objective(p, s))), "ok");
}

TEST(MovingTargets, PathFuelCountsTheLegShadowingAndFollowing) {
  const Problem p = tiny_problem([](Problem::Data& d) {
    coming(d);
    d.fuel_model = FuelModel::path;
  });
  const double fuel = 0.01 * (850.0 / 3.0);
  EXPECT_NEAR(recompute_objective(p, valid_solution()), testing::kPathObjective + 2.0 - fuel, 1e-9);
}

TEST(MovingTargets, TheReturnLegLeavesFromTheTargetsLastPosition) {
  SolutionRecord s = valid_solution();
  agent(s, 0).path = {10};
  agent(s, 0).times = {10.0};
  // back home at 15 + 25 / 10 = 17.5 (static geometry: 25)
  const Problem late = tiny_problem([](Problem::Data& d) {
    coming(d);
    d.agents[0].return_by = 17.4;
  });
  EXPECT_EQ(kind_of(check(late, with_consistent_objective(late, s))), "return_deadline");
  const Problem in_time = tiny_problem([](Problem::Data& d) {
    coming(d);
    d.agents[0].return_by = 17.5;
  });
  EXPECT_EQ(kind_of(check(in_time, with_consistent_objective(in_time, s))), "ok");
}

TEST(MovingTargets, AnAgentNotFasterThanTheTargetMayNotServeIt) {
  const Problem p = tiny_problem([](Problem::Data& d) { d.tasks[0].vel = Point{0.0, 6.0, 8.0}; });  // |v| = 10
  const CheckReport r = check(p, with_consistent_objective(p, valid_solution()));
  EXPECT_EQ(kind_of(r), "incompatible");
  EXPECT_THAT(r.violation->message, HasSubstr("speed 10 is not above the moving target's speed 10"));
}

TEST(MovingTargets, AZeroVelocityIsStatic) {
  const Problem p = tiny_problem([](Problem::Data& d) { d.tasks[0].vel = Point{0.0, 0.0, 0.0}; });
  const CheckReport r = check(p, valid_solution());
  EXPECT_EQ(kind_of(r), "ok");
  EXPECT_EQ(r.objective, check(tiny_problem(), valid_solution()).objective);
}

TEST(MovingTargets, ThePathAuditUsesTheIntercepts) {
  const Problem p = tiny_problem(coming);
  const PathAudit audit = audit_paths(p, valid_solution());
  ASSERT_TRUE(audit.ok());
  EXPECT_EQ(audit.proved, 2);
  // Agent 0's earliest times: 10 at max(5, 20/3); 11 at max(40, 35/3 + (200 - 125/3) / 10 = 27.5).
  const double best0 = 100.0 * std::exp(-0.02 * (kIntercept - 5.0)) + 50.0;
  EXPECT_NEAR(audit.best, best0 + 30.0, 1e-9);
}

// meet() against a brute-force chase: the first time on a fine grid at which
// the agent's reachable ball |x - q| <= s (t - t0) holds the target, refined
// by bisection (the condition is monotone in t when s > |v|).
TEST(MovingTargets, TheInterceptMatchesABruteForceChase) {
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> coord(-500.0, 500.0);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Agent agent{.id = 0, .type = "a", .avail = 0, .start = {}, .velocity = 12.0, .fuel = 0,
                    .return_by = {}, .return_to = {}};
  for (int trial = 0; trial < 300; ++trial) {
    Task task{.id = 0, .type = "t", .value = 1, .start = 0, .end = 1e9, .duration = 0,
              .pos = {coord(rng), coord(rng), trial % 3 == 0 ? 0.0 : coord(rng)}, .discount = 0, .vel = {}};
    const double speed = 11.0 * std::abs(unit(rng));
    Point dir{unit(rng), unit(rng), unit(rng)};
    const double n = std::hypot(dir.x, dir.y, dir.z);
    task.vel = Point{speed * dir.x / n, speed * dir.y / n, speed * dir.z / n};
    const Point q = trial % 10 == 0 ? detail::where(task, 3.0) : Point{coord(rng), coord(rng), coord(rng)};
    const double t0 = 3.0;
    auto reached = [&](double t) {
      const Point p = detail::where(task, t);
      return std::hypot(p.x - q.x, p.y - q.y, p.z - q.z) <= agent.velocity * (t - t0);
    };
    double hi = t0;
    while (!reached(hi)) hi += 0.5;
    double lo = std::max(t0, hi - 0.5);
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (reached(mid) ? hi : lo) = mid;
    }
    EXPECT_NEAR(detail::meet(agent, q, t0, task), hi, 1e-9 * std::max(1.0, hi)) << "trial " << trial;
  }
}

}  // namespace
}  // namespace teamtask::verify
