#pragma once

#include "verify/check.hpp"
// A tiny hand-checkable instance for the checker's tests.
//
// Agent 0 "quad" at the origin, v = 10 m/s, fuel 0.01 /m, avail 0.
// Agent 1 "car" at (0, 100, 0), v = 10 m/s, fuel 0, avail 0.
// Task 10 "track"  at (100, 0, 0): window [5, 100], duration 5, value 100, discount 0.02.
// Task 11 "track"  at (200, 0, 0): window [40, 200], duration 0, value 50, discount 0.01.
// Task 12 "rescue" at (0, 200, 0): window [0, 100], duration 0, value 30, discount 0.
// quad may do track and rescue, car only rescue; max_bundle 2.
//
// The valid solution: agent 0 does 10 at 10 (100 m / 10 m/s) and 11 at 45
// (earliest 10 + 5 + 10 = 25, then waits); agent 1 does 12 at 10.
// Rewards 100 e^-0.1 + 50 e^-0.05 + 30; fuel (constant) 0.01 * (100 + 200).

#include <functional>
#include <optional>

#include "model/problem.hpp"
#include "model/solution.hpp"

namespace teamtask::verify::testing {

/// Hand-computed objectives of valid_solution().
inline constexpr double kConstantObjective = 165.04521302863165;    // fuel 3
inline constexpr double kPathObjective = 166.04521302863165;        // fuel 0.01 * 200
inline constexpr double kPathReturnObjective = 164.04521302863165;  // + return leg 200 m

/// The instance above, after `edit` has changed its data (before validation);
/// e.g. `[](Problem::Data& d) { d.agents[0].return_by = 60.0; }` (agents[0] is agent 0).
Problem tiny_problem(const std::function<void(Problem::Data&)>& edit = {});

/// Edits for tiny_problem().
void path_fuel(Problem::Data& d);
void constant_fuel(Problem::Data& d);

/// The valid solution described above, objective kConstantObjective.
SolutionRecord valid_solution();

/// `record` with the objective the checker recomputes, so that a test's one
/// defect is not hidden behind an objective mismatch.
SolutionRecord with_consistent_objective(const Problem& problem, SolutionRecord record);

/// The kind of the report's first violation, or "ok".
std::string kind_of(const CheckReport& report);

/// The record of agent `id` in `s`; throws std::logic_error when absent.
AgentRecord& agent(SolutionRecord& s, int id);

}  // namespace teamtask::verify::testing
