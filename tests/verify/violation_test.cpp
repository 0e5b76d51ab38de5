// One test per ViolationKind, named after it: a solution that is valid except
// for that one defect must be rejected with exactly that kind.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

#include "model/error.hpp"
#include "tests/verify/fixtures.hpp"
#include "verify/check.hpp"

namespace teamtask::verify {
namespace {

using ::testing::HasSubstr;
using testing::tiny_problem;
using testing::valid_solution;
using testing::agent;
using testing::kind_of;
using testing::with_consistent_objective;


TEST(Violation, InstanceMismatch) {
  SolutionRecord s = valid_solution();
  s.instance = "other";
  const CheckReport r = check(tiny_problem(), s);
  EXPECT_EQ(kind_of(r), "instance_mismatch");
  EXPECT_THAT(r.violation->message, HasSubstr("\"other\""));
  EXPECT_THAT(r.violation->message, HasSubstr("\"tiny\""));
}

TEST(Violation, UnknownAgent) {
  SolutionRecord s = valid_solution();
  s.agents.push_back({.id = 7, .path = {}, .times = {}});
  const CheckReport r = check(tiny_problem(), s);
  EXPECT_EQ(kind_of(r), "unknown_agent");
  EXPECT_THAT(r.violation->message, HasSubstr("agent 7"));
}

TEST(Violation, DuplicateAgent) {
  SolutionRecord s = valid_solution();
  s.agents.push_back({.id = 1, .path = {}, .times = {}});
  const CheckReport r = check(tiny_problem(), s);
  EXPECT_EQ(kind_of(r), "duplicate_agent");
  EXPECT_EQ(r.violation->message,
            "agent 1: listed twice, as entries 1 and 2 of the solution's agents");
}

TEST(Violation, MissingAgent) {
  const Problem p = tiny_problem();
  SolutionRecord s = valid_solution();
  s.agents.pop_back();  // agent 1 and its task 12
  s = with_consistent_objective(p, s);
  const CheckReport r = check(p, s);
  EXPECT_EQ(kind_of(r), "missing_agent");
  EXPECT_THAT(r.violation->message, HasSubstr("agent 1"));
}

TEST(Violation, TimesMismatch) {
  SolutionRecord s = valid_solution();
  agent(s, 0).times = {10.0};
  const CheckReport r = check(tiny_problem(), s);
  EXPECT_EQ(kind_of(r), "times_mismatch");
  EXPECT_EQ(r.violation->message, "agent 0: the path has 2 tasks but 1 times");
}

TEST(Violation, UnknownTask) {
  SolutionRecord s = valid_solution();
  agent(s, 0).path = {10, 99};
  const CheckReport r = check(tiny_problem(), s);
  EXPECT_EQ(kind_of(r), "unknown_task");
  EXPECT_THAT(r.violation->message, HasSubstr("agent 0, task 99 (position 1)"));
}

TEST(Violation, Conflict) {
  const Problem p = tiny_problem();
  {  // a task in two paths: agent 0 also does 12 (reachable at 10 + 5 + 22.36)
    SolutionRecord s = valid_solution();
    agent(s, 0).path = {10, 12};
    agent(s, 0).times = {10.0, 40.0};
    std::swap(s.agents[0], s.agents[1]);  // agent 1 is listed first and keeps the task
    const CheckReport r = check(p, with_consistent_objective(p, s));
    EXPECT_EQ(kind_of(r), "conflict");
    EXPECT_EQ(r.violation->message,
              "agent 0, task 12 (position 1): the task is already in the path of agent 1 "
              "(position 0); a task is done by at most one agent, once");
  }
  {  // a task twice in one path
    SolutionRecord s = valid_solution();
    agent(s, 0).path = {10, 10};
    agent(s, 0).times = {10.0, 15.0};
    const CheckReport r = check(p, with_consistent_objective(p, s));
    EXPECT_EQ(kind_of(r), "conflict");
    EXPECT_THAT(r.violation->message, HasSubstr("agent 0, task 10 (position 1)"));
    EXPECT_THAT(r.violation->message, HasSubstr("position 0 of the same path"));
  }
}

TEST(Violation, BundleLength) {
  const Problem p = tiny_problem();  // max_bundle 2
  SolutionRecord s = valid_solution();
  agent(s, 1).path = {};
  agent(s, 1).times = {};
  agent(s, 0).path = {10, 11, 12};  // 12 after 11: 45 + sqrt(200^2 + 200^2) / 10 = 73.28
  agent(s, 0).times = {10.0, 45.0, 74.0};
  ASSERT_TRUE(check(tiny_problem([](Problem::Data& d) { d.max_bundle = 3; }), with_consistent_objective(p, s)).ok());
  const CheckReport r = check(p, with_consistent_objective(p, s));
  EXPECT_EQ(kind_of(r), "bundle_length");
  EXPECT_EQ(r.violation->message, "agent 0: the path has 3 tasks, more than max_bundle 2");
}

TEST(Violation, Incompatible) {
  const Problem p = tiny_problem();
  SolutionRecord s = valid_solution();
  agent(s, 0).path = {10};
  agent(s, 0).times = {10.0};
  agent(s, 1).path = {11};  // a car may not track; travel sqrt(200^2 + 100^2) / 10 = 22.36
  agent(s, 1).times = {45.0};
  const CheckReport r = check(p, with_consistent_objective(p, s));
  EXPECT_EQ(kind_of(r), "incompatible");
  EXPECT_EQ(r.violation->message,
            "agent 1, task 11 (position 0): agent type \"car\" may not perform task type "
            "\"track\"");
}

TEST(Violation, Arrival) {
  const Problem p = tiny_problem();
  {  // first leg: 100 m at 10 m/s from avail 0
    SolutionRecord s = valid_solution();
    agent(s, 0).times = {9.0, 45.0};
    const CheckReport r = check(p, with_consistent_objective(p, s));
    EXPECT_EQ(kind_of(r), "arrival");
    EXPECT_EQ(r.violation->message,
              "agent 0, task 10 (position 0): start time 9 is before the earliest arrival 10 "
              "(available at 0 + travel 10 from the start) (tolerance 1e-06)");
  }
  {  // second leg: 30 + duration 5 + 10 s of travel = 45
    SolutionRecord s = valid_solution();
    agent(s, 0).times = {30.0, 44.0};
    const CheckReport r = check(p, with_consistent_objective(p, s));
    EXPECT_EQ(kind_of(r), "arrival");
    EXPECT_EQ(r.violation->message,
              "agent 0, task 11 (position 1): start time 44 is before the earliest arrival 45 "
              "(task 10 starts at 30 + duration 5 + travel 10) (tolerance 1e-06)");
  }
}

TEST(Violation, Window) {
  const Problem p = tiny_problem();
  {  // late: 11's window ends at 200
    SolutionRecord s = valid_solution();
    agent(s, 0).times = {10.0, 250.0};
    const CheckReport r = check(p, with_consistent_objective(p, s));
    EXPECT_EQ(kind_of(r), "window");
    EXPECT_EQ(r.violation->message,
              "agent 0, task 11 (position 1): start time 250 is after the window end 200 "
              "(tolerance 1e-06)");
  }
  {  // early: reachable at 25, but 11's window opens at 40
    SolutionRecord s = valid_solution();
    agent(s, 0).times = {10.0, 30.0};
    const CheckReport r = check(p, with_consistent_objective(p, s));
    EXPECT_EQ(kind_of(r), "window");
    EXPECT_THAT(r.violation->message, HasSubstr("start time 30 is before the window start 40"));
  }
}

TEST(Violation, WindowForNonFiniteTimes) {
  const Problem p = tiny_problem();
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity()}) {
    SolutionRecord s = valid_solution();
    agent(s, 0).times = {bad, 45.0};
    s.objective = 0.0;
    const CheckReport r = check(p, s);
    EXPECT_EQ(kind_of(r), "window") << bad;
    EXPECT_THAT(r.violation->message, HasSubstr("is not a finite number")) << bad;
  }
}

TEST(Violation, ReturnDeadline) {
  // Back at the origin at 45 + 0 + 200 / 10 = 65.
  const Problem p = tiny_problem([](Problem::Data& d) { d.agents[0].return_by = 60.0; });
  const CheckReport r = check(p, with_consistent_objective(p, valid_solution()));
  EXPECT_EQ(kind_of(r), "return_deadline");
  EXPECT_EQ(r.violation->message,
            "agent 0, task 11 (position 1): back home at 65 (start 45 + duration 0 + travel 20), "
            "after return_by 60 (tolerance 1e-06)");
}

TEST(Violation, ObjectiveMismatch) {
  SolutionRecord s = valid_solution();
  s.objective += 1.0;
  const CheckReport r = check(tiny_problem(), s);
  EXPECT_EQ(kind_of(r), "objective_mismatch");
  EXPECT_NEAR(r.objective, testing::kConstantObjective, 1e-9);
  EXPECT_THAT(r.violation->message, HasSubstr("reported objective 166.04521302863165"));
  EXPECT_THAT(r.violation->message, HasSubstr("recomputed objective 165.04521302863165"));

  s.objective = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(kind_of(check(tiny_problem(), s)), "objective_mismatch");
}

TEST(Violation, ObjectiveNotFinite) {
  // An infinite recomputed objective made the tolerance infinite: any report passed.
  SolutionRecord s = valid_solution();
  for (const double bad : {std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()}) {
    s.objective = bad;
    const CheckReport r = check(tiny_problem(), s);
    EXPECT_EQ(kind_of(r), "objective_mismatch");
    EXPECT_THAT(r.violation->message, HasSubstr("recomputed objective 165.04521302863165"));
    EXPECT_THAT(r.violation->message, HasSubstr("must be finite"));
  }
  // Rewards whose sum overflows: 1.5e308 + 1.5e308 (+ 30) is +inf.
  std::optional<Problem> huge;
  try {
    huge.emplace(tiny_problem([](Problem::Data& d) {
      d.tasks[0].value = 1.5e308;
      d.tasks[1].value = 1.5e308;
      d.tasks[0].discount = d.tasks[1].discount = 0.0;
    }));
  } catch (const ModelError&) {
    // Instance validation bounds the magnitudes: the overflow cannot happen.
    return;
  }
  s.objective = std::numeric_limits<double>::infinity();
  const CheckReport r = check(*huge, s);
  EXPECT_EQ(kind_of(r), "objective_mismatch");
  EXPECT_THAT(r.violation->message, HasSubstr("reported objective inf, recomputed objective inf"));
  s.objective = 1.0;
  EXPECT_EQ(kind_of(check(*huge, s)), "objective_mismatch");
}

TEST(Violation, BoundBelowObjective) {
  SolutionRecord s = valid_solution();
  s.bound = testing::kConstantObjective - 1.0;
  const CheckReport r = check(tiny_problem(), s);
  EXPECT_EQ(kind_of(r), "bound_below_objective");
  EXPECT_THAT(r.violation->message, HasSubstr("reported bound 164.04521302863165"));

  s.bound = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(kind_of(check(tiny_problem(), s)), "bound_below_objective");
}

// ---- the order in which violations are reported -------------------------

TEST(ViolationOrder, StructureBeforeTimes) {
  // agent 0 breaks a window, agent 1 (listed later) a conflict: conflict first.
  const Problem p = tiny_problem();
  SolutionRecord s = valid_solution();
  agent(s, 0).times = {10.0, 250.0};
  agent(s, 1).path = {12, 12};
  agent(s, 1).times = {10.0, 10.0};
  EXPECT_EQ(kind_of(check(p, s)), "conflict");
}

TEST(ViolationOrder, EachKindOverTheWholeSolutionBeforeTheNext) {
  // agent 0 breaks a window, agent 1 (listed later) an arrival: arrival first.
  const Problem p = tiny_problem();
  SolutionRecord s = valid_solution();
  agent(s, 0).times = {10.0, 250.0};
  agent(s, 1).times = {5.0};
  const CheckReport r = check(p, s);
  EXPECT_EQ(kind_of(r), "arrival");
  EXPECT_THAT(r.violation->message, HasSubstr("agent 1, task 12 (position 0)"));
}

TEST(ViolationOrder, ObjectiveIsRecomputedEvenWhenTimesAreInfeasible) {
  const Problem p = tiny_problem();
  SolutionRecord s = valid_solution();
  agent(s, 0).times = {10.0, 250.0};
  const CheckReport r = check(p, s);
  EXPECT_EQ(kind_of(r), "window");
  EXPECT_DOUBLE_EQ(r.objective, recompute_objective(p, s));
}

// ---- the API around the checks --------------------------------------------

TEST(ViolationKindNames, AreDistinct) {
  std::set<std::string> names;
  const int last = static_cast<int>(ViolationKind::bound_below_objective);
  for (int k = 0; k <= last; ++k) names.insert(to_string(static_cast<ViolationKind>(k)));
  EXPECT_EQ(names.size(), static_cast<std::size_t>(last + 1));
  EXPECT_FALSE(names.contains("unknown"));
}

TEST(RecomputeObjective, RejectsRecordsItCannotScore) {
  const Problem p = tiny_problem();
  SolutionRecord s = valid_solution();
  agent(s, 0).path = {10, 99};
  EXPECT_THROW((void)recompute_objective(p, s), std::invalid_argument);
  s = valid_solution();
  agent(s, 0).times = {10.0};
  EXPECT_THROW((void)recompute_objective(p, s), std::invalid_argument);
  s = valid_solution();
  s.agents.push_back({.id = 5, .path = {}, .times = {}});
  EXPECT_THROW((void)recompute_objective(p, s), std::invalid_argument);
}

}  // namespace
}  // namespace teamtask::verify
