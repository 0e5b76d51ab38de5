#pragma once
// Internal: turning columns into a Solution, and an incumbent into columns.

#include <string>
#include <vector>

#include "model/solution.hpp"
#include "solvers/exact/column.hpp"

namespace teamtask::exact::detail {

/// Plans from one column per busy agent; times re-derived with
/// scoring::earliest_times, objective with scoring::objective.
Solution to_solution(const Problem& problem, const std::vector<Column>& chosen,
                     const std::string& method);

/// The columns of a solution's non-empty plans (scores by scoring::evaluate_path).
std::vector<Column> to_columns(const Problem& problem, const Solution& solution);

/// max(1, |z|) * kObjectiveTolerance.
double tolerance(double z);

}  // namespace teamtask::exact::detail
