// exact == brute force on random tiny instances (both fuel models, both
// column sources: full enumeration and labeling pricing + gap enumeration);
// bounds never below the optimum, SGA never above it.

#include <gtest/gtest.h>

#include "brute_force.hpp"
#include "model/error.hpp"
#include "solvers/exact/exact.hpp"
#include "solvers/sga/sga.hpp"
#include "tiny.hpp"

namespace teamtask::testing {
namespace {

constexpr double kTol = 1e-6;

double tol(double z) { return kTol * std::max(1.0, std::abs(z)); }

struct OracleCase {
  FuelModel fuel;
  bool pricing;  ///< force labeling pricing (no full enumeration)
  std::string name;
};

class Oracle : public ::testing::TestWithParam<OracleCase> {};

TEST_P(Oracle, ExactEqualsBruteForceOnRandomTinyInstances) {
  const OracleCase& c = GetParam();
  exact::Options options{.time_limit_s = 30.0};
  if (c.pricing) options.enumeration_budget = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    const Problem p = tiny_problem(seed * 7919 + (c.pricing ? 1 : 0), {.fuel = c.fuel});
    const double optimum = brute_force(p).objective;
    const Solution s = exact::solve(p, options);
    SCOPED_TRACE(p.name());
    ASSERT_EQ(s.status, Status::optimal);
    EXPECT_NEAR(s.objective, optimum, tol(optimum));
    ASSERT_TRUE(s.bound.has_value());
    EXPECT_GE(*s.bound, optimum - tol(optimum));
    EXPECT_EQ(violation(p, s), "");
    EXPECT_LE(sga::solve(p).objective, optimum + tol(optimum));
  }
}

TEST_P(Oracle, LpBoundNeverBelowOptimum) {
  const OracleCase& c = GetParam();
  exact::Options options{.time_limit_s = 30.0};
  if (c.pricing) options.enumeration_budget = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const Problem p = tiny_problem(seed * 104729 + 3, {.fuel = c.fuel});
    const double optimum = brute_force(p).objective;
    const Solution s = exact::lp_bound(p, options);
    SCOPED_TRACE(p.name());
    EXPECT_EQ(s.status, Status::bound_only);
    ASSERT_TRUE(s.bound.has_value());
    EXPECT_GE(*s.bound, optimum - tol(optimum));
    EXPECT_LE(s.objective, optimum + tol(optimum));
    EXPECT_EQ(violation(p, s), "");
  }
}

INSTANTIATE_TEST_SUITE_P(
    Exact, Oracle,
    ::testing::Values(OracleCase{FuelModel::constant, false, "constant_enumeration"},
                      OracleCase{FuelModel::path, false, "path_enumeration"},
                      OracleCase{FuelModel::constant, true, "constant_pricing"},
                      OracleCase{FuelModel::path, true, "path_pricing"}),
    [](const auto& param_info) { return param_info.param.name; });

TEST(Oracle, LongBundlesUseEveryOrder) {
  // L_t up to the number of tasks: orders matter most.
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Problem p = tiny_problem(seed, {.max_agents = 2, .max_tasks = 7, .max_bundle = 7,
                                          .fuel = seed % 2 == 0 ? FuelModel::path : FuelModel::constant});
    const double optimum = brute_force(p).objective;
    exact::Options pricing{.time_limit_s = 30.0, .enumeration_budget = 0};
    for (const exact::Options& o : {exact::Options{.time_limit_s = 30.0}, pricing}) {
      const Solution s = exact::solve(p, o);
      SCOPED_TRACE(p.name());
      EXPECT_EQ(s.status, Status::optimal);
      EXPECT_NEAR(s.objective, optimum, tol(optimum));
    }
  }
}

TEST(Oracle, EmptyInstances) {
  Problem::Data d{.name = "no-tasks", .max_bundle = 2};
  d.agents.push_back(Agent{.id = 0, .type = "quad", .velocity = 1});
  const Problem p(d);
  const Solution s = exact::solve(p);
  EXPECT_EQ(s.status, Status::optimal);
  EXPECT_EQ(s.objective, 0.0);
  EXPECT_EQ(s.plans.size(), 1U);
}

TEST(Oracle, MovingTargetAsFastAsTheAgentIsNotServed) {
  // docs/spec.md §4: s_i^2 > |v_j|^2 or the pair is incompatible; the
  // constant fuel model is accepted with moving targets, path is not.
  Problem::Data d{.name = "moving", .max_bundle = 1};
  d.agents.push_back(Agent{.id = 0, .type = "quad", .velocity = 1});
  d.tasks.push_back(Task{.id = 0, .type = "t", .value = 1, .end = 10, .vel = Point{1, 0, 0}});
  const Problem p(d);
  EXPECT_EQ(exact::solve(p).status, Status::optimal);
  EXPECT_EQ(exact::solve(p).objective, 0.0);
  EXPECT_EQ(*exact::lp_bound(p).bound, 0.0);
  d.fuel_model = FuelModel::path;
  EXPECT_THROW(exact::solve(Problem(d)), UnsupportedError);
  EXPECT_THROW(exact::lp_bound(Problem(d)), UnsupportedError);
}

}  // namespace
}  // namespace teamtask::testing
