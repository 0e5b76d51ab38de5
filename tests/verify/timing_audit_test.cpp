// The eq. 2.2 audit (verify/timing.hpp) and the checker's own rewards of every
// score kind, on the hand-checked instance of fixtures.hpp with task 11 given
// a revisit score: each audit verdict has its own test.

#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.hpp"
#include "verify/timing.hpp"

namespace teamtask::verify {
namespace {

using testing::tiny_problem;
using testing::valid_solution;
using testing::with_consistent_objective;

// Task 11 (index 1): window [40, 200], a gaussian peak at 120, width 20.
void revisit_11(Problem::Data& d) {
  for (Task& t : d.tasks) {
    if (t.id == 11) {
      t.score = {.kind = ScoreFunction::Kind::revisit, .peaks = {{.time = 120.0, .width = 20.0}}};
    }
  }
}

SolutionRecord with_insertion(double lo, double hi, double time, double reward) {
  SolutionRecord s = valid_solution();
  s.insertions = {{.agent = 0, .task = 11, .lo = lo, .hi = hi, .time = time, .reward = reward}};
  return s;
}

TEST(TimingAudit, BestTimeIsAccepted) {
  const Problem p = tiny_problem(revisit_11);
  const InsertionAudit a = audit_insertions(p, with_insertion(45.0, 200.0, 120.0, 50.0));
  EXPECT_TRUE(a.ok());
  EXPECT_EQ(a.checked, 1U);
  EXPECT_LT(a.worst_shortfall, 1e-9);
}

TEST(TimingAudit, EarliestTimeIsShort) {
  const Problem p = tiny_problem(revisit_11);
  const double r45 = 50.0 * std::exp(-0.5 * (75.0 / 20.0) * (75.0 / 20.0));
  const InsertionAudit a = audit_insertions(p, with_insertion(45.0, 200.0, 45.0, r45));
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.violation->kind, ViolationKind::insertion_shortfall);
  EXPECT_NEAR(a.worst_shortfall, 50.0 - r45, 1e-6);
  EXPECT_NEAR(a.worst_best_time, 120.0, 1e-3);
}

TEST(TimingAudit, TimeOutsideTheWindow) {
  const Problem p = tiny_problem(revisit_11);
  const InsertionAudit a = audit_insertions(p, with_insertion(45.0, 100.0, 120.0, 50.0));
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.violation->kind, ViolationKind::insertion_window);
}

TEST(TimingAudit, InvertedWindowIsRejectedNotSwapped) {
  // [60, 50] used to be read as [60, 60]: time 60 passed as the window's best.
  const Problem p = tiny_problem(revisit_11);
  const double r60 = 50.0 * std::exp(-0.5 * (60.0 / 20.0) * (60.0 / 20.0));
  const InsertionAudit a = audit_insertions(p, with_insertion(60.0, 50.0, 60.0, r60));
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.violation->kind, ViolationKind::insertion_window);
  EXPECT_NE(a.violation->message.find("recorded window [60, 50] is inverted (lo exceeds hi by 10)"),
            std::string::npos)
      << a.violation->message;
  // Inverted by less than the time tolerance: the feasible single point lo.
  const double lo = 120.0 + 5e-7;
  const double r = 50.0 * std::exp(-0.5 * (5e-7 / 20.0) * (5e-7 / 20.0));
  EXPECT_TRUE(audit_insertions(p, with_insertion(lo, 120.0, lo, r)).ok());
}

// ---- the path audit ------------------------------------------------------

TEST(PathAudit, LateStartsOfFallingRewardsAreCaughtWithAProvedOptimum) {
  // Agent 0 starts task 11 at 45 although 40 is possible; its reward falls
  // (discount 0.01), so the earliest times are optimal: gain 50 (1 - e^-0.05).
  const Problem p = tiny_problem();
  const PathAudit a = audit_paths(p, valid_solution());
  EXPECT_TRUE(a.ok());
  EXPECT_EQ(a.paths, 2);
  EXPECT_EQ(a.proved, 2);
  const double gain = 50.0 * (1.0 - std::exp(-0.05));
  EXPECT_NEAR(a.best - a.given, gain, 1e-9);
  EXPECT_NEAR(a.worst_gain, gain, 1e-9);
  ASSERT_TRUE(a.worst_agent.has_value());
  EXPECT_EQ(*a.worst_agent, 0);
}

TEST(PathAudit, OptimalTimesGainNothing) {
  const Problem p = tiny_problem();
  SolutionRecord s = valid_solution();
  testing::agent(s, 0).times = {10.0, 40.0};
  const PathAudit a = audit_paths(p, s);
  EXPECT_TRUE(a.ok());
  EXPECT_EQ(a.best, a.given);
  EXPECT_FALSE(a.worst_agent.has_value());
  // 1e-9 s late gains 5e-10: rounding, within the tolerance, not named.
  testing::agent(s, 0).times = {10.0, 40.0 + 1e-9};
  const PathAudit late = audit_paths(p, s);
  EXPECT_GT(late.best, late.given);
  EXPECT_FALSE(late.worst_agent.has_value());
}

TEST(PathAudit, ARisingRewardIsRetimedToItsPeak) {
  // Task 11 peaks at 120 (gaussian, width 20): started at 45 it scores
  // 50 e^(-0.5 (75/20)^2); the grid programme finds the peak (not proved).
  const Problem p = tiny_problem(revisit_11);
  const PathAudit a = audit_paths(p, valid_solution());
  EXPECT_TRUE(a.ok());
  EXPECT_EQ(a.paths, 2);
  EXPECT_EQ(a.proved, 1);  // agent 1 only
  const double r45 = 50.0 * std::exp(-0.5 * (75.0 / 20.0) * (75.0 / 20.0));
  // Agent 0 also gains 100 (e^-0.1 - e^-0.1) = 0 on task 10: its best is at 10 too.
  EXPECT_NEAR(a.best - a.given, 50.0 - r45, 1e-3);
  EXPECT_EQ(*a.worst_agent, 0);
}

TEST(PathAudit, RewardAboveTheProvedOptimumIsAViolation) {
  // Task 11 at 30, before its window opens at 40 (check() would reject it):
  // a falling reward scores more than at any feasible time.
  const Problem p = tiny_problem();
  SolutionRecord s = valid_solution();
  testing::agent(s, 0).times = {10.0, 30.0};
  const PathAudit a = audit_paths(p, s);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.violation->kind, ViolationKind::path_above_optimum);
  EXPECT_NE(a.violation->message.find("agent 0: reward"), std::string::npos) << a.violation->message;
}

TEST(TimingAudit, WrongRecordedReward) {
  const Problem p = tiny_problem(revisit_11);
  const InsertionAudit a = audit_insertions(p, with_insertion(45.0, 200.0, 120.0, 49.0));
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.violation->kind, ViolationKind::insertion_reward);
}

TEST(TimingAudit, UnknownTask) {
  const Problem p = tiny_problem(revisit_11);
  SolutionRecord s = with_insertion(45.0, 200.0, 120.0, 50.0);
  s.insertions[0].task = 99;
  EXPECT_EQ(audit_insertions(p, s).violation->kind, ViolationKind::insertion_reward);
}

TEST(TimingAudit, ResolveFindsTheHigherOfTwoPeaks) {
  const Task t{.value = 10.0, .start = 0.0, .end = 100.0,
               .score = {.kind = ScoreFunction::Kind::revisit,
                         .peaks = {{.time = 20.0, .width = 2.0, .weight = 0.9}, {.time = 77.7, .width = 0.5}}}};
  const auto [time, reward] = resolve_best_time(t, 0.0, 100.0);
  EXPECT_NEAR(time, 77.7, 1e-6);
  EXPECT_NEAR(reward, 10.0, 1e-9);
}

TEST(CheckerRewards, EveryKindMatchesTheModel) {
  // The checker's rewards (verify/reward.cpp) are written again from the
  // format; on the valid solution's times they agree with the model's.
  const std::vector<ScoreFunction> kinds{
      {.kind = ScoreFunction::Kind::linear, .slope = 0.3},
      {.kind = ScoreFunction::Kind::linear, .slope = -0.3},
      {.kind = ScoreFunction::Kind::revisit, .shape = ScoreFunction::Shape::triangular,
       .peaks = {{.time = 40.0, .width = 30.0}, {.time = 12.0, .width = 5.0, .weight = 0.5}}},
      {.kind = ScoreFunction::Kind::piecewise, .points = {{.t = 0.0, .r = 3.0}, {.t = 30.0, .r = 70.0}, {.t = 60.0, .r = 1.0}}},
  };
  for (const ScoreFunction& f : kinds) {
    const Problem p = tiny_problem([&](Problem::Data& d) {
      for (Task& t : d.tasks) t.score = f;
    });
    const SolutionRecord s = with_consistent_objective(p, valid_solution());
    double model = 0.0;
    for (const AgentRecord& a : s.agents) {
      for (std::size_t k = 0; k < a.path.size(); ++k) model += reward_at(p.task(p.task_index(a.path[k])), a.times[k]);
    }
    model -= 0.01 * (100.0 + 200.0);  // the fixture's constant fuel
    const CheckReport r = check(p, s);
    EXPECT_TRUE(r.ok());
    EXPECT_NEAR(r.objective, model, 1e-9) << to_string(f.kind);
  }
}

}  // namespace
}  // namespace teamtask::verify
