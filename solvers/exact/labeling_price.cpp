// One pass of the pricing labeling (labeling_relaxed.hpp): best adjusted
// paths of one agent with elementarity enforced on a critical set Theta.
// Labels are extended level by level (by number of tasks). A label's set
// holds the Theta tasks it visited and those it can no longer reach (Feillet
// et al. 2004, restricted to Theta as in Righini & Salani 2009), so M
// dominates L at the same last task when set(M) is a subset of set(L),
// count(M) <= count(L), ready(M) <= ready(L) and adjusted(M) >= adjusted(L):
// the labeling's rewards never increase with time (the rewards themselves,
// or their non-increasing envelopes when the agent re-times,
// agent_graph.hpp), so every elementary completion of L (its tasks outside
// set(L), none of them L's last) is a completion of M that scores at least
// as much. With Theta = every task, every path is elementary. Subset-row
// cuts (labeling_cuts.hpp) add a parity per cut and weaken the score test
// by the duals of the cuts where M is odd and L even.

#include <algorithm>
#include <functional>
#include <optional>
#include <queue>

#include "solvers/exact/labeling_cuts.hpp"
#include "solvers/exact/labeling_detail.hpp"
#include "solvers/exact/labeling_relaxed.hpp"
#include "solvers/exact/labeling_time_bound.hpp"

namespace teamtask::exact::detail {

CriticalSet CriticalSet::all(const AgentGraph& g) {
  CriticalSet c;
  c.slot.resize(static_cast<std::size_t>(g.num_tasks));
  for (int k = 0; k < g.num_tasks; ++k) c.slot[static_cast<std::size_t>(k)] = k;
  c.size = g.num_tasks;
  return c;
}

CriticalSet CriticalSet::none(const AgentGraph& g) {
  CriticalSet c;
  c.slot.assign(static_cast<std::size_t>(g.num_tasks), -1);
  return c;
}

void CriticalSet::add(TaskIndex k) {
  if (contains(k)) return;
  slot[static_cast<std::size_t>(k)] = size++;
}

namespace {

constexpr int kClockEvery = 256;  ///< labels between deadline checks

using Heap = std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>,
                                 std::greater<>>;

/// Heap entries best first (ties: lower label index first).
std::vector<std::pair<double, int>> drain(Heap& heap) {
  std::vector<std::pair<double, int>> found;
  while (!heap.empty()) {
    found.push_back(heap.top());
    heap.pop();
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return a.first > b.first || (a.first == b.first && a.second < b.second);
  });
  return found;
}

class Pricer {
 public:
  Pricer(const AgentGraph& g, std::span<const double> pi, double floor, int max_columns,
         const Deadline& deadline, long long budget, int beam, const CriticalSet& critical,
         const CutDuals* cuts, bool time_bound)
      : g_(g), pi_(pi), floor_(floor), max_columns_(std::max(1, max_columns)), beam_(beam),
        deadline_(deadline), budget_(budget), critical_(critical), bits_(std::max(1, critical.size)),
        parity_(g, cuts), buckets_(static_cast<std::size_t>(g.num_tasks)) {
    if (time_bound) time_.emplace(g, pi);
    constant_gains_ = !g.retime;
    for (const TaskIndex m : g.tasks) {
      if (g.plain[static_cast<std::size_t>(m)] == 0 || g.discount[m] != 0.0) constant_gains_ = false;
    }
  }

  RelaxedPricing run() {
    set_.assign(static_cast<std::size_t>(bits_.words()), 0);
    for (const TaskIndex m : g_.tasks) {
      if (slot(m) >= 0) critical_tasks_.push_back(m);
      // A bound on m's gain anywhere after a first task: its reward at its
      // earliest start on any path, the least fuel into it, its price.
      const double fuel = g_.path_fuel ? g_.min_in_fuel[m] : g_.task_fuel[m];
      const double gain = g_.reward(m, g_.earliest[static_cast<std::size_t>(m)]) - fuel - pi_[m];
      if (gain > 0.0) static_gains_.emplace_back(gain, m);
    }
    std::sort(static_gains_.begin(), static_gains_.end(),
              [](const auto& a, const auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
    std::vector<int> level;
    for (const TaskIndex k : g_.tasks) {
      if (stopped_) break;
      Label l;
      if (!detail::extend(g_, pi_, nullptr, kNone, k, l)) continue;
      parity_.first(k);
      add(l, nullptr, level);
    }
    first_level_done_ = !stopped_;
    std::vector<int> next;
    while (!level.empty() && !stopped_) {
      if (beam_ > 0 && static_cast<int>(level.size()) > beam_) {
        // Heuristic: extend the most promising labels only; the others stay
        // open (alive, not extended), so the upper bound accounts for them.
        std::partial_sort(level.begin(), level.begin() + beam_, level.end(), [&](int a, int b) {
          const double ba = labels_[static_cast<std::size_t>(a)].bound;
          const double bb = labels_[static_cast<std::size_t>(b)].bound;
          return ba > bb || (ba == bb && a < b);
        });
        level.resize(static_cast<std::size_t>(beam_));
        truncated_ = true;
      }
      next.clear();
      for (const int id : level) {
        if (stopped_) break;
        Label& l = labels_[static_cast<std::size_t>(id)];
        if (!l.alive) continue;
        if (l.bound <= prune_floor() || l.count >= g_.max_bundle) {
          l.extended = true;
          continue;
        }
        extend_label(id, next);
      }
      level.swap(next);
    }
    return finish();
  }

 private:
  double prune_floor() const {
    return static_cast<int>(best_.size()) < max_columns_ ? floor_
                                                         : std::max(floor_, best_.top().first);
  }

  int slot(TaskIndex k) const { return critical_.slot[static_cast<std::size_t>(k)]; }

  /// Is task k on the path ending at label `id`?
  bool on_path(int id, TaskIndex k) const {
    for (int l = id; l != kNone; l = labels_[static_cast<std::size_t>(l)].parent) {
      if (labels_[static_cast<std::size_t>(l)].last == k) return true;
    }
    return false;
  }

  /// May task m follow `l` in an elementary completion (not its last task,
  /// not in its set, not out of reach)?
  bool open_after(const Label& l, const std::uint64_t* set, TaskIndex m) const {
    const int s = slot(m);
    if (m == l.last) return false;
    if (s >= 0) return !BitStore::test(set, s);  // Theta: reachability is in the set
    return !detail::unreachable(g_, l, m, detail::earliest_next(g_, l, m));
  }

  /// l.adjusted + the L_t - count best gains of the tasks open after `l`
  /// (each at most once: the completions that matter are elementary,
  /// labeling_relaxed.hpp). First with each task's gain at its earliest
  /// start on any path (sorted once per pass, so only the first few open
  /// tasks are looked at); when that cannot prune, with the gains at the
  /// earliest start after `l`, walking the same list until no task left can
  /// enter the best L_t - count (each task's true gain is at most both
  /// values, so the smaller sum is a bound too). Between the two, the time
  /// knapsack (labeling_time_bound.hpp) over the same open tasks; every
  /// bound holds for every elementary completion, so the smallest is kept.
  double completion_bound(const Label& l, const std::uint64_t* set) {
    const int slots = g_.max_bundle - l.count;
    if (slots <= 0) return l.adjusted;
    double quick = l.adjusted;
    int taken = 0;
    for (const auto& [gain, m] : static_gains_) {
      if (taken == slots) break;
      if (!open_after(l, set, m)) continue;
      quick += gain;
      ++taken;
    }
    if (quick <= prune_floor()) return quick;
    if (time_ && time_->may_beat_count(l.ready, slots)) {
      // Stopped once it reaches the count bound (short routes: after a few items).
      const double knapsack =
          l.adjusted +
          time_->bound(l.ready, [&](TaskIndex m) { return open_after(l, set, m); }, quick - l.adjusted);
      quick = std::min(quick, knapsack);
      if (quick <= prune_floor()) return quick;
    }
    // Gains that do not depend on the start time: the second stage would
    // sum the same gains of the same open tasks.
    if (constant_gains_) return quick;
    gains_.clear();
    // The gain of an open task is at most its static gain: only tasks whose
    // static gain beats the smallest of the best `slots` found can matter.
    for (const auto& [upper, m] : static_gains_) {
      if (static_cast<int>(gains_.size()) >= slots && upper <= gains_.front()) break;
      if (!open_after(l, set, m)) continue;
      const double gain = detail::gain_bound(g_, pi_, m, detail::earliest_next(g_, l, m));
      if (gain <= 0.0) continue;
      // gains_: a min-heap of the best `slots` gains so far.
      if (static_cast<int>(gains_.size()) < slots) {
        gains_.push_back(gain);
        std::push_heap(gains_.begin(), gains_.end(), std::greater<>());
      } else if (gain > gains_.front()) {
        std::pop_heap(gains_.begin(), gains_.end(), std::greater<>());
        gains_.back() = gain;
        std::push_heap(gains_.begin(), gains_.end(), std::greater<>());
      }
    }
    double sum = l.adjusted;
    for (const double gain : gains_) sum += gain;
    return std::min(quick, sum);
  }

  void extend_label(int id, std::vector<int>& next) {
    // Copy: labels_ may reallocate while children are added.
    const Label parent = labels_[static_cast<std::size_t>(id)];
    candidates_.clear();
    {
      const std::uint64_t* set = bits_.at(id);
      for (const TaskIndex k : g_.tasks) {
        if (k == parent.last) continue;
        const int s = slot(k);
        if (s >= 0 && BitStore::test(set, s)) continue;
        candidates_.push_back(k);
      }
    }
    for (const TaskIndex k : candidates_) {
      Label child;
      if (!detail::extend(g_, pi_, &parent, id, k, child)) continue;
      child.adjusted -= parity_.extend(id, k);  // sigma of the cuts k makes even
      // A Theta task outside the set was never visited; others may repeat.
      child.elementary = parent.elementary && (slot(k) >= 0 || !on_path(id, k));
      add(child, bits_.at(id), next);
      if (stopped_) return;
    }
    labels_[static_cast<std::size_t>(id)].extended = true;
  }

  /// Completes `l` (set, bound), records it as a path, files it in its bucket
  /// unless dominated, and queues it for extension.
  void add(Label l, const std::uint64_t* parent_set, std::vector<int>& queue) {
    // The set: parent's Theta tasks, the new task if in Theta, Theta tasks
    // out of reach from here.
    std::uint64_t* set = set_.data();
    if (parent_set != nullptr) {
      std::copy(parent_set, parent_set + bits_.words(), set);
    } else {
      std::fill(set_.begin(), set_.end(), 0);
    }
    if (slot(l.last) >= 0) BitStore::set(set, slot(l.last));
    for (const TaskIndex m : critical_tasks_) {
      const int s = slot(m);
      if (BitStore::test(set, s)) continue;
      if (l.count >= g_.max_bundle || detail::unreachable(g_, l, m, detail::earliest_next(g_, l, m))) {
        BitStore::set(set, s);
      }
    }
    l.bound = completion_bound(l, set);
    ++created_;
    std::optional<double> record;
    if (detail::can_close(g_, l)) {
      const double closed = l.adjusted - detail::closing_fuel(g_, l);
      if (closed > prune_floor()) record = closed;
    }
    if (!record && l.bound <= prune_floor()) {
      check_clock();
      return;  // neither a useful path nor a useful prefix
    }
    // Dominance within the bucket of the last task.
    std::vector<int>& bucket = buckets_[static_cast<std::size_t>(l.last)];
    for (std::size_t b = 0; b < bucket.size();) {
      const int other = bucket[b];
      const Label& m = labels_[static_cast<std::size_t>(other)];
      if (m.count <= l.count && m.ready <= l.ready && m.adjusted >= l.adjusted &&
          bits_.subset(bits_.at(other), set) &&
          (!parity_.active() || m.adjusted - parity_.odd_over_scratch(other) >= l.adjusted)) {
        check_clock();
        return;  // dominated (its closing is no better than m's either)
      }
      if (l.count <= m.count && l.ready <= m.ready && l.adjusted >= m.adjusted &&
          bits_.subset(set, bits_.at(other)) &&
          (!parity_.active() || l.adjusted - parity_.scratch_over(other) >= m.adjusted)) {
        labels_[static_cast<std::size_t>(other)].alive = false;
        bucket[b] = bucket.back();
        bucket.pop_back();
        continue;
      }
      ++b;
    }
    const int id = static_cast<int>(labels_.size());
    labels_.push_back(l);
    std::copy(set, set + bits_.words(), bits_.add());
    parity_.store();
    bucket.push_back(id);
    if (record) {
      best_.emplace(*record, id);
      if (static_cast<int>(best_.size()) > max_columns_) best_.pop();
      if (l.elementary) {
        elementary_.emplace(*record, id);
        if (static_cast<int>(elementary_.size()) > max_columns_) elementary_.pop();
      }
    }
    queue.push_back(id);
    check_clock();
  }

  void check_clock() {
    if (created_ >= budget_) {
      stopped_ = true;
    } else if (created_ % kClockEvery == 0 && deadline_.expired()) {
      stopped_ = true;
      timed_out_ = true;
    }
  }

  RelaxedPricing finish() {
    RelaxedPricing out;
    out.stopped = stopped_;
    PricingResult& r = out.result;
    r.labels = created_;
    r.timed_out = timed_out_;
    r.complete = !stopped_ && !truncated_;
    const std::vector<std::pair<double, int>> found = drain(best_);
    for (const auto& [adjusted, id] : drain(elementary_)) {
      r.columns.push_back(detail::make_column(g_, labels_, id));
      r.adjusted.push_back(adjusted);
    }
    // The best recorded path (repeating or not) bounds every elementary one.
    if (!found.empty()) r.upper_bound = found.front().first;
    // Tasks repeated on recorded paths: the next critical set. Asking that
    // every recorded path, not only the best, be elementary costs passes but
    // gives the master more columns per round.
    for (const auto& [adjusted, id] : found) {
      if (!labels_[static_cast<std::size_t>(id)].elementary) add_repeated(id, out.repeated);
    }
    if (!r.complete) {
      // Any path not found extends a label that was never extended.
      for (const Label& l : labels_) {
        if (l.alive && !l.extended) r.upper_bound = std::max(r.upper_bound, l.bound);
      }
      if (!first_level_done_) {
        // Stopped before every first label existed: the root's completion bound.
        std::vector<double> gains;
        for (const TaskIndex m : g_.tasks) {
          // Earliest possible start and least fuel of m anywhere on a path.
          const double t = g_.earliest[static_cast<std::size_t>(m)];
          const double fuel = g_.path_fuel ? std::min(g_.task_fuel[m], g_.min_in_fuel[m]) : g_.task_fuel[m];
          const double gain = g_.reward(m, t) - fuel - pi_[m];
          if (gain > 0.0) gains.push_back(gain);
        }
        r.upper_bound = std::max(r.upper_bound, detail::top_sum(gains, g_.max_bundle));
      }
    }
    return out;
  }

  /// Adds to `out` the tasks that occur twice on the path ending at `id`.
  void add_repeated(int id, std::vector<TaskIndex>& out) const {
    std::vector<TaskIndex> path;
    for (int l = id; l != kNone; l = labels_[static_cast<std::size_t>(l)].parent) {
      path.push_back(labels_[static_cast<std::size_t>(l)].last);
    }
    std::sort(path.begin(), path.end());
    for (std::size_t q = 1; q < path.size(); ++q) {
      if (path[q] == path[q - 1] && std::find(out.begin(), out.end(), path[q]) == out.end()) {
        out.push_back(path[q]);
      }
    }
  }

  const AgentGraph& g_;
  std::span<const double> pi_;
  double floor_;
  int max_columns_;
  int beam_;  ///< 0: exact; else labels extended per level
  bool truncated_ = false;  ///< the beam left labels open
  bool first_level_done_ = false;  ///< every one-task label was created
  const Deadline& deadline_;
  long long budget_;
  const CriticalSet& critical_;
  BitStore bits_;
  CutParity parity_;  ///< subset-row cut parities of the stored labels
  std::vector<Label> labels_;
  std::vector<std::vector<int>> buckets_;  ///< per last task: alive labels
  /// min-heaps of (closed adjusted score, label) of the best paths found,
  /// all of them and the elementary ones
  Heap best_;
  Heap elementary_;
  std::vector<std::uint64_t> set_;   ///< scratch: the set of the label being added
  std::vector<TaskIndex> candidates_;  ///< scratch: tasks a label may extend to
  std::vector<double> gains_;
  std::vector<TaskIndex> critical_tasks_;  ///< usable tasks in Theta
  std::vector<std::pair<double, TaskIndex>> static_gains_;  ///< positive gain bounds, best first
  std::optional<TimeKnapsack> time_;  ///< the time-resource bound, when enabled
  /// Every task's reward is constant in time (default kind, discount 0), so
  /// a gain bound does not depend on the start time.
  bool constant_gains_ = false;
  long long created_ = 0;
  bool stopped_ = false;
  bool timed_out_ = false;  ///< the deadline (not the budget) stopped it
};

}  // namespace

RelaxedPricing price_relaxed(const AgentGraph& g, std::span<const double> pi, double floor,
                             int max_columns, const Deadline& deadline, long long label_budget,
                             int beam, const CriticalSet& critical, const CutDuals* cuts, bool time_bound) {
  return Pricer(g, pi, floor, max_columns, deadline, label_budget, beam, critical, cuts, time_bound).run();
}

}  // namespace teamtask::exact::detail
