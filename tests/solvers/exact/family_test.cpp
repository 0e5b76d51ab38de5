// exact == brute force on tiny instances of every family (instances::generate),
// both fuel models; lp-bound above, SGA below the optimum.

#include <gtest/gtest.h>

#include "brute_force.hpp"
#include "solvers/exact/exact.hpp"
#include "solvers/sga/sga.hpp"
#include "tiny.hpp"

namespace teamtask::testing {
namespace {

struct FamilyCase {
  instances::Family family;
  FuelModel fuel;
};

std::string case_name(const ::testing::TestParamInfo<FamilyCase>& info) {
  std::string name = std::string(instances::to_string(info.param.family)) + "_" +
                     (info.param.fuel == FuelModel::constant ? "constant" : "path");
  for (char& ch : name) {
    if (ch == '-') ch = '_';
  }
  return name;
}

class Family : public ::testing::TestWithParam<FamilyCase> {};

TEST_P(Family, ExactEqualsBruteForce) {
  const FamilyCase& c = GetParam();
  const bool tethered = c.family == instances::Family::tethered;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const int agents = tethered ? 3 + static_cast<int>(seed % 3) : 2 + static_cast<int>(seed % 2);
    const int tasks = tethered ? agents : 5 + static_cast<int>(seed % 3);
    const int bundle = tethered ? 0 : 1 + static_cast<int>(seed % 4);
    const Problem p = family_problem(c.family, agents, tasks, seed, c.fuel, bundle);
    SCOPED_TRACE(p.name());
    const double optimum = brute_force(p).objective;
    const double tol = 1e-6 * std::max(1.0, std::abs(optimum));
    const Solution s = exact::solve(p, {.time_limit_s = 30.0});
    ASSERT_EQ(s.status, Status::optimal);
    EXPECT_NEAR(s.objective, optimum, tol);
    EXPECT_GE(*s.bound, optimum - tol);
    EXPECT_EQ(violation(p, s), "");
    const Solution pricing = exact::solve(p, {.time_limit_s = 30.0, .enumeration_budget = 0});
    EXPECT_NEAR(pricing.objective, optimum, tol);
    const Solution lp = exact::lp_bound(p, {.time_limit_s = 30.0});
    EXPECT_GE(*lp.bound, optimum - tol);
    EXPECT_LE(lp.objective, optimum + tol);
    EXPECT_LE(sga::solve(p).objective, optimum + tol);
  }
}

std::vector<FamilyCase> all_cases() {
  std::vector<FamilyCase> cases;
  for (const std::string& name : instances::family_names()) {
    for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) {
      cases.push_back({*instances::parse_family(name), fuel});
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Exact, Family, ::testing::ValuesIn(all_cases()), case_name);

}  // namespace
}  // namespace teamtask::testing
