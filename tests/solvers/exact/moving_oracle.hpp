#pragma once
// Test oracle for tiny instances with moving targets (docs/spec.md §4),
// written from the document alone: it shares no code with model/motion,
// scoring/, timing/ or solvers/. Intercepts by bisection on the strictly
// increasing f(t) = s (t - t0) - |p_j(t) - q| (not the closed form), earliest
// start times along every order, constant fuel at the task's listed
// position, every assignment of tasks to agents (or to nobody).

#include <optional>
#include <string>
#include <vector>

#include "model/problem.hpp"
#include "model/solution.hpp"

namespace teamtask::testing::moving {

/// May agent i serve task j: types match and s_i^2 > |v_j|^2.
bool may_serve(const Problem& p, AgentIndex i, TaskIndex j);

/// The earliest t >= t0 at which an agent of speed s leaving q at t0 meets j.
double intercept(const Problem& p, TaskIndex j, const Point& q, double t0, double s);

/// Earliest start times of `order` for agent i (nullopt: a window end or the
/// return deadline missed by more than 1e-6 s).
std::optional<std::vector<double>> earliest_times(const Problem& p, AgentIndex i, const std::vector<TaskIndex>& order);

/// Best score of agent i's single task j when its reward is linear (or
/// non-increasing): the better end of the feasible start interval.
std::optional<double> single_task_best(const Problem& p, AgentIndex i, TaskIndex j);

/// Score of `order` at `times` (rewards minus constant fuel).
double score(const Problem& p, AgentIndex i, const std::vector<TaskIndex>& order, const std::vector<double>& times);

/// The optimum over every assignment and order at earliest times (rewards
/// non-increasing, constant fuel); with single = true (L_t = 1) each agent's
/// task at its best time (single_task_best).
double brute_force(const Problem& p, bool single = false);

/// "" when every plan of `s` is feasible by the oracle's intercepts (each
/// start >= its intercept - 1e-6, in its window within 1e-6, home by
/// return_by within 1e-6) and the objective matches its scores; else why.
std::string check(const Problem& p, const Solution& s);

}  // namespace teamtask::testing::moving
