// The labeling pricing against the full enumeration: for random prices, the
// best adjusted path found by price() equals the best over enumerate()'s
// columns, and enumerate()'s scores are the brute-force best orders.

#include <random>

#include <gtest/gtest.h>

#include "scoring/path_score.hpp"
#include "solvers/exact/labeling.hpp"
#include "tiny.hpp"

namespace teamtask::testing {
namespace {

TEST(Labeling, PricingMatchesEnumeration) {
  std::mt19937_64 rng(5);
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    const Problem p = tiny_problem(seed * 13 + 1, {.max_agents = 2, .max_tasks = 8,
                                                   .fuel = seed % 2 ? FuelModel::path : FuelModel::constant});
    SCOPED_TRACE(p.name());
    std::vector<double> pi(static_cast<std::size_t>(p.num_tasks()));
    for (double& v : pi) v = std::uniform_real_distribution<double>(0, 60)(rng);
    const exact::Deadline deadline(30.0);
    for (AgentIndex i = 0; i < p.num_agents(); ++i) {
      const exact::AgentGraph g = exact::build_agent_graph(p, i);
      const exact::EnumerationResult all =
          exact::enumerate(g, pi, -std::numeric_limits<double>::infinity(), deadline, 1'000'000);
      ASSERT_TRUE(all.complete);
      double best = 0.0;  // the empty path
      for (const exact::Column& c : all.columns) {
        double a = c.score;
        for (const TaskIndex j : c.order) a -= pi[static_cast<std::size_t>(j)];
        best = std::max(best, a);
      }
      const exact::PricingResult r = exact::price(g, pi, 0.0, 3, deadline, 1'000'000);
      ASSERT_TRUE(r.complete);
      const double found = r.columns.empty() ? 0.0 : r.adjusted.front();
      EXPECT_NEAR(found, best, 1e-9 * std::max(1.0, best));
      EXPECT_LE(r.columns.size(), 3U);
      // Cut short (beam of 2 labels per level, or a 5-label budget) the
      // pricing is a heuristic, but its upper bound stays valid.
      for (const exact::PricingResult& cut :
           {exact::price(g, pi, 0.0, 3, deadline, 1'000'000, 2),
            exact::price(g, pi, 0.0, 3, deadline, 5)}) {
        EXPECT_GE(std::max(0.0, cut.upper_bound), best - 1e-9 * std::max(1.0, best));
        if (!cut.columns.empty()) {
          EXPECT_LE(cut.adjusted.front(), best + 1e-9 * std::max(1.0, best));
        }
      }
    }
  }
}

}  // namespace
}  // namespace teamtask::testing

namespace teamtask::testing {
namespace {

// Re-timing mode (rewards that rise): the pricing's best optimistic adjusted
// path equals the best optimistic score over enumerate()'s columns, every
// column's optimistic score is at least its true one, and its true score is
// that of its re-timed times.
TEST(Labeling, RetimingPricingMatchesEnumeration) {
  std::mt19937_64 rng(7);
  int retimed = 0;
  for (std::uint64_t seed = 1; seed <= 80; ++seed) {
    const Problem p = with_scores(tiny_problem(seed * 17 + 3, {.max_agents = 2, .max_tasks = 7,
                                                               .fuel = seed % 2 ? FuelModel::path : FuelModel::constant}),
                                  seed % 3 == 0 ? ScoreMix::mixed : (seed % 3 == 1 ? ScoreMix::triangular_two
                                                                                   : ScoreMix::linear_rising),
                                  seed);
    SCOPED_TRACE(p.name());
    std::vector<double> pi(static_cast<std::size_t>(p.num_tasks()));
    for (double& v : pi) v = std::uniform_real_distribution<double>(0, 40)(rng);
    const exact::Deadline deadline(30.0);
    for (AgentIndex i = 0; i < p.num_agents(); ++i) {
      const exact::AgentGraph g = exact::build_agent_graph(p, i);
      retimed += g.retime ? 1 : 0;
      const exact::EnumerationResult all =
          exact::enumerate(g, pi, -std::numeric_limits<double>::infinity(), deadline, 1'000'000);
      ASSERT_TRUE(all.complete);
      double best = 0.0;
      for (const exact::Column& c : all.columns) {
        EXPECT_GE(c.optimistic, c.score - 1e-9 * std::max(1.0, std::abs(c.score)));
        EXPECT_NEAR(scoring::evaluate_path(p, i, c.order, c.times).score(), c.score, 1e-9);
        double a = c.optimistic;
        for (const TaskIndex j : c.order) a -= pi[static_cast<std::size_t>(j)];
        best = std::max(best, a);
      }
      const exact::PricingResult r = exact::price(g, pi, 0.0, 3, deadline, 1'000'000);
      ASSERT_TRUE(r.complete);
      const double found = r.columns.empty() ? 0.0 : r.adjusted.front();
      EXPECT_NEAR(found, best, 1e-9 * std::max(1.0, best));
    }
  }
  EXPECT_GT(retimed, 40);
}

}  // namespace
}  // namespace teamtask::testing
