#include "solvers/cbba/lazy_bids.hpp"

#include <bit>
#include <cassert>
#include <cstdint>

#include "solvers/cbba/bid_rule.hpp"

namespace teamtask::cbba {

LazyBids::LazyBids(const Problem& problem, AgentIndex self, int dense_slot_tasks)
    : problem_(&problem),
      self_(self),
      score0_(static_cast<std::size_t>(problem.num_tasks()), 0.0),
      flags_(static_cast<std::size_t>(problem.num_tasks()), 0) {
  if (problem.num_tasks() <= dense_slot_tasks) {
    dense_slots_ = true;
    slots_.resize(static_cast<std::size_t>(problem.num_tasks()));
  }
}

namespace {

/// Below this many candidates std::sort is cheaper than the radix passes.
constexpr std::size_t kRadixMin = 1024;

/// The tasks of `entries` (pushed in ascending task order, every score
/// > 0) in (score desc, task asc) order, into `out`: a stable LSD radix
/// sort (8-bit digits) on the complemented bits of the score. For
/// positive doubles the bit pattern read as an unsigned integer grows with
/// the value, so ascending complemented bits is descending score, and
/// stability keeps equal scores in ascending task order: the same strict
/// order as std::sort with `ahead` (tasks are distinct), in linear time
/// (Knuth, TAOCP vol. 3, 5.2.5). Digits that every key shares are skipped.
void sort_by_key_impl(std::vector<std::uint64_t>& keys, std::vector<TaskIndex>& tasks,
                      std::vector<std::uint64_t>& keys2, std::vector<TaskIndex>& tasks2) {
  const std::size_t size = keys.size();
  for (int shift = 0; shift < 64; shift += 8) {
    std::size_t count[257] = {};
    for (const std::uint64_t k : keys) ++count[((k >> shift) & 0xFF) + 1];
    if (count[((keys[0] >> shift) & 0xFF) + 1] == size) continue;  // one digit: order kept
    for (int d = 0; d < 256; ++d) count[d + 1] += count[d];
    for (std::size_t n = 0; n < size; ++n) {
      const std::size_t at = count[(keys[n] >> shift) & 0xFF]++;
      keys2[at] = keys[n];
      tasks2[at] = tasks[n];
    }
    keys.swap(keys2);
    tasks.swap(tasks2);
  }
}

/// Is `ins`, task j's insertion into the empty path, the highest c_ij any
/// path can give j (lazy_bids.hpp, "The ceiling")? An exponential reward
/// with discount >= 0 and value >= 0, started at the window's start.
bool is_ceiling(const Problem& problem, TaskIndex j, const scoring::Insertion& ins) {
  const Task& task = problem.task(j);
  return problem.fuel_model() == FuelModel::constant && problem.reward_non_increasing(j) &&
         task.score.kind == ScoreFunction::Kind::exponential && task.discount >= 0.0 &&
         task.value >= 0.0 && ins.lo == task.start && ins.time == task.start;
}

}  // namespace

void LazyBids::start(const scoring::PathState& path) {
  assert(!started_ && path.size() == 0);
  started_ = true;
  // The depth-0 keys, sorted once (scratch of this thread: start() never spans threads).
  thread_local std::vector<Entry> sorted;
  sorted.clear();
  for (TaskIndex j = 0; j < problem_->num_tasks(); ++j) {
    if (!problem_->compatible(self_, j)) continue;
    const scoring::Insertion ins = path.gap_insertion(j, 0);  // the only gap
    ++evaluations_;
    if (!ins.feasible() || !(ins.marginal > 0.0)) continue;  // never a candidate
    score0_[j] = ins.marginal;
    set(j, kStatic);
    if (is_ceiling(*problem_, j, ins)) set(j, kCeiling);
    sorted.push_back({ins.marginal, j, -1});
  }
  order_.resize(sorted.size());
  if (sorted.size() < kRadixMin) {
    std::sort(sorted.begin(), sorted.end(), [](const Entry& a, const Entry& b) { return ahead(a, b); });
    for (std::size_t n = 0; n < sorted.size(); ++n) order_[n] = sorted[n].task;
  } else {
    sort_by_key(sorted, order_);
  }
  cursor_ = 0;
}

void LazyBids::sort_by_key(const std::vector<Entry>& entries, std::vector<TaskIndex>& out) {
  // Scratch of this thread (start() never spans threads).
  thread_local std::vector<std::uint64_t> keys, keys2;
  thread_local std::vector<TaskIndex> tasks2;
  const std::size_t size = entries.size();
  keys.resize(size);
  keys2.resize(size);
  tasks2.resize(size);
  for (std::size_t n = 0; n < size; ++n) {
    assert(entries[n].score > 0.0 && (n == 0 || entries[n - 1].task < entries[n].task));
    keys[n] = ~std::bit_cast<std::uint64_t>(entries[n].score);
    out[n] = entries[n].task;
  }
  sort_by_key_impl(keys, out, keys2, tasks2);
#ifndef NDEBUG
  for (std::size_t n = 1; n < size; ++n) {
    assert(ahead({score0_[out[n - 1]], out[n - 1]}, {score0_[out[n]], out[n]}));
  }
#endif
}

LazyBids::Entry LazyBids::top() {
  if (cursor_ < order_.size() && !has(order_[cursor_], kStatic)) {
    do {
      ++cursor_;
    } while (cursor_ < order_.size() && !has(order_[cursor_], kStatic));
    if (cursor_ >= 1024 && 2 * cursor_ >= order_.size()) {
      // Nothing before the cursor is read again: give its memory back
      // (docs/cbba.md, "Under 500 MB"); checked only when the cursor moved.
      order_.erase(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(cursor_));
      order_.shrink_to_fit();
      cursor_ = 0;
    }
  }
  if (cursor_ < order_.size()) {
    const TaskIndex j = order_[cursor_];
    const Entry front{score0_[j], j, -1};
    if (heap_.empty() || ahead(front, heap_.front())) return front;
  }
  if (heap_.empty()) return {0.0, kNone, -1};
  return heap_.front();
}

template <bool Dense>
void LazyBids::remove_candidate(TaskIndex j) {
  if (has(j, kStatic)) {
    clear(j, kStatic);  // top() steps over it
  } else {
    heap_remove<Dense>(j);
  }
}

template <bool Dense>
int LazyBids::push_record(TaskIndex j, int depth, const scoring::Insertion& ins) {
  assert(depth > 0);  // depth 0 is exact for every candidate from the start
  const bool alive = ins.feasible() && ins.marginal > 0.0;
  records_.push_back(Record{.score = alive ? ins.marginal : 0.0,
                            .task = j,
                            .position = alive ? ins.position : kNone,
                            .depth = depth,
                            .prev = -1});
  const int at = slot_of<Dense>(j);
  Slot& slot = slots_[static_cast<std::size_t>(at)];
  records_.back().prev = slot.head;
  slot.head = static_cast<int>(records_.size()) - 1;
  return at;
}

template <bool Dense>
void LazyBids::refresh(TaskIndex j, const scoring::PathState& path) {
  const scoring::Insertion ins = path.best_insertion(j);
  ++evaluations_;
  const int at = push_record<Dense>(j, path.size(), ins);
  const Record r = records_.back();  // its newest record
  if (!r.alive()) {
    remove_candidate<Dense>(j);  // infeasible now or c_ij <= 0: never again at this depth or deeper
    return;
  }
  if (has(j, kStatic)) {
    clear(j, kStatic);  // its key moved: from the sorted array to the heap
    heap_push<Dense>(j);
    return;
  }
  const Slot& slot = slots_[static_cast<std::size_t>(at)];  // no slot moved since push_record
  heap_[static_cast<std::size_t>(slot.heap_pos)].score = r.score;
  sift_up(slot.heap_pos);
  sift_down(slot.heap_pos);
}

bool LazyBids::winnable(TaskIndex j, double c, std::span<const AgentIndex> z,
                        std::span<const double> y, const BidRule& rule) const {
  // The bid is monotone in c, and so is `beats`: a bound that is not
  // winnable proves the exact c_ij is not either.
  const double bid = rule.bid(c);
  return bid > 0.0 && beats(bid, self_, y[j], z[j]);
}

TaskIndex LazyBids::uncertain_below(const Entry& top, int depth, std::span<const AgentIndex> z,
                                    std::span<const double> y, const BidRule& rule) {
  // Every other candidate ranks behind `top` by its key, an upper bound of
  // its c_ij; only a bound within the slack of top's exact c_ij that is not
  // exact yet, not its ceiling (it then cannot pass top: see above) and
  // could be winnable needs a look (usually none).
  auto uncertain = [&](const Entry& e) {
    return head_of(e).depth != depth && !at_ceiling(e.task, e.score) && winnable(e.task, e.score, z, y, rule);
  };
  // The static candidates, in key order (the whole array is sorted by
  // score0_, static or not): stop at the first beyond the slack.
  for (std::size_t n = cursor_; n < order_.size(); ++n) {
    const TaskIndex j = order_[n];
    if (!may_exceed(score0_[j], top.score)) break;
    if (!has(j, kStatic) || j == top.task) continue;
    if (uncertain(Entry{score0_[j], j, -1})) return j;  // static: only its depth-0 record
  }
  // The heap: a node beyond the slack hides its subtree.
  stack_.clear();
  const int size = static_cast<int>(heap_.size());
  if (size > 0) stack_.push_back(0);
  while (!stack_.empty()) {
    const int n = stack_.back();
    stack_.pop_back();
    const Entry& e = heap_[static_cast<std::size_t>(n)];
    if (!may_exceed(e.score, top.score)) continue;  // nor anything below it
    if (e.task != top.task && uncertain(e)) return e.task;
    for (int c = 2 * n + 1; c <= 2 * n + 2 && c < size; ++c) stack_.push_back(c);
  }
  return kNone;
}

LazyBids::Pick LazyBids::select(const scoring::PathState& path, std::span<const AgentIndex> z,
                                std::span<const double> y, const BidRule& rule) {
  return dense_slots_ ? select_in<true>(path, z, y, rule) : select_in<false>(path, z, y, rule);
}

template <bool Dense>
LazyBids::Pick LazyBids::select_in(const scoring::PathState& path, std::span<const AgentIndex> z,
                                   std::span<const double> y, const BidRule& rule) {
  const int depth = path.size();
  decide_pending<Dense>(z, y, rule);
  while (true) {
    const Entry best = top();
    if (best.task == kNone) break;
    const Record r = head_of(best);
    if (!winnable(best.task, r.score, z, y, rule)) {
      // Stays not winnable while its belief and bound stay (the bound only
      // falls between truncations) and the cap does not rise (deeper
      // depths have lower caps; only a truncation raises one).
      park<Dense>(best.task, rule.capped);
      continue;
    }
    if (r.depth != depth) {
      refresh<Dense>(best.task, path);
      continue;
    }
    const TaskIndex u = uncertain_below(best, depth, z, y, rule);
    if (u != kNone) {
      refresh<Dense>(u, path);
      continue;
    }
    return Pick{.task = best.task, .position = r.position, .score = r.score, .bid = rule.bid(r.score)};
  }
  return {};
}

void LazyBids::take(TaskIndex j) {
  if (dense_slots_) {
    remove_candidate<true>(j);
  } else {
    remove_candidate<false>(j);
  }
  set(j, kInBundle);
}

template <bool Dense>
void LazyBids::park(TaskIndex j, bool capped) {
  remove_candidate<Dense>(j);
  mark_parked(j, capped);
}

void LazyBids::mark_parked(TaskIndex j, bool capped) {
  set(j, kParked);
  // Without a cap the bound alone is not winnable, whatever the cap later.
  if (capped) parked_list_.push_back(j);
}

void LazyBids::unpark(TaskIndex j) {
  // Most tasks unparked by a belief change are still not winnable at the
  // next build (another agent's higher bid replaced a higher one): deciding
  // them there, before they enter the heap, spares a push and a pop each.
  clear(j, kParked);
  set(j, kPending);
  pending_.push_back(j);
}

template <bool Dense>
void LazyBids::decide_pending(std::span<const AgentIndex> z, std::span<const double> y,
                              const BidRule& rule) {
  // What select() would do with each of them at the top: park a bound that
  // is not winnable (the same rule and beliefs hold until it reaches the
  // top); the others are candidates with their current bound.
  for (const TaskIndex j : pending_) {
    if (!has(j, kPending)) continue;
    clear(j, kPending);
    if (winnable(j, head<Dense>(j).score, z, y, rule)) {
      heap_push<Dense>(j);
    } else {
      mark_parked(j, rule.capped);
    }
  }
  pending_.clear();
}

void LazyBids::truncate(int n, std::span<const TaskIndex> released) {
  if (dense_slots_) {
    truncate_in<true>(n, released);
  } else {
    truncate_in<false>(n, released);
  }
}

template <bool Dense>
void LazyBids::truncate_in(int n, std::span<const TaskIndex> released) {
  for (const TaskIndex j : released) clear(j, kInBundle);
  // The caps of the rebuilt depths may be higher: every task parked under
  // a cap is a candidate again.
  for (const TaskIndex j : parked_list_) {
    if (has(j, kParked)) unpark(j);
  }
  parked_list_.clear();
  // The arena's depths never decrease, so the records deeper than n (for
  // prefixes that no longer exist) are exactly its tail.
  while (!records_.empty() && records_.back().depth > n) {
    const TaskIndex j = records_.back().task;
    slots_[static_cast<std::size_t>(find_slot<Dense>(j))].head = records_.back().prev;
    records_.pop_back();
    release_slot<Dense>(j);
    restore<Dense>(j);
  }
  for (const TaskIndex j : released) restore<Dense>(j);
}

template <bool Dense>
void LazyBids::restore(TaskIndex j) {
  if (has(j, kInBundle) || !(score0_[j] > 0.0)) return;
  const Record h = head<Dense>(j);
  if (!h.alive()) return;  // dead for this prefix too (was never put back)
  if (has(j, kPending)) return;  // decided by the next select(), with this bound
  clear(j, kParked);       // a larger bound: decided again
  if (has(j, kStatic)) return;  // keyed by its depth-0 value already
  const int n = Dense || has(j, kSlot) ? slots_[static_cast<std::size_t>(find_slot<Dense>(j))].heap_pos : -1;
  if (n < 0) {
    heap_push<Dense>(j);
    return;
  }
  heap_[static_cast<std::size_t>(n)].score = h.score;  // an older, larger bound
  sift_up(n);
}

void LazyBids::history(TaskIndex j, std::vector<Record>& out) const {
  out.clear();
  if (!(score0_[j] > 0.0)) return;  // never a candidate
  for (int r = dense_slots_ ? head_index<true>(j) : head_index<false>(j); r >= 0; r = records_[static_cast<std::size_t>(r)].prev) {
    out.push_back(records_[static_cast<std::size_t>(r)]);
  }
  out.push_back(Record{.score = score0_[j], .task = j, .position = 0, .depth = 0, .prev = -1});
  for (std::size_t a = 0, b = out.size(); a + 1 < b; ++a, --b) std::swap(out[a], out[b - 1]);
}

int LazyBids::new_hashed_slot(TaskIndex j) {
  if (4 * (slots_used_ + 1) > 3 * slots_.size()) {
    // Grow to keep the table at most 3/4 full; heap entries name their slots.
    std::vector<Slot> old(std::max<std::size_t>(16, 2 * slots_.size()));
    old.swap(slots_);
    const std::size_t mask = slots_.size() - 1;
    for (const Slot& e : old) {
      if (e.task == kNone) continue;
      std::size_t n = slot_hash(e.task) & mask;
      while (slots_[n].task != kNone) n = (n + 1) & mask;
      slots_[n] = e;
    }
    for (Entry& e : heap_) e.slot = find_slot<false>(e.task);
  }
  const std::size_t mask = slots_.size() - 1;
  std::size_t n = slot_hash(j) & mask;
  while (slots_[n].task != kNone) n = (n + 1) & mask;
  slots_[n] = Slot{.task = j, .head = -1, .heap_pos = -1};
  ++slots_used_;
  set(j, kSlot);
  return static_cast<int>(n);
}

void LazyBids::release_hashed_slot(TaskIndex j) {
  std::size_t hole = static_cast<std::size_t>(find_slot<false>(j));
  if (slots_[hole].head >= 0 || slots_[hole].heap_pos >= 0) return;
  // Backward-shift deletion (linear probing, Knuth TAOCP vol. 3, 6.4
  // Algorithm R): every later slot of the run that may sit in the hole moves
  // there, so lookups never meet a gap before their task.
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t n = (hole + 1) & mask; slots_[n].task != kNone; n = (n + 1) & mask) {
    const std::size_t home = slot_hash(slots_[n].task) & mask;
    if (((n - home) & mask) < ((n - hole) & mask)) continue;  // its home lies after the hole
    slots_[hole] = slots_[n];
    if (slots_[hole].heap_pos >= 0) heap_[static_cast<std::size_t>(slots_[hole].heap_pos)].slot = static_cast<int>(hole);
    hole = n;
  }
  slots_[hole] = Slot{};
  --slots_used_;
  clear(j, kSlot);
}

// --- indexed binary max-heap ---------------------------------------------

void LazyBids::sift_up(int n) {
  const Entry e = heap_[static_cast<std::size_t>(n)];
  while (n > 0) {
    const int parent = (n - 1) / 2;
    if (!ahead(e, heap_[static_cast<std::size_t>(parent)])) break;
    place(n, heap_[static_cast<std::size_t>(parent)]);
    n = parent;
  }
  place(n, e);
}

void LazyBids::sift_down(int n) {
  const Entry e = heap_[static_cast<std::size_t>(n)];
  const int size = static_cast<int>(heap_.size());
  while (true) {
    int c = 2 * n + 1;
    if (c >= size) break;
    if (c + 1 < size && ahead(heap_[static_cast<std::size_t>(c + 1)], heap_[static_cast<std::size_t>(c)])) ++c;
    if (!ahead(heap_[static_cast<std::size_t>(c)], e)) break;
    place(n, heap_[static_cast<std::size_t>(c)]);
    n = c;
  }
  place(n, e);
}

template <bool Dense>
void LazyBids::heap_push(TaskIndex j) {
  const int slot = slot_of<Dense>(j);
  heap_.push_back({head<Dense>(j).score, j, slot});
  slots_[static_cast<std::size_t>(slot)].heap_pos = static_cast<int>(heap_.size()) - 1;
  sift_up(static_cast<int>(heap_.size()) - 1);
}

template <bool Dense>
void LazyBids::heap_remove(TaskIndex j) {
  Slot& slot = slots_[static_cast<std::size_t>(find_slot<Dense>(j))];
  const int n = slot.heap_pos;
  assert(n >= 0);
  slot.heap_pos = -1;
  const Entry last = heap_.back();
  heap_.pop_back();
  if (n != static_cast<int>(heap_.size())) {
    place(n, last);
    sift_up(n);
    sift_down(slots_[static_cast<std::size_t>(last.slot)].heap_pos);
  }
  release_slot<Dense>(j);
}

}  // namespace teamtask::cbba
