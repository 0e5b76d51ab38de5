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

/// Is `order` feasible for the agent of g at its earliest times, under the
/// exact model's rule (late(), once per window end and return deadline)?
bool feasible_at_earliest_times(const AgentGraph& g, const std::vector<TaskIndex>& order);

/// The columns of a solution's non-empty plans (scores by scoring::evaluate_path;
/// for an agent with graph.retime, re-timed exactly when that scores better,
/// and optimistic = the labeling's score of the order).
/// Plans whose orders are not feasible_at_earliest_times are left out.
std::vector<Column> to_columns(const Problem& problem, const std::vector<AgentGraph>& graphs,
                               const Solution& solution);

}  // namespace teamtask::exact::detail
