// L_t = 1: the assignment by LEMON NetworkSimplex == by the CBC master ==
// brute force == exact; other L_t are refused.

#include <gtest/gtest.h>

#include "brute_force.hpp"
#include "model/error.hpp"
#include "solvers/exact/exact.hpp"
#include "tiny.hpp"

namespace teamtask::testing {
namespace {

double tol(double z) { return 1e-6 * std::max(1.0, std::abs(z)); }

TEST(Assignment, FlowEqualsCbcEqualsBruteForce) {
  ASSERT_TRUE(exact::have_flow_assignment());
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const Problem p = tiny_problem(seed * 31 + 5,
                                   {.max_agents = 4, .max_tasks = 7, .max_bundle = 1,
                                    .fuel = seed % 2 == 0 ? FuelModel::path : FuelModel::constant});
    SCOPED_TRACE(p.name());
    const double optimum = brute_force(p).objective;
    const Solution flow = exact::assignment_flow(p);
    const Solution cbc = exact::assignment_cbc(p);
    EXPECT_EQ(flow.status, Status::optimal);
    EXPECT_EQ(cbc.status, Status::optimal);
    EXPECT_NEAR(flow.objective, optimum, tol(optimum));
    EXPECT_NEAR(cbc.objective, optimum, tol(optimum));
    EXPECT_EQ(violation(p, flow), "");
    EXPECT_EQ(violation(p, cbc), "");
    EXPECT_NEAR(exact::solve(p).objective, optimum, tol(optimum));
  }
}

TEST(Assignment, TetheredFamilyLarger) {
  // Beyond brute force: the two exact assignments and `exact` must agree.
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const int n = 10 + static_cast<int>(seed) * 3;
    const Problem p = family_problem(instances::Family::tethered, n, n, seed, FuelModel::constant);
    SCOPED_TRACE(p.name());
    const Solution flow = exact::assignment_flow(p);
    const Solution cbc = exact::assignment_cbc(p);
    EXPECT_NEAR(flow.objective, cbc.objective, tol(cbc.objective));
    EXPECT_NEAR(exact::solve(p).objective, cbc.objective, tol(cbc.objective));
    EXPECT_EQ(violation(p, flow), "");
  }
}

TEST(Assignment, RefusesLongerBundles) {
  const Problem p = tiny_problem(3, {.max_bundle = 2});
  EXPECT_THROW(exact::assignment(p), UnsupportedError);
  EXPECT_THROW(exact::assignment_flow(p), UnsupportedError);
  EXPECT_THROW(exact::assignment_cbc(p), UnsupportedError);
}

}  // namespace
}  // namespace teamtask::testing
