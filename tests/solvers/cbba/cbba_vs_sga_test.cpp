// Choi, Brunet & How 2009, Theorem 1 as SPEC 3 states it: with the `constant`
// fuel model CBBA converges to exactly the SGA assignment (tasks, order and
// times per agent) on any connected network, within min(N_t, L_t N_a) * D
// rounds. Every family x network shape, several seeds and sizes; both
// consensus scans; the checker accepts every result.

#include <algorithm>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "instances/generate.hpp"
#include "model/error.hpp"
#include "solvers/cbba/cbba.hpp"
#include "solvers/sga/sga.hpp"
#include "verify/check.hpp"

namespace teamtask::cbba {
namespace {

using instances::Family;
using instances::NetworkShape;

struct Size {
  int agents;
  int tasks;
};

class CbbaEqualsSga : public ::testing::TestWithParam<std::tuple<Family, NetworkShape>> {};

TEST_P(CbbaEqualsSga, SameAssignmentWithinTheRoundBound) {
  const auto [family, shape] = GetParam();
  int solved = 0;
  for (const Size size : {Size{2, 6}, Size{5, 20}, Size{8, 30}, Size{12, 40}, Size{20, 80}}) {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      instances::GeneratorOptions o{.family = family,
                                    .agents = size.agents,
                                    .tasks = family == Family::tethered ? size.agents : size.tasks,
                                    .seed = seed,
                                    .network = shape,
                                    .range = 6000.0};
      const Problem p = instances::generate(o);
      const std::string what = p.name() + " " + instances::to_string(shape);
      if (!p.network_connected()) {
        EXPECT_THROW(solve(p), UnsupportedError) << what;
        continue;
      }
      const Solution greedy = sga::solve(p);
      const long long nmin = std::min<long long>(p.num_tasks(),
                                                 1LL * p.max_bundle() * p.num_agents());
      const long long bound = nmin * std::max(1, p.network_diameter());
      for (const ConsensusScan scan : {ConsensusScan::sparse, ConsensusScan::exhaustive}) {
        const Solution s = solve(p, {.scan = scan});
        ASSERT_EQ(s.status, Status::converged) << what;
        EXPECT_EQ(s.plans, greedy.plans) << what;
        EXPECT_EQ(s.objective, greedy.objective) << what;
        EXPECT_LE(*s.stats.rounds, bound) << what;
        const auto report = verify::check(p, to_record(p, s));
        EXPECT_TRUE(report.ok()) << what << ": " << report.violation->message;
      }
      ++solved;
    }
  }
  EXPECT_GE(solved, 25);  // range networks: enough of them connected
}

TEST(CbbaLiteralRelease, CanSettleOnAStaleChoice) {
  // The seed's release rule alone: agent 7 picks tasks 22 and 38 in round 3
  // against agent 2's bid on task 23, which agent 2 had already withdrawn;
  // nothing ever makes it revisit them (docs/cbba.md, "Stale choices").
  const Problem p = instances::generate({.family = Family::tight_windows, .agents = 12,
                                         .tasks = 40, .seed = 5});
  const Solution literal = solve(p, {.release_stale = false});
  const Solution greedy = sga::solve(p);
  EXPECT_EQ(literal.status, Status::converged);
  EXPECT_TRUE(verify::check(p, to_record(p, literal)).ok());
  EXPECT_NE(literal.plans, greedy.plans);
  EXPECT_EQ(solve(p).plans, greedy.plans);
}

std::string name_of(const ::testing::TestParamInfo<std::tuple<Family, NetworkShape>>& info) {
  std::string n = std::string(instances::to_string(std::get<0>(info.param))) + "_" +
                  instances::to_string(std::get<1>(info.param));
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

INSTANTIATE_TEST_SUITE_P(
    FamiliesTimesNetworks, CbbaEqualsSga,
    ::testing::Combine(::testing::Values(Family::uniform, Family::clustered, Family::tight_windows,
                                         Family::heterogeneous, Family::return_deadline,
                                         Family::tethered),
                       ::testing::Values(NetworkShape::full, NetworkShape::line,
                                         NetworkShape::ring, NetworkShape::star,
                                         NetworkShape::tree, NetworkShape::range)),
    name_of);

}  // namespace
}  // namespace teamtask::cbba
