#pragma once
// The local state of one CBBA agent (seed 2.3): bundle b_i, path p_i with
// times tau_i, winners z_i, winning bids y_i and timestamps s_i, plus the
// caches that make bundle building and consensus incremental. Only the agent
// itself (through bundle.cpp, consensus.cpp, release.cpp) touches it; the
// runner moves Messages between agents and never reads another's state.

#include <cassert>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "model/problem.hpp"
#include "scoring/insertion.hpp"
#include "solvers/cbba/lazy_bids.hpp"
#include "solvers/cbba/winner_index.hpp"

namespace teamtask::cbba {

/// Round number of the latest information an agent holds about another (eq. 2.6).
using Stamp = std::int64_t;
/// "Never": the round of an event that has not happened.
inline constexpr Stamp kNever = std::numeric_limits<Stamp>::max();

/// c_ij of one task for one bundle prefix (eq. 2.2-2.3), plus the runner-up
/// gap so that the next prefix can be scored without rescanning the path.
struct Candidate {
  TaskIndex task;  ///< the task
  int position;    ///< gap of its best insertion into the prefix (ties: smallest)
  double score;    ///< its best marginal score c_ij (feasible insertion)
  /// The second feasible gap in the order of docs/spec.md §3 (marginal desc, position asc),
  /// kNone when it is not known or does not exist (see `complete`).
  int second_position = kNone;
  double second_score = 0.0;
  /// Every feasible gap of the prefix is among {position, second_position}.
  /// When false and second_position is kNone, nothing is known below the best.
  bool complete = false;
};

class AgentState {
 public:
  /// dense_slot_tasks: the lazy cache's slot table (LazyBids).
  AgentState(const Problem& problem, AgentIndex self, int dense_slot_tasks = LazyBids::kDenseSlotTasks);

  AgentIndex self() const { return self_; }
  int num_tasks() const { return static_cast<int>(z_.size()); }

  // --- seed 2.3 vectors -------------------------------------------------
  /// b_i: tasks in the order they were added (eq. 2.5, 2.8).
  const std::vector<TaskIndex>& bundle() const { return bundle_; }
  /// The bid placed for bundle()[n] (what y_i held when it was added).
  const std::vector<double>& bundle_bids() const { return bundle_bids_; }
  /// c_ij of bundle()[n] when it was selected (= the bid unless warped).
  const std::vector<double>& bundle_scores() const { return bundle_scores_; }
  /// The path gap bundle()[n] was inserted at (into the prefix of length n).
  const std::vector<int>& bundle_positions() const { return bundle_positions_; }
  /// The start time of bundle()[n].
  const std::vector<double>& bundle_times() const { return bundle_times_; }
  /// p_i and tau_i: tasks in execution order with fixed start times.
  const scoring::PathState& path() const { return path_; }
  /// Instrumentation set by the runner before the first round: the timing
  /// rule of the path's insertions and where to log them (nullptr: nowhere).
  void instrument(scoring::InsertionTiming timing, std::vector<InsertionRecord>* log) {
    path_.set_timing(timing);
    path_.record_insertions(log);
  }
  /// z_i[j]: who agent i believes wins task j, kNone for nobody. Index: task.
  const std::vector<AgentIndex>& z() const { return z_; }
  /// y_i[j]: the winning bid agent i believes in, 0 with no winner. Index: task.
  const std::vector<double>& y() const { return y_; }
  /// s_i[k]: round of the latest information about agent k (eq. 2.6). Index: agent.
  const std::vector<Stamp>& s() const { return s_; }
  std::vector<Stamp>& s_mut() { return s_; }

  /// Sets (z_ij, y_ij); when that changes the pair, appends j to the change
  /// log and keeps the per-winner index. Every write of z or y goes through
  /// here, or through stage_belief while staging (below).
  /// Inline: consensus calls it for every adopted row.
  [[gnu::always_inline]] void set_belief(TaskIndex j, AgentIndex winner, double bid) {
    assert(!staging());
    if (z_[j] == winner && y_[j] == bid) return;
    if (tracking_ && !touched(j)) remember(j, z_[j], y_[j]);
    if (z_[j] != winner) {
      won_.move(j, z_[j], winner);
      z_[j] = winner;
    }
    y_[j] = bid;
    log_.push_back(j);
    if (lazy_bids) lazy_bids->belief_changed(j);
  }

  // --- publication and staging (mailbox.cpp, docs/cbba.md "Memory") ------
  /// One (z_j, y_j) row.
  struct Row {
    TaskIndex task;
    AgentIndex z;
    double y;
  };
  /// From now on every row changed after a publication is remembered with
  /// the value it was published with (the rows start as never published:
  /// no winner, bid 0), so that a message can list the rows that differ
  /// from the previous one without a copy of the rows (mailbox.cpp).
  void track_publication() { tracking_ = true; }
  /// The rows changed since the last mark_published(), in the order of
  /// their first change, each with its value at that publication.
  const std::vector<Row>& unpublished() const { return changed_; }
  /// The current rows are published: forgets unpublished().
  void mark_published();

  /// A thread's scratch for staged rows (indexed by task; only the entries
  /// an agent staged are meaningful, during its staging).
  struct StagedRows {
    std::vector<AgentIndex> z;
    std::vector<double> y;
  };
  /// The delivery phase begins, right after a publication: until
  /// end_staging() every set_belief goes to `scratch`, so the rows z(), y()
  /// stay as published while neighbours read them, and belief() gives the
  /// agent's current (staged or published) values.
  void begin_staging(StagedRows& scratch);
  /// Keeps the staged values (in unpublished()); the scratch is free again.
  void end_staging();
  /// Writes the values kept by end_staging() into z, y (after every
  /// neighbour has read them); unpublished() then holds the published ones.
  void apply_staged();
  /// (z_ij, y_ij) as the agent believes them now: the staged value while
  /// staging, else the row.
  struct Belief {
    AgentIndex z;
    double y;
  };
  Belief belief(TaskIndex j) const {
    if (staged_z_ != nullptr && touched(j)) return {staged_z_[j], staged_y_[j]};
    return {z_[j], y_[j]};
  }
  /// Between begin_staging() and end_staging()?
  bool staging() const { return staged_z_ != nullptr; }
  /// belief(j) while staging (consensus.cpp: every row it reads).
  [[gnu::always_inline]] Belief staged_belief(TaskIndex j) const {
    assert(staged_z_ != nullptr);
    if (touched(j)) return {staged_z_[j], staged_y_[j]};
    return {z_[j], y_[j]};
  }
  /// set_belief while staging (inline: consensus adopts rows through it).
  [[gnu::always_inline]] void stage_belief(TaskIndex j, AgentIndex winner, double bid) {
    assert(staged_z_ != nullptr);
    const bool staged = touched(j);
    const AgentIndex zj = staged ? staged_z_[j] : z_[j];
    if (zj == winner && (staged ? staged_y_[j] : y_[j]) == bid) return;
    if (!staged) remember(j, kNone, 0.0);  // the value is filled in by end_staging()
    if (zj != winner) won_.move(j, zj, winner);
    staged_z_[j] = winner;
    staged_y_[j] = bid;
    log_.push_back(j);
    if (lazy_bids) lazy_bids->belief_changed(j);
  }

  /// Appends j to the bundle and inserts it into the path (eq. 2.5); the
  /// caller sets (z_ij, y_ij) = (i, bid).
  void push_bundle(TaskIndex j, double score, double bid, int position, double time);
  /// Truncates the bundle to its first `n` tasks (eq. 2.8) and removes them
  /// from the path; z and y are the caller's business (eq. 2.7).
  void truncate_bundle(int n);

  /// The path of the bundle prefix b_i1..b_in (n <= |b_i|), built on demand
  /// and kept until a truncation shortens the bundle below it.
  const scoring::PathState& prefix_path(int n);

  // --- bid caches (bundle.cpp) -------------------------------------------
  /// `constant` fuel with unrounded legs (marginal gains diminish): the lazy
  /// cache, levels unused.
  std::optional<LazyBids> lazy_bids;
  /// Otherwise: levels[d] holds c_ij of every still possible task (every
  /// compatible one when legs are rounded) for the prefix b_i1..b_id,
  /// ascending task; valid for d < valid_levels; d < min(L_t, N_t).
  /// Times never move, so a truncation back to length d finds its level d intact.
  std::vector<std::vector<Candidate>> levels;
  int valid_levels = 0;

  // --- change log (consensus.cpp) -----------------------------------------
  /// Number of (z, y) changes so far (the event clock of this agent).
  long long events() const { return log_base_ + static_cast<long long>(log_.size()); }
  /// Task changed by event e, for log_begin() <= e < events().
  TaskIndex logged(long long e) const { return log_[static_cast<std::size_t>(e - log_base_)]; }
  long long log_begin() const { return log_base_; }
  /// Forgets events before e (no reader needs them any more).
  void trim_log(long long e);

  // --- per-winner index (consensus.cpp) ------------------------------------
  /// First task agent i believes agent a wins (kNone if none); next_won() walks on.
  TaskIndex first_won(AgentIndex a) const { return won_.first(a); }
  TaskIndex next_won(TaskIndex j) const { return won_.next(j); }
  /// Number of tasks agent i believes agent a wins.
  int won_count(AgentIndex a) const { return won_.count(a); }

  /// First round at whose end every s_ik was > 0 (kNever so far).
  Stamp complete_since = kNever;

 private:
  const Problem* problem_;
  AgentIndex self_;
  std::vector<TaskIndex> bundle_;
  std::vector<double> bundle_bids_;
  std::vector<double> bundle_scores_;
  std::vector<int> bundle_positions_;
  std::vector<double> bundle_times_;
  scoring::PathState path_;
  std::vector<scoring::PathState> prefixes_;  ///< prefix_path cache, valid below prefixes_valid_
  int prefixes_valid_ = 0;
  std::vector<TaskIndex> released_;           ///< scratch of truncate_bundle
  std::vector<AgentIndex> z_;   ///< [task]
  std::vector<double> y_;       ///< [task]
  std::vector<Stamp> s_;        ///< [agent]
  std::vector<TaskIndex> log_;  ///< tasks whose (z, y) changed, event log_base_ + position
  long long log_base_ = 0;
  WinnerIndex won_;             ///< tasks by believed winner (over the current beliefs)

  bool touched(TaskIndex j) const {
    return ((touched_[static_cast<std::size_t>(j) >> 6] >> (static_cast<unsigned>(j) & 63U)) & 1U) != 0;
  }
  void remember(TaskIndex j, AgentIndex z, double y) {
    touched_[static_cast<std::size_t>(j) >> 6] |= std::uint64_t{1} << (static_cast<unsigned>(j) & 63U);
    changed_.push_back({j, z, y});
  }

  bool tracking_ = false;
  /// [task / 64] bit: j is in changed_ (cleared by mark_published).
  std::vector<std::uint64_t> touched_;
  /// The rows changed since the last publication: the published value, or
  /// the staged one between end_staging() and apply_staged().
  std::vector<Row> changed_;
  AgentIndex* staged_z_ = nullptr;  ///< scratch while staging, else nullptr
  double* staged_y_ = nullptr;
  bool kept_staged_ = false;        ///< end_staging() done, apply_staged() not yet
};

}  // namespace teamtask::cbba
