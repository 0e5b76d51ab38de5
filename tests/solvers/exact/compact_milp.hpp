#pragma once
// A second exact formulation for tests, independent of solvers/exact: the
// compact MILP of the team orienteering problem with time windows (arc and
// time variables, big-M), solved by CBC directly.
//
// Per agent k and compatible tasks i, j (depot o = the agent's start at
// avail, sink e = home):
//   y_kj          task j done by k                      (binary)
//   x_koj, x_kij, x_kje  arcs o->j, i->j, j->e           (binary)
//   u_kj in [1, L'] MTZ position (L' = min(L_t, tasks of k)), removes subtours
//   T_j in [start_j, end_j + eps]  start time of j (one per task: <= 1 agent)
// with eps = 1e-6 s, the tolerance of docs/scoring.md, and
//   in(j) = y_kj = out(j);  sum_j x_koj <= 1;  sum_k y_kj <= 1;  sum_j y_kj <= L_t
//   u_ki - u_kj + L' x_kij <= L' - 1
//   T_j >= avail_k + tt_k(o, j)       - M (1 - x_koj)
//   T_j >= T_i + dur_i + tt_k(i, j)   - M (1 - x_kij)
//   T_j + dur_j + tt_k(j, home) <= return_by_k + eps + M (1 - x_kje)   (return_by set)
// Lower bounds carry no slack: the least times of a route are its earliest
// times (docs/scoring.md), so a route is feasible here exactly when its
// earliest times meet every upper bound within eps. Each M is the smallest
// valid one, from the bounds of T (e.g. M = end_i + eps + dur_i + tt - start_j);
// an arc whose constraint cannot hold even at its earliest is fixed to 0, a
// constraint that can never bind is left out.
//
// Objective (maximised): sum value_j y_kj - fuel, fuel `constant`:
// fuel_k d(o, j) y_kj; `path`: fuel_k times the length of the arcs (the arc
// to the sink counting only with return_by). Rewards must not depend on the
// start time: every task has the default exponential reward with discount 0
// (the discounted reward is not linear in T; discounted instances are
// cross-checked against the brute force instead).
//
// CBC: integer tolerance 1e-9, Clp primal tolerance 1e-9, cutoff increment
// and allowed gap 1e-9 * max(1, sum of the values) (below 1e-6 * max(1, |z|),
// the objective tolerance of docs/exact.md). The routes of CBC's solution are
// re-scored by the oracle (oracle_timing.hpp) in the arithmetic of
// docs/scoring.md. CBC's own tolerances (1e-9 on rows, M * 1e-9 through the
// integrality tolerance) cannot resolve a route whose earliest time sits
// within about 1e-9 of the 1e-6 s boundary (floored distances make such ties
// common): a route CBC accepts but the oracle rejects is cut off by a no-good
// row on its arcs and CBC solves again (`cuts`). A route the oracle accepts
// is never cut off by CBC (its violations are below 1e-9). A score differing
// from CBC's objective throws std::logic_error.

#include <vector>

#include "model/problem.hpp"

namespace teamtask::testing {

struct CompactMilp {
  double objective = 0.0;                     ///< CBC's proved optimum (maximisation)
  double bound = 0.0;                         ///< CBC's best possible objective
  std::vector<std::vector<TaskIndex>> paths;  ///< CBC's routes, one per agent
  int cuts = 0;  ///< routes cut off because only CBC's tolerances made them feasible
};

/// Throws std::invalid_argument when a task's reward depends on time or a
/// target moves, std::logic_error when CBC does not prove optimality or its
/// solution fails the exact re-check.
CompactMilp compact_milp(const Problem& problem);

}  // namespace teamtask::testing
