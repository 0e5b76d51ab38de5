#pragma once
// Bundle building (seed 2.4, eq. 2.2-2.5; docs/spec.md §3).

#include "model/problem.hpp"
#include "solvers/cbba/agent_state.hpp"

namespace teamtask::cbba {

/// Adds tasks to agent's bundle greedily until it holds L_t tasks or no task
/// is winnable: for every task j not in the bundle, c_ij is the best insertion
/// score with the path's times fixed (eq. 2.2-2.3, scoring::PathState); the
/// bid is c_ij, or min(c_ij, previous bid in the bundle) with `bid_warping`;
/// j is winnable (h_ij = 1) when the bid is > 0 and beats (y_ij, z_ij) under
/// the tie rule of docs/spec.md §3. The winnable task with the highest c_ij (lowest task on
/// ties) is added at its best position with z_ij = i, y_ij = bid (eq. 2.4-2.5).
/// With warping the ranking uses c_ij while the shared bid is warped
/// (Johnson, Choi, Ponda & How 2012). Returns the number of tasks added.
///
/// Under the `constant` model with unrounded legs marginal gains diminish:
/// bids come from the lazy cache (AgentState::lazy_bids, lazy_bids.hpp),
/// which recomputes only the candidates whose bound from a shorter prefix
/// could still win. Otherwise bids are cached per bundle depth
/// (AgentState::levels): c_ij only changes when the path changes, and when
/// the feasible windows only shrink as tasks are inserted (unrounded legs) a
/// level is computed from the tasks still possible one level up; with
/// rounded legs every compatible task is kept. Either way the picks are
/// those of a fresh evaluation of every task.
int build_bundle(const Problem& problem, AgentState& agent, bool bid_warping);

/// Do the leg lengths obey the triangle inequality, so that a task's
/// insertion windows only shrink as tasks are inserted (an infeasible task
/// stays infeasible) and, under `constant` fuel, c_ij never grows? Euclidean
/// legs do; rounded ones (docs/spec.md §1 `distance`, floor or nearest) may not: a
/// detour through an inserted task can then be shorter than the direct leg
/// (docs/cbba.md, "Rounded distances"). False whenever rounding is on.
bool legs_obey_triangle_inequality(const Problem& problem);

/// The most tasks a bundle can hold: min(L_t, N_t). Every per-depth
/// structure is sized by it, never by L_t alone (which may be 2^31 - 1).
int bundle_capacity(const Problem& problem);

/// The level-d candidates (exposed for tests): recomputes levels[d] for the
/// agent's current prefix of length d from levels[d-1] (or every compatible
/// task for d = 0). Precondition: bundle().size() == d, d < L_t.
void compute_level(const Problem& problem, AgentState& agent, int d);

}  // namespace teamtask::cbba
