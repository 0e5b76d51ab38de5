// What the checker must accept, and the exact objective it recomputes, on
// hand-checked instances (fixtures.hpp), including the tolerance edges.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "tests/verify/fixtures.hpp"
#include "verify/check.hpp"

namespace teamtask::verify {
namespace {

using testing::kConstantObjective;
using testing::kPathObjective;
using testing::kPathReturnObjective;
using testing::tiny_problem;
using testing::valid_solution;
using testing::agent;
using testing::kind_of;
using testing::with_consistent_objective;


// Exact to a few ulps of ~165.
constexpr double kExact = 1e-12;

TEST(Accept, ValidSolutionConstantFuel) {
  const CheckReport r = check(tiny_problem(), valid_solution());
  EXPECT_EQ(kind_of(r), "ok");
  // 100 e^{-0.02 (10 - 5)} + 50 e^{-0.01 (45 - 40)} - 0.01 (100 + 200) + 30.
  EXPECT_NEAR(r.objective, 100.0 * std::exp(-0.1) + 50.0 * std::exp(-0.05) - 3.0 + 30.0, kExact);
  EXPECT_NEAR(r.objective, kConstantObjective, kExact);
}

TEST(Accept, ConstantFuelIgnoresTheReturnLeg) {
  const Problem p = tiny_problem([](Problem::Data& d) { d.agents[0].return_by = 1000.0; });
  const CheckReport r = check(p, valid_solution());
  EXPECT_EQ(kind_of(r), "ok");
  EXPECT_NEAR(r.objective, kConstantObjective, kExact);
}

TEST(Accept, ValidSolutionPathFuelWithoutReturn) {
  SolutionRecord s = valid_solution();
  s.objective = kPathObjective;
  const CheckReport r = check(tiny_problem(testing::path_fuel), s);
  EXPECT_EQ(kind_of(r), "ok");
  // fuel 0.01 * (100 + 100): origin -> task 10 -> task 11, no way home.
  EXPECT_NEAR(r.objective, kPathObjective, kExact);
}

TEST(Accept, ValidSolutionPathFuelWithReturn) {
  SolutionRecord s = valid_solution();
  s.objective = kPathReturnObjective;
  const CheckReport r =
      check(tiny_problem([](Problem::Data& d) { testing::path_fuel(d);
    d.agents[0].return_by = 1000.0; }), s);
  EXPECT_EQ(kind_of(r), "ok");
  // fuel 0.01 * (100 + 100 + 200): and back from (200, 0, 0) to the origin.
  EXPECT_NEAR(r.objective, kPathReturnObjective, kExact);
}

TEST(Accept, ReturnToDiffersFromStart) {
  // Home (200, 50, 0) is 50 m from task 11: back at 45 + 5 = 50, fuel
  // 0.01 * (100 + 100 + 50); the start would be 200 m away (back at 65).
  const auto home = [](Problem::Data& d) {
    testing::path_fuel(d);
    d.agents[0].return_by = 50.0;
    d.agents[0].return_to = Point{200.0, 50.0, 0.0};
  };
  SolutionRecord s = valid_solution();
  s.objective = 165.54521302863165;
  const CheckReport r = check(tiny_problem(home), s);
  EXPECT_EQ(kind_of(r), "ok");
  EXPECT_NEAR(r.objective, 165.54521302863165, kExact);

  const Problem to_start = tiny_problem([](Problem::Data& d) { testing::path_fuel(d);
    d.agents[0].return_by = 50.0; });
  EXPECT_EQ(kind_of(check(to_start, with_consistent_objective(to_start, s))), "return_deadline");
}

TEST(Accept, WaitingIsAllowed) {
  const Problem p = tiny_problem();
  SolutionRecord s = valid_solution();
  agent(s, 0).times = {50.0, 90.0};  // reachable at 10 and 65
  agent(s, 1).times = {100.0};       // reachable at 10, window end 100
  const CheckReport r = check(p, with_consistent_objective(p, s));
  EXPECT_EQ(kind_of(r), "ok");
  EXPECT_NEAR(r.objective,
              100.0 * std::exp(-0.02 * 45.0) + 50.0 * std::exp(-0.01 * 50.0) - 3.0 + 30.0, kExact);
}

TEST(Accept, EmptySolutionIsValidWithObjectiveZero) {
  for (const auto fuel : {testing::constant_fuel, testing::path_fuel}) {
    const Problem p = tiny_problem([fuel](Problem::Data& d) {
      fuel(d);
      d.agents[0].return_by = 10.0;
    });
    SolutionRecord s = valid_solution();
    for (AgentRecord& a : s.agents) {
      a.path.clear();
      a.times.clear();
    }
    s.objective = 0.0;
    const CheckReport r = check(p, s);
    EXPECT_EQ(kind_of(r), "ok");
    EXPECT_EQ(r.objective, 0.0);
  }
}

TEST(Accept, AgentsInAnyOrder) {
  SolutionRecord s = valid_solution();
  std::swap(s.agents[0], s.agents[1]);
  EXPECT_EQ(kind_of(check(tiny_problem(), s)), "ok");
}

// ---- tolerance edges: 1e-7 beyond a bound is accepted, 1e-5 rejected ------

struct Edge {
  double excess;      // how far past the bound
  const char* kind;   // the expected outcome
};
constexpr Edge kInside{1e-7, "ok"};

TEST(ToleranceEdge, Arrival) {
  const Problem p = tiny_problem();
  for (const auto& [excess, kind] : {kInside, Edge{1e-5, "arrival"}}) {
    SolutionRecord s = valid_solution();
    agent(s, 0).times = {10.0 - excess, 45.0};  // earliest arrival 10
    EXPECT_EQ(kind_of(check(p, with_consistent_objective(p, s))), kind) << excess;
  }
}

TEST(ToleranceEdge, WindowStartAndEnd) {
  const Problem p = tiny_problem();
  for (const auto& [excess, kind] : {kInside, Edge{1e-5, "window"}}) {
    SolutionRecord early = valid_solution();
    agent(early, 0).times = {10.0, 40.0 - excess};  // window of 11 opens at 40
    EXPECT_EQ(kind_of(check(p, with_consistent_objective(p, early))), kind) << excess;

    SolutionRecord late = valid_solution();
    agent(late, 0).times = {100.0 + excess, 150.0};  // window of 10 closes at 100
    EXPECT_EQ(kind_of(check(p, with_consistent_objective(p, late))), kind) << excess;
  }
}

TEST(ToleranceEdge, ReturnDeadline) {
  for (const auto& [excess, kind] : {kInside, Edge{1e-5, "return_deadline"}}) {
    const Problem p = tiny_problem([x = excess](Problem::Data& d) { d.agents[0].return_by = 65.0 - x; });  // back at 65
    EXPECT_EQ(kind_of(check(p, valid_solution())), kind) << excess;
  }
}

TEST(ToleranceEdge, ObjectiveIsRelative) {
  const Problem p = tiny_problem();
  SolutionRecord s = valid_solution();
  s.objective = kConstantObjective * (1.0 + 0.9e-6);
  EXPECT_EQ(kind_of(check(p, s)), "ok");
  s.objective = kConstantObjective * (1.0 + 1.1e-6);
  EXPECT_EQ(kind_of(check(p, s)), "objective_mismatch");
}

TEST(ToleranceEdge, ObjectiveIsAbsoluteBelowOne) {
  const Problem p = tiny_problem();
  SolutionRecord s = valid_solution();
  for (AgentRecord& a : s.agents) {
    a.path.clear();
    a.times.clear();
  }
  s.objective = 0.9e-6;
  EXPECT_EQ(kind_of(check(p, s)), "ok");
  s.objective = 1.1e-6;
  EXPECT_EQ(kind_of(check(p, s)), "objective_mismatch");
}

TEST(ToleranceEdge, Bound) {
  const Problem p = tiny_problem();
  SolutionRecord s = valid_solution();
  s.bound = kConstantObjective;  // a tight bound is fine
  EXPECT_EQ(kind_of(check(p, s)), "ok");
  s.bound = kConstantObjective * (1.0 - 0.9e-6);
  EXPECT_EQ(kind_of(check(p, s)), "ok");
  s.bound = kConstantObjective * (1.0 - 1.1e-6);
  EXPECT_EQ(kind_of(check(p, s)), "bound_below_objective");
}

// ---- the distance convention (docs/spec.md §1 `distance`) ----------------------------

// Agent at the origin, v = 1 m/s, fuel 1 /m; tasks at (1, 1, 0) and (2, 2, 0):
// both legs are sqrt(2) = 1.41421... m, 1.4 m when truncated to 1 decimal.
Problem diagonal_problem(DistanceRule rule) {
  return Problem(Problem::Data{
      .name = "diagonal",
      .max_bundle = 2,
      .fuel_model = FuelModel::path,
      .agents = {Agent{.id = 0, .type = "quad", .avail = 0.0, .start = {0.0, 0.0, 0.0},
                       .velocity = 1.0, .fuel = 1.0, .return_by = {}, .return_to = {}}},
      .tasks = {Task{.id = 0, .type = "track", .value = 10.0, .start = 0.0, .end = 10.0,
                     .duration = 0.0, .pos = {1.0, 1.0, 0.0}, .discount = 0.0, .vel = {}},
                Task{.id = 1, .type = "track", .value = 10.0, .start = 0.0, .end = 10.0,
                     .duration = 0.0, .pos = {2.0, 2.0, 0.0}, .discount = 0.0, .vel = {}}},
      .compatibility = {},
      .network = {},
      .distance = rule,
      .extensions = {},
  });
}

TEST(DistanceRounding, FloorOneDecimalShortensEveryLeg) {
  const Problem floor1 = diagonal_problem({.round = Rounding::floor, .decimals = 1});
  const Problem exact = diagonal_problem({});
  // Feasible only with truncated legs: first leg 1.4 <= 1.42 < 1.414 is fine
  // either way, second leg 1.42 + 1.4 <= 2.83 < 1.42 + 1.41421.
  const SolutionRecord s{.instance = "diagonal",
                         .method = "hand",
                         .objective = 20.0 - 2.8,  // fuel 1 * (1.4 + 1.4)
                         .agents = {AgentRecord{.id = 0, .path = {0, 1}, .times = {1.42, 2.83}}},
                         .status = Status::feasible,
                         .bound = {},
                         .stats = {},
                         .options = {}};
  const CheckReport r = check(floor1, s);
  EXPECT_EQ(kind_of(r), "ok");
  EXPECT_NEAR(r.objective, 17.2, kExact);

  const CheckReport without = check(exact, with_consistent_objective(exact, s));
  EXPECT_EQ(kind_of(without), "arrival");
  EXPECT_THAT(without.violation->message, ::testing::HasSubstr("task 1 (position 1)"));

  SolutionRecord first_leg = s;  // 1.405: after 1.4, before sqrt(2)
  first_leg.agents[0].times = {1.405, 2.83};
  EXPECT_EQ(kind_of(check(floor1, with_consistent_objective(floor1, first_leg))), "ok");
  EXPECT_EQ(kind_of(check(exact, with_consistent_objective(exact, first_leg))), "arrival");
}

}  // namespace
}  // namespace teamtask::verify
