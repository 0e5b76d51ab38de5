#pragma once
// The eq. 2.2 audit behind `teamtask verify --timing`: for every insertion a
// solver recorded (window [lo, hi], chosen time, its reward), re-solve
// max c_j(t) over the window independently of timing/ and scoring/ — dense
// sampling refined by golden sections, and NLopt's AGS global method as a
// second solver — and report the worst shortfall of the chosen time.

#include <cstddef>
#include <optional>

#include "model/problem.hpp"
#include "model/solution.hpp"
#include "verify/check.hpp"

namespace teamtask::verify {

struct TimingAuditOptions {
  /// A chosen time may score below the re-solved best by at most
  /// tolerance * max(1, best).
  double tolerance = 1e-6;
  int samples = 2000;  ///< evenly spaced samples per window (plus both ends)
};

struct InsertionAudit {
  std::size_t checked = 0;         ///< insertions examined
  double worst_shortfall = 0.0;    ///< max over insertions of best - c_j(time), >= 0
  std::optional<std::size_t> worst;  ///< index of that insertion in the record
  double worst_best_time = 0.0;    ///< the re-solved best time of that insertion
  std::optional<Violation> violation;  ///< the first bad insertion, if any
  bool ok() const { return !violation.has_value(); }
};

/// The path audit: every non-empty path's reward at its times as given
/// against the best times of the same order (path_audit.cpp, from docs/spec.md §2
/// alone). Requires check() to have passed (ids known, lengths equal).
struct PathAudit {
  int paths = 0;        ///< non-empty paths examined
  int proved = 0;       ///< of which the best times are proved optimal (every reward non-increasing)
  double given = 0.0;   ///< total reward at the times as given
  double best = 0.0;    ///< total reward at the best times found, >= given
  double worst_gain = 0.0;          ///< the largest best - given of one path beyond the tolerance
  std::optional<int> worst_agent;   ///< the agent id of that path (none: no path gains more)
  std::optional<Violation> violation;  ///< a path above a proved optimum (path_above_optimum)
  bool ok() const { return !violation.has_value(); }
};

/// The audit above; `options.samples` times per position for the orders
/// whose optimum is not proved, `options.tolerance` relative to max(1, optimum).
PathAudit audit_paths(const Problem& problem, const SolutionRecord& solution,
                      const TimingAuditOptions& options = {});

/// The independent best of c_j over [lo, max(lo, hi)]: (time, reward).
std::pair<double, double> resolve_best_time(const Task& task, double lo, double hi,
                                            const TimingAuditOptions& options = {});

/// Audits solution.insertions (ids as in the file). Unknown task ids are
/// insertion_reward violations.
InsertionAudit audit_insertions(const Problem& problem, const SolutionRecord& solution,
                                const TimingAuditOptions& options = {});

}  // namespace teamtask::verify
