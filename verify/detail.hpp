#pragma once
// Internal parts of the checker, one pass group per file:
//   structure.cpp  ids, agents, lengths, conflicts, bundle size, compatibility
//   pursuit.cpp    moving targets: positions and intercepts
//   schedule.cpp   the feasibility walk of docs/spec.md §2 (arrival, window, return)
//   objective.cpp  the objective of docs/spec.md §2, recomputed from scratch
//   reward.cpp     c_j(t) for every score kind
//   timing.cpp     the eq. 2.2 audit of recorded insertions (verify --timing)
//   format.cpp     numbers and message prefixes
// Not installed and not part of the module's interface.

#include <optional>
#include <string>

#include "model/problem.hpp"
#include "model/solution.hpp"
#include "verify/check.hpp"

namespace teamtask::verify::detail {

/// Structural checks (instance_mismatch .. incompatible), in ViolationKind order.
std::optional<Violation> check_structure(const Problem& problem, const SolutionRecord& solution);

/// Travel time of `agent` from `from` to `to`: d / v (docs/scoring.md).
inline double travel(const Problem& problem, const Agent& agent, const Point& from, const Point& to) {
  return problem.distance(from, to) / agent.velocity;
}

// Moving targets (pursuit.cpp, docs/spec.md §4), independent of model/motion.
/// May `agent` serve `task`: static, or strictly faster (s^2 > |v|^2)?
bool serves(const Agent& agent, const Task& task);
/// Does the task have a non-zero velocity?
bool moving(const Task& task);
/// |v| of a moving task, 0 otherwise.
double speed(const Task& task);
/// The task's position at time t.
Point where(const Task& task, double t);
/// The earliest time >= t0 at which `agent`, leaving q at t0, is with the
/// moving `task` (+inf when it is not faster). Only for moving tasks.
double meet(const Agent& agent, const Point& q, double t0, const Task& task);

/// Time checks (arrival, window, return_deadline), in ViolationKind order.
/// Requires check_structure() to have passed.
std::optional<Violation> check_schedule(const Problem& problem, const SolutionRecord& solution);

/// c_j(t): reward of task j started at t, for every score kind (reward.cpp).
double reward(const Task& task, double t);

/// Path score S_i (docs/spec.md §2) of agent `i` following `record` at its times.
/// Requires known task ids and matching lengths.
double path_score(const Problem& problem, AgentIndex i, const AgentRecord& record);

/// Shortest decimal text that reads back as `v` ("812.4", "1e-06", "nan").
std::string num(double v);

/// "agent 3" / "agent 3, task 17 (position 2)": the subject of a message.
std::string subject(int agent_id);
std::string subject(int agent_id, int task_id, std::size_t position);

/// " (tolerance 1e-06)" for the time tolerance.
std::string time_tolerance();

}  // namespace teamtask::verify::detail
