#pragma once
// Making a plan a valid solution when a method stops early (CBBA at its
// round limit, CNP at its step limit) or removes tasks from fixed-time paths
// on instances whose rounded distances break the triangle inequality (then a
// path with a task removed may no longer fit its fixed times).

#include <functional>
#include <vector>

#include "model/problem.hpp"
#include "model/solution.hpp"

namespace teamtask::scoring {

/// Do `plan`'s times satisfy docs/spec.md §2 for agent i (travel, windows, return)?
bool times_feasible(const Problem& problem, AgentIndex i, const AgentPlan& plan);

/// `plan` if its times are feasible; otherwise the same order at its earliest
/// feasible times (at its best times, timing::retime_path, when some reward
/// may rise); if that order has none, its longest feasible prefix.
AgentPlan repair_plan(const Problem& problem, AgentIndex i, AgentPlan plan);

/// Leaves each task in at most one plan: the agent whose `bid(i, j)` beats
/// the others' (higher bid, ties to the lower agent index) keeps it; the
/// others drop it, then every changed plan is repaired. Returns the number of
/// tasks dropped; `repairs` (when given) is increased by the number of plans
/// whose repair then changed them.
int resolve_conflicts(const Problem& problem, std::vector<AgentPlan>& plans,
                      const std::function<double(AgentIndex, TaskIndex)>& bid, int* repairs = nullptr);

}  // namespace teamtask::scoring
