#pragma once
// Optimal re-timing of whole plans (`--retime`): every agent keeps its order
// and gets the start times that maximise its rewards (timing/retime.hpp).
// Fuel does not depend on the times, so the objective can only rise; with
// the `path` fuel model and moving targets it does (docs/spec.md §4): such a
// plan keeps its re-timed times only when its full score rises.

#include <vector>

#include "model/problem.hpp"
#include "model/solution.hpp"

namespace teamtask::scoring {

/// Re-times each plan in place when that raises its reward (its score, when
/// its fuel depends on the times); returns the total score gained (>= 0).
double retime_plans(const Problem& problem, std::vector<AgentPlan>& plans);

}  // namespace teamtask::scoring
