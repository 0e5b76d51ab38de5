#pragma once
// Release of outbid tasks (seed eq. 2.7-2.8, SPEC 3).

#include "solvers/cbba/agent_state.hpp"

namespace teamtask::cbba {

/// n-bar = the first bundle position whose task the agent no longer believes
/// it wins (z_ij != i: updated to another winner or reset). That task and
/// every task added after it leave the bundle, path and times (eq. 2.8). The
/// later tasks that still carry the agent's own bid get z = none, y = 0
/// (eq. 2.7); the outbid task, and any later task already outbid by a
/// message, keep the winner and bid just learned (Choi, Brunet & How 2009,
/// eq. 7, n > n-bar). Returns the number of tasks released.
int release_outbid(AgentState& agent);

}  // namespace teamtask::cbba
