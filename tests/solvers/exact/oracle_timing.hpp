#pragma once
// The test oracles' own scoring of one agent's fixed order (docs/scoring.md
// "Paths and times", "Score"): rewards from the formulas of docs/formats.md,
// earliest start times from the docs/spec.md §2 recurrences, fuel of both models, and
// the best start times of the order. Written from the documents alone: it
// shares no code with timing/, scoring/ or solvers/ (only model/ types and
// Problem::distance, which is the instance's distance rule).
//
// Tolerance: the earliest times are computed exactly as written (no slack on
// the lower bounds, which the recurrences meet with equality), and an order
// is feasible when they meet every upper bound (window end, return deadline)
// within kTimeTolerance = 1e-6 s, applied once per inequality. When re-timing,
// an upper bound the earliest time exceeds within the tolerance is raised to
// that earliest time (the only later time the tolerance admits there), the
// others are kept as written.
//
// Best times of an order:
// - every reward never increases on its window: the earliest times
//   (docs/scoring.md, docs/spec.md §2);
// - every reward is piecewise linear: some optimal schedule is a vertex of a
//   linear piece, where each start time is an "anchor" (window bound, the
//   first arrival, the latest return, a breakpoint) of some task of its tight
//   block shifted by the minimal separations in between; a dynamic programme
//   over those candidate times along the order finds the exact optimum;
// - otherwise (a nonlinear reward that rises somewhere, e.g. gaussian revisit
//   with a peak inside the window, or such a reward mixed with rising ones)
//   the oracle has no exact method and throws std::logic_error.

#include <optional>
#include <span>
#include <vector>

#include "model/problem.hpp"

namespace teamtask::testing::oracle {

/// c_j(t) by the formulas of docs/formats.md.
double reward(const Task& task, double t);
/// Does c_j never increase on [start, end]? (Sufficient test: false may be conservative.)
bool never_increases(const Task& task);
/// Is c_j piecewise linear (linear, piecewise, triangular revisit, undiscounted exponential)?
bool piecewise_linear(const Task& task);

/// Earliest start times of `order` for agent i, nullopt when some upper bound
/// is missed by more than the tolerance.
std::optional<std::vector<double>> earliest_times(const Problem& p, AgentIndex i, std::span<const TaskIndex> order);

/// Fuel of `order` for agent i under the instance's fuel model (0 for an empty order).
double fuel(const Problem& p, AgentIndex i, std::span<const TaskIndex> order);

struct Timed {
  std::vector<double> times;  ///< best start times
  double reward = 0.0;        ///< sum of rewards at those times
};
/// Best times of a feasible order (see above); nullopt when infeasible.
/// Throws std::logic_error when the oracle has no exact method for the order.
std::optional<Timed> best_times(const Problem& p, AgentIndex i, std::span<const TaskIndex> order);

/// Best score (rewards at the best times - fuel) of `order`; nullopt when infeasible.
std::optional<double> path_score(const Problem& p, AgentIndex i, std::span<const TaskIndex> order);

}  // namespace teamtask::testing::oracle
