#pragma once
// The independent checker (docs/spec.md §2 and §5). It depends only on the model: it
// shares no code with the scoring engine or any solver, so that a bug there
// cannot hide itself here.

#include <optional>
#include <string>

#include "model/problem.hpp"
#include "model/solution.hpp"

namespace teamtask::verify {

enum class ViolationKind {
  instance_mismatch,   ///< the solution names another instance
  unknown_agent,       ///< an agent id not in the instance
  duplicate_agent,     ///< an agent listed twice
  missing_agent,       ///< an agent of the instance not listed
  times_mismatch,      ///< path and times differ in length
  unknown_task,        ///< a task id not in the instance
  conflict,            ///< a task in two paths, or twice in one
  bundle_length,       ///< a path longer than max_bundle
  incompatible,        ///< a task the agent's type may not perform
  arrival,             ///< a start time before the agent can be there
  window,              ///< a start time outside [start, end]
  return_deadline,     ///< back at home after return_by
  objective_mismatch,  ///< reported objective differs from the recomputed one
  bound_below_objective,  ///< a reported bound below the objective
  // Only from audit_insertions (verify --timing):
  insertion_window,     ///< a recorded insertion time outside its window [lo, hi]
  insertion_reward,     ///< a recorded reward that is not c_j(time)
  insertion_shortfall,  ///< a recorded time scoring below the window's best by more than the tolerance
  // Only from audit_paths (verify --timing):
  path_above_optimum,   ///< a path's reward above the proved optimum of its order
};
const char* to_string(ViolationKind kind);

struct Violation {
  ViolationKind kind;
  std::string message;  ///< one sentence naming the agent, task and numbers
};

struct CheckReport {
  std::optional<Violation> violation;  ///< the first violation found, if any
  double objective = 0.0;              ///< objective recomputed from the paths and times
  bool ok() const { return !violation.has_value(); }
};

/// Relative tolerance on the reported objective: |reported - recomputed| <=
/// kObjectiveTolerance * max(1, |recomputed|).
inline constexpr double kObjectiveTolerance = 1e-6;

/// Checks feasibility (docs/spec.md §2, tolerance kTimeTolerance on every time
/// inequality) and recomputes the objective. Never throws on a bad solution;
/// throws UnsupportedError for instances with moving targets.
///
/// The checks run in the order of ViolationKind, each over the whole solution
/// (agents in file order, positions in path order, both counted from 0), and
/// the first violation found is reported; docs/verify.md lists them.
/// `CheckReport::objective` is the recomputed objective of the times as given
/// once the structure is sound (ids known, no conflict, lengths, bundle size,
/// compatibility); it stays 0 when a structural check fails.
CheckReport check(const Problem& problem, const SolutionRecord& solution);

/// The objective (docs/spec.md §2) of the paths and times of `solution` as given, with
/// no feasibility check: the sum over agents of value_j * exp(-discount_j *
/// (t - start_j)) minus the fuel cost of the instance's fuel model; an empty
/// path scores 0. Throws std::invalid_argument when an agent or task id is not
/// in the instance or a path and its times differ in length, and
/// UnsupportedError for instances with moving targets.
double recompute_objective(const Problem& problem, const SolutionRecord& solution);

}  // namespace teamtask::verify
