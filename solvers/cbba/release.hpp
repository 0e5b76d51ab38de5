#pragma once
// Release of outbid tasks (seed eq. 2.7-2.8, docs/spec.md §3).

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

namespace teamtask::cbba {

/// Release of stale choices (docs/cbba.md, "Stale choices"; not in the seed):
/// bundle position n holds the task that building picked at depth n against
/// the beliefs of that time. When a belief changed since event `since` makes
/// another task j (not in the bundle) now the pick at depth n (winnable:
/// bid > 0 beating (y_ij, z_ij); higher c_ij at depth n, or equal and lower
/// task), position n and every later one are released; all of them carry
/// the agent's own bid, so z = none, y = 0 (as eq. 2.7). Without this an
/// agent can keep a choice made against a winning bid that was withdrawn a
/// round later, and CBBA settles on a fixed point that is not SGA's.
/// Uses the bid cache (AgentState::lazy_bids, made exact on the prefix path
/// where its bound could still beat the choice, or AgentState::levels).
/// Returns the number of tasks released.
int release_stale(AgentState& agent, long long since, bool bid_warping);

}  // namespace teamtask::cbba
