#pragma once
// Sequential greedy assignment (SGA, docs/spec.md §3): the centralized reference that
// CBBA reproduces under diminishing marginal gains (Choi, Brunet & How 2009).

#include "model/problem.hpp"
#include "model/solution.hpp"
#include "scoring/insertion.hpp"

namespace teamtask::sga {

struct Options {
  /// eq. 2.2's best time in each window (default) or docs/spec.md §3's t = lo; the two
  /// agree when every reward is non-increasing.
  scoring::InsertionTiming timing = scoring::InsertionTiming::optimal;
  bool record_insertions = false;  ///< fill Solution::insertions (verify --timing)
};

/// Starting from empty paths, repeatedly assigns the (agent, task) pair with
/// the highest marginal score (docs/spec.md §3 insertion rule; ties to the lowest agent
/// id, then the lowest task id) among unassigned tasks and agents whose bundle
/// is not full, while that score is > 0. Status `converged`.
/// Throws UnsupportedError for moving targets.
Solution solve(const Problem& problem, const Options& options = {});

}  // namespace teamtask::sga
