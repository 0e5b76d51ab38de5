#pragma once
// Internal: turning columns into a Solution, and an incumbent into columns.

#include <string>
#include <vector>

#include "model/solution.hpp"
#include "solvers/exact/agent_graph.hpp"
#include "solvers/exact/column.hpp"

namespace teamtask::exact::detail {

/// Plans from one column per busy agent; times re-derived with
/// scoring::earliest_times when every task of the column has a non-increasing
/// reward, else the column's (re-timed) times; objective with scoring::objective.
Solution to_solution(const Problem& problem, const std::vector<Column>& chosen,
                     const std::string& method);

/// The columns of a solution's non-empty plans (scores by scoring::evaluate_path;
/// for an agent with graph.retime, re-timed exactly when that scores better,
/// and optimistic = the labeling's score of the order).
std::vector<Column> to_columns(const Problem& problem, const std::vector<AgentGraph>& graphs,
                               const Solution& solution);

}  // namespace teamtask::exact::detail
