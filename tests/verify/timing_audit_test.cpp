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
