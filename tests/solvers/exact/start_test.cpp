// The start incumbent (docs/exact.md "Start solution"): the ILS's solution,
// when better than SGA's, becomes exact's first incumbent; the start prunes
// and never changes an optimum or the validity of a bound.

#include <gtest/gtest.h>

#include "solvers/exact/exact.hpp"
#include "solvers/ils/ils.hpp"
#include "solvers/sga/sga.hpp"
#include "tiny.hpp"

namespace teamtask::testing {
namespace {

TEST(ExactStart, IlsStartIsKeptWhenTheSearchStopsEarly) {
  // A label limit stops exact right after the start: its incumbent is then
  // the start's (or better), and both runs' bounds hold for both solutions.
  // The first seeded instance on which the ILS improves on SGA.
  std::uint64_t seed = 1;
  const auto instance = [&] { return family_problem(instances::Family::uniform, 12, 90, seed, FuelModel::constant, 6); };
  for (; seed <= 20; ++seed) {
    const Problem q = instance();
    if (ils::solve(q).objective > sga::solve(q).objective) break;
  }
  ASSERT_LE(seed, 20U) << "no instance among 20 seeds where the ILS improves on SGA";
  const Problem p = instance();
  const double ils = ils::solve(p).objective;
  const double sga = sga::solve(p).objective;
  const exact::Options base{.time_limit_s = 120.0, .max_labels = 2'000};
  exact::Options with_ils = base, with_sga = base;
  with_ils.start = exact::PrimalStart::ils;
  with_sga.start = exact::PrimalStart::sga;
  const Solution a = exact::solve(p, with_ils);
  const Solution b = exact::solve(p, with_sga);
  EXPECT_EQ(violation(p, a), "");
  EXPECT_EQ(violation(p, b), "");
  EXPECT_EQ(a.stats.extra.at("ils_objective"), ils);
  EXPECT_EQ(a.stats.extra.at("start_objective"), sga);
  EXPECT_EQ(b.stats.extra.count("ils_objective"), 0U);
  EXPECT_EQ(a.stats.extra.count("iterations"), 0U) << "the ILS's own statistics are not exact's";
  EXPECT_EQ(a.options.count("insert"), 0U) << "nor are its options";
  EXPECT_GE(a.objective, ils);
  EXPECT_GE(b.objective, sga);
  ASSERT_TRUE(a.bound && b.bound);
  EXPECT_GE(*a.bound, b.objective - 1e-6 * b.objective);
  EXPECT_GE(*b.bound, a.objective - 1e-6 * a.objective);
  EXPECT_EQ(a.options.at("start"), "ils");
  EXPECT_EQ(b.options.at("start"), "sga");
  EXPECT_EQ(exact::lp_bound(p, base).options.at("start"), "sga") << "lp-bound always starts from SGA";
}

TEST(ExactStart, BothStartsProveTheSameOptimum) {
  int improved = 0;
  for (const auto family : {instances::Family::uniform, instances::Family::clustered,
                            instances::Family::tight_windows, instances::Family::heterogeneous}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Problem p = family_problem(family, 6, 30, seed, FuelModel::constant, 4);
      exact::Options with_sga{.time_limit_s = 60.0, .start = exact::PrimalStart::sga};
      const Solution a = exact::solve(p, exact::Options{.time_limit_s = 60.0});
      const Solution b = exact::solve(p, with_sga);
      ASSERT_EQ(a.status, Status::optimal) << to_string(family) << " seed " << seed;
      ASSERT_EQ(b.status, Status::optimal) << to_string(family) << " seed " << seed;
      EXPECT_NEAR(a.objective, b.objective, 1e-6 * std::max(1.0, b.objective)) << to_string(family) << " seed " << seed;
      improved += a.stats.extra.at("ils_objective") > a.stats.extra.at("start_objective") ? 1 : 0;
    }
  }
  EXPECT_GT(improved, 0) << "the ILS should improve SGA's start on some of these instances";
}

}  // namespace
}  // namespace teamtask::testing
