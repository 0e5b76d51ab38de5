// Identical agents priced once per class (solvers/exact/agent_classes.hpp,
// docs/exact.md "Identical agents"): on teams of 2-4 copies of one agent,
// exact and lp-bound with classes equal themselves without
// (Options::share_identical_agents = false) and the brute force (and the
// compact MILP: every reward here is time-independent), by the pool, by the
// labeling pricing and by branch-and-price; agents that differ in one
// attribute are never put in one class; a branch-and-price decision on
// one member splits its class.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "brute_force.hpp"
#include "compact_milp.hpp"
#include "solvers/exact/agent_classes.hpp"
#include "solvers/exact/branching.hpp"
#include "solvers/exact/exact.hpp"
#include "tiny.hpp"

namespace teamtask::testing {
namespace {

double tol(double z) { return 1e-6 * std::max(1.0, std::abs(z)); }

double extra(const Solution& s, const std::string& key) {
  const auto it = s.stats.extra.find(key);
  return it == s.stats.extra.end() ? 0.0 : it->second;
}

/// Three copies of a generated instance's first agent (every task allowed), path fuel.
Problem generated_team(instances::Family family, std::uint64_t seed) {
  Problem::Data d = family_problem(family, 3, 16 + static_cast<int>(seed % 3) * 4, seed, FuelModel::path).data();
  d.compatibility.reset();
  for (Agent& a : d.agents) {
    const int id = a.id;
    a = d.agents.front();
    a.id = id;
  }
  return Problem(std::move(d));
}

std::vector<exact::AgentGraph> graphs_of(const Problem& p) {
  std::vector<exact::AgentGraph> out;
  for (AgentIndex i = 0; i < p.num_agents(); ++i) out.push_back(exact::build_agent_graph(p, i));
  return out;
}

/// The ways exact reaches its proof on a tiny instance: the full pool, the
/// labeling pricing (no pool) with the gap enumeration, branch-and-price.
std::vector<std::pair<std::string, exact::Options>> paths() {
  return {{"pool", {.time_limit_s = 30.0}},
          {"labeling", {.time_limit_s = 30.0, .enumeration_budget = 0}},
          {"branch-and-price", {.time_limit_s = 30.0, .enumeration_budget = 0, .branching = true}}};
}

/// exact with and without classes, by every path, equals `optimum`; both
/// lp-bounds equal each other (the LP optimum at convergence).
void expect_same_optimum(const Problem& p, double optimum) {
  for (auto [name, options] : paths()) {
    SCOPED_TRACE(name);
    options.share_identical_agents = true;
    const Solution shared = exact::solve(p, options);
    options.share_identical_agents = false;
    const Solution separate = exact::solve(p, options);
    ASSERT_EQ(shared.status, Status::optimal);
    ASSERT_EQ(separate.status, Status::optimal);
    EXPECT_NEAR(shared.objective, optimum, tol(optimum));
    EXPECT_NEAR(separate.objective, optimum, tol(optimum));
    EXPECT_EQ(violation(p, shared), "");
  }
  exact::Options o{.time_limit_s = 30.0, .enumeration_budget = 0};
  const Solution shared = exact::lp_bound(p, o);
  o.share_identical_agents = false;
  const Solution separate = exact::lp_bound(p, o);
  ASSERT_TRUE(shared.bound && separate.bound);
  EXPECT_EQ(extra(shared, "converged"), 1.0);
  EXPECT_EQ(extra(separate, "converged"), 1.0);
  EXPECT_NEAR(*shared.bound, *separate.bound, tol(*separate.bound));
  EXPECT_GE(*shared.bound, optimum - tol(optimum));
}

TEST(IdenticalAgents, TeamsEqualBruteForceAndTheCompactMilp) {
  int shared_classes = 0;
  for (int m = 2; m <= 4; ++m) {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const Problem p(identical_team(seed * 2654435761ULL + static_cast<std::uint64_t>(m), m, m == 4 ? 6 : 7));
      SCOPED_TRACE(p.name());
      const auto classes = exact::agent_classes(graphs_of(p), true);
      ASSERT_EQ(classes.size(), 1u);  // copies of one agent: one class
      ASSERT_EQ(classes.front().size(), static_cast<std::size_t>(m));
      ++shared_classes;
      const double optimum = brute_force(p).objective;
      EXPECT_NEAR(compact_milp(p).objective, optimum, tol(optimum));
      expect_same_optimum(p, optimum);
    }
  }
  EXPECT_EQ(shared_classes, 30);
}

TEST(IdenticalAgents, SharingIsDeterministicAcrossThreads) {
  for (const std::uint64_t seed : {1, 5}) {
    const Problem p = generated_team(instances::Family::clustered, seed);
    SCOPED_TRACE(p.name());
    for (const bool branching : {false, true}) {
      const exact::Options one{.time_limit_s = 60.0, .threads = 1, .enumeration_budget = 0, .branching = branching};
      exact::Options two = one;
      two.threads = 2;
      const Solution a = exact::solve(p, one), b = exact::solve(p, two);
      ASSERT_EQ(a.status, Status::optimal);
      EXPECT_EQ(a.objective, b.objective);
      EXPECT_EQ(a.bound, b.bound);
      for (const char* key : {"labels", "cg_rounds", "lp_bound", "bp_nodes", "root_columns"}) {
        EXPECT_EQ(extra(a, key), extra(b, key)) << key;
      }
    }
  }
}

/// The attribute one agent of a team is given differently.
enum class Differs { speed, start, fuel, avail, return_by, home };

void change(Agent& a, Differs what) {
  switch (what) {
    case Differs::speed: a.velocity *= 1.25; break;
    case Differs::start: a.start.x += 7.0; break;
    case Differs::fuel: a.fuel += 0.05; break;
    case Differs::avail: a.avail += 5.0; break;
    case Differs::return_by: a.return_by = a.return_by.value_or(400.0) - 20.0; break;
    case Differs::home: {
      if (!a.return_by) a.return_by = 400.0;
      a.return_to = Point{a.home().x + 9.0, a.home().y, a.home().z};
      break;
    }
  }
}

TEST(IdenticalAgents, AgentsDifferingInOneAttributeDoNotShare) {
  for (const Differs what : {Differs::speed, Differs::start, Differs::fuel, Differs::avail, Differs::return_by,
                             Differs::home}) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      Problem::Data d = identical_team(seed * 104729 + static_cast<std::uint64_t>(what), 3, 7);
      // Every task possible for every agent, so only the attribute tells them apart.
      d.compatibility.reset();
      change(d.agents.back(), what);
      const Problem p(std::move(d));
      SCOPED_TRACE(p.name() + " differs in attribute " + std::to_string(static_cast<int>(what)));
      const auto graphs = graphs_of(p);
      EXPECT_FALSE(exact::same_pricing(graphs[0], graphs[2]));
      EXPECT_TRUE(exact::same_pricing(graphs[0], graphs[1]));
      const auto classes = exact::agent_classes(graphs, true);
      ASSERT_EQ(classes.size(), 2u);
      EXPECT_EQ(classes[0], (std::vector<AgentIndex>{0, 1}));
      EXPECT_EQ(classes[1], (std::vector<AgentIndex>{2}));
      expect_same_optimum(p, brute_force(p).objective);
    }
  }
}

TEST(IdenticalAgents, LatestStartSeparatesAnAgent) {
  const Problem p(identical_team(31, 3, 7));
  exact::Options o{.time_limit_s = 30.0, .enumeration_budget = 0};
  o.latest_start[p.agent(1).id] = 40.0;
  const std::vector<exact::AgentGraph> graphs{exact::build_agent_graph(p, 0), exact::build_agent_graph(p, 1, 40.0),
                                              exact::build_agent_graph(p, 2)};
  ASSERT_GT(p.num_tasks(), 0);
  EXPECT_FALSE(exact::same_pricing(graphs[0], graphs[1]));
  EXPECT_TRUE(exact::same_pricing(graphs[0], graphs[2]));
  const Solution shared = exact::solve(p, o);
  o.share_identical_agents = false;
  const Solution separate = exact::solve(p, o);
  ASSERT_EQ(shared.status, Status::optimal);
  ASSERT_EQ(separate.status, Status::optimal);
  EXPECT_NEAR(shared.objective, separate.objective, tol(separate.objective));
}

TEST(IdenticalAgents, SharingOffGivesOneClassPerAgent) {
  const Problem p(identical_team(5, 4, 6));
  const auto classes = exact::agent_classes(graphs_of(p), false);
  ASSERT_EQ(classes.size(), 4u);
  for (std::size_t i = 0; i < classes.size(); ++i) EXPECT_EQ(classes[i], (std::vector<AgentIndex>{static_cast<AgentIndex>(i)}));
}

TEST(IdenticalAgents, AnAgentTaskDecisionSplitsTheClass) {
  // "j forbidden for agent 1" (branching.hpp rule 2) removes j from agent
  // 1's graph only: agent 1 leaves the class, the others stay together.
  Problem::Data d = identical_team(77, 3, 7);
  d.compatibility.reset();
  const Problem p(std::move(d));
  ASSERT_GT(p.num_tasks(), 0);
  const auto graphs = graphs_of(p);
  TaskIndex j = kNone;
  for (TaskIndex k = 0; k < p.num_tasks() && j == kNone; ++k) {
    if (graphs[1].usable[static_cast<std::size_t>(k)] != 0) j = k;
  }
  ASSERT_NE(j, kNone);
  exact::detail::Decisions decisions = exact::detail::no_decisions(3, p.num_tasks());
  decisions.remove(1, j);
  const auto classes = exact::agent_classes(exact::detail::restrict_graphs(graphs, decisions), true);
  ASSERT_EQ(classes.size(), 2u);
  EXPECT_EQ(classes[0], (std::vector<AgentIndex>{0, 2}));
  EXPECT_EQ(classes[1], (std::vector<AgentIndex>{1}));
}

TEST(IdenticalAgents, BranchAndPriceEqualsBruteForceOnTeams) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    Problem::Data d = identical_team(seed * 6151 + 11, 2 + static_cast<int>(seed % 2), 7);
    d.max_bundle = 2 + static_cast<int>(seed % 2);
    const Problem p(std::move(d));
    SCOPED_TRACE(p.name());
    const double optimum = brute_force(p).objective;
    exact::Options o{.time_limit_s = 30.0, .enumeration_budget = 0, .branching = true};
    const Solution shared = exact::solve(p, o);
    ASSERT_EQ(shared.status, Status::optimal);
    EXPECT_NEAR(shared.objective, optimum, tol(optimum));
    EXPECT_EQ(violation(p, shared), "");
  }
}

TEST(IdenticalAgents, BranchAndPriceSplitsClassesAndStaysExact) {
  // Teams of identical copies of a generated instance's first agent, path
  // fuel: the LP splits task sets between identical agents, agent-task
  // branching (branching.hpp rule 2) then gives members different graphs
  // and the class splits at those nodes. Oracles (too many tasks for the
  // brute force): exact without classes, by branch-and-price and by the
  // gap enumeration.
  const std::vector<std::pair<instances::Family, std::uint64_t>> cases{
      {instances::Family::uniform, 6}, {instances::Family::clustered, 1},
      {instances::Family::clustered, 3}, {instances::Family::clustered, 5}};
  for (const auto& [family, seed] : cases) {
    const Problem p = generated_team(family, seed);
    SCOPED_TRACE(p.name());
    ASSERT_EQ(exact::agent_classes(graphs_of(p), true).size(), 1u);
    // Without subset-row cuts: their tighter root leaves these trees no
    // agent-task branch to make (the default exact below cuts).
    exact::Options o{.time_limit_s = 60.0, .branching = true, .cuts = exact::Cuts::none};
    const Solution shared = exact::solve(p, o);
    o.share_identical_agents = false;
    const Solution separate = exact::solve(p, o);
    const Solution gap_shared = exact::solve(p, {.time_limit_s = 60.0});
    const Solution gap_separate = exact::solve(p, {.time_limit_s = 60.0, .share_identical_agents = false});
    for (const Solution* s : {&shared, &separate, &gap_shared, &gap_separate}) {
      ASSERT_EQ(s->status, Status::optimal);
      EXPECT_NEAR(s->objective, separate.objective, tol(separate.objective));
      EXPECT_EQ(violation(p, *s), "");
    }
    EXPECT_GT(extra(shared, "bp_agent_task_branches"), 0.0);  // the tree split the class
  }
}

TEST(IdenticalAgents, WorkLimitedSharingKeepsValidBoundsAndIsRepeatable) {
  // Label shares per class (column_generation.cpp): a run stopped by
  // max_labels keeps bound >= optimum >= objective and gives the same
  // result for 1 and 2 threads.
  for (const std::uint64_t seed : {1, 3}) {
    const Problem p = generated_team(instances::Family::clustered, seed);
    SCOPED_TRACE(p.name());
    const double optimum = exact::solve(p, {.time_limit_s = 60.0, .share_identical_agents = false}).objective;
    for (const long long labels : {500LL, 5'000LL, 50'000LL}) {
      for (const bool branching : {false, true}) {
        exact::Options o{.time_limit_s = 60.0, .enumeration_budget = 0, .max_labels = labels, .branching = branching};
        const Solution one = exact::solve(p, o);
        o.threads = 2;
        const Solution two = exact::solve(p, o);
        ASSERT_TRUE(one.bound.has_value());
        EXPECT_GE(*one.bound, optimum - tol(optimum)) << labels;
        EXPECT_LE(one.objective, optimum + tol(optimum)) << labels;
        if (one.status == Status::optimal) {
          EXPECT_NEAR(one.objective, optimum, tol(optimum));
        }
        EXPECT_EQ(one.status, two.status);
        EXPECT_EQ(one.objective, two.objective);
        EXPECT_EQ(one.bound, two.bound);
        EXPECT_EQ(extra(one, "labels"), extra(two, "labels"));
        EXPECT_EQ(violation(p, one), "");
        if (labels == 500) {
          EXPECT_EQ(extra(one, "work_limited"), 1.0);  // the limit did stop it
        }
      }
    }
  }
}

TEST(IdenticalAgents, DeadlineCutsKeepValidBounds) {
  // Pricing of a class cut short by the clock: U includes the open labels,
  // so each member's max(mu_i, U) still bounds (docs/exact.md "Identical agents").
  const Problem p = generated_team(instances::Family::clustered, 5);
  const double optimum = exact::solve(p, {.time_limit_s = 60.0, .share_identical_agents = false}).objective;
  for (const double limit : {0.02, 0.05, 0.2}) {
    const Solution s = exact::solve(p, {.time_limit_s = limit, .enumeration_budget = 0});
    ASSERT_TRUE(s.bound.has_value());
    EXPECT_GE(*s.bound, optimum - tol(optimum)) << limit;
    EXPECT_LE(s.objective, optimum + tol(optimum)) << limit;
    const Solution lp = exact::lp_bound(p, {.time_limit_s = limit, .enumeration_budget = 0});
    ASSERT_TRUE(lp.bound.has_value());
    EXPECT_GE(*lp.bound, optimum - tol(optimum)) << limit;
  }
}

}  // namespace
}  // namespace teamtask::testing
