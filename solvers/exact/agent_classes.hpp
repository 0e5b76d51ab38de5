#pragma once
// Identical agents priced once (docs/exact.md "Identical agents"). Agents
// whose pricing graphs hold the same data (tasks, legs, fuel, scores,
// windows, L_t, start, home, speed) have the same columns and the same
// adjusted score of every path for the same task duals pi; their pricing
// problems differ only in the convexity dual mu_i. A column's reduced cost
// for agent i is its adjusted score minus mu_i, so one labeling of the
// class with the smallest mu_i as floor finds every member's improving
// columns, and its upper bound U bounds every member's best path.

#include <vector>

#include "solvers/exact/agent_graph.hpp"
#include "solvers/exact/column.hpp"

namespace teamtask::exact {

/// Do agents a.agent and b.agent have the same pricing problem: the same
/// graph data (every table the labeling, the enumeration and the re-timing
/// read, compared exactly) and the same agent attributes (start, home,
/// avail, speed, fuel, return deadline) of one problem?
bool same_pricing(const AgentGraph& a, const AgentGraph& b);

/// The agents partitioned into classes of identical pricing problems,
/// each class ascending, classes by their first member. `share` false:
/// one class per agent (pricing agent by agent).
std::vector<std::vector<AgentIndex>> agent_classes(const std::vector<AgentGraph>& graphs, bool share);

/// Column c of one class member as the column of member i (the same
/// order, times and scores: the members' graphs are identical).
inline Column for_member(const Column& c, AgentIndex i) {
  Column out = c;
  out.agent = i;
  return out;
}

}  // namespace teamtask::exact
