// Branch-and-price (solvers/exact/branch_and_price.hpp, docs/exact.md
// "Branch-and-price"): alone (Options::branching, no column enumeration) it
// equals the brute-force oracle on tiny instances of every family and today's
// `exact` on generated ones; node-limited runs keep bound >= optimum >=
// objective; each branching rule on an LP solution where it is the one used.

#include <gtest/gtest.h>

#include <cmath>

#include "brute_force.hpp"
#include "solvers/exact/branching.hpp"
#include "solvers/exact/exact.hpp"
#include "solvers/exact/master.hpp"
#include "tiny.hpp"

namespace teamtask::testing {
namespace {

using exact::detail::Branch;
using exact::detail::BranchRule;
using exact::detail::choose_branch;
using exact::detail::Decisions;
using exact::detail::no_decisions;

double tol(double z) { return 1e-6 * std::max(1.0, std::abs(z)); }

double extra(const Solution& s, const std::string& key) {
  const auto it = s.stats.extra.find(key);
  return it == s.stats.extra.end() ? 0.0 : it->second;
}

exact::Column column(AgentIndex agent, std::vector<TaskIndex> order) {
  exact::Column c;
  c.agent = agent;
  c.order = std::move(order);
  c.times.assign(c.order.size(), 0.0);
  c.score = c.optimistic = 1.0;
  return c;
}

TEST(ExactBranchAndPrice, EqualsBruteForceOnEveryFamily) {
  long long branched = 0;
  for (const std::string& name : instances::family_names()) {
    const instances::Family family = *instances::parse_family(name);
    const bool tethered = family == instances::Family::tethered;
    for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) {
      for (std::uint64_t seed = 1; seed <= 12; ++seed) {
        const int agents = tethered ? 3 + static_cast<int>(seed % 3) : 2 + static_cast<int>(seed % 2);
        const int tasks = tethered ? agents : 5 + static_cast<int>(seed % 3);
        const int bundle = tethered ? 0 : 1 + static_cast<int>(seed % 4);
        const Problem p = family_problem(family, agents, tasks, seed, fuel, bundle);
        SCOPED_TRACE(p.name());
        const double optimum = brute_force(p).objective;
        const Solution s = exact::solve(p, {.time_limit_s = 30.0, .branching = true});
        ASSERT_EQ(s.status, Status::optimal);
        EXPECT_NEAR(s.objective, optimum, tol(optimum));
        ASSERT_TRUE(s.bound.has_value());
        EXPECT_GE(*s.bound, optimum - tol(optimum));
        EXPECT_EQ(violation(p, s), "");
        branched += extra(s, "bp_nodes") > 1 ? 1 : 0;
      }
    }
  }
  EXPECT_GT(branched, 0);  // some trees branched (not only root proofs)
}

TEST(ExactBranchAndPrice, EqualsBruteForceOnRandomTinyInstances) {
  for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) {
    for (std::uint64_t seed = 1; seed <= 80; ++seed) {
      const Problem p = tiny_problem(seed * 7919 + 3, {.fuel = fuel});
      SCOPED_TRACE(p.name());
      const double optimum = brute_force(p).objective;
      const Solution s = exact::solve(p, {.time_limit_s = 30.0, .branching = true});
      ASSERT_EQ(s.status, Status::optimal);
      EXPECT_NEAR(s.objective, optimum, tol(optimum));
      EXPECT_GE(*s.bound, optimum - tol(optimum));
      EXPECT_EQ(violation(p, s), "");
    }
  }
}

TEST(ExactBranchAndPrice, RisingRewardsKeepTheCertificate) {
  // Optimistic column scores (column.hpp) can leave integral nodes above
  // their true value: then the status may be feasible, never a wrong claim.
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Problem p = with_scores(tiny_problem(seed * 104729, {}), ScoreMix::linear_rising, seed);
    SCOPED_TRACE(p.name());
    const double optimum = brute_force(p).objective;
    const Solution s = exact::solve(p, {.time_limit_s = 30.0, .branching = true});
    EXPECT_LE(s.objective, optimum + tol(optimum));
    EXPECT_GE(*s.bound, optimum - tol(optimum));
    if (s.status == Status::optimal) {
      EXPECT_NEAR(s.objective, optimum, tol(optimum));
    }
    EXPECT_EQ(violation(p, s), "");
  }
}

TEST(ExactBranchAndPrice, EqualsExactOnGeneratedInstances) {
  // 6 agents, 30 tasks, path fuel (LP gaps of 0.1-1%, docs/exact.md): trees
  // of a few to about 50 nodes, both rules used.
  const std::vector<std::pair<instances::Family, std::uint64_t>> cases{
      {instances::Family::uniform, 2}, {instances::Family::uniform, 3},
      {instances::Family::clustered, 3}, {instances::Family::return_deadline, 3},
      {instances::Family::tight_windows, 1}, {instances::Family::tight_windows, 3}};
  double task_visit = 0.0, agent_task = 0.0;
  for (const auto& [family, seed] : cases) {
    const Problem p = family_problem(family, 6, 30, seed, FuelModel::path);
    SCOPED_TRACE(p.name());
    const Solution today = exact::solve(p, {.time_limit_s = 60.0});
    // The tree without subset-row cuts, so that both rules get used (the
    // cuts' tighter roots need fewer branches); `today` cuts (the default).
    const Solution bp = exact::solve(p, {.time_limit_s = 60.0, .branching = true, .cuts = exact::Cuts::none});
    ASSERT_EQ(today.status, Status::optimal);
    ASSERT_EQ(bp.status, Status::optimal);
    EXPECT_NEAR(bp.objective, today.objective, tol(today.objective));
    EXPECT_EQ(violation(p, bp), "");
    task_visit += extra(bp, "bp_task_visit_branches");
    agent_task += extra(bp, "bp_agent_task_branches");
  }
  EXPECT_GT(task_visit, 0.0);
  EXPECT_GT(agent_task, 0.0);
}

/// A tiny instance whose tree branches (bp_nodes > 2) and its optimum.
std::pair<Problem, double> branching_instance() {
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    Problem p = tiny_problem(seed * 7919 + 3, {});
    const Solution s = exact::solve(p, {.time_limit_s = 30.0, .branching = true});
    if (extra(s, "bp_nodes") > 2) return {p, brute_force(p).objective};
  }
  ADD_FAILURE() << "no tiny instance branches";
  return {tiny_problem(1, {}), 0.0};
}

TEST(ExactBranchAndPrice, NodeLimitedRunKeepsTheCertificate) {
  const auto [p, optimum] = branching_instance();
  SCOPED_TRACE(p.name());
  const Solution s = exact::solve(p, {.time_limit_s = 30.0, .max_bp_nodes = 1, .branching = true});
  EXPECT_LE(s.objective, optimum + tol(optimum));
  ASSERT_TRUE(s.bound.has_value());
  EXPECT_GE(*s.bound, optimum - tol(optimum));
  EXPECT_EQ(violation(p, s), "");
  // The full tree needs more than one node: one node leaves it open.
  EXPECT_EQ(s.status, Status::feasible);
  EXPECT_EQ(extra(s, "work_limited"), 1.0);
  EXPECT_EQ(extra(s, "bp_nodes"), 1.0);
  EXPECT_GT(extra(s, "bp_open_nodes"), 0.0);
}

TEST(ExactBranchAndPrice, TakesOverWhenTheGapEnumerationIsIncomplete) {
  // A one-label gap enumeration never completes: the default `exact` then
  // proves the optimum by branch-and-price (without full enumeration). With
  // the root keeping every set's best order (docs/exact.md "Bound") the root
  // bound closes more tiny instances, so more seeds are drawn to meet some
  // with an LP gap. Without subset-row cuts: with them the root closes
  // every one of these instances.
  long long used = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const Problem p = tiny_problem(seed * 7919 + 5, {});
    SCOPED_TRACE(p.name());
    const double optimum = brute_force(p).objective;
    const Solution s =
        exact::solve(p, {.time_limit_s = 30.0, .enumeration_budget = 0, .gap_enumeration_budget = 1,
                         .cuts = exact::Cuts::none});
    ASSERT_EQ(s.status, Status::optimal);
    EXPECT_NEAR(s.objective, optimum, tol(optimum));
    EXPECT_GE(*s.bound, optimum - tol(optimum));
    used += extra(s, "bp_nodes") > 0 ? 1 : 0;
  }
  EXPECT_GT(used, 0);
}

TEST(ExactBranchAndPrice, SameResultForOneAndTwoThreads) {
  const auto [p, optimum] = branching_instance();
  const Solution one = exact::solve(p, {.time_limit_s = 30.0, .threads = 1, .branching = true});
  const Solution two = exact::solve(p, {.time_limit_s = 30.0, .threads = 2, .branching = true});
  EXPECT_EQ(one.status, two.status);
  EXPECT_EQ(one.objective, two.objective);
  EXPECT_EQ(*one.bound, *two.bound);
  EXPECT_EQ(extra(one, "bp_nodes"), extra(two, "bp_nodes"));
  EXPECT_NEAR(one.objective, optimum, tol(optimum));
}

TEST(ExactBranching, TaskVisitOnAFractionalTask) {
  // Task 0 covered half: s_0 = 0.5.
  const Decisions d = no_decisions(2, 3);
  const std::vector<exact::Column> cols{column(0, {0, 1}), column(1, {1})};
  const auto b = choose_branch(d, 2, cols, {0.5, 0.5});
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->rule, BranchRule::task_visit);
  EXPECT_EQ(b->task, 0);
  EXPECT_TRUE(b->first.is_removed(0, 0) && b->first.is_removed(1, 0));
  EXPECT_FALSE(b->first.forced[0]);
  EXPECT_TRUE(b->second.forced[0]);
  EXPECT_FALSE(b->second.is_removed(0, 0) || b->second.is_removed(1, 0));
  EXPECT_FALSE(exact::detail::admits(b->first, cols[0]));
  EXPECT_TRUE(exact::detail::admits(b->first, cols[1]));
}

TEST(ExactBranching, AgentTaskWhenEveryTaskSumIsIntegral) {
  // s_0 = 1 but split between agents 0 and 1.
  const Decisions d = no_decisions(2, 2);
  const std::vector<exact::Column> cols{column(0, {0}), column(1, {0})};
  const auto b = choose_branch(d, 2, cols, {0.5, 0.5});
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->rule, BranchRule::agent_task);
  EXPECT_EQ(b->agent, 0);
  EXPECT_EQ(b->task, 0);
  EXPECT_TRUE(b->first.is_removed(0, 0));
  EXPECT_FALSE(b->first.is_removed(1, 0));
  EXPECT_TRUE(b->second.is_removed(1, 0));
  EXPECT_FALSE(b->second.is_removed(0, 0));
}

TEST(ExactBranching, ForcedTaskIsNotBranchedAgainAndIntegralHasNoBranch) {
  Decisions d = no_decisions(1, 2);
  d.forced[0] = 1;
  // Task 0 forced, covered half (an artificial column holds the rest), one
  // agent only: no rule adds a decision.
  EXPECT_FALSE(choose_branch(d, 1, {column(0, {0})}, {0.5}).has_value());
  // Integral solution: no branch.
  const Decisions free = no_decisions(2, 2);
  EXPECT_FALSE(choose_branch(free, 2, {column(0, {0}), column(1, {1})}, {1.0, 1.0}).has_value());
}

TEST(ExactBranching, RestrictedGraphsLoseTheRemovedTasks) {
  const Problem p = tiny_problem(11, {.max_agents = 2, .max_tasks = 5});
  std::vector<exact::AgentGraph> graphs;
  for (AgentIndex i = 0; i < p.num_agents(); ++i) graphs.push_back(exact::build_agent_graph(p, i));
  ASSERT_FALSE(graphs[0].tasks.empty());
  const TaskIndex j = graphs[0].tasks.front();
  Decisions d = no_decisions(p.num_agents(), p.num_tasks());
  d.remove(0, j);
  const auto restricted = exact::detail::restrict_graphs(graphs, d);
  EXPECT_EQ(std::count(restricted[0].tasks.begin(), restricted[0].tasks.end(), j), 0);
  EXPECT_EQ(restricted[0].usable[static_cast<std::size_t>(j)], 0);
  EXPECT_EQ(restricted[0].tasks.size() + 1, graphs[0].tasks.size());
  if (p.num_agents() > 1) {
    EXPECT_EQ(restricted[1].tasks, graphs[1].tasks);
  }
}

TEST(ExactMasterLp, ForcedRowUsesTheArtificialUntilAColumnCoversIt) {
  exact::MasterLp lp(2, 1);
  lp.force_task(0, 10.0);
  lp.add(column(0, {1}));  // score 1, does not cover task 0
  ASSERT_TRUE(lp.solve());
  EXPECT_NEAR(lp.artificial_sum(), 1.0, 1e-9);
  EXPECT_NEAR(lp.objective(), 1.0 - 10.0, 1e-9);
  lp.add(column(0, {0}));
  ASSERT_TRUE(lp.solve());
  EXPECT_NEAR(lp.artificial_sum(), 0.0, 1e-9);
  EXPECT_NEAR(lp.objective(), 1.0, 1e-9);
  ASSERT_EQ(lp.values().size(), 2u);
  EXPECT_NEAR(lp.values()[1], 1.0, 1e-9);
}

}  // namespace
}  // namespace teamtask::testing
