#pragma once
// Eq. 2.2 of the seed for one insertion: the start time in the feasible
// window [lo, hi] that maximises the task's score c_j(t), with the rest of
// the path fixed. One interface, several solvers; which one is used is a
// property of the score kind (docs/timing.md):
//
//   kind                                   automatic solver
//   exponential, linear (slope >= 0),      closed form: lo (non-increasing)
//   non-increasing piecewise
//   linear (slope < 0)                     closed form: hi (increasing)
//   piecewise, triangular revisit          closed form: best breakpoint
//   gaussian revisit, one peak             closed form: the peak clamped to [lo, hi]
//   gaussian revisit, several peaks        global: NLopt GN_DIRECT_L, polished locally
//
// Ties go to the earliest time. Times are absolute (s).

#include "model/problem.hpp"

namespace teamtask::timing {

struct TimedReward {
  double time = 0.0;
  double reward = 0.0;
};

enum class TimingSolver {
  automatic,    ///< the per-kind choice of the table above
  closed_form,  ///< only for kinds that have one (throws std::invalid_argument otherwise)
  global,       ///< NLopt GN_DIRECT_L + local polish, for any kind
};

/// Does the task's score kind have a closed-form maximiser over a window?
bool has_closed_form(const Task& task);

/// The solver `automatic` picks for this task.
TimingSolver preferred_solver(const Task& task);

/// max c_j(t) over [lo, hi] (hi < lo is read as the single point lo, as
/// docs/spec.md §3's tolerance allows lo <= hi + 1e-6).
TimedReward best_time(const Task& task, double lo, double hi,
                      TimingSolver solver = TimingSolver::automatic);

/// The global method alone (exposed for tests and benchmarks).
TimedReward best_time_global(const Task& task, double lo, double hi, bool polish = true);

}  // namespace teamtask::timing
