#pragma once
// The insertion query of docs/spec.md §3 (seed eq. 2.2-2.3): the best position at
// which to insert a task into an agent's path whose times never move, its
// start time and its marginal score.
//
// PathState caches, for each gap n = 0..|p| of the path, the finish time and
// departure point of the previous stop, the start time and position (at that
// time) of the next one, and the length of the leg it replaces (moving
// targets: docs/spec.md §4, docs/scoring.md#moving-targets). A query is then O(1) per position
// (two leg lengths, one exp), never a re-walk of the path.

#include <limits>
#include <span>
#include <vector>

#include "model/problem.hpp"
#include "model/solution.hpp"

namespace teamtask::scoring {

/// How an insertion picks the start time in its window [lo, hi].
enum class InsertionTiming {
  optimal,   ///< eq. 2.2: the time maximising c_j over [lo, hi] (timing/best_time.hpp)
  earliest,  ///< t = lo, docs/spec.md §3's rule (the same when rewards never increase)
};

/// Result of an insertion query.
struct Insertion {
  int position = kNone;  ///< gap index 0..|p|, kNone when no position is feasible
  double time = 0.0;     ///< execution start time in [lo, hi] (lo for non-increasing rewards)
  double lo = 0.0;       ///< the gap's window
  double hi = 0.0;
  double marginal = -std::numeric_limits<double>::infinity();  ///< S(p + j) - S(p)
  bool feasible() const { return position != kNone; }
};

/// One agent's path with fixed execution times, plus the per-gap cache.
/// Invariant: the times are feasible for the agent (as produced by insertions).
class PathState {
 public:
  PathState(const Problem& problem, AgentIndex agent,
            InsertionTiming timing = InsertionTiming::optimal);

  /// How later queries choose their start times.
  void set_timing(InsertionTiming timing) { timing_ = timing; }
  /// Appends every later insert() to `log` (nullptr: stop recording).
  void record_insertions(std::vector<InsertionRecord>* log) { log_ = log; }

  AgentIndex agent() const { return agent_; }
  std::span<const TaskIndex> tasks() const { return tasks_; }
  std::span<const double> times() const { return times_; }
  int size() const { return static_cast<int>(tasks_.size()); }
  bool contains(TaskIndex j) const;

  /// Best position for task j (docs/spec.md §3): for each gap the window [lo, hi],
  /// feasible if lo <= hi + kTimeTolerance, t = the best time in [lo, hi]
  /// (lo when the reward never increases); marginal = reward(j, t) minus the
  /// marginal fuel; ties to the smallest position. Does not check
  /// compatibility, L_t or whether j is already in the path: callers do.
  Insertion best_insertion(TaskIndex j) const;

  /// The docs/spec.md §3 window and marginal score of task j at gap n alone
  /// (infeasible Insertion when the gap cannot take it).
  Insertion gap_insertion(TaskIndex j, int n) const;

  /// A test without square roots: false only when gap_insertion(j, n) is
  /// infeasible (true does not promise feasibility).
  bool may_fit(TaskIndex j, int n) const;

  /// best_insertion(k) after `insert(.., inserted_at, ..)`, given `before`,
  /// the best insertion of k just before that insert. O(1) unless the old
  /// best gap was the one split. Equal to best_insertion(k) by construction.
  Insertion refresh_after_insert(TaskIndex k, const Insertion& before, int inserted_at) const;

  /// Inserts j at `position` with start time `time` (from best_insertion).
  void insert(TaskIndex j, int position, double time);
  /// Removes j from the path; the other tasks keep their times.
  void remove(TaskIndex j);
  /// Removes every task.
  void clear();

 private:
  void rebuild_gaps();
  /// gap_insertion with the earliest arrival at j already computed (and,
  /// for a static j, the leg length d(prev, j) it came from).
  Insertion gap_insertion(TaskIndex j, int n, double d_in, double arrive) const;
  /// Earliest time the agent, leaving gap n's previous stop, meets task j.
  double earliest_arrival(TaskIndex j, int n) const;
  /// `path` fuel distance of gap n with j inserted at t when j or the next
  /// stop moves: in-leg + shadowing + following + out-leg (docs/spec.md §4).
  double moving_path_legs(TaskIndex j, int n, double t) const;

  const Problem* problem_;
  AgentIndex agent_;
  InsertionTiming timing_;
  std::vector<InsertionRecord>* log_ = nullptr;
  double velocity_;  ///< travel time = distance / velocity, exactly as docs/spec.md §2 writes it
  std::vector<TaskIndex> tasks_;  ///< path order
  std::vector<double> times_;     ///< start time per path entry
  // Per gap n (size |p| + 1): what precedes and follows an insertion there.
  std::vector<double> prev_finish_;  ///< avail (n = 0) or finish time of entry n-1
  std::vector<Point> prev_pos_;      ///< agent start (n = 0) or departure point of entry n-1
  std::vector<double> next_time_;    ///< start of entry n; for n = |p| the return deadline bound
  std::vector<Point> next_pos_;      ///< position of entry n at its start; for n = |p| the home position
  std::vector<double> replaced_leg_;  ///< distance flown prev -> next ('path' fuel), 0 where no leg exists
};

}  // namespace teamtask::scoring
