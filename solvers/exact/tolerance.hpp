#pragma once
// The one objective tolerance of the exact methods (docs/exact.md,
// "Tolerances"): tol(z) = 1e-6 * max(1, |z|). CBC's cutoff increment,
// allowed gaps and integer tolerance, the re-check of every claimed optimum
// and the consistency check of bounds against verified objectives all use it.

#include <algorithm>
#include <cmath>
#include <string>

namespace teamtask::exact {

/// Relative part of tol(z).
inline constexpr double kObjectiveTolerance = 1e-6;

/// tol(z) = kObjectiveTolerance * max(1, |z|): optima and bounds are
/// certified to this (absolute) tolerance around the objective z.
inline double objective_tolerance(double z) { return kObjectiveTolerance * std::max(1.0, std::abs(z)); }

/// Does `bound` prove `objective` optimal (bound <= objective + tol(objective))?
inline bool proves_optimal(double bound, double objective) {
  return bound <= objective + objective_tolerance(objective);
}

/// Throws InternalError naming both numbers (and `what`, e.g. "exact: the
/// Lagrangian bound") when the proved upper bound `bound` lies below the
/// verified objective `objective` by more than tol(objective), or is NaN:
/// a proof and a solution contradict each other. Never clamps.
void require_consistent(double bound, double objective, const std::string& what);

}  // namespace teamtask::exact
