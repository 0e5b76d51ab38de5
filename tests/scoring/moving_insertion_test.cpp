// The insertion query with moving targets (docs/spec.md §4,
// docs/scoring.md#moving-targets) against brute force over the gaps with an
// independent intercept (tests/scoring/moving_reference.hpp), the O(1)
// refresh against a fresh query, and zero velocities against static tasks.

#include <gtest/gtest.h>

#include <random>

#include "scoring/insertion.hpp"
#include "scoring/path_score.hpp"
#include "scoring/repair.hpp"
#include "scoring/retime_plans.hpp"
#include "tests/scoring/moving_reference.hpp"
#include "tests/scoring/random_problem.hpp"

namespace teamtask::scoring {
namespace {

namespace ref = testing::reference;

/// Best gap by brute force: for each gap, the earliest start (eq. 2.2 with
/// non-increasing rewards), feasible when the rest of the path (times fixed)
/// is still reachable; marginal = reward - fuel of the whole path difference.
Insertion brute_force(const Problem& p, AgentIndex i, std::span<const TaskIndex> path,
                      std::span<const double> times, TaskIndex j) {
  const Agent& a = p.agent(i);
  const Task& t = p.task(j);
  const int m = static_cast<int>(path.size());
  Insertion best;
  for (int n = 0; n <= m; ++n) {
    const double prev_finish = n == 0 ? a.avail : times[n - 1] + p.task(path[n - 1]).duration;
    const Point prev = n == 0 ? a.start : ref::position(p, path[n - 1], prev_finish);
    const double lo = std::max(t.start, ref::meet(p, a.velocity, prev, prev_finish, j));
    std::vector<TaskIndex> with(path.begin(), path.end());
    std::vector<double> at(times.begin(), times.end());
    with.insert(with.begin() + n, j);
    at.insert(at.begin() + n, lo);
    if (!ref::times_ok(p, i, with, at, 0.0)) continue;
    const double fuel = p.fuel_model() == FuelModel::constant
                            ? a.fuel * ref::length(a.start, t.pos)
                            : a.fuel * (ref::flown(p, i, with, at) - ref::flown(p, i, path, times));
    const double marginal = reward(t, lo) - fuel;
    if (!best.feasible() || marginal > best.marginal) best = Insertion{.position = n, .time = lo, .marginal = marginal};
  }
  return best;
}

struct Case {
  FuelModel fuel;
  bool returns;
};

class MovingInsertion : public ::testing::TestWithParam<Case> {};

TEST_P(MovingInsertion, MatchesBruteForceAndKeepsPathFeasible) {
  const Case c = GetParam();
  int moving_inserted = 0;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    const Problem p = testing::random_moving_problem(seed, 2, 25, 8, c.fuel, c.returns, 0.6);
    for (AgentIndex i = 0; i < p.num_agents(); ++i) {
      PathState state(p, i);
      std::mt19937 rng(seed * 13 + static_cast<unsigned>(i));
      for (int step = 0; step < 60 && state.size() < p.max_bundle(); ++step) {
        const TaskIndex j = static_cast<TaskIndex>(rng() % p.num_tasks());
        if (state.contains(j) || !p.compatible(i, j)) continue;
        const Insertion got = state.best_insertion(j);
        const Insertion want = brute_force(p, i, state.tasks(), state.times(), j);
        ASSERT_EQ(got.position, want.position) << "seed " << seed << " agent " << i << " task " << j;
        if (!got.feasible()) continue;
        ASSERT_NEAR(got.time, want.time, 1e-6) << "seed " << seed;
        ASSERT_NEAR(got.marginal, want.marginal, 1e-6) << "seed " << seed;
        const double before = evaluate_path(p, i, state.tasks(), state.times()).score();
        state.insert(j, got.position, got.time);
        moving_inserted += p.moves(j) ? 1 : 0;
        const std::vector<TaskIndex> tasks(state.tasks().begin(), state.tasks().end());
        const std::vector<double> times(state.times().begin(), state.times().end());
        ASSERT_TRUE(ref::times_ok(p, i, tasks, times)) << "seed " << seed;
        ASSERT_TRUE(times_feasible(p, i, AgentPlan{.path = tasks, .times = times}));
        const double after = evaluate_path(p, i, tasks, times).score();
        ASSERT_NEAR(after - before, got.marginal, 1e-9);  // marginal = S(p + j) - S(p)
      }
    }
  }
  EXPECT_GT(moving_inserted, 50);
}

INSTANTIATE_TEST_SUITE_P(FuelAndReturn, MovingInsertion,
                         ::testing::Values(Case{FuelModel::constant, false}, Case{FuelModel::constant, true},
                                           Case{FuelModel::path, false}, Case{FuelModel::path, true}),
                         [](const auto& param_info) {
                           return std::string(param_info.param.fuel == FuelModel::path ? "path" : "constant") +
                                  (param_info.param.returns ? "_return" : "");
                         });

TEST(MovingInsertion, RefreshAfterInsertEqualsFreshQuery) {
  for (unsigned seed = 1; seed <= 30; ++seed) {
    for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) {
      const Problem p = testing::random_moving_problem(seed, 1, 40, 12, fuel, seed % 2 == 1, 0.5);
      PathState s(p, 0);
      std::vector<Insertion> cached(p.num_tasks());
      for (TaskIndex k = 0; k < p.num_tasks(); ++k) cached[k] = s.best_insertion(k);
      for (TaskIndex j = 0; j < p.num_tasks() && s.size() < p.max_bundle(); ++j) {
        if (!cached[j].feasible() || !p.compatible(0, j)) continue;
        s.insert(j, cached[j].position, cached[j].time);
        const int at = cached[j].position;
        for (TaskIndex k = 0; k < p.num_tasks(); ++k) {
          if (s.contains(k)) continue;
          const Insertion refreshed = s.refresh_after_insert(k, cached[k], at);
          const Insertion fresh = s.best_insertion(k);
          ASSERT_EQ(refreshed.position, fresh.position) << "seed " << seed << " task " << k;
          ASSERT_EQ(refreshed.time, fresh.time);
          ASSERT_EQ(refreshed.marginal, fresh.marginal);
          cached[k] = refreshed;
        }
      }
    }
  }
}

TEST(MovingInsertion, ZeroVelocityIsBitIdenticalToStatic) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) {
      const Problem fixed = testing::random_problem(seed, 1, 30, 10, fuel, seed % 2 == 0);
      const Problem zero = testing::random_moving_problem(seed, 1, 30, 10, fuel, seed % 2 == 0, 1.0, true);
      PathState a(fixed, 0), b(zero, 0);
      for (TaskIndex j = 0; j < fixed.num_tasks(); ++j) {
        const Insertion x = a.best_insertion(j), y = b.best_insertion(j);
        ASSERT_EQ(x.position, y.position);
        ASSERT_EQ(x.time, y.time);
        ASSERT_EQ(x.lo, y.lo);
        ASSERT_EQ(x.hi, y.hi);
        ASSERT_EQ(x.marginal, y.marginal);
        if (x.feasible() && a.size() < fixed.max_bundle()) {
          a.insert(j, x.position, x.time);
          b.insert(j, y.position, y.time);
        }
      }
    }
  }
}


// `path` fuel with a moving target: a later start costs shadowing fuel, so
// --retime (which maximises the reward) keeps its times only when the full
// score rises (docs/timing.md, "Moving targets").
TEST(MovingRetimePlans, KeepsNewTimesOnlyWhenTheScoreRises) {
  for (const double fuel : {0.01, 0.0001}) {
    Problem::Data d{.name = "shadow", .max_bundle = 1, .fuel_model = FuelModel::path};
    d.agents.push_back(Agent{.id = 0, .type = "u", .velocity = 10, .fuel = fuel});
    d.tasks.push_back(Task{.id = 0, .type = "t", .value = 10, .start = 0, .end = 1000, .pos = {100, 0, 0},
                           .vel = Point{5, 0, 0},
                           .score = {.kind = ScoreFunction::Kind::linear, .slope = -0.01}});
    const Problem p(std::move(d));
    const auto earliest = earliest_times(p, 0, std::vector<TaskIndex>{0});
    ASSERT_TRUE(earliest.has_value());
    EXPECT_NEAR((*earliest)[0], 20.0, 1e-9);  // 100 m ahead, closing at 5 m/s
    std::vector<AgentPlan> plans{AgentPlan{.path = {0}, .times = *earliest}};
    const double before = objective(p, plans);
    const double gain = retime_plans(p, plans);
    const double after = objective(p, plans);
    // Waiting 980 s gains 9.8 in reward and flies 4900 m more in the shadow.
    if (fuel == 0.01) {
      EXPECT_EQ(plans[0].times, *earliest);
      EXPECT_EQ(gain, 0.0);
    } else {
      EXPECT_NEAR(plans[0].times[0], 1000.0, 1e-6);
      EXPECT_NEAR(gain, after - before, 1e-9);
      EXPECT_GT(after, before);
    }
  }
}

}  // namespace
}  // namespace teamtask::scoring
