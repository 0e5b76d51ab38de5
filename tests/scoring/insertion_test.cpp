// The insertion query against a literal transcription of docs/spec.md §3 that
// recomputes every window from the path's times (no caches).

#include "scoring/insertion.hpp"

#include <gtest/gtest.h>

#include <random>

#include "scoring/path_score.hpp"
#include "tests/scoring/random_problem.hpp"

namespace teamtask::scoring {
namespace {

Insertion reference_insertion(const Problem& p, AgentIndex i, std::span<const TaskIndex> path,
                              std::span<const double> times, TaskIndex j) {
  const Agent& a = p.agent(i);
  const Task& t = p.task(j);
  const int m = static_cast<int>(path.size());
  Insertion best;
  for (int n = 0; n <= m; ++n) {
    const Point prev = n == 0 ? a.start : p.task(path[n - 1]).pos;
    const double prev_finish = n == 0 ? a.avail : times[n - 1] + p.task(path[n - 1]).duration;
    const double lo = std::max(t.start, prev_finish + p.distance(prev, t.pos) / a.velocity);
    double hi = t.end;
    if (n < m) {
      hi = std::min(hi, times[n] - t.duration - p.distance(t.pos, p.task(path[n]).pos) / a.velocity);
    } else if (a.return_by) {
      hi = std::min(hi, *a.return_by - t.duration - p.distance(t.pos, a.home()) / a.velocity);
    }
    if (!(lo <= hi + kTimeTolerance)) continue;
    double fuel = 0.0;
    if (p.fuel_model() == FuelModel::constant) {
      fuel = a.fuel * p.distance(a.start, t.pos);
    } else if (n < m) {
      const Point next = p.task(path[n]).pos;
      fuel = a.fuel * (p.distance(prev, t.pos) + p.distance(t.pos, next) - p.distance(prev, next));
    } else {
      fuel = a.fuel * p.distance(prev, t.pos);
      if (a.return_by) {
        fuel += a.fuel * p.distance(t.pos, a.home());
        if (m > 0) fuel -= a.fuel * p.distance(prev, a.home());
      }
    }
    const double marginal = reward(t, lo) - fuel;
    if (best.position == kNone || marginal > best.marginal) {
      best = Insertion{.position = n, .time = lo, .marginal = marginal};
    }
  }
  return best;
}

// Feasibility of fixed times, walked from scratch.
bool times_feasible(const Problem& p, AgentIndex i, std::span<const TaskIndex> path,
                    std::span<const double> times) {
  const Agent& a = p.agent(i);
  double ready = a.avail;
  Point at = a.start;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Task& t = p.task(path[k]);
    if (times[k] + kTimeTolerance < ready + p.distance(at, t.pos) / a.velocity) return false;
    if (times[k] < t.start - kTimeTolerance || times[k] > t.end + kTimeTolerance) return false;
    ready = times[k] + t.duration;
    at = t.pos;
  }
  return !a.return_by || path.empty() ||
         ready + p.distance(at, a.home()) / a.velocity <= *a.return_by + kTimeTolerance;
}

struct Case {
  FuelModel fuel;
  bool returns;
  DistanceRule rule;
};

class InsertionProperty : public ::testing::TestWithParam<Case> {};

TEST_P(InsertionProperty, MatchesSpecTranscriptionAndKeepsPathFeasible) {
  const Case c = GetParam();
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const Problem p = testing::random_problem(seed, 2, 25, 8, c.fuel, c.returns, c.rule);
    for (AgentIndex i = 0; i < p.num_agents(); ++i) {
      PathState state(p, i);
      std::mt19937 rng(seed * 7 + static_cast<unsigned>(i));
      for (int step = 0; step < 60 && state.size() < p.max_bundle(); ++step) {
        const TaskIndex j = static_cast<TaskIndex>(rng() % p.num_tasks());
        if (state.contains(j)) continue;
        const Insertion got = state.best_insertion(j);
        const Insertion want = reference_insertion(p, i, state.tasks(), state.times(), j);
        ASSERT_EQ(got.position, want.position) << "seed " << seed << " task " << j;
        if (!got.feasible()) continue;
        ASSERT_EQ(got.time, want.time);
        ASSERT_NEAR(got.marginal, want.marginal, 1e-9);
        const double before = evaluate_path(p, i, state.tasks(), state.times()).score();
        state.insert(j, got.position, got.time);
        ASSERT_TRUE(times_feasible(p, i, state.tasks(), state.times()));
        const double after = evaluate_path(p, i, state.tasks(), state.times()).score();
        ASSERT_NEAR(after - before, got.marginal, 1e-9);  // marginal = S(p + j) - S(p)
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    FuelAndReturn, InsertionProperty,
    ::testing::Values(Case{FuelModel::constant, false, {}}, Case{FuelModel::constant, true, {}},
                      Case{FuelModel::path, false, {}}, Case{FuelModel::path, true, {}},
                      Case{FuelModel::path, true, {Rounding::floor, 1}}),
    [](const auto& param_info) {
      const Case& c = param_info.param;
      return std::string(c.fuel == FuelModel::path ? "path" : "constant") +
             (c.returns ? "_return" : "") + (c.rule.round == Rounding::floor ? "_floor1" : "");
    });

TEST(Insertion, TiesGoToTheSmallestPosition) {
  // No discount and no fuel: every feasible position scores the same.
  Problem::Data d{.name = "tie", .max_bundle = 3};
  d.agents.push_back(Agent{.id = 0, .type = "u", .velocity = 1});
  for (int j = 0; j < 3; ++j) {
    d.tasks.push_back(Task{.id = j, .type = "t", .value = 5, .start = 0, .end = 1000,
                           .pos = {static_cast<double>(10 * j), 0, 0}});
  }
  const Problem p(std::move(d));
  PathState s(p, 0);
  s.insert(1, 0, 10);
  s.insert(2, 1, 20);
  const Insertion ins = s.best_insertion(0);
  EXPECT_EQ(ins.position, 0);
  EXPECT_EQ(ins.marginal, 5.0);
}

TEST(Insertion, RemoveKeepsOtherTimes) {
  const Problem p = testing::random_problem(3, 1, 10, 5, FuelModel::constant, false);
  PathState s(p, 0);
  for (TaskIndex j = 0; j < p.num_tasks() && s.size() < 3; ++j) {
    if (const Insertion ins = s.best_insertion(j); ins.feasible()) s.insert(j, ins.position, ins.time);
  }
  ASSERT_GE(s.size(), 2);
  const TaskIndex removed = s.tasks()[0];
  const std::vector<double> later(s.times().begin() + 1, s.times().end());
  s.remove(removed);
  EXPECT_FALSE(s.contains(removed));
  EXPECT_EQ(std::vector<double>(s.times().begin(), s.times().end()), later);
}

}  // namespace
}  // namespace teamtask::scoring

namespace teamtask::scoring {
namespace {

// refresh_after_insert must equal a fresh best_insertion after every insert,
// bit for bit, including on rounded distances (no triangle inequality).
TEST(Insertion, RefreshAfterInsertEqualsFreshQuery) {
  for (unsigned seed = 1; seed <= 30; ++seed) {
    for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) {
      const Problem p = testing::random_problem(seed, 1, 40, 12, fuel, seed % 2 == 1,
                                                DistanceRule{Rounding::floor, 0});
      PathState s(p, 0);
      std::vector<Insertion> cached(p.num_tasks());
      for (TaskIndex k = 0; k < p.num_tasks(); ++k) cached[k] = s.best_insertion(k);
      for (TaskIndex j = 0; j < p.num_tasks() && s.size() < p.max_bundle(); ++j) {
        if (!cached[j].feasible()) continue;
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

}  // namespace
}  // namespace teamtask::scoring
