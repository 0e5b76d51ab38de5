#pragma once
// Optimal re-timing of whole plans (`--retime`): every agent keeps its order
// and gets the start times that maximise its rewards (timing/retime.hpp).
// Fuel does not depend on the times, so the objective can only rise.

#include <vector>

#include "model/problem.hpp"
#include "model/solution.hpp"

namespace teamtask::scoring {

/// Re-times each plan in place when that raises its reward; returns the
/// total reward gained (>= 0).
double retime_plans(const Problem& problem, std::vector<AgentPlan>& plans);

}  // namespace teamtask::scoring
