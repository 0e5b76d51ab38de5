// SGA against a naive transcription of docs/spec.md §3 (recompute every pair every
// step), on hand-made tie cases, and through the independent checker.

#include "solvers/sga/sga.hpp"

#include <gtest/gtest.h>

#include "instances/generate.hpp"
#include "model/error.hpp"
#include "scoring/insertion.hpp"
#include "scoring/path_score.hpp"
#include "scoring/repair.hpp"
#include "tests/scoring/moving_reference.hpp"
#include "tests/scoring/random_problem.hpp"
#include "verify/check.hpp"

namespace teamtask::sga {
namespace {

std::vector<AgentPlan> naive_sga(const Problem& p) {
  std::vector<scoring::PathState> paths;
  for (AgentIndex i = 0; i < p.num_agents(); ++i) paths.emplace_back(p, i);
  std::vector<bool> taken(p.num_tasks(), false);
  while (true) {
    double best = 0.0;
    AgentIndex bi = kNone;
    TaskIndex bj = kNone;
    scoring::Insertion bins;
    for (AgentIndex i = 0; i < p.num_agents(); ++i) {
      if (paths[i].size() >= p.max_bundle()) continue;
      for (TaskIndex j = 0; j < p.num_tasks(); ++j) {
        if (taken[j] || !p.compatible(i, j)) continue;
        const scoring::Insertion ins = paths[i].best_insertion(j);
        if (ins.feasible() && ins.marginal > best) {  // strict: lowest agent, then task, wins ties
          best = ins.marginal;
          bi = i;
          bj = j;
          bins = ins;
        }
      }
    }
    if (bi == kNone) break;
    paths[bi].insert(bj, bins.position, bins.time);
    taken[bj] = true;
  }
  std::vector<AgentPlan> plans;
  for (const auto& s : paths) {
    plans.push_back({{s.tasks().begin(), s.tasks().end()}, {s.times().begin(), s.times().end()}});
  }
  return plans;
}

TEST(Sga, EqualsNaiveGreedyOnRandomProblems) {
  for (unsigned seed = 1; seed <= 30; ++seed) {
    for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) {
      const Problem p = testing::random_problem(seed, 4, 30, 4, fuel, seed % 2 == 0);
      const Solution s = solve(p);
      EXPECT_EQ(s.plans, naive_sga(p)) << "seed " << seed;
      EXPECT_DOUBLE_EQ(s.objective, scoring::objective(p, s.plans));
    }
  }
}

TEST(Sga, TiesGoToLowestAgentThenLowestTask) {
  // Two identical agents, two identical tasks at the same place.
  Problem::Data d{.name = "ties", .max_bundle = 1};
  for (int i = 0; i < 2; ++i) d.agents.push_back(Agent{.id = 10 + i, .type = "u", .velocity = 1});
  for (int j = 0; j < 2; ++j) {
    d.tasks.push_back(Task{.id = 5 - j, .type = "t", .value = 3, .end = 100, .pos = {1, 0, 0}});
  }
  const Problem p(std::move(d));
  const Solution s = solve(p);
  // Agent id 10 (index 0) takes the lowest task id 4 (index 0); agent 11 the other.
  ASSERT_EQ(s.plans.size(), 2u);
  EXPECT_EQ(s.plans[0].path, std::vector<TaskIndex>{0});
  EXPECT_EQ(s.plans[1].path, std::vector<TaskIndex>{1});
  EXPECT_DOUBLE_EQ(s.objective, 6.0);
}

TEST(Sga, StopsWhenNoMarginalIsPositive) {
  Problem::Data d{.name = "costly", .max_bundle = 3};
  d.agents.push_back(Agent{.id = 0, .type = "u", .velocity = 1, .fuel = 1.0});
  d.tasks.push_back(Task{.id = 0, .type = "t", .value = 5, .end = 100, .pos = {5, 0, 0}});
  d.tasks.push_back(Task{.id = 1, .type = "t", .value = 5, .end = 100, .pos = {4, 0, 0}});
  const Solution s = solve(Problem(std::move(d)));
  EXPECT_EQ(s.plans[0].path, std::vector<TaskIndex>{1});  // 5 - 5 = 0 is not added
  EXPECT_DOUBLE_EQ(s.objective, 1.0);
}

TEST(Sga, RespectsBundleLimitAndCompatibility) {
  Problem::Data d{.name = "types", .max_bundle = 1};
  d.agents.push_back(Agent{.id = 0, .type = "car", .velocity = 1});
  d.agents.push_back(Agent{.id = 1, .type = "quad", .velocity = 1});
  d.tasks.push_back(Task{.id = 0, .type = "track", .value = 9, .end = 100});
  d.tasks.push_back(Task{.id = 1, .type = "track", .value = 8, .end = 100});
  d.compatibility = std::map<std::string, std::vector<std::string>>{{"quad", {"track"}}};
  const Solution s = solve(Problem(std::move(d)));
  EXPECT_TRUE(s.plans[0].path.empty());
  EXPECT_EQ(s.plans[1].path, std::vector<TaskIndex>{0});
}

class SgaOnFamily : public ::testing::TestWithParam<instances::Family> {};

TEST_P(SgaOnFamily, CheckerAcceptsEverySolution) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    instances::GeneratorOptions o{.family = GetParam(), .agents = 6, .tasks = 30, .seed = seed};
    if (GetParam() == instances::Family::tethered) o.tasks = o.agents;
    for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) {
      o.fuel_model = fuel;
      const Problem p = instances::generate(o);
      const Solution s = solve(p);
      const verify::CheckReport r = verify::check(p, to_record(p, s));
      ASSERT_TRUE(r.ok()) << p.name() << ": " << r.violation->message;
      EXPECT_NEAR(r.objective, s.objective, 1e-6 * std::max(1.0, std::abs(s.objective)));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Families, SgaOnFamily,
                         ::testing::Values(instances::Family::uniform, instances::Family::clustered,
                                           instances::Family::tight_windows,
                                           instances::Family::heterogeneous,
                                           instances::Family::return_deadline,
                                           instances::Family::tethered),
                         [](const auto& param_info) {
                           std::string name = instances::to_string(param_info.param);
                           for (char& ch : name) ch = ch == '-' ? '_' : ch;
                           return name;
                         });

// Moving targets (docs/spec.md §4): zero velocities give the static result
// bit for bit; on moving instances SGA still equals the naive greedy over
// the same insertion query, and its times are feasible (independent intercept).
TEST(Sga, ZeroVelocityIsBitIdenticalToStatic) {
  for (const instances::Family family : {instances::Family::uniform, instances::Family::tight_windows,
                                         instances::Family::return_deadline, instances::Family::heterogeneous}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) {
        const Problem p = instances::generate(
            {.family = family, .agents = 6, .tasks = 30, .seed = seed, .fuel_model = fuel});
        const Problem zero = testing::moving_variant(p, static_cast<unsigned>(seed), 1.0, true);
        const Solution a = solve(p), b = solve(zero);
        EXPECT_EQ(a.plans, b.plans) << p.name();
        EXPECT_EQ(a.objective, b.objective) << p.name();
      }
    }
  }
}

TEST(Sga, MovingTargetsEqualNaiveGreedyAndAreFeasible) {
  int moving_served = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) {
      const Problem p = testing::random_moving_problem(seed, 4, 30, 4, fuel, seed % 2 == 0, 0.5);
      const Solution s = solve(p);
      EXPECT_EQ(s.plans, naive_sga(p)) << "seed " << seed;
      EXPECT_DOUBLE_EQ(s.objective, scoring::objective(p, s.plans));
      for (AgentIndex i = 0; i < p.num_agents(); ++i) {
        EXPECT_TRUE(scoring::times_feasible(p, i, s.plans[i])) << "seed " << seed;
        EXPECT_TRUE(testing::reference::times_ok(p, i, s.plans[i].path, s.plans[i].times)) << "seed " << seed;
        for (const TaskIndex j : s.plans[i].path) moving_served += p.moves(j) ? 1 : 0;
      }
      const verify::CheckReport r = verify::check(p, to_record(p, s));  // the checker's own intercepts
      EXPECT_TRUE(r.ok()) << "seed " << seed << ": " << r.violation->message;
      EXPECT_NEAR(r.objective, s.objective, 1e-6 * std::max(1.0, std::abs(s.objective)));
    }
  }
  EXPECT_GT(moving_served, 100);
}

TEST(Sga, ATargetAsFastAsTheAgentIsNotServed) {
  Problem::Data d{.name = "moving", .max_bundle = 1};
  d.agents.push_back(Agent{.id = 0, .type = "u", .velocity = 1});
  d.tasks.push_back(Task{.id = 0, .type = "t", .value = 1, .end = 10, .vel = Point{1, 0, 0}});
  const Solution s = solve(Problem(std::move(d)));
  EXPECT_TRUE(s.plans[0].path.empty());
}

}  // namespace
}  // namespace teamtask::sga
