// Moving targets across every method, through the registry (docs/moving.md):
//  - the checker (its own pursuit code) accepts every method's solution on
//    generated instances with half the targets moving, under both fuel models;
//  - no heuristic scores above a proved optimum, and lp-bound's bound is not
//    below it;
//  - a velocity of (0, 0, 0) gives every method exactly (bitwise) the static
//    results;
//  - a start moved before the intercept is caught;
//  - exact, lp-bound and assignment refuse the `path` fuel model with moving
//    targets (docs/moving.md, "Fuel").

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "instances/generate.hpp"
#include "io/json_io.hpp"
#include "model/error.hpp"
#include "solvers/registry.hpp"
#include "verify/check.hpp"

namespace teamtask {
namespace {

using instances::Family;

const std::vector<std::string> kHeuristics = {"sga", "cbba", "cnp"};

/// `p` with a `fraction` of its tasks moving in the horizontal plane at up to
/// 0.8 x the slowest agent's speed (every agent may serve every target), from
/// a stream of its own.
Problem with_motion(const Problem& p, double fraction, std::uint64_t seed) {
  Problem::Data d = p.data();
  double slowest = INFINITY;
  for (const Agent& a : d.agents) slowest = std::min(slowest, a.velocity);
  std::mt19937_64 rng(seed * 7919 + 17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (Task& t : d.tasks) {
    if (unit(rng) >= fraction) continue;
    const double speed = 0.8 * slowest * unit(rng);
    const double angle = 2.0 * M_PI * unit(rng);
    t.vel = Point{speed * std::cos(angle), speed * std::sin(angle), 0.0};
  }
  return Problem(std::move(d));
}

Problem with_zero_velocity(const Problem& p) {
  Problem::Data d = p.data();
  for (Task& t : d.tasks) t.vel = Point{0.0, 0.0, 0.0};
  return Problem(std::move(d));
}

Problem generated(Family family, std::uint64_t seed, FuelModel fuel, int max_bundle = 3) {
  const int agents = 3;
  const int tasks = family == Family::tethered ? 3 : 8;
  std::optional<int> bundle = max_bundle;
  if (family == Family::tethered) bundle.reset();  // the family's L_t = 1
  return instances::generate({.family = family, .agents = agents, .tasks = tasks, .seed = seed,
                              .max_bundle = bundle, .fuel_model = fuel});
}

const std::vector<Family> kFamilies = {Family::uniform, Family::clustered, Family::tight_windows,
                                       Family::heterogeneous, Family::return_deadline, Family::tethered};

Solution run(const Problem& p, const std::string& method) {
  std::map<std::string, std::string> options;
  if (method == "exact" || method == "lp-bound") options["time-limit"] = "30";
  if (method == "cbba" && p.fuel_model() == FuelModel::path) options["bid-warping"] = "true";
  return methods::solve(p, method, options);
}

verify::CheckReport checked(const Problem& p, const Solution& s) {
  return verify::check(p, io::parse_solution(io::solution_to_json(to_record(p, s)), "s.json"));
}

double tol(double z) { return 1e-6 * std::max(1.0, std::abs(z)); }

TEST(MovingMethods, EveryMethodIsVerifiedAndNoHeuristicBeatsTheOptimum) {
  int moving_served = 0;
  for (const Family family : kFamilies) {
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const Problem p = with_motion(generated(family, seed, FuelModel::constant), 0.5, seed);
      ASSERT_TRUE(p.has_moving_tasks()) << p.name();
      const Solution exact = run(p, "exact");
      const verify::CheckReport e = checked(p, exact);
      ASSERT_TRUE(e.ok()) << p.name() << " exact: " << e.violation->message;
      ASSERT_EQ(exact.status, Status::optimal) << p.name();
      const Solution bound = run(p, "lp-bound");
      ASSERT_TRUE(bound.bound.has_value());
      EXPECT_GE(*bound.bound, exact.objective - tol(exact.objective)) << p.name();
      for (const std::string& m : kHeuristics) {
        const Solution s = run(p, m);
        const verify::CheckReport r = checked(p, s);
        EXPECT_TRUE(r.ok()) << p.name() << " " << m << ": " << r.violation->message;
        EXPECT_LE(s.objective, exact.objective + tol(exact.objective)) << p.name() << " " << m;
        for (const AgentPlan& plan : s.plans) {
          for (const TaskIndex j : plan.path) moving_served += p.moves(j) ? 1 : 0;
        }
      }
    }
  }
  EXPECT_GT(moving_served, 20);  // the instances do exercise moving targets
}

TEST(MovingMethods, AssignmentIsVerifiedAndOptimal) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Problem p = with_motion(generated(Family::uniform, seed, FuelModel::constant, 1), 0.7, seed);
    const Solution a = run(p, "assignment");
    const verify::CheckReport r = checked(p, a);
    ASSERT_TRUE(r.ok()) << p.name() << ": " << r.violation->message;
    const Solution exact = run(p, "exact");
    EXPECT_NEAR(a.objective, exact.objective, tol(exact.objective)) << p.name();
  }
}

TEST(MovingMethods, PathFuelHeuristicsAreVerified) {
  for (const Family family : kFamilies) {
    const Problem p = with_motion(generated(family, 3, FuelModel::path), 0.5, 3);
    for (const std::string& m : kHeuristics) {
      const Solution s = run(p, m);
      const verify::CheckReport r = checked(p, s);
      EXPECT_TRUE(r.ok()) << p.name() << " " << m << ": " << r.violation->message;
      EXPECT_NEAR(s.objective, r.objective, tol(r.objective)) << p.name() << " " << m;
    }
  }
}

TEST(MovingMethods, ExactMethodsRefusePathFuelWithMovingTargets) {
  const Problem p = with_motion(generated(Family::uniform, 1, FuelModel::path, 1), 0.5, 1);
  for (const std::string m : {"exact", "lp-bound", "assignment"}) {
    EXPECT_THROW((void)run(p, m), UnsupportedError) << m;
  }
}

TEST(MovingMethods, ZeroVelocityGivesEveryMethodTheStaticResultsBitForBit) {
  for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) {
    for (const Family family : kFamilies) {
      const Problem still = generated(family, 2, fuel);
      const Problem zero = with_zero_velocity(still);
      ASSERT_FALSE(zero.has_moving_tasks());
      for (const std::string m : {"sga", "cbba", "cnp", "exact", "lp-bound"}) {
        const Solution a = run(still, m);
        const Solution b = run(zero, m);
        EXPECT_EQ(a.objective, b.objective) << still.name() << " " << m;
        EXPECT_EQ(a.bound, b.bound) << still.name() << " " << m;
        ASSERT_EQ(a.plans.size(), b.plans.size());
        for (std::size_t i = 0; i < a.plans.size(); ++i) {
          EXPECT_EQ(a.plans[i].path, b.plans[i].path) << still.name() << " " << m << " agent " << i;
          EXPECT_EQ(a.plans[i].times, b.plans[i].times) << still.name() << " " << m << " agent " << i;
        }
      }
    }
  }
}

TEST(MovingMethods, AStartBeforeTheInterceptIsCaught) {
  int caught = 0;
  for (std::uint64_t seed = 1; seed <= 6 && caught < 3; ++seed) {
    const Problem p = with_motion(generated(Family::uniform, seed, FuelModel::constant), 1.0, seed);
    Solution s = run(p, "sga");
    for (AgentPlan& plan : s.plans) {
      for (std::size_t k = 0; k < plan.path.size(); ++k) {
        const Task& t = p.task(plan.path[k]);
        // A start at its intercept (not at its window start): 1 ms earlier is unreachable.
        if (plan.times[k] - 1e-3 < t.start) continue;
        const double kept = plan.times[k];
        plan.times[k] -= 1e-3;
        const verify::CheckReport r = checked(p, s);
        ASSERT_FALSE(r.ok()) << p.name();
        EXPECT_EQ(r.violation->kind, verify::ViolationKind::arrival) << r.violation->message;
        plan.times[k] = kept;
        ++caught;
        break;
      }
    }
  }
  EXPECT_GE(caught, 3);
}

}  // namespace
}  // namespace teamtask
