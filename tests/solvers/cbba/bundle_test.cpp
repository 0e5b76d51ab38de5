// Bundle building (seed 2.4, eq. 2.2-2.5) on hand-made states.

#include <algorithm>

#include <gtest/gtest.h>

#include "instances/generate.hpp"
#include "solvers/cbba/agent_state.hpp"
#include "solvers/cbba/bid_rule.hpp"
#include "solvers/cbba/bundle.hpp"
#include "tests/solvers/cbba/fixtures.hpp"

namespace teamtask::cbba {
namespace {

using V = std::vector<TaskIndex>;
using T = std::vector<double>;

V path_of(const AgentState& a) { return {a.path().tasks().begin(), a.path().tasks().end()}; }
T times_of(const AgentState& a) { return {a.path().times().begin(), a.path().times().end()}; }

TEST(Bundle, AddsHighestScoreFirstWithFixedTimes) {
  const Problem p = testing::line_problem(2);
  AgentState a(p, 0);
  EXPECT_EQ(build_bundle(p, a, false), 4);
  EXPECT_EQ(a.bundle(), (V{0, 1, 2, 3}));
  EXPECT_EQ(a.bundle_bids(), (T{100, 90, 80, 70}));
  EXPECT_EQ(times_of(a), (T{10, 20, 30, 40}));
  for (TaskIndex j = 0; j < 4; ++j) {
    EXPECT_EQ(a.z()[j], 0);
    EXPECT_EQ(a.y()[j], 100.0 - 10.0 * j);
  }
}

TEST(Bundle, BundleOrderDiffersFromPathOrder) {
  // Task 3 is worth most: added first, flown last.
  const Problem p = testing::line_problem(2, 4, {}, [](Problem::Data& d) { d.tasks[3].value = 500; });
  AgentState a(p, 0);
  build_bundle(p, a, false);
  EXPECT_EQ(a.bundle().front(), 3);
  EXPECT_EQ(path_of(a).back(), 3);
  EXPECT_EQ(times_of(a).back(), 40.0);
}

TEST(Bundle, StopsAtMaxBundle) {
  const Problem p = testing::line_problem(2, 2);
  AgentState a(p, 0);
  EXPECT_EQ(build_bundle(p, a, false), 2);
  EXPECT_EQ(a.bundle(), (V{0, 1}));
  EXPECT_EQ(build_bundle(p, a, false), 0);  // full
}

TEST(Bundle, SkipsTasksWonByHigherBids) {
  const Problem p = testing::line_problem(2);
  AgentState a(p, 0);
  a.set_belief(0, 1, 150.0);
  a.set_belief(2, 1, 80.5);
  EXPECT_EQ(build_bundle(p, a, false), 2);  // nothing else is winnable
  EXPECT_EQ(a.bundle(), (V{1, 3}));
  EXPECT_EQ(a.z()[0], 1);
  EXPECT_EQ(a.z()[2], 1);
}

TEST(Bundle, EqualBidWinsAgainstHigherIndexOnly) {
  const Problem p = testing::line_problem(3, 1, {}, [](Problem::Data& d) {
    d.agents[1].start = {0, 0, 0};  // agent 1 scores exactly like agent 0
  });
  AgentState a0(p, 0);
  a0.set_belief(0, 1, 100.0);  // agent 1 bid the same 100
  build_bundle(p, a0, false);
  EXPECT_EQ(a0.bundle(), (V{0}));  // the lower index wins the tie
  AgentState a1(p, 1);
  a1.set_belief(0, 0, 100.0);
  build_bundle(p, a1, false);
  EXPECT_EQ(a1.bundle(), (V{1}));  // beaten on the tie: takes the next task
}

TEST(Bundle, EqualScoresGoToTheLowestTask) {
  const Problem p = testing::line_problem(1, 1, {}, [](Problem::Data& d) {
    for (Task& t : d.tasks) t.value = 50;
  });
  AgentState a(p, 0);
  build_bundle(p, a, false);
  EXPECT_EQ(a.bundle(), (V{0}));
}

TEST(Bundle, NeverAddsNonPositiveOrInfeasibleTasks) {
  const Problem p = testing::line_problem(1, 4, {}, [](Problem::Data& d) {
    d.agents[0].fuel = 3.0;          // task j costs 30 (j + 1): only tasks 0, 1 pay
    d.tasks[1].end = 5;              // ... and task 1 cannot be reached by t = 5
  });
  AgentState a(p, 0);
  build_bundle(p, a, false);
  EXPECT_EQ(a.bundle(), (V{0}));
  EXPECT_EQ(a.bundle_bids(), (T{70}));
}

TEST(Bundle, LevelsShrinkAsThePathGrows) {
  const Problem p = testing::line_problem(1, 4, {}, [](Problem::Data& d) {
    d.tasks[3].pos = {5, 0, 0};  // reachable at t = 5 <= 8 on its own ...
    d.tasks[3].end = 8;
    d.tasks[3].duration = 3;     // ... but not before or after task 0 (t = 10)
  });
  AgentState a(p, 0);
  build_bundle(p, a, false);
  // Task 3 is possible on the empty path and infeasible once task 0 occupies
  // t = 10 (its bound 70 comes up at depth 3, after tasks 1 and 2): dropped.
  EXPECT_EQ(a.bundle(), (V{0, 1, 2}));
  ASSERT_TRUE(a.lazy_bids.has_value());
  std::vector<LazyBids::Record> history;
  a.lazy_bids->history(3, history);
  ASSERT_EQ(history.size(), 2u);
  EXPECT_TRUE(history[0].alive());
  EXPECT_EQ(history[0].depth, 0);
  EXPECT_EQ(history[0].score, 70.0);
  EXPECT_FALSE(history[1].alive());
  EXPECT_EQ(history[1].depth, 3);
  // Tasks 1 and 2 were evaluated once more each (at the depth they were
  // picked); nothing else was recomputed.
  EXPECT_EQ(a.lazy_bids->evaluations(), 4 + 3);
}

// Fuel 0 and every task reachable by its window's start in any bundle: all
// twenty bids tie at their value 100, the highest c_ij any path can give
// them (the ceiling of lazy_bids.hpp). The lazy cache refreshes only the top
// at each depth; before the ceiling rule every tied task was re-scored at
// every depth (20 + 190 evaluations).
TEST(Bundle, TiedBidsAtTheirCeilingAreNotRescored) {
  const Problem p = testing::line_problem(1, 20, {}, [](Problem::Data& d) {
    d.agents[0].fuel = 0.0;
    d.tasks.clear();
    for (int j = 0; j < 20; ++j) {
      const double start = 100.0 * (j + 1);
      d.tasks.push_back(Task{.id = j, .type = "t", .value = 100.0, .start = start, .end = start + 1,
                             .pos = {10.0 * (j + 1), 0, 0}, .discount = 0.1});
    }
  });
  AgentState a(p, 0);
  EXPECT_EQ(build_bundle(p, a, false), 20);
  V in_order(20);
  for (int j = 0; j < 20; ++j) in_order[static_cast<std::size_t>(j)] = j;
  EXPECT_EQ(a.bundle(), in_order);  // ties: the lowest task first
  EXPECT_EQ(path_of(a), in_order);
  for (int j = 0; j < 20; ++j) EXPECT_EQ(a.bundle_bids()[static_cast<std::size_t>(j)], 100.0);
  ASSERT_TRUE(a.lazy_bids.has_value());
  EXPECT_EQ(a.lazy_bids->evaluations(), 20 + 19);  // depth 0, then the top once per depth
}

// A task that could not be won is parked by the lazy cache; a change of its
// belief brings it back for the next build.
TEST(Bundle, ParkedTaskReturnsWhenItsBeliefChanges) {
  const Problem p = testing::line_problem(2);
  AgentState a(p, 0);
  a.set_belief(0, 1, 150.0);  // beyond reach of agent 0's 100
  build_bundle(p, a, false);
  EXPECT_EQ(a.bundle(), (V{1, 2, 3}));
  a.set_belief(0, kNone, 0.0);  // agent 1 let it go
  EXPECT_EQ(build_bundle(p, a, false), 1);
  EXPECT_EQ(a.bundle(), (V{1, 2, 3, 0}));
  EXPECT_EQ(times_of(a), (T{10, 20, 30, 40}));
}

// Path fuel: task A (x = 100, value 150) costs 100, c = 50; task B (x = 110,
// value 80) alone costs 110 (c < 0) but after A only 10 more (c = 70 > 50).
Problem growing_gain_problem() {
  Problem::Data d{.name = "growing", .max_bundle = 2, .fuel_model = FuelModel::path};
  d.agents.push_back(Agent{.id = 0, .type = "u", .velocity = 1, .fuel = 1});
  d.agents.push_back(Agent{.id = 1, .type = "u", .start = {0, 1e5, 0}, .velocity = 1});
  d.tasks.push_back(Task{.id = 0, .type = "t", .value = 150, .end = 1000, .pos = {100, 0, 0}});
  d.tasks.push_back(Task{.id = 1, .type = "t", .value = 80, .end = 1000, .pos = {110, 0, 0}});
  return Problem(std::move(d));
}

TEST(Bundle, WithoutWarpingTheBidIsTheMarginal) {
  const Problem p = growing_gain_problem();
  AgentState a(p, 0);
  build_bundle(p, a, false);
  EXPECT_EQ(a.bundle(), (V{0, 1}));
  EXPECT_DOUBLE_EQ(a.y()[0], 50.0);
  EXPECT_DOUBLE_EQ(a.y()[1], 70.0);  // gains grow under the path model
}

TEST(Bundle, BidWarpingCapsAtThePreviousBid) {
  const Problem p = growing_gain_problem();
  AgentState a(p, 0);
  build_bundle(p, a, true);
  EXPECT_EQ(a.bundle(), (V{0, 1}));
  EXPECT_DOUBLE_EQ(a.y()[0], 50.0);
  EXPECT_DOUBLE_EQ(a.y()[1], 50.0);  // min(70, 50)
}

TEST(Bundle, WarpedBidMustStillBeatTheWinner) {
  const Problem p = growing_gain_problem();
  AgentState a(p, 0);
  // Agent 1 holds task 1 at 60: the true marginal 70 would win, the warped
  // bid 50 does not.
  a.set_belief(1, 1, 60.0);
  build_bundle(p, a, true);
  EXPECT_EQ(a.bundle(), (V{0}));
  AgentState b(p, 0);
  b.set_belief(1, 1, 60.0);
  build_bundle(p, b, false);
  EXPECT_EQ(b.bundle(), (V{0, 1}));
}

// The path fuel model keeps exact levels: the cached level of every depth (best gap kept with its runner-up, refreshed
// from the two new gaps) equals a fresh best_insertion into that prefix, also
// after truncations and rebuilds with some tasks taken by another agent.
TEST(Bundle, CachedLevelsEqualFreshBestInsertion) {
  using instances::Family;
  int checked = 0;
  for (const Family family : {Family::uniform, Family::clustered, Family::tight_windows,
                              Family::heterogeneous, Family::return_deadline}) {
    for (const FuelModel fuel : {FuelModel::path}) {  // constant: lazy cache, next test
      for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        const Problem p = instances::generate({.family = family, .agents = 3, .tasks = 60,
                                               .seed = seed, .max_bundle = 8, .fuel_model = fuel});
        for (AgentIndex i = 0; i < p.num_agents(); ++i) {
          AgentState a(p, i);
          const AgentIndex other = i == 0 ? 1 : 0;
          for (int pass = 0; pass < 3; ++pass) {
            build_bundle(p, a, false);
            const std::vector<TaskIndex> built = a.bundle();
            const int size = static_cast<int>(built.size());
            for (int d = size; d >= 0; --d) {
              a.truncate_bundle(d);
              if (d >= p.max_bundle() || d >= a.valid_levels) continue;
              for (const Candidate& c : a.levels[static_cast<std::size_t>(d)]) {
                const scoring::Insertion fresh = a.path().best_insertion(c.task);
                ASSERT_TRUE(fresh.feasible()) << p.name() << " d=" << d << " task " << c.task;
                EXPECT_EQ(c.position, fresh.position) << p.name() << " d=" << d << " task " << c.task;
                EXPECT_EQ(c.score, fresh.marginal) << p.name() << " d=" << d << " task " << c.task;
                ++checked;
              }
            }
            // Next pass: the bundle is released and some tasks (among them
            // the first choice) go to another agent, so other paths are built.
            for (const TaskIndex j : built) a.set_belief(j, kNone, 0.0);
            if (size > 0) a.set_belief(built.front(), other, 1e12);
            for (const Candidate& c : a.levels[0]) {
              if (c.task % (pass + 2) == 0) a.set_belief(c.task, other, 1e12);
            }
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

/// The pick of eq. 2.4 at depth d computed from scratch: a fresh
/// best_insertion of every task into the prefix, winnable against (z0, y0).
TaskIndex fresh_pick(const Problem& p, AgentState& a, int d, const std::vector<AgentIndex>& z0,
                     const std::vector<double>& y0, bool warping, double& score) {
  const scoring::PathState prefix = a.prefix_path(d);
  TaskIndex best = kNone;
  for (TaskIndex j = 0; j < p.num_tasks(); ++j) {
    if (!p.compatible(a.self(), j)) continue;
    if (std::find(a.bundle().begin(), a.bundle().begin() + d, j) != a.bundle().begin() + d) continue;
    const scoring::Insertion ins = prefix.best_insertion(j);
    if (!ins.feasible()) continue;
    const double c = ins.marginal;
    const double bid = (warping && d > 0) ? std::min(c, a.bundle_bids()[static_cast<std::size_t>(d - 1)]) : c;
    if (!(bid > 0.0) || !beats(bid, a.self(), y0[j], z0[j])) continue;
    if (best == kNone || c > score) {
      best = j;
      score = c;
    }
  }
  return best;
}

// Constant fuel: the lazy cache (bounds from shorter prefixes, refreshed at
// the top) picks exactly what a fresh evaluation of every task picks, at
// every depth, after truncations and with beliefs that make some tasks
// winnable only at some depths; with and without bid warping.
/// Builds each agent's bundle of `p` in four passes (the back half released
/// and some beliefs raised between them) and compares every pick of the lazy
/// cache with a fresh greedy pick; returns the number of picks compared.
/// `hashed_slots`: the cache keeps its slots in the hash table of large
/// instances instead of the dense one (LazyBids::kDenseSlotTasks).
int check_lazy_against_fresh(const Problem& p, bool warping, bool hashed_slots = false) {
  int checked = 0;
  for (AgentIndex i = 0; i < p.num_agents(); ++i) {
    AgentState a(p, i);
    EXPECT_TRUE(a.lazy_bids.has_value());
    if (!a.lazy_bids.has_value()) return checked;
    if (hashed_slots) a.lazy_bids.emplace(p, i, 0);
    const AgentIndex other = i == 0 ? 1 : 0;
    for (int pass = 0; pass < 4; ++pass) {
      const std::vector<AgentIndex> z0 = a.z();
      const std::vector<double> y0 = a.y();
      const int from = static_cast<int>(a.bundle().size());
      build_bundle(p, a, warping);
      const int size = static_cast<int>(a.bundle().size());
      for (int d = from; d <= size && d < p.max_bundle(); ++d) {
        double score = 0.0;
        const TaskIndex want = fresh_pick(p, a, d, z0, y0, warping, score);
        if (d == size) {
          EXPECT_EQ(want, kNone) << p.name() << " d=" << d;
          continue;
        }
        EXPECT_EQ(want, a.bundle()[static_cast<std::size_t>(d)]) << p.name() << " d=" << d;
        EXPECT_EQ(score, a.bundle_scores()[static_cast<std::size_t>(d)]) << p.name() << " d=" << d;
        ++checked;
      }
      // Next pass: release the back half; the first choice goes to
      // another agent for good, every third task to a modest bid that
      // only high-value tasks beat.
      const std::vector<TaskIndex> built = a.bundle();
      const int keep = size / 2;
      for (int n = keep; n < size; ++n) a.set_belief(built[static_cast<std::size_t>(n)], kNone, 0.0);
      a.truncate_bundle(keep);
      if (keep < size) a.set_belief(built[static_cast<std::size_t>(keep)], other, 1e12);
      for (TaskIndex j = pass; j < p.num_tasks(); j += 3) {
        if (a.z()[j] != i) a.set_belief(j, other, 20.0 + 10.0 * pass);
      }
    }
  }
  return checked;
}

TEST(Bundle, LazyPicksEqualFreshGreedy) {
  using instances::Family;
  int checked = 0;
  for (const Family family : {Family::uniform, Family::clustered, Family::tight_windows,
                              Family::heterogeneous, Family::return_deadline}) {
    for (const bool warping : {false, true}) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const Problem p =
            instances::generate({.family = family, .agents = 3, .tasks = 60, .seed = seed, .max_bundle = 8});
        for (const bool hashed : {false, true}) checked += check_lazy_against_fresh(p, warping, hashed);
      }
    }
  }
  EXPECT_GT(checked, 500);
}

// The same on the tied bids of the Python port's model (mit profile, fuel 0:
// most c_ij are exactly the task's value 100, its ceiling, lazy_bids.hpp),
// where the ceiling rule decides which tied bounds are left unrefreshed.
TEST(Bundle, LazyPicksEqualFreshGreedyOnTiedBids) {
  int checked = 0;
  int ties = 0;
  for (const bool warping : {false, true}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      Problem::Data d = instances::generate({.family = instances::Family::uniform, .agents = 4, .tasks = 40,
                                             .seed = seed, .max_bundle = 20,
                                             .profile = instances::Profile::mit})
                            .data();
      for (Agent& agent : d.agents) agent.fuel = 0.0;
      const Problem p(std::move(d));
      for (const bool hashed : {false, true}) checked += check_lazy_against_fresh(p, warping, hashed);
      AgentState a(p, 0);
      build_bundle(p, a, warping);
      ties += static_cast<int>(std::count(a.bundle_scores().begin(), a.bundle_scores().end(), 100.0));
    }
  }
  EXPECT_GT(checked, 200);
  EXPECT_GT(ties, 20);  // the instances do tie
}

}  // namespace
}  // namespace teamtask::cbba
