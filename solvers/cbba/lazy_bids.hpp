#pragma once
// Lazy bid cache for the `constant` fuel model: the "accelerated greedy" of
// Minoux (1978) applied to CBBA's bundle building (seed eq. 2.2-2.5).
//
// Under `constant` fuel the marginal fuel of a task is fixed and, when the
// legs obey the triangle inequality (unrounded distances; rounded ones use
// the levels instead, docs/cbba.md "Rounded distances"), every gap of
// a longer prefix is a gap of the shorter one or a piece of one (same or
// later earliest start, same or earlier latest one), and rewards never grow
// with time, so c_ij never increases as the bundle grows (the property
// docs/cbba.md already uses to drop tasks with c_ij <= 0 for good). A c_ij
// computed for a shorter prefix is therefore an upper bound for the current
// one. The candidates sit in a max-heap keyed by their latest c_ij; selection
// refreshes only the top ones until the top is exact for the current prefix
// and winnable. The pick is exactly eq. 2.4 over exact c_ij (highest c_ij,
// lowest task on ties); a task within a relative 1e-9 of the pick is always
// refreshed, so rounding in the bound cannot change it, unless its bound is
// its ceiling (below): then no rounding can lift c_ij above it.
//
// The ceiling. A task with an exponential reward (discount >= 0, value >= 0)
// that the empty path reaches by its window's start scores there
// c = value - fuel_ij, computed exactly as every gap computes it: t = lo =
// start gives exp(-0) = 1. Every other gap, at any depth, starts at
// lo >= start, where exp of a non-positive argument is <= 1 in floating
// point too, and pays the same constant fuel, so its computed c_ij is <= that
// c bit for bit. A candidate whose bound is its ceiling and that ranks behind
// the top (lower bound, or an equal one and a higher task) can therefore never
// be picked over it: it needs no refresh, however close its bound is. This
// is what makes tied bids (e.g. fuel 0, every task reachable by its start,
// docs/cbba.md "Scale") cheap: without it every tied task was re-scored at
// every depth.
//
// Every evaluation is kept as a record (depth, c_ij, gap) on a per-task stack:
// the depth-0 value in a dense array (it is never popped), the deeper ones in
// one arena whose depths never decrease, so a truncation of the bundle to
// length n pops exactly the records deeper than n and every remaining one is
// again exact for its own prefix and an upper bound for the current one.
//
// The candidates are kept in two parts. Most keys never move from their
// depth-0 value: those candidates stay in one array sorted once by
// (c_ij on the empty path desc, task asc) and are consumed from its front
// (the "static" candidates, 4 bytes each). A candidate whose key changed
// (refreshed, put back after parking or a truncation) moves to a small
// indexed max-heap. The top is the better of the two fronts, in the same
// (key desc, task asc) order as one heap over all of them.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "model/problem.hpp"
#include "scoring/insertion.hpp"

namespace teamtask::cbba {

/// May a c_ij whose upper bound is `bound` reach `c`? The bound is exact in
/// exact arithmetic; the relative slack of 1e-9 absorbs rounding in the
/// window arithmetic (a bound within it is always recomputed).
inline bool may_exceed(double bound, double c) {
  return bound + 1e-9 * std::max(1.0, std::abs(bound)) >= c;
}

class LazyBids {
 public:
  /// c_ij of one task for the bundle prefix of length `depth`.
  struct Record {
    double score;      ///< c_ij, when alive
    TaskIndex task;
    int position;      ///< best gap (docs/spec.md §3); kNone: infeasible or c_ij <= 0 (dead at depth >= this)
    int depth;         ///< prefix length it was computed for
    int prev;          ///< older record of the same task in the arena, -1: the depth-0 one
    bool alive() const { return position != kNone; }
  };
  /// The selection of eq. 2.4 at the current depth (task kNone: nothing winnable).
  struct Pick {
    TaskIndex task = kNone;
    int position = kNone;
    double score = 0.0;
    double bid = 0.0;
  };
  /// What a bundle-building rule may bid: bid(c) = c or min(c, cap) (warping).
  struct BidRule {
    bool capped = false;
    double cap = 0.0;
    double bid(double c) const { return capped && cap < c ? cap : c; }
  };

  /// Largest number of tasks for which the slot table is dense (indexed by task; below).
  static constexpr int kDenseSlotTasks = 4096;
  /// `dense_slot_tasks`: that limit (tests pass 0 to run the hash table on small instances).
  LazyBids(const Problem& problem, AgentIndex self, int dense_slot_tasks = kDenseSlotTasks);

  /// Whether depth 0 has been evaluated (start()).
  bool started() const { return started_; }
  /// Evaluates every compatible task on the empty path (depth 0); tasks that
  /// are infeasible or score <= 0 there are never candidates.
  void start(const scoring::PathState& path);

  /// eq. 2.4 at depth path.size(): the winnable task (bid > 0 beating
  /// (y_ij, z_ij), docs/spec.md §3) with the highest exact c_ij, lowest task on ties.
  /// Candidates found not winnable are parked (out of the heap) until
  /// something that decides their winnability changes: their belief
  /// (belief_changed), their bound or, with a bid cap, the cap (truncate).
  Pick select(const scoring::PathState& path, std::span<const AgentIndex> z,
              std::span<const double> y, const BidRule& rule);
  /// The pick enters the bundle (leaves the candidates).
  void take(TaskIndex j);
  /// (z_ij, y_ij) of task j changed: a parked j becomes a candidate again.
  void belief_changed(TaskIndex j) {
    if (has(j, kParked)) unpark(j);
  }
  /// The bundle was truncated to length n; `released` are the tasks that left it.
  void truncate(int n, std::span<const TaskIndex> released);

  /// c_ij of task j on the empty path, a bound at every depth (0: never a candidate).
  double bound0(TaskIndex j) const { return score0_[j]; }
  /// The records of task j, oldest (depth 0) first, into `out` (cleared).
  void history(TaskIndex j, std::vector<Record>& out) const;
  /// Depth of the newest record (0: only the depth-0 values): every record
  /// is for a prefix this long or shorter.
  int deepest() const { return records_.empty() ? 0 : records_.back().depth; }
  /// Number of evaluations of c_ij so far (a statistic).
  long long evaluations() const { return evaluations_; }

 private:
  struct Entry {
    double score;
    TaskIndex task;
    int slot = -1;  ///< heap entries: the task's slot (slots_); unused elsewhere
  };
  static bool ahead(const Entry& a, const Entry& b) {
    return a.score > b.score || (a.score == b.score && a.task < b.task);
  }
  /// Per-task state bits (flags_).
  enum Flag : unsigned char {
    kInBundle = 1,  ///< in the bundle
    kParked = 2,    ///< alive, not in the bundle, known not winnable
    kCeiling = 4,   ///< score0_ is a bit-exact upper bound of c_ij at every depth
    kStatic = 8,    ///< a candidate in order_ (at or after cursor_), keyed by score0_
    kPending = 16,  ///< unparked, in pending_: select() decides it first (heap or parked again)
    kSlot = 32,     ///< hashed slot table: has a slot in slots_ (arena records or a heap place)
  };
  bool has(TaskIndex j, Flag f) const { return (flags_[j] & f) != 0; }
  void set(TaskIndex j, Flag f) { flags_[j] = static_cast<unsigned char>(flags_[j] | f); }
  void clear(TaskIndex j, Flag f) { flags_[j] = static_cast<unsigned char>(flags_[j] & ~f); }
  /// The per-task links that only re-keyed tasks need, in a small
  /// open-addressing table instead of two arrays over every task (docs/cbba.md,
  /// "Under 500 MB"): most candidates never leave the sorted array. Up to
  /// kDenseSlotTasks tasks the table is one slot per task instead (slot j is
  /// task j's: no probing, no kSlot flag; 12 bytes per task, at most 48 KB
  /// per agent). Every function that reaches a slot is compiled once per
  /// kind (template <bool Dense>) and the public entry points choose the
  /// kind once, so the dense kind reads plain arrays with no test of the
  /// kind or of kSlot (docs/cbba.md, "Back under 20 M").
  struct Slot {
    TaskIndex task = kNone;  ///< hashed kind: kNone when free (the dense kind leaves it unused)
    int head = -1;           ///< newest arena record, -1: only the depth-0 one
    int heap_pos = -1;       ///< index in heap_, -1 when not in it
  };
  /// The slot of task j (dense: every task has one; hashed: j has kSlot).
  template <bool Dense>
  int find_slot(TaskIndex j) const {
    if constexpr (Dense) {
      return j;
    } else {
      const std::size_t mask = slots_.size() - 1;
      std::size_t n = slot_hash(j) & mask;
      while (slots_[n].task != j) n = (n + 1) & mask;
      return static_cast<int>(n);
    }
  }
  /// The slot of task j, created when it has none (hashed: may move every slot).
  template <bool Dense>
  int slot_of(TaskIndex j) {
    if constexpr (Dense) {
      return j;  // head and heap_pos are -1 while it links nothing
    } else {
      return has(j, kSlot) ? find_slot<false>(j) : new_hashed_slot(j);
    }
  }
  int new_hashed_slot(TaskIndex j);
  /// Frees task j's slot when it links nothing (no record, not in the heap);
  /// hashed: may move other slots. A dense slot that links nothing is free.
  template <bool Dense>
  void release_slot(TaskIndex j) {
    if constexpr (!Dense) release_hashed_slot(j);
  }
  void release_hashed_slot(TaskIndex j);
  static std::size_t slot_hash(TaskIndex j) {
    return (static_cast<std::uint32_t>(j) * 2654435761U) >> 7;  // Knuth's multiplicative hash
  }
  /// Index of task j's newest arena record, -1: only the depth-0 one.
  template <bool Dense>
  int head_index(TaskIndex j) const {
    if constexpr (Dense) {
      return slots_[static_cast<std::size_t>(j)].head;
    } else {
      return has(j, kSlot) ? slots_[static_cast<std::size_t>(find_slot<false>(j))].head : -1;
    }
  }
  /// Task j's newest record (j a candidate: score0_[j] > 0).
  template <bool Dense>
  Record head(TaskIndex j) const {
    const int h = head_index<Dense>(j);
    if (h < 0) return Record{.score = score0_[j], .task = j, .position = 0, .depth = 0, .prev = -1};
    return records_[static_cast<std::size_t>(h)];
  }
  /// The newest record of the candidate of entry e (top() or the heap): a
  /// heap entry names its slot, a static candidate has only its depth-0 record.
  Record head_of(const Entry& e) const {
    const int h = e.slot >= 0 ? slots_[static_cast<std::size_t>(e.slot)].head : -1;
    if (h < 0) return Record{.score = score0_[e.task], .task = e.task, .position = 0, .depth = 0, .prev = -1};
    return records_[static_cast<std::size_t>(h)];
  }
  /// The best candidate by (key desc, task asc); task kNone when there is none.
  Entry top();
  /// The tasks of `entries` (ascending task, scores > 0) by (score desc,
  /// task asc) into `out` (sized), in linear time (lazy_bids.cpp).
  void sort_by_key(const std::vector<Entry>& entries, std::vector<TaskIndex>& out);
  /// select() and truncate() for one slot kind (chosen by them, once per call).
  template <bool Dense>
  Pick select_in(const scoring::PathState& path, std::span<const AgentIndex> z,
                 std::span<const double> y, const BidRule& rule);
  template <bool Dense>
  void truncate_in(int n, std::span<const TaskIndex> released);
  /// Takes candidate j out of the candidates (static or heap).
  template <bool Dense>
  void remove_candidate(TaskIndex j);
  /// Pushes task j's record for `depth`; returns j's slot.
  template <bool Dense>
  int push_record(TaskIndex j, int depth, const scoring::Insertion& ins);
  /// Evaluates j on the current path (depth path.size()) and re-keys it.
  template <bool Dense>
  void refresh(TaskIndex j, const scoring::PathState& path);
  /// Puts j back among the candidates after a truncation (if alive, not in the bundle).
  template <bool Dense>
  void restore(TaskIndex j);
  /// Parks candidate j (out of the candidates).
  template <bool Dense>
  void park(TaskIndex j, bool capped);
  /// Marks j parked (j is in no structure).
  void mark_parked(TaskIndex j, bool capped);
  /// j's winnability may have changed: decided again by the next select().
  void unpark(TaskIndex j);
  /// Decides every pending task: to the heap if its bound is winnable, else parked again.
  template <bool Dense>
  void decide_pending(std::span<const AgentIndex> z, std::span<const double> y, const BidRule& rule);
  /// Is the key `bound` of candidate j its ceiling (no c_ij of j can exceed it)?
  bool at_ceiling(TaskIndex j, double bound) const { return has(j, kCeiling) && bound == score0_[j]; }
  /// A candidate that must be refreshed before `top` is certain, kNone if none.
  TaskIndex uncertain_below(const Entry& top, int depth, std::span<const AgentIndex> z,
                            std::span<const double> y, const BidRule& rule);
  bool winnable(TaskIndex j, double c, std::span<const AgentIndex> z, std::span<const double> y,
                const BidRule& rule) const;

  template <bool Dense>
  void heap_push(TaskIndex j);
  template <bool Dense>
  void heap_remove(TaskIndex j);
  void sift_up(int n);
  void sift_down(int n);
  /// Puts e at heap node n (inline: every sift step calls it).
  void place(int n, const Entry& e) {
    heap_[static_cast<std::size_t>(n)] = e;
    slots_[static_cast<std::size_t>(e.slot)].heap_pos = n;
  }

  const Problem* problem_;
  AgentIndex self_;
  bool started_ = false;
  long long evaluations_ = 0;
  std::vector<double> score0_;      ///< [task] c_ij on the empty path, 0: never a candidate
  std::vector<Record> records_;     ///< arena of the records at depth >= 1, depths non-decreasing
  std::vector<TaskIndex> order_;    ///< depth-0 candidates by (score0_ desc, task asc)
  std::size_t cursor_ = 0;          ///< no static candidate lies before order_[cursor_]
  std::vector<Entry> heap_;         ///< the other candidates, max-heap by (key desc, task asc)
  std::vector<Slot> slots_;         ///< the tasks with kSlot, open addressing (size a power of 2)
  std::size_t slots_used_ = 0;
  bool dense_slots_ = false;        ///< slots_[j] is task j's slot (kDenseSlotTasks)
  std::vector<unsigned char> flags_;    ///< [task] Flag bits
  std::vector<TaskIndex> parked_list_;  ///< tasks parked under a bid cap (some unparked since)
  std::vector<TaskIndex> pending_;      ///< unparked since the last select() (kPending)
  std::vector<int> stack_;          ///< scratch of uncertain_below
};

}  // namespace teamtask::cbba
